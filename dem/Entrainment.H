// Wind drag on the exposed grains and the measurement of entrainment (DESIGN §4).
//   WindDrag           a force hook: log-law wind (or a flow solver's velocity) at each exposed
//                      grain's centre, Schiller–Naumann drag; exposure recomputed from a height
//                      map every exposureInterval steps; a grain that has been entrained is
//                      always exposed. Sleeping grains keep the drag they fell asleep with; one
//                      wakes when it becomes exposed or hidden, when u* changes, or (coupled) when
//                      its drag at rest moves away from the kept one by the sleeping tolerance.
//   EntrainmentMonitor records each grain once, at the step its bottom (y - r) first rises above
//                      the bed surface: time, id, group, position, velocity, take-off speed
//                      sqrt(u^2 + w^2) and angle atan2(w, u).
#pragma once

#include "Exposure.H"
#include "Simulation.H"
#include "Wind.H"

#include <algorithm>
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
    explicit EntrainmentMonitor(double surfaceHeight) : surface_(surfaceHeight) {}

    // Records the grains that took off since the last call; returns how many did.
    std::size_t check(const Simulation<D>& sim);

    const std::vector<TakeoffEvent<D>>& events() const { return events_; }
    std::vector<TakeoffEvent<D>>& events() { return events_; }
    // Entrained flags by local index (valid while the grains are not reordered).
    const std::vector<bool>& entrained() const { return entrained_; }
    // Restores the flags after a restart, from the ids of the recorded events.
    void restore(const Simulation<D>& sim, const std::vector<TakeoffEvent<D>>& events);
    double surfaceHeight() const { return surface_; }
    // Grains whose bottom is above the surface now (airborne or rolling on top).
    std::size_t airborne(const Simulation<D>& sim) const;

private:
    double surface_;
    std::vector<bool> entrained_;
    std::vector<TakeoffEvent<D>> events_;
};

template <int D> class WindDrag
{
public:
    // columnWidth [m] of the exposure height map; exposureInterval in DEM steps.
    WindDrag(const LogLawWind& wind, const FluidProperties& fluid, double columnWidth,
             int exposureInterval, const Box<D>& box);

    // Adds the drag to the exposed grains (called once per step as a Simulation force hook).
    void apply(Simulation<D>& sim, const std::vector<bool>* entrained);

    void setWind(const LogLawWind& wind) { wind_ = wind; }
    const LogLawWind& wind() const { return wind_; }
    const std::vector<double>& exposedFraction() const { return exposed_; }
    // The DEM step of the last exposure update, and a restart's way back to the same state.
    long lastUpdate() const { return lastUpdate_; }
    void restoreExposure(const std::vector<double>& fraction, long lastUpdate)
    {
        exposed_ = fraction;
        lastUpdate_ = lastUpdate;
    }
    // Total drag force [N] of the last step (for momentum checks).
    const Vec<D>& totalForce() const { return total_; }

    // Coupled modes: the fluid velocity [m/s] at each grain's centre, set by the flow solver
    // before the DEM sub-steps of a fluid step, replaces the log law (nullptr: the log law).
    // While it is set, the drag impulse of every step (force times time step) is summed per
    // grain, so that the flow can take back exactly what the grains received.
    void setFluidVelocity(const std::vector<Vec<D>>* velocity) { fluidVelocity_ = velocity; }
    // [N s] drag impulse of each grain since the last clearImpulses.
    const std::vector<Vec<D>>& impulses() const { return impulse_; }
    void clearImpulses() { std::fill(impulse_.begin(), impulse_.end(), Vec<D>::Zero()); }
    // The grains that feel the wind: exposed, or entrained (flying) ones.
    bool feelsWind(std::size_t i, const std::vector<bool>* entrained) const
    {
        return (i < exposed_.size() && exposed_[i] > 0.0) ||
               (entrained && i < entrained->size() && (*entrained)[i]);
    }
    // [s] the drag relaxation time of grain i (Stokes, eq. 2), known after the first apply.
    double relaxationTime(std::size_t i) const { return relaxation_[i]; }
    const FluidProperties& fluid() const { return fluid_; }

private:
    void applyFluid(Simulation<D>& sim, const std::vector<bool>* entrained);

    LogLawWind wind_;
    FluidProperties fluid_;
    ExposureMap<D> map_;
    int interval_;
    long lastUpdate_ = -1;
    std::vector<double> exposed_;
    std::vector<double> relaxation_; // [s] per grain
    Vec<D> total_ = Vec<D>::Zero();
    const std::vector<Vec<D>>* fluidVelocity_ = nullptr;
    std::vector<Vec<D>> impulse_;
    // Sleeping grains (Simulation::sleeping()): the drag of each grain at its last awake step
    // (the one it keeps asleep), the u* it was computed with, and whether the exposure map was
    // made with every grain asleep (then nothing has moved since).
    std::vector<Vec<D>> lastDrag_;
    double appliedUStar_ = -1.0;
    bool mapOfSleepingBed_ = false;

    void updateExposure(Simulation<D>& sim);
};

} // namespace dem
