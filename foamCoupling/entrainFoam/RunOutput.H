// The run's files for ParaView and for a restart (entrainFoam, DESIGN §9).
#pragma once

#include "BedSetup.H"
#include "Entrainment.H"
#include "EntrainmentOutput.H"
#include "Ranks.H"
#include "ReplaceFile.H"
#include "TextOutput.H"
#include "VtkWriter.H"

#include "OSspecific.H"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace entrain
{

// The grains' drag of a case (wind/..., fluid/...): the case's drag law and turbulence model, and
// the log law over the zero plane y0, which the coupled modes replace by the flow's velocity
// (WindDrag::useFluidVelocity).
template <int D>
dem::WindDrag<D> caseWindDrag(const CaseSettings& s, double zeroPlane, const dem::Box<D>& box)
{
    const dem::LogLawWind wind{s.wind.uStar, s.wind.kappa, s.roughnessLength(), zeroPlane};
    const dem::FluidProperties fluid{s.fluid.density, s.fluid.kinematicViscosity};
    dem::WindDrag<D> drag(wind, fluid, 0.1 * s.smallestDiameter(), s.wind.exposureInterval, box);
    drag.setModels(s.wind.dragModel, s.wind.turbulence); // wind/dragModel, wind/turbulence
    return drag;
}

// The figures of summary.json that every mode reports: the wind, the run's times, the bed.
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
    return f;
}

// Written every writeInterval of simulated time (and at the start and the end): the grains and
// bonds for ParaView (VTK/particles_<k>.vtp, VTK/bonds_<k>.vtp and their .pvd series) and the
// state to restart from (restart/state.dat in the bed file format, restart/events.csv, and
// restart/run.dat with the surface, the exposure map's state and the VTK series so far).
template <int D> class Output
{
public:
    Output(const std::string& caseDir, double interval, const CaseSettings& s)
        : vtkFolder_(caseDir + "/VTK"), restartFolder_(caseDir + "/restart"), interval_(interval),
          settings_(s), grains_(vtkFolder_ + "/particles.pvd"), bonds_(vtkFolder_ + "/bonds.pvd")
    {
        if (interval_ > 0.0 && Foam::Pstream::master())
        {
            Foam::mkDir(vtkFolder_);
            Foam::mkDir(restartFolder_);
        }
    }

    bool enabled() const { return interval_ > 0.0; }
    // [s] added to the DEM time in the .pvd series: in a coupled run the grains are released
    // after the flow's spin-up, and the series then keeps the flow's clock, so that ParaView
    // shows grains and flow of the same instant together.
    void setTimeOffset(double offset) { offset_ = offset; }

    // Writes when the time has reached the next write time, or when forced (the start and the
    // end of the run) unless this time is written already. Collective: in a parallel run the
    // whole system is gathered on the master, which writes the files.
    // Returns whether it wrote.
    bool maybeWrite(dem::Simulation<D>& sim, Ranks<D>& ranks, const dem::WindDrag<D>& drag,
                    const dem::EntrainmentMonitor<D>& monitor, double zeroPlane, bool force = false)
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
        if (ranks.master())
        {
            dem::writeGrainsVtp(vtkFolder_ + "/particles_" + k + ".vtp", whole,
                                owners(whole, ranks));
            dem::writeBondsVtp(vtkFolder_ + "/bonds_" + k + ".vtp", whole);
            grains_.add(sim.time() + offset_, "particles_" + k + ".vtp");
            bonds_.add(sim.time() + offset_, "bonds_" + k + ".vtp");
            writeRestart(whole, drag, events, monitor.surfaceHeight(), zeroPlane);
        }
        return true;
    }

    // Reads the restart state into sim, drag and monitor; returns the zero plane.
    // Call before the run is decomposed (sim holds the whole system, in the file's order).
    double restore(dem::Simulation<D>& sim, dem::WindDrag<D>& drag,
                   dem::EntrainmentMonitor<D>& monitor, double& surface)
    {
        std::ifstream in(restartFolder_ + "/run.dat");
        std::string tag;
        double zeroPlane = 0.0;
        long lastUpdate = 0, exposed = 0, series = 0;
        in >> tag >> surface >> zeroPlane >> lastUpdate >> next_ >> exposed;
        if (!in || tag != "entrainFoamRestart1")
        {
            throw dem::BedFileError(restartFolder_ + "/run.dat",
                                    "is missing or not a restart file");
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
        count_ = series;
        lastTime_ = sim.time();
        drag.restoreExposure(sim.particles(), fraction, lastUpdate);
        monitor = dem::EntrainmentMonitor<D>(surface, monitor.freeGrainsOnly());
        monitor.restore(sim, readTakeoffCsv<D>(restartFolder_ + "/events.csv"));
        return zeroPlane;
    }

    std::string statePath() const { return restartFolder_ + "/state.dat"; }
    const std::string& restartFolder() const { return restartFolder_; }

private:
    std::string vtkFolder_, restartFolder_;
    double interval_;
    const CaseSettings& settings_;
    double next_ = 0.0;
    double offset_ = 0.0;
    double lastTime_ = 0.0;
    long count_ = 0;
    dem::PvdSeries grains_, bonds_;

    // The rank that owns each grain of the whole system, for the VTK files.
    static std::vector<int> owners(const dem::Simulation<D>& whole, const Ranks<D>& ranks)
    {
        const auto& p = whole.particles();
        std::vector<int> rank(p.size(), 0);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            rank[i] = ranks.ownerOf(p.position[i]);
        }
        return rank;
    }

    void writeRestart(const dem::Simulation<D>& whole, const dem::WindDrag<D>& drag,
                      const std::vector<dem::TakeoffEvent<D>>& events, double surface,
                      double zeroPlane)
    {
        dem::writeBed(statePath(), whole, bedFileInfo(settings_));
        writeTakeoffCsv<D>(restartFolder_ + "/events.csv", events);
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
        replaceFile(restartFolder_ + "/run.dat", os.str());
    }
};

} // namespace entrain
