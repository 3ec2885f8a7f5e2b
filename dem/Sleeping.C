// Sleeping grains of the DEM engine (SleepSettings in Simulation.H, rules in docs/numerics.md):
// the checks that put quiet grains to sleep and wake them, and the bookkeeping of the constant
// loads that sleeping grains exert on each other, which the force loops then skip.
#include "Simulation.H"

#include "ForceLoops.H"

#include <cmath>

namespace dem
{

template <int D> void Simulation<D>::refreshSleepLists()
{
    const std::size_t owned = ownedGrains();
    if (asleep_.size() != particles_.size())
    {
        growSleepState();
    }
    awake_.clear();
    sleepers_.clear();
    for (std::size_t i = 0; i < owned; ++i)
    {
        (asleep_[i] ? sleepers_ : awake_).push_back(static_cast<int>(i));
    }
    // The pair loop visits only the rows that hold a pair with an awake grain; the sleeping
    // grains of those pairs and of bonds with awake grains are the border, whose force changes.
    activeRows_.clear();
    borderSleepers_.clear();
    std::vector<std::uint8_t>& border = changing_; // all zero between transitions
    const auto& list = list_;
    const int rows = static_cast<int>(list.offset.size()) - 1;
    for (int i = 0; i < rows; ++i)
    {
        bool active = false;
        for (int k = list.offset[i]; k < list.offset[i + 1]; ++k)
        {
            const int j = list.partner[k];
            if (asleep_[i] != asleep_[j])
            {
                border[asleep_[i] ? i : j] = 1;
            }
            active = active || !asleep_[i] || !asleep_[j];
        }
        if (active)
        {
            activeRows_.push_back(i);
        }
    }
    for (const auto& b : bonds_)
    {
        if (!b.broken && asleep_[b.i] != asleep_[b.j])
        {
            border[asleep_[b.i] ? b.i : b.j] = 1;
        }
    }
    for (const int i : sleepers_)
    {
        if (border[i])
        {
            borderSleepers_.push_back(i);
            border[i] = 0;
        }
    }
    sleepListsValid_ = true;
}

template <int D> void Simulation<D>::addRestLoads(bool add)
{
    // The loads between two grains at rest (zero velocities: the springs alone) of every pair
    // and bond between sleeping grains of which at least one is changing. add: the changing
    // grains fall asleep, both grains take the load into their rest loads; otherwise the changing
    // grains wake up and their sleeping partners give the load back (the pair loop computes it
    // from now on).
    auto& p = particles_;
    const auto& list = list_;
    auto apply = [&](int a, const VecD& force, const SpinD& torque)
    {
        if (add || !changing_[a])
        {
            // The force of a sleeping grain is its rest load plus what awake grains add.
            const VecD df = add ? force : VecD(-force);
            const SpinD dt = add ? torque : SpinD(-torque);
            restForce_[a] += df;
            restTorque_[a] += dt;
            if (!changing_[a])
            {
                p.force[a] += df;
                p.torque[a] += dt;
            }
        }
    };
    const int rows = static_cast<int>(list.offset.size()) - 1;
    // The pairs, with the contact law's concrete type (one dispatch for the loop).
    contact_.visit(
        [&](const auto& law)
        {
            for (int i = 0; i < rows; ++i)
            {
                for (int k = list.offset[i]; k < list.offset[i + 1]; ++k)
                {
                    const int j = list.partner[k];
                    if (!(asleep_[i] && asleep_[j] && (changing_[i] || changing_[j])))
                    {
                        continue;
                    }
                    const VecD d = p.position[i] - p.position[j] - list.shift[list.image[k]];
                    const double reach = p.radius[i] + p.radius[j];
                    const double d2 = d.squaredNorm();
                    if (d2 >= reach * reach)
                    {
                        continue;
                    }
                    const double distance = std::sqrt(d2);
                    const VecD nrm = d / distance; // from j to i
                    VecD spring =
                        list.shear[k]; // a copy: the rest load leaves the history as it is
                    VecD ft;
                    // The contact law at rest: no approach, no slip, no history increment.
                    const double fn = law.force(reach - distance, list.sqrtEffectiveMass[k], 0.0,
                                                nrm, VecD(VecD::Zero()), spring, 0.0, ft);
                    const VecD fc = fn * nrm + ft;
                    const SpinD nxf = Space<D>::cross(nrm, ft);
                    apply(i, fc, SpinD(-p.radius[i] * nxf));
                    apply(j, -fc, SpinD(-p.radius[j] * nxf));
                }
            }
        });
    for (const auto& b : bonds_)
    {
        const int i = b.i, j = b.j;
        if (b.broken || !(asleep_[i] && asleep_[j] && (changing_[i] || changing_[j])))
        {
            continue;
        }
        const VecD nrm = box_.minimumImage(p.position[i], p.position[j]).normalized();
        const VecD f = b.normalForce * nrm + b.shearForce;
        const SpinD nxf = Space<D>::cross(nrm, b.shearForce);
        apply(i, f, SpinD(-p.radius[i] * nxf + b.moment));
        apply(j, -f, SpinD(-p.radius[j] * nxf - b.moment));
    }
}

template <int D> void Simulation<D>::fallAsleep()
{
    if (!sleepListsValid_)
    {
        refreshSleepLists();
    }
    auto& p = particles_;
    const SleepSettings& s = settings_.sleeping;
    const double speed2 = s.speed * s.speed;
    const double g = settings_.gravity.norm();
    std::vector<int> falling;
    for (const int i : awake_)
    {
        if (p.inverseMass[i] == 0.0)
        {
            continue; // a fixed grain is not integrated anyway
        }
        const double tolerance = s.forceTolerance * p.mass[i] * g; // [N]
        const double r = p.radius[i];
        const VecD& f = p.force[i];
        const bool quiet = p.velocity[i].squaredNorm() <= speed2 &&
                           Space<D>::squaredNorm(p.angularVelocity[i]) * r * r <= speed2 &&
                           f.squaredNorm() <= tolerance * tolerance &&
                           Space<D>::squaredNorm(p.torque[i]) <= tolerance * tolerance * r * r &&
                           (f - checkForce_[i]).squaredNorm() <= tolerance * tolerance;
        checkForce_[i] = f;
        quiet_[i] = quiet ? quiet_[i] + 1 : 0;
        if (quiet_[i] >= s.quietChecks)
        {
            falling.push_back(i);
        }
    }
    if (falling.empty())
    {
        return;
    }
    const int walls = box_.topWall ? 2 : 1;
    for (const int i : falling)
    {
        p.velocity[i].setZero();
        p.angularVelocity[i] = Space<D>::zeroSpin();
        asleep_[i] = 1;
        changing_[i] = 1;
        quiet_[i] = -1; // its net force is taken as the reference at the next force evaluation
        restForce_[i] = p.mass[i] * settings_.gravity + hookForce_[i];
        restTorque_[i] = hookTorque_[i];
        for (int wall = 0; wall < walls; ++wall)
        {
            VecD spring = wallShear_[wall][i], force;
            SpinD torque;
            contact_.visit(
                [&](const auto& law)
                {
                    wallContact(law, i, wall, VecD(VecD::Zero()), Space<D>::zeroSpin(), spring, 0.0,
                                force, torque);
                });
            restForce_[i] += force;
            restTorque_[i] += torque;
        }
    }
    addRestLoads(true);
    for (const int i : falling)
    {
        changing_[i] = 0;
    }
    fallsAsleep_ += static_cast<long>(falling.size());
    fellAsleep_ = falling;
    ++sleepTransitions_;
    refreshSleepLists();
    // One with no awake partner is not visited by the force loops: its force is its rest load
    // from now on, and the reference of the wake test.
    for (const int i : falling)
    {
        p.force[i] = restForce_[i];
        p.torque[i] = restTorque_[i];
        sleepForce_[i] = restForce_[i];
        sleepTorque_[i] = restTorque_[i];
    }
}

template <int D> void Simulation<D>::updateSleepers()
{
    // Called at the end of a force evaluation: the force of a sleeping grain is complete.
    auto& p = particles_;
    const SleepSettings& s = settings_.sleeping;
    const double g = settings_.gravity.norm();
    std::vector<int> woken;
    auto test = [&](int i)
    {
        if (quiet_[i] < 0 && !wakeRequest_[i])
        {
            sleepForce_[i] = p.force[i];
            sleepTorque_[i] = p.torque[i];
            quiet_[i] = 0;
            return;
        }
        const double tolerance = s.forceTolerance * p.mass[i] * g; // [N]
        const double r = p.radius[i];
        const bool loadChanged =
            (p.force[i] - sleepForce_[i]).squaredNorm() > tolerance * tolerance ||
            Space<D>::squaredNorm(p.torque[i] - sleepTorque_[i]) > tolerance * tolerance * r * r;
        if ((wakeRequest_[i] || loadChanged) && !changing_[i])
        {
            changing_[i] = 1; // listed once
            woken.push_back(i);
        }
    };
    // Only the border's forces change; others wake on request (a hook, a broken bond).
    for (const int i : borderSleepers_)
    {
        test(i);
    }
    for (const int i : wakeList_)
    {
        if (asleep_[i])
        {
            test(i);
        }
    }
    wakeList_.clear();
    if (!woken.empty())
    {
        applyWakeUps(woken);
    }
}

template <int D> void Simulation<D>::applyWakeUps(const std::vector<int>& woken)
{
    addRestLoads(false); // the woken grains are marked as changing

    for (const int i : woken)
    {
        asleep_[i] = 0;
        changing_[i] = 0;
        wakeRequest_[i] = 0;
        quiet_[i] = 0;
        checkForce_[i] = particles_.force[i]; // complete: the half kick that follows uses it
    }
    wakeUps_ += static_cast<long>(woken.size());
    ++sleepTransitions_;
    sleepListsValid_ = false;
}

template void Simulation<2>::refreshSleepLists();
template void Simulation<2>::addRestLoads(bool);
template void Simulation<2>::fallAsleep();
template void Simulation<2>::updateSleepers();
template void Simulation<2>::applyWakeUps(const std::vector<int>&);
template void Simulation<3>::refreshSleepLists();
template void Simulation<3>::addRestLoads(bool);
template void Simulation<3>::fallAsleep();
template void Simulation<3>::updateSleepers();
template void Simulation<3>::applyWakeUps(const std::vector<int>&);

} // namespace dem
