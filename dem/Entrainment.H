// Wind drag on the exposed grains and the measurement of entrainment (DESIGN §4).
//   WindDrag           a force hook: log-law wind (or a flow solver's velocity) at each exposed
//                      grain's centre, Schiller–Naumann drag; exposure recomputed from a height
//                      map every exposureInterval steps; a grain that has been entrained is
//                      always exposed. With the profile dragPartition (models/profile/) the
//                      exposed bed grains feel s u_log, s solved at each exposure update so that
//                      their drag carries the stress of the air. Sleeping grains keep the drag
//                      they fell asleep with; one wakes when it becomes exposed or hidden, when u*
//                      or s changes, or (coupled) when its drag at rest moves away from the kept
//                      one by the sleeping tolerance.
//   EntrainmentMonitor records each grain once, at the step its bottom (y - r) first rises above
//                      the bed surface: time, id, group, position, velocity, take-off speed
//                      sqrt(u^2 + w^2) and angle atan2(w, u). With freeGrainsOnly, a grain that
//                      still has an intact bond does not count (a crust grain must break free).
#pragma once

#include "Exposure.H"
#include "Simulation.H"
#include "Wind.H"
#include "models/DragModels.H"
#include "models/LiftModels.H"
#include "models/TurbulenceModels.H"
#include "models/WindProfiles.H"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace dem
{

template <int D> struct TakeoffEvent
{
    double time = 0.0;
    std::int64_t id = 0;
    Group group = Group::sand;
    Vec<D> position = Vec<D>::Zero();
    Vec<D> velocity = Vec<D>::Zero();
    double speed = 0.0;    // [m/s] sqrt(u^2 + w^2), u streamwise, w vertical
    double angleDeg = 0.0; // [deg] atan2(w, u)
};

template <int D> class EntrainmentMonitor
{
public:
    // surfaceHeight [m]: the mean top of the initial surface grains.
    // freeGrainsOnly: a grain with an intact bond is not entrained, however high it is (it rides
    // on the crust). Needs every bond of a grain on its rank: serial runs only.
    explicit EntrainmentMonitor(double surfaceHeight, bool freeGrainsOnly = false)
        : surface_(surfaceHeight), freeGrainsOnly_(freeGrainsOnly)
    {
    }

    // Records this rank's grains that took off since the last call and flags them airborne
    // (particles().entrained, Flight); returns how many did. An airborne grain that has come to
    // rest (atRest) is flagged landed: it is in the bed again for the wind, and when it rises
    // again it is airborne again without a second record (DESIGN section 4: each entrained grain is
    // recorded once).
    std::size_t check(Simulation<D>& sim);
    // At rest: |v| and |omega| r at most restSpeedFraction sqrt(g d) (a tenth of the speed of a
    // fall through half a diameter; 0 without gravity, when only a grain at rest exactly is).
    static constexpr double restSpeedFraction = 0.1;
    static bool atRest(const Simulation<D>& sim, std::size_t i);

    // This rank's events, in the order they were found.
    const std::vector<TakeoffEvent<D>>& events() const { return events_; }
    std::vector<TakeoffEvent<D>>& events() { return events_; }
    // After a restart: the events so far, and the flags of the grains they name (by id):
    // airborne, or the written flags where the restart has them (flight, per grain).
    void restore(Simulation<D>& sim, const std::vector<TakeoffEvent<D>>& events,
                 const std::vector<std::uint8_t>* flight = nullptr);
    double surfaceHeight() const { return surface_; }
    bool freeGrainsOnly() const { return freeGrainsOnly_; }
    // This rank's grains whose bottom is above the surface now (airborne or rolling on top).
    std::size_t airborne(const Simulation<D>& sim) const;

private:
    double surface_;
    bool freeGrainsOnly_;
    std::vector<TakeoffEvent<D>> events_;
    // (freeGrainsOnly) per grain: an intact bond; made afresh in each check that needs it, so it
    // holds nothing by index from one step to the next (the grains may be renumbered between)
    std::vector<std::uint8_t> bonded_;
};

template <int D> class WindDrag
{
public:
    // columnWidth [m] of the exposure height map; exposureInterval in DEM steps.
    WindDrag(const LogLawWind& wind, const FluidProperties& fluid, double columnWidth,
             int exposureInterval, const Box<D>& box);

    // Adds the drag to this rank's exposed and entrained grains (once per step, as a Simulation
    // force hook); recomputes the exposure (particles().exposure) every exposureInterval steps.
    void apply(Simulation<D>& sim);

    // The drag law (wind/dragModel) and the turbulence model (wind/turbulence); by default
    // schillerNaumann and none.
    void setModels(const DragModel& drag, const TurbulenceModel& turbulence)
    {
        drag_ = drag;
        turbulence_ = turbulence;
    }
    const DragModel& dragModel() const { return drag_; }
    const TurbulenceModel& turbulenceModel() const { return turbulence_; }
    bool gusty() const { return !std::holds_alternative<NoTurbulence>(turbulence_); }
    // Gusts (a turbulence model other than none): the model's fluctuation is sampled at the
    // centres of this rank's grains that feel the wind every sampleInterval of the model (in DEM
    // steps, at least one) and held per grain (particles().gust) until the next sample. With
    // kEpsilon the field's scales are set at the first sample from the means of the flow's k and
    // epsilon over the grains that feel the wind (particles().fluidTke, fluidDissipation; every
    // rank's), and kept for the run. The DEM step of the last sample (-1: none yet), the scales'
    // k and epsilon, and a restart's way back to them (the held gusts are restored with the
    // grains).
    long lastGustSample() const { return gustStep_; }
    // [s] the wall time spent sampling the gusts so far (this rank's), and the samples taken
    double gustSeconds() const { return gustSeconds_; }
    long gustSamples() const { return gustSamples_; }
    const GustWind& gustWind() const { return gustWind_; }
    // The coupled modes' spin-up: the held grains feel the mean flow while it develops
    // (suspendGusts zeroes their gusts), and the gusts start afresh at the release (resumeGusts:
    // the first sample then, kEpsilon's scales from the developed flow).
    void suspendGusts(Particles<D>& p)
    {
        gustsOn_ = false;
        std::fill(p.gust.begin(), p.gust.end(), Vec<D>::Zero());
    }
    void resumeGusts()
    {
        gustsOn_ = true;
        gustStep_ = -1;
        bedScalesSet_ = false;
    }
    void restoreGusts(long lastSample, double bedK, double bedEpsilon)
    {
        gustStep_ = lastSample;
        gustWind_.bedK = bedK;
        gustWind_.bedEpsilon = bedEpsilon;
        bedScalesSet_ = bedK > 0.0;
    }
    // The lift model (wind/liftModel; none by default): its force is added to the drag of each
    // grain that feels the wind, in the shear of the wind at the grain's centre (the prescribed
    // wind's, or in the coupled modes particles().fluidShear, which the flow sets).
    void setLift(const LiftModel& lift) { lift_ = lift; }
    const LiftModel& liftModel() const { return lift_; }

    // The prescribed wind's profile (wind/profile): logLaw by default; with dragPartition the
    // bed's plan area planArea [m^2] (Lx d in 2D, Lx Lz in 3D) carries rho_f u*^2
    // (DragPartition.H).
    void setProfile(const WindProfile& profile, double planArea);
    const WindProfile& profile() const { return profile_; }
    double planArea() const { return planArea_; }
    // [-] the factor s of the exposed bed grains' wind (1 with logLaw), the solve of the last
    // exposure update and that of the run's first (the defaults, s = 1, until they happen).
    double partitionFactor() const { return factor_; }
    const PartitionSolution& lastPartition() const { return partition_; }
    const PartitionSolution& firstPartition() const { return firstPartition_; }
    // dragPartition: the solve for the grains as they are now, with an exposure map made for it;
    // changes nothing (the wind's first line, before the first step). Collective.
    PartitionSolution previewPartition(const Simulation<D>& sim) const;
    // A restart: the solves of the first and the last exposure update of the written run.
    void restorePartition(const PartitionSolution& first, const PartitionSolution& last);

    void setWind(const LogLawWind& wind) { wind_ = wind; }
    const LogLawWind& wind() const { return wind_; }
    // The DEM step of the last exposure update, and a restart's way back to the same state.
    long lastUpdate() const { return lastUpdate_; }
    void restoreExposure(Particles<D>& p, const std::vector<double>& fraction, long lastUpdate);
    // Total drag force [N] on this rank's grains in the last step (for momentum checks).
    Vec<D> totalForce(const Simulation<D>& sim) const;

    // Coupled modes: the fluid velocity at each grain's centre (particles().fluidVelocity, set
    // by the flow solver before the DEM sub-steps of a fluid step) replaces the log law. While
    // it does, the drag impulse of every step (force times time step) is summed per grain
    // (particles().dragImpulse), so that the flow can take back exactly what the grains received.
    void useFluidVelocity(bool use) { useFluid_ = use; }
    // The porous bed (coupling/bed porous): every grain inside the flow feels it, the flow's decay
    // into the bed doing the shielding. With the rule off, the exposure is not computed: the flow
    // sets it (particles().exposure 1 inside the mesh, 0 outside), and the drag law gets the fluid
    // fraction at each grain (particles().solidFraction).
    void useExposureRule(bool use) { exposureRule_ = use; }
    bool exposureRule() const { return exposureRule_; }
    static void clearImpulses(Particles<D>& p)
    {
        std::fill(p.dragImpulse.begin(), p.dragImpulse.end(), Vec<D>::Zero());
    }
    // The grains that feel the wind: exposed, or airborne ones.
    static bool feelsWind(const Particles<D>& p, std::size_t i)
    {
        return p.exposure[i] > 0.0 || p.entrained[i] == Flight::airborne;
    }
    // [kg/s] the drag force per slip velocity of grain i at the given slip speed: m f(Re) / T_p
    // (the implicit part of the two-way exchange).
    double dragRate(const Particles<D>& p, std::size_t i, double slipSpeed) const
    {
        const double re = 2.0 * p.radius[i] * slipSpeed / fluid_.kinematicViscosity;
        const double eps = 1.0 - p.solidFraction[i];
        return std::visit([&](const auto& law) { return p.mass[i] * law.correction(re, eps); },
                          drag_) /
               relaxationTime(p, i);
    }
    // [m/s] grain i's slip speed in the flow: |u_f + u' - u_p| (u' its held gust, if any).
    double fluidSlipSpeed(const Particles<D>& p, std::size_t i) const
    {
        Vec<D> slip = p.fluidVelocity[i] - p.velocity[i];
        if (gusty() && i < p.gust.size())
        {
            slip += p.gust[i];
        }
        return slip.norm();
    }
    // [s] the drag relaxation time of grain i (Stokes, eq. 2).
    double relaxationTime(const Particles<D>& p, std::size_t i) const
    {
        const double density = p.mass[i] / Particles<D>::sphereMass(p.radius[i], 1.0);
        return drag::relaxationTime(density, 2.0 * p.radius[i], fluid_);
    }
    const FluidProperties& fluid() const { return fluid_; }

private:
    LogLawWind wind_;
    FluidProperties fluid_;
    DragModel drag_;
    TurbulenceModel turbulence_;
    LiftModel lift_;
    WindProfile profile_;
    double planArea_ = 0.0;    // [m^2] (dragPartition)
    double factor_ = 1.0;      // [-] s: the exposed bed grains feel s u_log
    bool partitioned_ = false; // a first solve was made (firstPartition_)
    PartitionSolution partition_, firstPartition_;
    ExposureMap<D> map_;
    int interval_;
    long lastUpdate_ = -1;
    Vec<D> total_ = Vec<D>::Zero();
    bool useFluid_ = false;
    bool exposureRule_ = true;
    std::array<double, 3> period_{0.0, 0.0, 0.0}; // [m] of the box along x and z
    long gustStep_ = -1;
    bool gustsOn_ = true;
    long gustSamples_ = 0;
    double gustSeconds_ = 0.0;
    GustWind gustWind_;
    bool bedScalesSet_ = false;
    // Sleeping grains (Simulation::sleeping()): the drag of each grain at its last awake step
    // (the one it keeps asleep), the u* it was computed with, and whether the exposure map was
    // made with every grain asleep and none has woken since (then nothing has moved). The only
    // state kept here by grain index between steps (the exposures are the grains' own,
    // particles().exposure): the spatial sort, which renumbers the grains, is refused with
    // sleeping grains, and removeGrains wakes every grain, which renews these before they are
    // read (a drag is kept from the step a grain falls asleep in; the still map from the
    // sleepTransitions() it was made at).
    std::vector<Vec<D>> lastDrag_;
    double appliedUStar_ = -1.0;
    double appliedFactor_ = -1.0; // s of the kept drags
    long mapOfSleepingBed_ = -1;  // sleepTransitions() of a map made with every grain asleep
    bool keptDrags_ = false;      // the last step visited the awake grains only (totalForce)
    long stillMapOf_ = -1;        // sleepTransitions() when the sleeping grains' map was made
    std::vector<std::uint8_t> still_;
    std::vector<int> moving_;
    std::vector<double> before_; // the exposure before an update

    // Samples the turbulence model's gusts when a sample is due (apply).
    void sampleGusts(Simulation<D>& sim);
    // Returns false when the map is kept because nothing moved since it was made.
    bool updateExposure(Simulation<D>& sim);
    // dragPartition: the factor s of the grains as they are now (collective).
    void updatePartition(const Simulation<D>& sim);
    PartitionSolution solvePartition(const Simulation<D>& sim,
                                     const std::vector<double>& exposure) const;
    // The drag loops, one instance per drag law, turbulence model and lift model (dispatched once
    // per step).
    template <class Law, class Turbulence, class Lift>
    void applyWith(const Law& law, const Turbulence& turbulence, const Lift& lift,
                   Simulation<D>& sim);
    // [N] the wind's force on grain i: the drag of the log law's wind (times s for an exposed bed
    // grain), or of the flow's velocity at its centre, plus the turbulence model's fluctuation;
    // and the lift model's force in the wind's shear there.
    template <class Law, class Turbulence, class Lift>
    Vec<D> dragOn(const Law& law, const Turbulence& turbulence, const Lift& lift,
                  const Particles<D>& p, std::size_t i) const;
};

} // namespace dem
