// The run's files for ParaView and for a restart (entrainFoam, DESIGN §9).
#pragma once

#include "BedSetup.H"
#include "Entrainment.H"
#include "EntrainmentOutput.H"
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

// The grains' drag of a case (wind/..., fluid/...): the log law over the zero plane y0, which the
// coupled modes replace by the flow's velocity (WindDrag::setFluidVelocity).
template <int D>
dem::WindDrag<D> caseWindDrag(const CaseSettings& s, double zeroPlane, const dem::Box<D>& box)
{
    const dem::LogLawWind wind{s.wind.uStar, s.wind.kappa, s.roughnessLength(), zeroPlane};
    const dem::FluidProperties fluid{s.fluid.density, s.fluid.kinematicViscosity};
    return dem::WindDrag<D>(wind, fluid, 0.1 * s.smallestDiameter(), s.wind.exposureInterval,
                            box);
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
        if (interval_ > 0.0)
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
    // end of the run) unless this time is written already.
    // Returns whether it wrote.
    bool maybeWrite(dem::Simulation<D>& sim, const dem::WindDrag<D>& drag,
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
        dem::writeGrainsVtp(vtkFolder_ + "/particles_" + k + ".vtp", sim, drag.exposedFraction(),
                            monitor.entrained());
        dem::writeBondsVtp(vtkFolder_ + "/bonds_" + k + ".vtp", sim);
        grains_.add(sim.time() + offset_, "particles_" + k + ".vtp");
        bonds_.add(sim.time() + offset_, "bonds_" + k + ".vtp");
        while (next_ <= sim.time() + 1e-12)
        {
            next_ += interval_;
        }
        writeRestart(sim, drag, monitor, zeroPlane);
        return true;
    }

    // Reads the restart state into sim, drag and monitor; returns the zero plane.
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
            grains_.add(t, g);
            bonds_.add(t, b);
        }
        if (!in)
        {
            throw dem::BedFileError(restartFolder_ + "/run.dat", "is truncated");
        }
        count_ = series;
        lastTime_ = sim.time();
        drag.restoreExposure(fraction, lastUpdate);
        monitor = dem::EntrainmentMonitor<D>(surface);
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

    void writeRestart(dem::Simulation<D>& sim, const dem::WindDrag<D>& drag,
                      const dem::EntrainmentMonitor<D>& monitor, double zeroPlane)
    {
        // A list rebuilt here is rebuilt the same way when the state is read back, so that
        // the continued run repeats this one exactly (dem::Simulation::restoreState).
        sim.refreshNeighbours();
        dem::writeBed(statePath(), sim, bedFileInfo(settings_));
        writeTakeoffCsv<D>(restartFolder_ + "/events.csv", monitor.events());
        std::ostringstream os;
        os << std::setprecision(17) << "entrainFoamRestart1 " << monitor.surfaceHeight() << ' '
           << zeroPlane << ' ' << drag.lastUpdate() << ' ' << next_ << ' '
           << drag.exposedFraction().size() << '\n';
        for (double f : drag.exposedFraction())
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
