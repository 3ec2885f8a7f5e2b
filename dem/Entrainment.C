// Drag on exposed grains and take-off detection.
#include "Entrainment.H"

#include "Error.H"

#include <cmath>
#include <unordered_set>

namespace dem
{

template <int D> std::size_t EntrainmentMonitor<D>::check(const Simulation<D>& sim)
{
    const auto& p = sim.particles();
    entrained_.resize(p.size(), false);
    std::size_t found = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (entrained_[i] || p.position[i][verticalAxis] - p.radius[i] <= surface_)
        {
            continue;
        }
        entrained_[i] = true;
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
void EntrainmentMonitor<D>::restore(const Simulation<D>& sim,
                                    const std::vector<TakeoffEvent<D>>& events)
{
    events_ = events;
    std::unordered_set<std::int64_t> ids;
    for (const auto& e : events)
    {
        ids.insert(e.id);
    }
    const auto& p = sim.particles();
    entrained_.assign(p.size(), false);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        entrained_[i] = ids.count(p.id[i]) > 0;
    }
}

template <int D> std::size_t EntrainmentMonitor<D>::airborne(const Simulation<D>& sim) const
{
    const auto& p = sim.particles();
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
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

template <int D> void WindDrag<D>::apply(Simulation<D>& sim, const std::vector<bool>* entrained)
{
    auto& p = sim.particles();
    if (relaxation_.size() != p.size())
    {
        relaxation_.resize(p.size());
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double d = 2.0 * p.radius[i];
            const double density = p.mass[i] / Particles<D>::sphereMass(p.radius[i], 1.0);
            relaxation_[i] = drag::relaxationTime(density, d, fluid_);
        }
    }
    if (lastUpdate_ < 0 || exposed_.size() != p.size() || sim.steps() - lastUpdate_ >= interval_)
    {
        updateExposure(sim);
    }
    const bool sleeping = sim.sleeping().enabled;
    if (sleeping)
    {
        lastDrag_.resize(p.size(), Vec<D>::Zero());
        if (appliedUStar_ != wind_.uStar && !fluidVelocity_)
        {
            for (std::size_t i = 0; i < p.size(); ++i) // the kept drag is the old wind's
            {
                if (sim.asleep(i) && feelsWind(i, entrained))
                {
                    sim.wakeGrain(i);
                }
            }
        }
        appliedUStar_ = wind_.uStar;
    }
    total_.setZero();
    if (fluidVelocity_)
    {
        applyFluid(sim, entrained);
        return;
    }
    if (wind_.uStar <= 0.0)
    {
        return;
    }
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!feelsWind(i, entrained))
        {
            continue;
        }
        if (sleeping && sim.asleep(i))
        {
            total_ += lastDrag_[i]; // it keeps its drag: the same wind at the same place
            continue;
        }
        Vec<D> slip = -p.velocity[i];
        slip[0] += wind_.velocity(p.position[i][verticalAxis]);
        const Vec<D> f = drag::force(p.mass[i], 2.0 * p.radius[i], relaxation_[i],
                                     fluid_.kinematicViscosity, slip);
        p.force[i] += f;
        total_ += f;
        if (sleeping)
        {
            lastDrag_[i] = f;
        }
    }
}

template <int D> void WindDrag<D>::updateExposure(Simulation<D>& sim)
{
    const auto& p = sim.particles();
    lastUpdate_ = sim.steps();
    if (!sim.sleeping().enabled)
    {
        map_.compute(p, exposed_);
        return;
    }
    const bool allAsleep = sim.sleepingGrains() == sim.ownedGrains();
    if (allAsleep && mapOfSleepingBed_ && exposed_.size() == p.size())
    {
        return; // nothing moved since the last map
    }
    const std::vector<double> before = exposed_;
    map_.compute(p, exposed_);
    mapOfSleepingBed_ = allAsleep;
    for (std::size_t i = 0; i < p.size() && i < before.size(); ++i)
    {
        if (sim.asleep(i) && (before[i] > 0.0) != (exposed_[i] > 0.0))
        {
            sim.wakeGrain(i); // it starts or stops feeling the wind
        }
    }
}

template <int D>
void WindDrag<D>::applyFluid(Simulation<D>& sim, const std::vector<bool>* entrained)
{
    auto& p = sim.particles();
    const std::vector<Vec<D>>& u = *fluidVelocity_;
    impulse_.resize(p.size(), Vec<D>::Zero());
    const double dt = sim.timeStep();
    const bool sleeping = sim.sleeping().enabled;
    // [N/kg] the wake tolerance of the force per unit mass (forceTolerance is in weights)
    const double g = sim.sleeping().forceTolerance * sim.gravity().norm();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!feelsWind(i, entrained))
        {
            if (sleeping)
            {
                lastDrag_[i].setZero();
            }
            continue;
        }
        const Vec<D> slip = (i < u.size() ? u[i] : Vec<D>::Zero()) - p.velocity[i];
        const Vec<D> f = drag::force(p.mass[i], 2.0 * p.radius[i], relaxation_[i],
                                     fluid_.kinematicViscosity, slip);
        if (sleeping && sim.asleep(i))
        {
            // The grain keeps its drag (the engine holds it); the flow gives it that impulse.
            const double tolerance = g * p.mass[i];
            if ((f - lastDrag_[i]).squaredNorm() > tolerance * tolerance)
            {
                sim.wakeGrain(i);
            }
            total_ += lastDrag_[i];
            impulse_[i] += lastDrag_[i] * dt;
            continue;
        }
        if (sleeping)
        {
            lastDrag_[i] = f;
        }
        p.force[i] += f;
        total_ += f;
        impulse_[i] += f * dt;
    }
}

template class EntrainmentMonitor<2>;
template class EntrainmentMonitor<3>;
template class WindDrag<2>;
template class WindDrag<3>;

} // namespace dem
