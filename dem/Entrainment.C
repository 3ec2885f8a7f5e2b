// Drag on exposed grains and take-off detection.
#include "Entrainment.H"

#include "Error.H"

#include <cmath>
#include <string>
#include <unordered_set>

namespace dem
{

template <int D> std::size_t EntrainmentMonitor<D>::check(Simulation<D>& sim)
{
    auto& p = sim.particles();
    std::size_t found = 0;
    for (std::size_t i = 0; i < sim.ownedGrains(); ++i)
    {
        if (p.entrained[i] || p.position[i][verticalAxis] - p.radius[i] <= surface_)
        {
            continue;
        }
        p.entrained[i] = 1;
        TakeoffEvent<D> e;
        e.time = sim.time();
        e.id = p.id[i];
        e.group = p.group[i];
        e.position = p.position[i];
        e.velocity = p.velocity[i];
        const double u = e.velocity[0], w = e.velocity[verticalAxis];
        e.speed = std::sqrt(u * u + w * w);
        e.angleDeg = std::atan2(w, u) * 180.0 / M_PI;
        events_.push_back(e);
        ++found;
    }
    return found;
}

template <int D>
void EntrainmentMonitor<D>::restore(Simulation<D>& sim, const std::vector<TakeoffEvent<D>>& events)
{
    events_ = events;
    std::unordered_set<std::int64_t> ids;
    for (const auto& e : events)
    {
        ids.insert(e.id);
    }
    auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.entrained[i] = ids.count(p.id[i]) > 0;
    }
}

template <int D> std::size_t EntrainmentMonitor<D>::airborne(const Simulation<D>& sim) const
{
    const auto& p = sim.particles();
    std::size_t n = 0;
    for (std::size_t i = 0; i < sim.ownedGrains(); ++i)
    {
        n += p.position[i][verticalAxis] - p.radius[i] > surface_;
    }
    return n;
}

template <int D>
WindDrag<D>::WindDrag(const LogLawWind& wind, const FluidProperties& fluid, double columnWidth,
                      int exposureInterval, const Box<D>& box)
    : wind_(wind), fluid_(fluid), map_(box, columnWidth), interval_(exposureInterval)
{
    requireInRange("wind/uStar", wind.uStar, 0.0, HUGE_VAL);
    requirePositive("wind/kappa", wind.kappa);
    requirePositive("wind/roughness", wind.roughness);
    requirePositive("fluid/density", fluid.density);
    requirePositive("fluid/kinematicViscosity", fluid.kinematicViscosity);
    requireInRange("wind/exposureInterval", exposureInterval, 1, 1e9);
}

template <int D>
void WindDrag<D>::restoreExposure(Particles<D>& p, const std::vector<double>& fraction,
                                  long lastUpdate)
{
    if (fraction.size() != p.size())
    {
        throw InputError("restart", "the exposure of " + std::to_string(fraction.size()) +
                                        " grains was saved for " + std::to_string(p.size()));
    }
    p.exposure = fraction;
    lastUpdate_ = lastUpdate;
}

template <int D> void WindDrag<D>::apply(Simulation<D>& sim)
{
    auto& p = sim.particles();
    if (lastUpdate_ < 0 || sim.steps() - lastUpdate_ >= interval_)
    {
        // Owned grains and ghosts: a ghost can hide the edge of an owned grain.
        map_.compute(p, p.exposure);
        lastUpdate_ = sim.steps();
    }
    total_.setZero();
    if (!useFluid_ && wind_.uStar <= 0.0)
    {
        return;
    }
    const double dt = sim.timeStep();
    for (std::size_t i = 0; i < sim.ownedGrains(); ++i)
    {
        if (!feelsWind(p, i))
        {
            continue;
        }
        Vec<D> slip = -p.velocity[i];
        if (useFluid_)
        {
            slip += p.fluidVelocity[i];
        }
        else
        {
            slip[0] += wind_.velocity(p.position[i][verticalAxis]);
        }
        const Vec<D> f = drag::force(p.mass[i], 2.0 * p.radius[i], relaxationTime(p, i),
                                     fluid_.kinematicViscosity, slip);
        p.force[i] += f;
        total_ += f;
        if (useFluid_)
        {
            p.dragImpulse[i] += f * dt;
        }
    }
}

template class EntrainmentMonitor<2>;
template class EntrainmentMonitor<3>;
template class WindDrag<2>;
template class WindDrag<3>;

} // namespace dem
