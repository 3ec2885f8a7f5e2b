// The run's files for ParaView and for a restart (RunOutput.H).
#include "RunOutput.H"

namespace entrain
{

template <int D>
dem::WindDrag<D> caseWindDrag(const CaseSettings& s, double zeroPlane, const dem::Box<D>& box)
{
    const dem::LogLawWind wind{s.wind.uStar, s.wind.kappa, s.roughnessLength(), zeroPlane};
    const dem::FluidProperties fluid{s.fluid.density, s.fluid.kinematicViscosity};
    dem::WindDrag<D> drag(wind, fluid, 0.1 * s.smallestDiameter(), s.wind.exposureInterval, box);
    drag.setModels(s.wind.dragModel, s.wind.turbulence); // wind/dragModel, wind/turbulence
    drag.setLift(s.wind.lift);                           // wind/liftModel
    // wind/profile, with the plan area that carries rho u*^2: Lx d in 2D (the monolayer's
    // depth d, as in its porosity), Lx Lz in 3D
    double planArea = box.length[0] * s.particles.diameter;
    if constexpr (D == 3)
    {
        planArea = box.length[0] * box.length[dem::spanwiseAxis];
    }
    drag.setProfile(s.wind.profile, planArea);
    return drag;
}

void describeGusts(const CaseSettings& s, double demStep)
{
    std::visit(
        [&](const auto& model)
        {
            if constexpr (std::decay_t<decltype(model)>::active)
            {
                const double every = model.sampleInterval();
                Foam::Info << "Gusts: wind/turbulence " << dem::modelName(s.wind.turbulence)
                           << ", seed " << model.field().seed() << ", " << model.field().modes()
                           << " Fourier modes, sampled every " << every << " s ("
                           << std::max(1L, std::lround(every / demStep))
                           << " DEM steps) and held per grain" << Foam::endl;
            }
        },
        s.wind.turbulence);
}

template <int D>
RunFigures runFigures(const dem::Simulation<D>& sim, const dem::BedSummary& bed,
                      const CaseSettings& s, double uStar, double wallTime, bool stoppedEarly)
{
    RunFigures f;
    f.uStar = uStar;
    f.simulatedTime = sim.time();
    f.wallTime = wallTime;
    f.bondsBroken = sim.bondsBroken();
    f.grains = bed.grains;
    f.crustGrains = bed.crustGrains;
    f.bonds = bed.bonds;
    f.timeStep = sim.timeStep();
    f.stiffnessScale = s.numerics.stiffnessScale;
    f.surfaceHeight = bed.surfaceHeight;
    f.zeroPlane = bed.zeroPlane;
    f.dimension = D;
    f.stoppedEarly = stoppedEarly;
    f.turbulence = dem::modelName(s.wind.turbulence);
    for (const auto& [key, value] :
         std::visit([](const auto& m) { return m.coefficientList(); }, s.wind.turbulence))
    {
        if (key == "seed")
        {
            f.gustSeed = value;
        }
    }
    return f;
}
template <int D>
bool Output<D>::maybeWrite(dem::Simulation<D>& sim, Ranks<D>& ranks, const dem::WindDrag<D>& drag,
                           const dem::EntrainmentMonitor<D>& monitor, double zeroPlane, bool force)
{
    const bool due = sim.time() >= next_ - 1e-12;
    const bool written = count_ > 0 && sim.time() <= lastTime_;
    if (!(interval_ > 0.0) || written || !(due || force))
    {
        return false;
    }
    lastTime_ = sim.time();
    const std::string k = std::to_string(count_++);
    while (next_ <= sim.time() + 1e-12)
    {
        next_ += interval_;
    }
    // A list rebuilt here is rebuilt the same way when the state is read back, so that
    // the continued run repeats this one exactly (dem::Simulation::restoreState).
    sim.refreshNeighbours();
    const dem::Simulation<D>& whole = ranks.whole();
    const std::vector<dem::TakeoffEvent<D>> events = ranks.allEvents(monitor.events());
    const std::vector<dem::BondBreak<D>> breaks = ranks.allBondBreaks(sim.bondBreaks());
    if (ranks.master())
    {
        dem::writeGrainsVtp(vtkFolder_ + "/particles_" + k + ".vtp", whole, owners(whole, ranks));
        dem::writeBondsVtp(vtkFolder_ + "/bonds_" + k + ".vtp", whole);
        grains_.add(sim.time() + offset_, "particles_" + k + ".vtp");
        bonds_.add(sim.time() + offset_, "bonds_" + k + ".vtp");
        writeRestart(whole, drag, events, monitor.surfaceHeight(), zeroPlane, breaks);
    }
    return true;
}

template <int D>
double Output<D>::restore(dem::Simulation<D>& sim, dem::WindDrag<D>& drag,
                          dem::EntrainmentMonitor<D>& monitor, double& surface)
{
    std::ifstream in(restartFolder_ + "/run.dat");
    std::string tag;
    double zeroPlane = 0.0;
    long lastUpdate = 0, exposed = 0, series = 0;
    in >> tag >> surface >> zeroPlane >> lastUpdate >> next_ >> exposed;
    if (!in || tag != "entrainFoamRestart1")
    {
        throw dem::BedFileError(restartFolder_ + "/run.dat", "is missing or not a restart file");
    }
    std::vector<double> fraction(exposed);
    for (double& f : fraction)
    {
        in >> f;
    }
    in >> series;
    for (long e = 0; e < series && in; ++e)
    {
        double t;
        std::string g, b;
        in >> t >> g >> b;
        if (Foam::Pstream::master()) // (each add rewrites the .pvd)
        {
            grains_.add(t, g);
            bonds_.add(t, b);
        }
    }
    if (!in)
    {
        throw dem::BedFileError(restartFolder_ + "/run.dat", "is truncated");
    }
    if (std::holds_alternative<dem::DragPartition>(drag.profile()))
    {
        // The factor in effect when the state was written (it changes only at exposure
        // updates) and the run's first, so that the continued run repeats the written one.
        dem::PartitionSolution first, last;
        in >> tag >> first.factor >> first.target >> first.logLawDrag >> first.drag >>
            last.factor >> last.target >> last.logLawDrag >> last.drag;
        if (!in || tag != "dragPartition")
        {
            throw dem::BedFileError(restartFolder_ + "/run.dat",
                                    "holds no drag-partition factor: it was written by a run "
                                    "with wind/profile logLaw, and the case now says "
                                    "dragPartition");
        }
        drag.restorePartition(first, last);
    }
    if (drag.gusty())
    {
        // The gusts held per grain since the last sample, that sample's step and the scales'
        // k and epsilon (kEpsilon): the continued run samples when the written one did.
        long lastSample = -1, held = 0;
        double bedK = 0.0, bedEpsilon = 0.0;
        in >> tag >> lastSample >> bedK >> bedEpsilon >> held;
        if (!in || tag != "gusts" || held != static_cast<long>(sim.particles().size()))
        {
            throw dem::BedFileError(restartFolder_ + "/run.dat",
                                    "holds no gusts for its grains: it was written by a run with "
                                    "wind/turbulence none, and the case now has gusts");
        }
        auto& gust = sim.particles().gust;
        gust.assign(held, dem::Vec<D>::Zero());
        for (auto& g : gust)
        {
            for (int a = 0; a < D; ++a)
            {
                in >> g[a];
            }
        }
        if (!in)
        {
            throw dem::BedFileError(restartFolder_ + "/run.dat", "is truncated (gusts)");
        }
        drag.restoreGusts(lastSample, bedK, bedEpsilon);
    }
    // Each grain's place in the entrainment bookkeeping (dem::Flight); a restart written before
    // grains could land again has none, and its events give it (airborne, or in the bed).
    std::vector<std::uint8_t> flight;
    long flagged = 0;
    const bool hasFlight = static_cast<bool>(in >> tag >> flagged) && tag == "flight";
    if (hasFlight)
    {
        flight.resize(flagged);
        for (auto& f : flight)
        {
            int v = 0;
            in >> v;
            f = static_cast<std::uint8_t>(v);
        }
        if (!in)
        {
            throw dem::BedFileError(restartFolder_ + "/run.dat", "is truncated (flight)");
        }
    }
    // The spatial sort's count of rebuilds (a restart written before the sort was a case key has
    // none: the continued run sorts at its first rebuild).
    long sinceSort = -1;
    if (hasFlight && in >> tag >> sinceSort && tag == "sort")
    {
        sim.restoreRebuildsSinceSort(sinceSort);
    }
    count_ = series;
    lastTime_ = sim.time();
    drag.restoreExposure(sim.particles(), fraction, lastUpdate);
    monitor = dem::EntrainmentMonitor<D>(surface, monitor.freeGrainsOnly());
    monitor.restore(sim, readTakeoffCsv<D>(restartFolder_ + "/events.csv"),
                    hasFlight ? &flight : nullptr);
    // the bonds broken so far (a restart written before they were recorded has none)
    std::ifstream breaks(restartFolder_ + "/bondBreaks.csv");
    sim.bondBreaks() =
        breaks ? readBondBreaksCsv<D>(restartFolder_ + "/bondBreaks.csv") : sim.bondBreaks();
    return zeroPlane;
}

template <int D>
std::vector<int> Output<D>::owners(const dem::Simulation<D>& whole, const Ranks<D>& ranks)
{
    const auto& p = whole.particles();
    std::vector<int> rank(p.size(), 0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        rank[i] = ranks.ownerOf(p.position[i]);
    }
    return rank;
}

template <int D>
void Output<D>::writeRestart(const dem::Simulation<D>& whole, const dem::WindDrag<D>& drag,
                             const std::vector<dem::TakeoffEvent<D>>& events, double surface,
                             double zeroPlane, const std::vector<dem::BondBreak<D>>& breaks)
{
    dem::writeBed(statePath(), whole, bedFileInfo(settings_));
    writeTakeoffCsv<D>(restartFolder_ + "/events.csv", events);
    writeBondBreaksCsv<D>(restartFolder_ + "/bondBreaks.csv", breaks, surface,
                          settings_.particles.diameter, settings_.crust.plateLength);
    std::ostringstream os;
    const auto& exposure = whole.particles().exposure;
    os << std::setprecision(17) << "entrainFoamRestart1 " << surface << ' ' << zeroPlane << ' '
       << drag.lastUpdate() << ' ' << next_ << ' ' << exposure.size() << '\n';
    for (double f : exposure)
    {
        os << f << '\n';
    }
    os << grains_.entries().size() << '\n';
    for (std::size_t e = 0; e < grains_.entries().size(); ++e)
    {
        os << grains_.entries()[e].first << ' ' << grains_.entries()[e].second << ' '
           << bonds_.entries()[e].second << '\n';
    }
    if (std::holds_alternative<dem::DragPartition>(drag.profile()))
    {
        const dem::PartitionSolution& a = drag.firstPartition();
        const dem::PartitionSolution& b = drag.lastPartition();
        os << "dragPartition " << a.factor << ' ' << a.target << ' ' << a.logLawDrag << ' '
           << a.drag << ' ' << b.factor << ' ' << b.target << ' ' << b.logLawDrag << ' ' << b.drag
           << '\n';
    }
    if (drag.gusty())
    {
        const auto& gust = whole.particles().gust;
        os << "gusts " << drag.lastGustSample() << ' ' << drag.gustWind().bedK << ' '
           << drag.gustWind().bedEpsilon << ' ' << whole.particles().size() << '\n';
        for (std::size_t i = 0; i < whole.particles().size(); ++i)
        {
            for (int a = 0; a < D; ++a)
            {
                os << (i < gust.size() ? gust[i][a] : 0.0) << (a + 1 < D ? ' ' : '\n');
            }
        }
    }
    const auto& flight = whole.particles().entrained;
    os << "flight " << flight.size() << '\n';
    for (std::size_t i = 0; i < flight.size(); ++i)
    {
        os << int(flight[i]) << ((i + 1) % 40 == 0 || i + 1 == flight.size() ? '\n' : ' ');
    }
    // (numerics/sortInterval: the continued run sorts at the rebuilds this one does)
    os << "sort " << whole.rebuildsSinceSort() << '\n';
    replaceFile(restartFolder_ + "/run.dat", os.str());
}

template dem::WindDrag<2> caseWindDrag<2>(const CaseSettings&, double, const dem::Box<2>&);
template dem::WindDrag<3> caseWindDrag<3>(const CaseSettings&, double, const dem::Box<3>&);
template RunFigures runFigures<2>(const dem::Simulation<2>&, const dem::BedSummary&,
                                  const CaseSettings&, double, double, bool);
template RunFigures runFigures<3>(const dem::Simulation<3>&, const dem::BedSummary&,
                                  const CaseSettings&, double, double, bool);
template class Output<2>;
template class Output<3>;

} // namespace entrain
