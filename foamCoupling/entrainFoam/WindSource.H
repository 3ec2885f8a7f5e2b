// The wind of a run behind one interface, so that entrainFoam has one time loop for every
// coupling/mode (DESIGN §5): the loop advances the DEM in wind steps of stepsPerWindStep() DEM
// steps, and the wind source does what its mode needs around them.
//   prescribed  the paper's log law (PrescribedWind below): one DEM step per wind step
//   oneWay      a solved flow gives its velocity to the grains (SolvedWind.H)
//   twoWay      and takes back the reaction of their drag
// The sources are selected by name in makeWindSource (WindSource.C); a new source is a class
// here or in its own file pair and one line there.
#pragma once

#include "CaseSettings.H"
#include "Entrainment.H"
#include "EntrainmentOutput.H"
#include "RunOutput.H"

#include "Time.H"

#include <memory>
#include <string>

namespace entrain
{

template <int D> class WindSource
{
public:
    virtual ~WindSource() = default;

    // Before the bed is read: a coupled restart sets the flow's clock from its restart state.
    virtual void prepare(bool restart) { (void)restart; }
    // With the bed and the drag made: checks the wind against the bed and starts it.
    virtual void attach(dem::Simulation<D>& sim, const dem::BedSummary& bed, dem::WindDrag<D>& drag,
                        bool restart) = 0;
    // Sets the DEM time step from the stable limit (numerics/timeStepFactor of it, or what the
    // fluid step divides into) and prints the wind's line.
    virtual void setTimeStep(dem::Simulation<D>& sim, double limit) = 0;
    virtual int stepsPerWindStep() const { return 1; }
    // After the decomposition: a solved wind's flow alone before the grains are released.
    // Returns false when the run ends there (-spinUpOnly).
    virtual bool spinUp(dem::Simulation<D>& sim, Ranks<D>& ranks, dem::WindDrag<D>& drag,
                        Output<D>& output, bool restart)
    {
        (void)sim, (void)ranks, (void)drag, (void)output, (void)restart;
        return true;
    }
    // Around the DEM sub-steps of one wind step.
    virtual void beforeSteps(dem::Simulation<D>& sim, dem::WindDrag<D>& drag)
    {
        (void)sim, (void)drag;
    }
    virtual void afterSteps(dem::Simulation<D>& sim, Ranks<D>& ranks) { (void)sim, (void)ranks; }
    // The VTK files and restart state when due (forced at the start and the end).
    virtual void write(Output<D>& output, dem::Simulation<D>& sim, Ranks<D>& ranks,
                       const dem::WindDrag<D>& drag, const dem::EntrainmentMonitor<D>& monitor,
                       double zeroPlane, bool force)
    {
        output.maybeWrite(sim, ranks, drag, monitor, zeroPlane, force);
    }
    // The progress line's part about the wind ("" for none).
    virtual std::string progress() { return ""; }
    // The figures of summary.json that are the wind's, and its part of the closing lines.
    virtual void addFigures(RunFigures& f, const Ranks<D>& ranks) { (void)f, (void)ranks; }
    virtual void report() const {}
    // Where the run writes its take-offs, for the closing line.
    virtual std::string outputs() const { return "takeoff.csv and summary.json"; }
};

// The paper's log law (eq. 11) over the bed's zero plane: the drag's own wind, shaped by the
// profile wind/profile (logLaw, or dragPartition: the exposed bed grains share rho u*^2 A).
template <int D> class PrescribedWind : public WindSource<D>
{
public:
    explicit PrescribedWind(const CaseSettings& s) : s_(s) {}
    void attach(dem::Simulation<D>&, const dem::BedSummary&, dem::WindDrag<D>& drag,
                bool restart) override
    {
        drag_ = &drag;
        restart_ = restart;
    }
    // The DEM step is numerics/timeStepFactor of the limit; the wind starts at t = 0.
    void setTimeStep(dem::Simulation<D>& sim, double limit) override;
    // The profile, and with dragPartition its factor at the first and the last exposure update.
    void addFigures(RunFigures& f, const Ranks<D>& ranks) override;
    void report() const override;

private:
    const CaseSettings& s_;
    const dem::WindDrag<D>* drag_ = nullptr;
    bool restart_ = false;
    bool partitioned() const { return std::holds_alternative<dem::DragPartition>(s_.wind.profile); }
};

// The wind source of coupling/mode: prescribed, oneWay or twoWay. spinUpOnly (-spinUpOnly)
// ends a solved wind's run after its spin-up.
template <int D>
std::unique_ptr<WindSource<D>> makeWindSource(const CaseSettings& s, const std::string& caseDir,
                                              Foam::Time& runTime, bool spinUpOnly);

} // namespace entrain
