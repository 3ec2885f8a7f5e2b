// The coupled modes' wind source (DESIGN §5, docs/coupling.md): a solved flow above the bed
// (WindFlow) that gives its velocity to the grains (oneWay) and, in twoWay, takes back the
// reaction of their drag (GrainFlowExchange).
//
// One run has two phases on the flow's clock (OpenFOAM's runTime):
//   spin-up  coupling/spinUpTime of flow alone with the grains held where they are (in twoWay
//            the held grains' drag already acts on the flow), from the log law or from the
//            start time's fields (coupling/initialFlow);
//   release  the grains move; each fluid step of deltaT advances the DEM by coupling/interval
//            sub-steps (or deltaT / DEM step, rounded up, when 0) with the flow's velocity at the
//            grains held for the step, then the flow takes its step with the drag's reaction.
// The observation window (endTime) starts at the release: take-off times are counted from it,
// like the prescribed wind's from its start. The flow's fields are written at the controlDict's
// writeInterval of the flow's clock; the grains' VTK series keeps the flow's clock too.
#pragma once

#include "GrainFlowExchange.H"
#include "WindFlow.H"
#include "WindSource.H"

#include "Time.H"

#include <fstream>
#include <memory>
#include <string>

namespace entrain
{

// Wall-clock time spent in a part of the run.
class Stopwatch
{
public:
    template <class F> auto time(F&& f)
    {
        const Clock::time_point start = Clock::now();
        struct Add
        {
            Stopwatch& w;
            Clock::time_point start;
            ~Add() { w.seconds_ += secondsSince(start); }
        } add{*this, start};
        return f();
    }
    double seconds() const { return seconds_; }

private:
    double seconds_ = 0.0;
};

// [m/s^2] the streamwise body force that holds the channel at friction velocity u*: in
// equilibrium the bed carries the weight of the whole column, rho f h = rho u*^2.
double drivingForce(double uStar, double channelHeight);
// entrainFoam drives the channel itself; a driving source in fvOptions as well (as the stock
// solvers need) would double the force. Says so when the case has an fvOptions file.
void warnOfFvOptions(const Foam::Time& runTime);
// Stops with a message when the case has no mesh for the wind.
void requireMesh(const Foam::Time& runTime);
// -fluidOnly: the flow alone over runTime's start to end time (no bed, no grains), for the
// comparison with OpenFOAM's own solvers and the clear-channel validation.
void runFluidOnly(const CaseSettings& s, Foam::Time& runTime);
// A parallel coupled run exchanges each grain with the cells of its own rank: the mesh must be
// decomposed in the DEM's parts (dem::Decomposition: N / slabsAlongZ slabs along x, slabsAlongZ
// along z, rank r at (r % slabs along x, r / slabs along x)), which decomposePar gives with
// method simple and n (N / slabsAlongZ 1 slabsAlongZ) on a mesh whose cells divide by those.
template <int D>
void requireMatchingSlabs(const WindFlow& flow, const dem::Box<D>& box, int slabsAlongZ);

template <int D> class SolvedWind : public WindSource<D>
{
public:
    // spinUpOnly: the run ends after the spin-up, which is kept in constant/spinUp/.
    SolvedWind(const CaseSettings& s, const std::string& caseDir, Foam::Time& runTime,
               bool spinUpOnly)
        : s_(s), caseDir_(caseDir), runTime_(runTime), spinUpOnly_(spinUpOnly)
    {
    }

    void prepare(bool restart) override;
    void attach(dem::Simulation<D>& sim, const dem::BedSummary& bed, dem::WindDrag<D>& drag,
                bool restart) override;
    void setTimeStep(dem::Simulation<D>& sim, double limit) override;
    int stepsPerWindStep() const override { return interval_; }
    bool spinUp(dem::Simulation<D>& sim, Ranks<D>& ranks, dem::WindDrag<D>& drag, Output<D>& output,
                bool restart) override;
    void beforeSteps(dem::Simulation<D>& sim, dem::WindDrag<D>& drag) override;
    void afterSteps(dem::Simulation<D>& sim, Ranks<D>& ranks) override;
    void write(Output<D>& output, dem::Simulation<D>& sim, Ranks<D>& ranks,
               const dem::WindDrag<D>& drag, const dem::EntrainmentMonitor<D>& monitor,
               double zeroPlane, bool force) override;
    std::string progress() override;
    void addFigures(RunFigures& f, const Ranks<D>& ranks) override;
    void report() const override;
    std::string outputs() const override { return "takeoff.csv, summary.json and momentum.csv"; }

private:
    const CaseSettings& s_;
    const std::string caseDir_;
    Foam::Time& runTime_;
    bool spinUpOnly_;
    bool restart_ = false;
    std::unique_ptr<WindFlow> flow_;
    std::unique_ptr<GrainFlowExchange<D>> exchange_;
    double releaseTime_ = 0.0;    // [s] on the flow's clock
    double shearAtRelease_ = 0.0; // bed shear stress / (rho u*^2)
    double fluidStep_ = 0.0;      // [s]
    double demStep_ = 0.0;        // [s]
    int interval_ = 1;            // DEM steps per fluid step
    double worstImbalance_ = 0.0; // of the momentum exchanged in a step
    Stopwatch fluidClock_, exchangeClock_;
    Clock::time_point demStart_; // of this fluid step's DEM sub-steps
    double demSeconds_ = 0.0;    // [s] wall time of the DEM sub-steps
    RunFigures figures_;         // as summary.json has them
    std::ofstream momentumLog_;  // (the master's)
    Ranks<D>* ranks_ = nullptr;  // set by spinUp

    // The porous bed (coupling/bed porous): the drag (for the grains' drag coefficients).
    dem::WindDrag<D>* drag_ = nullptr;
    double largestSolidFraction_ = 0.0;
    double restartBodyForce_ = 0.0; // [m/s^2] the porous bed's, from restart/flow.dat
    MomentumBalance pending_;       // a porous step's grain impulses, logged after the flow's step

    bool twoWay() const { return s_.coupling.twoWay(); }
    bool porous() const { return s_.coupling.porous(); }
    // The porous bed's body force: u*^2 A / (fluid volume), so that the wall and the grains carry
    // rho u*^2 A in equilibrium.
    void drivePorousFlow(dem::Simulation<D>& sim, const Ranks<D>& ranks);
    void logMomentum(const char* phase, MomentumBalance b, double taken);
    // [N s] the streamwise momentum the flow lost to the grains' drag in its last step, over dt
    double dragTaken(double dt) const;
    double grainShear_ = 0.0; // porous: summed streamwise drag / (rho u*^2 A) at the release
    // The porous bed's profile at the release: the fitted log law's z0 [m], zero plane [m], R^2.
    double fittedZ0_ = 0.0, fittedZeroPlane_ = 0.0, fitQuality_ = 0.0;
    double surface_ = 0.0; // [m] the bed's surface
    // postProcessing/profile/profile.csv (height, plan-averaged U and fluid fraction) and the log
    // law fitted to it over 5-50 d above the surface.
    void writeProfile();
    std::string restartFolder() const { return caseDir_ + "/restart"; }
    void writeFoamFile() const;
    void saveSpinUp(double shearRatio) const;
    void loadSpinUp();
    // Deposits the drag's reaction of the sub-steps (twoWay) and logs the balance.
    void exchangeMomentum(dem::Simulation<D>& sim, const char* phase, double dt);
    void checkExplicitReaction(dem::Simulation<D>& sim, const Ranks<D>& ranks,
                               dem::WindDrag<D>& drag) const;
};

} // namespace entrain
