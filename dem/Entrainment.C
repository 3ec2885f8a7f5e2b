// Drag on exposed grains and take-off detection.
#include "Entrainment.H"

#include "Error.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_set>

namespace dem
{

template <int D> std::size_t EntrainmentMonitor<D>::check(Simulation<D>& sim)
{
    auto& p = sim.particles();
    bool bondsMapped = false; // the intact-bond map, made once per check and only when needed
    std::size_t found = 0;
    // A sleeping grain has not moved since it was last checked, awake or in the step it fell
    // asleep, and its bonds are intact (a bond that breaks wakes both its grains): only those
    // can take off.
    const bool sleeping = sim.sleeping().enabled;
    const std::vector<int>* awake = sleeping ? &sim.awakeGrains() : nullptr;
    const std::vector<int>* fell = sleeping ? &sim.fellAsleepInLastStep() : nullptr;
    const std::size_t count = sleeping ? awake->size() + fell->size() : sim.ownedGrains();
    for (std::size_t k = 0; k < count; ++k)
    {
        const std::size_t i =
            !sleeping ? k
                      : static_cast<std::size_t>(k < awake->size() ? (*awake)[k]
                                                                   : (*fell)[k - awake->size()]);
        if (p.entrained[i] == Flight::airborne)
        {
            if (atRest(sim, i))
            {
                p.entrained[i] = Flight::landed; // back in the bed
            }
            continue;
        }
        if (p.position[i][verticalAxis] - p.radius[i] <= surface_)
        {
            continue;
        }
        if (p.entrained[i] == Flight::landed)
        {
            if (!atRest(sim, i))
            {
                p.entrained[i] = Flight::airborne; // off again: recorded at its first take-off
            }
            continue;
        }
        if (freeGrainsOnly_)
        {
            if (!bondsMapped)
            {
                bonded_.assign(p.size(), 0);
                for (const auto& b : sim.bonds())
                {
                    if (!b.broken)
                    {
                        bonded_[b.i] = bonded_[b.j] = 1;
                    }
                }
                bondsMapped = true;
            }
            if (bonded_[i])
            {
                continue;
            }
        }
        p.entrained[i] = Flight::airborne;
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

template <int D> bool EntrainmentMonitor<D>::atRest(const Simulation<D>& sim, std::size_t i)
{
    const auto& p = sim.particles();
    const double r = p.radius[i];
    const double rest = restSpeedFraction * std::sqrt(sim.gravity().norm() * 2.0 * r);
    return p.velocity[i].squaredNorm() <= rest * rest &&
           Space<D>::squaredNorm(p.angularVelocity[i]) * r * r <= rest * rest;
}

template <int D>
void EntrainmentMonitor<D>::restore(Simulation<D>& sim, const std::vector<TakeoffEvent<D>>& events,
                                    const std::vector<std::uint8_t>* flight)
{
    events_ = events;
    auto& p = sim.particles();
    if (flight != nullptr)
    {
        if (flight->size() != p.size())
        {
            throw InputError("restart", "the flight flags of " + std::to_string(flight->size()) +
                                            " grains do not match the bed's " +
                                            std::to_string(p.size()));
        }
        p.entrained = *flight;
        return;
    }
    std::unordered_set<std::int64_t> ids;
    for (const auto& e : events)
    {
        ids.insert(e.id);
    }
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.entrained[i] = ids.count(p.id[i]) > 0 ? Flight::airborne : Flight::inBed;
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
    for (int a = 0; a < D; ++a)
    {
        if (isPeriodicAxis<D>(a))
        {
            period_[a] = box.length[a]; // (x, and z in 3D: the field's axes are the box's)
        }
    }
}

template <int D> void WindDrag<D>::sampleGusts(Simulation<D>& sim)
{
    std::visit(
        [&](auto& model)
        {
            using Model = std::decay_t<decltype(model)>;
            if constexpr (Model::active)
            {
                const long every =
                    std::max(1L, std::lround(model.sampleInterval() / sim.timeStep()));
                // (a clock set back, as at a coupled run's release, samples at once)
                if (!gustsOn_ ||
                    (gustStep_ >= 0 && sim.steps() >= gustStep_ && sim.steps() - gustStep_ < every))
                {
                    return;
                }
                auto& p = sim.particles();
                const std::size_t owned = sim.ownedGrains();
                gustWind_.uStar = wind_.uStar;
                gustWind_.zeroPlane = wind_.zeroPlane;
                gustWind_.viscosity = fluid_.kinematicViscosity;
                gustWind_.period = period_;
                gustWind_.wall = exposureRule_;
                if constexpr (std::is_same_v<Model, KEpsilonGusts>)
                {
                    if (!bedScalesSet_)
                    {
                        // the means of k and epsilon over every rank's grains in the wind
                        std::vector<double> local{0.0, 0.0, 0.0};
                        for (std::size_t i = 0; i < owned; ++i)
                        {
                            if (feelsWind(p, i))
                            {
                                local[0] += p.fluidTke[i];
                                local[1] += p.fluidDissipation[i];
                                local[2] += 1.0;
                            }
                        }
                        const std::vector<double> all = sim.allGather(local);
                        double k = 0.0, epsilon = 0.0, n = 0.0;
                        for (std::size_t r = 0; r + 2 < all.size(); r += 3)
                        {
                            k += all[r];
                            epsilon += all[r + 1];
                            n += all[r + 2];
                        }
                        gustWind_.bedK = n > 0.0 ? k / n : 0.0;
                        gustWind_.bedEpsilon = n > 0.0 ? epsilon / n : 0.0;
                        bedScalesSet_ = true;
                    }
                }
                if (wind_.uStar <= 0.0)
                {
                    return; // (no wind: nothing to sample)
                }
                const auto start = std::chrono::steady_clock::now();
                model.prepare(gustWind_);
                p.gust.resize(p.size(), Vec<D>::Zero());
                const double time = sim.time();
                for (std::size_t i = 0; i < owned; ++i)
                {
                    p.gust[i] = feelsWind(p, i) ? model.template fluctuation<D>(p.position[i], time,
                                                                                p.fluidTke[i])
                                                : Vec<D>::Zero();
                }
                gustStep_ = sim.steps();
                ++gustSamples_;
                gustSeconds_ +=
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            }
        },
        turbulence_);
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

template <int D> void WindDrag<D>::setProfile(const WindProfile& profile, double planArea)
{
    if (std::holds_alternative<DragPartition>(profile) && !(planArea > 0.0 && planArea < HUGE_VAL))
    {
        throw InputError("wind/profile", "dragPartition needs the bed's plan area, a finite "
                                         "number > 0 [m^2], got " +
                                             std::to_string(planArea));
    }
    profile_ = profile;
    planArea_ = planArea;
    factor_ = 1.0;
}

template <int D>
void WindDrag<D>::restorePartition(const PartitionSolution& first, const PartitionSolution& last)
{
    firstPartition_ = first;
    partition_ = last;
    factor_ = last.factor;
    partitioned_ = true;
}

template <int D> void WindDrag<D>::apply(Simulation<D>& sim)
{
    auto& p = sim.particles();
    if (lastUpdate_ < 0 || sim.steps() - lastUpdate_ >= interval_)
    {
        // (a map kept because nothing moved keeps its factor too: the same grains, unmoved)
        if (updateExposure(sim))
        {
            updatePartition(sim);
        }
    }
    const bool sleeping = sim.sleeping().enabled;
    if (sleeping)
    {
        lastDrag_.resize(p.size(), Vec<D>::Zero());
        if ((appliedUStar_ != wind_.uStar || appliedFactor_ != factor_) && !useFluid_)
        {
            for (std::size_t i = 0; i < sim.ownedGrains(); ++i) // the kept drag is the old wind's
            {
                if (sim.asleep(i) && feelsWind(p, i))
                {
                    sim.wakeGrain(i);
                }
            }
        }
        appliedUStar_ = wind_.uStar;
        appliedFactor_ = factor_;
    }
    total_.setZero();
    keptDrags_ = false;
    if (!useFluid_ && wind_.uStar <= 0.0)
    {
        return;
    }
    sampleGusts(sim);
    std::visit([&](const auto& law, const auto& turbulence, const auto& lift)
               { applyWith(law, turbulence, lift, sim); },
               drag_, turbulence_, lift_);
}

template <int D>
template <class Law, class Turbulence, class Lift>
void WindDrag<D>::applyWith(const Law& law, const Turbulence& turbulence, const Lift& lift,
                            Simulation<D>& sim)
{
    auto& p = sim.particles();
    const bool sleeping = sim.sleeping().enabled;
    if (sleeping && !useFluid_)
    {
        // A sleeping grain keeps the drag it fell asleep with (the same wind at the same place):
        // only the awake grains are visited, and totalForce adds the kept drags when asked.
        for (const int i : sim.awakeGrains())
        {
            if (!feelsWind(p, i))
            {
                lastDrag_[i].setZero();
                continue;
            }
            lastDrag_[i] = dragOn(law, turbulence, lift, p, i);
            p.force[i] += lastDrag_[i];
        }
        keptDrags_ = true;
        return;
    }
    const double dt = sim.timeStep();
    // [N/kg] the wake tolerance of the force per unit mass (forceTolerance is in weights)
    const double g = sleeping ? sim.sleeping().forceTolerance * sim.gravity().norm() : 0.0;
    for (std::size_t i = 0; i < sim.ownedGrains(); ++i)
    {
        if (!feelsWind(p, i))
        {
            if (sleeping)
            {
                lastDrag_[i].setZero();
            }
            continue;
        }
        const bool asleep = sleeping && sim.asleep(i);
        const Vec<D> f = dragOn(law, turbulence, lift, p, i);
        if (asleep)
        {
            // Coupled: the grain keeps its drag (the engine holds it) and the flow gives it that
            // impulse, until the flow's drag differs from it by more than the tolerance.
            const double tolerance = g * p.mass[i];
            if ((f - lastDrag_[i]).squaredNorm() > tolerance * tolerance)
            {
                sim.wakeGrain(i);
            }
            total_ += lastDrag_[i];
            p.dragImpulse[i] += lastDrag_[i] * dt;
            continue;
        }
        if (sleeping)
        {
            lastDrag_[i] = f;
        }
        p.force[i] += f;
        total_ += f;
        if (useFluid_)
        {
            p.dragImpulse[i] += f * dt;
        }
    }
}

template <int D>
template <class Law, class Turbulence, class Lift>
Vec<D> WindDrag<D>::dragOn(const Law& law, const Turbulence& /*the held gusts*/, const Lift& lift,
                           const Particles<D>& p, std::size_t i) const
{
    Vec<D> slip = -p.velocity[i];
    // An exposed bed grain feels the drag partition's share s of the log law (s = 1 with logLaw,
    // and the product is then exact), an entrained grain the log law itself.
    const double share = p.entrained[i] == Flight::airborne ? 1.0 : factor_;
    if (useFluid_)
    {
        slip += p.fluidVelocity[i];
    }
    else
    {
        slip[0] += share * wind_.velocity(p.position[i][verticalAxis]);
    }
    if constexpr (Turbulence::active)
    {
        // the held gust (sampleGusts), in the drag partition's share as the mean wind is: the
        // sheltering that slows a bed grain's mean wind slows its gusts alike
        slip += share * p.gust[i];
    }
    const double diameter = 2.0 * p.radius[i];
    const double reynolds = diameter * slip.norm() / fluid_.kinematicViscosity;
    const double eps = 1.0 - p.solidFraction[i];
    const Vec<D> drag = (p.mass[i] / relaxationTime(p, i) * law.correction(reynolds, eps)) * slip;
    if constexpr (Lift::active)
    {
        // the prescribed wind's shear, or the flow's at the grain's centre
        const double shear =
            useFluid_ ? p.fluidShear[i] : share * wind_.shear(p.position[i][verticalAxis]);
        return drag + lift.template force<D>(
                          diameter, slip, shear, fluid_,
                          LiftGrain<D>{p.angularVelocity[i], p.entrained[i] == Flight::airborne});
    }
    return drag;
}

template <int D> Vec<D> WindDrag<D>::totalForce(const Simulation<D>& sim) const
{
    if (!keptDrags_)
    {
        return total_;
    }
    const auto& p = sim.particles();
    Vec<D> total = Vec<D>::Zero();
    for (std::size_t i = 0; i < sim.ownedGrains() && i < lastDrag_.size(); ++i)
    {
        if (feelsWind(p, i))
        {
            total += lastDrag_[i];
        }
    }
    return total;
}

template <int D> bool WindDrag<D>::updateExposure(Simulation<D>& sim)
{
    auto& p = sim.particles();
    lastUpdate_ = sim.steps();
    if (!exposureRule_)
    {
        p.exposure.resize(p.size(), 0.0); // (the flow's: set by the porous bed's exchange)
        return false;                     // (and no drag partition: that is the prescribed wind's)
    }
    // Owned grains and ghosts: a ghost can hide the edge of an owned grain.
    if (!sim.sleeping().enabled)
    {
        map_.compute(p, p.exposure);
        return true;
    }
    // (Sleeping runs are serial: this early return is never one rank's alone.)
    const bool allAsleep = sim.sleepingGrains() == sim.ownedGrains();
    if (allAsleep && mapOfSleepingBed_ == sim.sleepTransitions())
    {
        return false; // nothing moved since the last map
    }
    // The sleeping grains' part of the map is kept while none falls asleep or wakes; each
    // update adds the awake grains (and any ghosts) to it.
    const std::size_t owned = sim.ownedGrains();
    if (stillMapOf_ != sim.sleepTransitions() || still_.size() != p.size())
    {
        still_.assign(p.size(), 0);
        for (std::size_t i = 0; i < owned; ++i)
        {
            still_[i] = sim.asleep(i);
        }
        map_.computeStill(p, still_);
        stillMapOf_ = sim.sleepTransitions();
    }
    moving_ = sim.awakeGrains();
    for (std::size_t i = owned; i < p.size(); ++i)
    {
        moving_.push_back(static_cast<int>(i));
    }
    before_.swap(p.exposure);
    map_.computeOver(p, moving_, p.exposure);
    mapOfSleepingBed_ = allAsleep ? sim.sleepTransitions() : -1;
    const std::vector<double>& before = before_;
    for (std::size_t i = 0; i < owned && i < before.size(); ++i)
    {
        if (sim.asleep(i) && (before[i] > 0.0) != (p.exposure[i] > 0.0))
        {
            sim.wakeGrain(i); // it starts or stops feeling the wind
        }
    }
    return true;
}

template <int D> void WindDrag<D>::updatePartition(const Simulation<D>& sim)
{
    if (!std::holds_alternative<DragPartition>(profile_) || useFluid_)
    {
        return;
    }
    partition_ = solvePartition(sim, sim.particles().exposure);
    factor_ = partition_.factor;
    if (!partitioned_)
    {
        firstPartition_ = partition_;
        partitioned_ = true;
    }
}

template <int D> PartitionSolution WindDrag<D>::previewPartition(const Simulation<D>& sim) const
{
    ExposureMap<D> map = map_;
    std::vector<double> exposure;
    map.compute(sim.particles(), exposure);
    return solvePartition(sim, exposure);
}

template <int D>
PartitionSolution WindDrag<D>::solvePartition(const Simulation<D>& sim,
                                              const std::vector<double>& exposure) const
{
    const auto& partition = std::get<DragPartition>(profile_);
    const auto& p = sim.particles();
    // Per exposed bed grain in the wind: id, m / T_p [kg/s], diameter [m], u_log [m/s]; every
    // rank's, in the order of the ids, so that every rank (and a serial run) sums alike.
    constexpr std::size_t fields = 4;
    std::vector<double> local;
    for (std::size_t i = 0; i < sim.ownedGrains(); ++i)
    {
        const double u = wind_.velocity(p.position[i][verticalAxis]);
        if (exposure[i] > 0.0 && p.entrained[i] != Flight::airborne && u > 0.0)
        {
            local.insert(local.end(), {static_cast<double>(p.id[i]),
                                       p.mass[i] / relaxationTime(p, i), 2.0 * p.radius[i], u});
        }
    }
    const std::vector<double> all = sim.allGather(local);
    const std::size_t n = all.size() / fields;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return all[fields * a] < all[fields * b]; });
    std::vector<double> rate(n), diameter(n), speed(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        rate[k] = all[fields * order[k] + 1];
        diameter[k] = all[fields * order[k] + 2];
        speed[k] = all[fields * order[k] + 3];
    }
    const double nu = fluid_.kinematicViscosity;
    const double target = partition.bedForce(fluid_.density, wind_.uStar, planArea_);
    return std::visit(
        [&](const auto& law)
        {
            // [N] the summed drag at rest in the wind s u_log, as dragOn computes each
            auto drag = [&](double s)
            {
                double sum = 0.0;
                for (std::size_t k = 0; k < n; ++k)
                {
                    const double slip = s * speed[k];
                    const double reynolds = diameter[k] * slip / nu;
                    sum += (rate[k] * law.correction(reynolds)) * slip;
                }
                return sum;
            };
            return DragPartition::solve(drag, target);
        },
        drag_);
}

template class EntrainmentMonitor<2>;
template class EntrainmentMonitor<3>;
template class WindDrag<2>;
template class WindDrag<3>;

} // namespace dem
