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
dem::WindDrag<D> caseWindDrag(const CaseSettings& s, double zeroPlane, const dem::Box<D>& box);

// The log's line on the gusts (wind/turbulence other than none): the model, its seed and how
// often it is sampled, in seconds and in DEM steps of demStep [s].
void describeGusts(const CaseSettings& s, double demStep);

// The figures of summary.json that every mode reports: the wind, the run's times, the bed.
template <int D>
RunFigures runFigures(const dem::Simulation<D>& sim, const dem::BedSummary& bed,
                      const CaseSettings& s, double uStar, double wallTime, bool stoppedEarly);

// Written every writeInterval of simulated time (and at the start and the end): the grains and
// bonds for ParaView (VTK/particles_<k>.vtp, VTK/bonds_<k>.vtp and their .pvd series) and the
// state to restart from (restart/state.dat in the bed file format, restart/events.csv, and
// restart/run.dat with the surface, the exposure map's state, the VTK series so far and the
// spatial sort's count of rebuilds).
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
                    const dem::EntrainmentMonitor<D>& monitor, double zeroPlane,
                    bool force = false);

    // Reads the restart state into sim, drag and monitor; returns the zero plane.
    // Call before the run is decomposed (sim holds the whole system, in the file's order).
    double restore(dem::Simulation<D>& sim, dem::WindDrag<D>& drag,
                   dem::EntrainmentMonitor<D>& monitor, double& surface);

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
    static std::vector<int> owners(const dem::Simulation<D>& whole, const Ranks<D>& ranks);

    void writeRestart(const dem::Simulation<D>& whole, const dem::WindDrag<D>& drag,
                      const std::vector<dem::TakeoffEvent<D>>& events, double surface,
                      double zeroPlane, const std::vector<dem::BondBreak<D>>& breaks);
};

} // namespace entrain
