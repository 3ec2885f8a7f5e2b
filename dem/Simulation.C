// Set-up, time stepping and diagnostics of the DEM engine; the force loops are in ForceLoops.H.
#include "Simulation.H"

#include "Error.H"
#include "ForceLoops.H"
#include "Integrator.H"
#include "SpatialOrder.H"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace dem
{

void SleepSettings::validate() const
{
    requirePositive("numerics/sleepingCoeffs/speed", speed);
    requirePositive("numerics/sleepingCoeffs/forceTolerance", forceTolerance);
    requireInRange("numerics/sleepingCoeffs/checkInterval", checkInterval, 1, 1e9);
    requireInRange("numerics/sleepingCoeffs/quietChecks", quietChecks, 1, 1e9);
}

template <int D>
Simulation<D>::Simulation(const Box<D>& box, const ContactModel& contact,
                          const EngineSettings<D>& settings)
    : box_(box), contact_(contact), settings_(settings)
{
    contact_.validate("contact");
    requirePositive("numerics/stiffnessScale", settings_.stiffnessScale);
    if (settings_.sleeping.enabled)
    {
        settings_.sleeping.validate();
    }
    requireInRange("numerics/sortInterval", settings_.sortInterval, 0, 1e9);
    if (settings_.sortInterval > 0 && settings_.sleeping.enabled)
    {
        throw InputError("numerics/sortInterval",
                         "the spatial sort renumbers the grains, which sleeping grains do not "
                         "follow; set numerics/sortInterval 0 or switch numerics/sleeping off");
    }
    for (int a = 0; a < D; ++a)
    {
        requirePositive("domain/length", box_.length[a]);
    }
    contact_.setStiffnessScale(settings_.stiffnessScale);
    bondModel_.matchContacts(contact_.normalStiffness());
}

template <int D>
std::size_t Simulation<D>::addGrain(const VecD& x, double radius, double density, Group group)
{
    requirePositive("particles/diameter", 2.0 * radius);
    requirePositive("particles/density", density);
    const auto id =
        static_cast<std::int64_t>(particles_.size() == 0 ? 0 : particles_.id.back() + 1);
    const std::size_t i = particles_.add(x, radius, density, group, id);
    wallShear_[0].push_back(VecD::Zero());
    wallShear_[1].push_back(VecD::Zero());
    forcesValid_ = false;
    timeStepChecked_ = false;
    return i;
}

template <int D> void Simulation<D>::removeGrains(const std::vector<bool>& remove)
{
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        if (!remove[i])
        {
            keep.push_back(i);
        }
    }
    list_.permute(keep);
    for (auto& w : wallShear_)
    {
        std::vector<VecD> kept;
        for (std::size_t i : keep)
        {
            kept.push_back(w[i]);
        }
        w.swap(kept);
    }
    std::vector<int> newIndex(particles_.size(), -1);
    for (std::size_t k = 0; k < keep.size(); ++k)
    {
        newIndex[keep[k]] = static_cast<int>(k);
    }
    std::vector<Bond<D>> kept;
    for (Bond<D> b : bonds_)
    {
        if (newIndex[b.i] >= 0 && newIndex[b.j] >= 0)
        {
            b.i = newIndex[b.i];
            b.j = newIndex[b.j];
            kept.push_back(b);
        }
    }
    bonds_.swap(kept);
    particles_.removeIf(remove);
    forcesValid_ = false;
    timeStepChecked_ = false;
    wakeAll();
    for (auto& hook : renumberHooks_)
    {
        hook(keep);
    }
}

template <int D> void Simulation<D>::sortGrains()
{
    auto& p = particles_;
    double largest = 0.0;
    for (double r : p.radius)
    {
        largest = std::max(largest, r);
    }
    if (p.size() < 2 || !(largest > 0.0))
    {
        return;
    }
    // Cells of a diameter: a grain's partners lie in its cell and the next ones. The supply
    // grains stay last, in their order (SupplyIds::firstIndex).
    const std::vector<std::size_t> order =
        spatialOrder::mortonOrder<D>(p.position, SupplyIds::firstIndex(p.id), 2.0 * largest);
    list_.permute(order); // the springs go with their pairs, found again by the build
    forEachGrainField([&](auto& values, const GrainField&) { reorder(values, order); });
    std::vector<int> newIndex(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        newIndex[order[k]] = static_cast<int>(k);
    }
    for (auto& b : bonds_)
    {
        b.i = newIndex[b.i];
        b.j = newIndex[b.j];
    }
    ++renumberings_;
    for (auto& hook : renumberHooks_)
    {
        hook(order);
    }
}

template <int D> void Simulation<D>::setStiffnessScale(double scale)
{
    requirePositive("numerics/stiffnessScale", scale);
    const double springRatio = settings_.stiffnessScale / scale;
    settings_.stiffnessScale = scale;
    contact_.setStiffnessScale(scale);
    bondModel_.matchContacts(contact_.normalStiffness()); // bond forces are kept, as the springs'
    for (auto& s : list_.shear)
    {
        s *= springRatio;
    }
    for (auto& w : wallShear_)
    {
        for (auto& s : w)
        {
            s *= springRatio;
        }
    }
    forcesValid_ = false;
    timeStepChecked_ = false;
    dt_ = 0.0;
    wakeAll();
}

template <int D> void Simulation<D>::fixGrain(std::size_t i)
{
    particles_.inverseMass[i] = 0.0;
    particles_.inverseInertia[i] = 0.0;
    particles_.velocity[i].setZero();
    particles_.angularVelocity[i] = Space<D>::zeroSpin();
    wakeAll();
}

template <int D> void Simulation<D>::setExchange(GhostExchange<D>* exchange)
{
    if (exchange && settings_.sortInterval > 0)
    {
        throw InputError("numerics/sortInterval",
                         "the spatial sort does not work with a domain decomposition over MPI "
                         "ranks; set numerics/sortInterval 0 or run on one rank");
    }
    if (exchange && settings_.sleeping.enabled)
    {
        throw InputError("numerics/sleeping",
                         "sleeping grains do not work with a domain decomposition over MPI ranks "
                         "(docs/numerics.md); switch numerics/sleeping off or run on one rank");
    }
    // The next step starts with a rebuild; forces that were valid stay valid (those of the owned
    // grains are their whole forces), so that a decomposed run starts as the serial one would.
    exchange_ = exchange;
    rebuildDue_ = true;
}

template <int D> void Simulation<D>::setSleeping(const SleepSettings& sleeping)
{
    if (sleeping.enabled)
    {
        sleeping.validate();
        if (settings_.sortInterval > 0)
        {
            throw InputError("numerics/sleeping",
                             "sleeping grains do not follow the spatial sort's renumbering; set "
                             "numerics/sortInterval 0 to use them");
        }
        if (exchange_)
        {
            throw InputError("numerics/sleeping",
                             "sleeping grains do not work with a domain decomposition over MPI "
                             "ranks (docs/numerics.md); switch numerics/sleeping off or run on "
                             "one rank");
        }
    }
    settings_.sleeping = sleeping;
    wakeAll();
}

template <int D> void Simulation<D>::growSleepState()
{
    const std::size_t n = particles_.size();
    if (n < asleep_.size())
    {
        wakeAll(); // grains were removed: the indices changed
        return;
    }
    for (auto* flags : {&asleep_, &wakeRequest_, &changing_})
    {
        flags->resize(n, 0);
    }
    quiet_.resize(n, 0);
    for (auto* forces : {&checkForce_, &restForce_, &sleepForce_, &hookForce_})
    {
        forces->resize(n, VecD::Zero());
    }
    for (auto* torques : {&restTorque_, &sleepTorque_, &hookTorque_})
    {
        torques->resize(n, Space<D>::zeroSpin());
    }
    sleepListsValid_ = false;
    ++sleepTransitions_;
}

template <int D> void Simulation<D>::wakeAll()
{
    wakeUps_ += static_cast<long>(sleepers_.size());
    ++sleepTransitions_;
    for (auto* flags : {&asleep_, &wakeRequest_, &changing_})
    {
        flags->clear();
    }
    quiet_.clear();
    for (auto* forces : {&checkForce_, &restForce_, &sleepForce_, &hookForce_})
    {
        forces->clear();
    }
    for (auto* torques : {&restTorque_, &sleepTorque_, &hookTorque_})
    {
        torques->clear();
    }
    sleepers_.clear();
    borderSleepers_.clear();
    wakeList_.clear();
    growSleepState();
}

template <int D> void Simulation<D>::setBondModel(const BondModel& b)
{
    b.validate("crust");
    bondModel_ = b;
    bondModel_.matchContacts(contact_.normalStiffness());
    timeStepChecked_ = false;
}

template <int D> double Simulation<D>::bondNormalStiffness(double ri, double rj) const
{
    return bondModel_.normalStiffness(ri, rj);
}

template <int D>
std::size_t Simulation<D>::addBond(std::size_t i, std::size_t j, double radius,
                                   double normalStrength, double shearStrength)
{
    requirePositive("crust/bondRadius", radius);
    Bond<D> b;
    b.i = static_cast<std::int32_t>(i);
    b.j = static_cast<std::int32_t>(j);
    b.radius = radius;
    b.normalStrength = normalStrength;
    b.shearStrength = shearStrength;
    bonds_.push_back(b);
    timeStepChecked_ = false;
    return bonds_.size() - 1;
}

template <int D> std::size_t Simulation<D>::intactBonds() const
{
    std::size_t n = 0;
    for (const auto& b : bonds_)
    {
        n += !b.broken;
    }
    return n;
}

template <int D> std::vector<ContactRecord<D>> Simulation<D>::contactHistory() const
{
    std::vector<ContactRecord<D>> out;
    const auto& list = list_;
    for (std::size_t i = 0; i + 1 < list.offset.size(); ++i)
    {
        for (int k = list.offset[i]; k < list.offset[i + 1]; ++k)
        {
            if (list.shear[k].squaredNorm() > 0.0)
            {
                out.push_back({particles_.id[i], particles_.id[list.partner[k]], list.shear[k]});
            }
        }
    }
    return out;
}

template <int D> void Simulation<D>::restoreState(const std::vector<ContactRecord<D>>& records)
{
    // (in the order loaded: what a restart restores by index after this, the exposures and the
    // flight flags, stays with its grains)
    rebuild(SortRule::keep);
    std::unordered_map<std::int64_t, int> index;
    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        index[particles_.id[i]] = static_cast<int>(i);
    }
    auto& list = list_;
    for (const auto& rec : records)
    {
        const auto a = index.find(rec.idA), b = index.find(rec.idB);
        if (a == index.end() || b == index.end())
        {
            throw InputError("contactHistory", "a contact names a grain that does not exist");
        }
        if (!list.setSpring(a->second, b->second, rec.shear))
        {
            throw InputError("contactHistory", "a saved contact is not among the neighbours");
        }
    }
    forcesValid_ = true; // the loaded forces are those of this state
    wakeAll();           // a restart starts with every grain awake (docs/numerics.md)
}

template <int D> double Simulation<D>::criticalTimeStep() const
{
    // The two stiffest modes of a pair of the lightest grains: normal (effective mass m/2) and
    // tangential, where rotation adds compliance (1/m + r^2/I per grain = 7/(2m) for spheres).
    // For a damped oscillator, velocity Verlet is stable for dt < 2/omega (sqrt(1+b^2) - b).
    double lightest = std::numeric_limits<double>::infinity();
    for (double m : particles_.mass)
    {
        lightest = std::min(lightest, m);
    }
    if (!std::isfinite(lightest))
    {
        return std::numeric_limits<double>::infinity();
    }
    auto limit = [](double omega2, double beta)
    {
        return omega2 > 0.0 ? 2.0 / std::sqrt(omega2) * (std::sqrt(1.0 + beta * beta) - beta)
                            : std::numeric_limits<double>::infinity();
    };
    // A bond acts in parallel with the contact: its stiffnesses add. Its bending spring
    // k_b I_b turns both grains (1/I per grain = 5/(2 m r^2)).
    double bondNormal = 0.0, bondShear = 0.0, bondBending = 0.0;
    for (const auto& b : bonds_)
    {
        const double ri = particles_.radius[b.i], rj = particles_.radius[b.j];
        const double kb = bondNormalStiffness(ri, rj);
        const double r = std::min(ri, rj);
        bondNormal = std::max(bondNormal, kb * bond::area(b.radius));
        bondShear = std::max(bondShear, bondModel_.shearStiffness(ri, rj) * bond::area(b.radius));
        bondBending = std::max(bondBending, kb * bond::secondMoment(b.radius) / (r * r));
    }
    const double normal =
        limit(2.0 * (normalStiffness() + bondNormal) / lightest, contact_.normalDampingRatio());
    const double tangential = limit(7.0 * (tangentialStiffness() + bondShear) / lightest,
                                    contact_.tangentialDampingRatio());
    const double bending = limit(5.0 * bondBending / lightest, 0.0);
    return std::min({normal, tangential, bending});
}

template <int D> void Simulation<D>::setTimeStep(double dt)
{
    requirePositive("deltaT", dt);
    dt_ = dt;
    timeStepChecked_ = false;
    checkTimeStep();
    timeStepChecked_ = true;
}

template <int D> void Simulation<D>::checkTimeStep() const
{
    if (!(dt_ > 0.0))
    {
        throw InputError("deltaT", "no time step set");
    }
    const double limit = criticalTimeStep();
    if (dt_ > limit)
    {
        std::ostringstream msg;
        msg << "time step " << dt_ << " s is above the stable limit " << limit
            << " s of these contacts (kn = " << normalStiffness()
            << " N/m, ks = " << tangentialStiffness()
            << " N/m on the lightest grain); use deltaT <= " << limit
            << " s or a smaller timeStepFactor";
        throw InputError("deltaT", msg.str());
    }
}

template <int D> void Simulation<D>::rebuild(SortRule sort)
{
    checkFinite();
    auto& p = particles_;
    for (std::size_t i = 0; i < ownedGrains(); ++i)
    {
        p.position[i] = box_.wrap(p.position[i]);
    }
    if (skin_ <= 0.0)
    {
        skin_ = settings_.skin;
        if (skin_ <= 0.0)
        {
            double smallest = std::numeric_limits<double>::infinity();
            for (double r : p.radius)
            {
                smallest = std::min(smallest, r);
            }
            skin_ = 0.1 * 2.0 * smallest;
        }
    }
    if (exchange_)
    {
        exchange_->redistribute(*this);
    }
    else if (settings_.sortInterval > 0 && sort == SortRule::whenDue)
    {
        if (rebuildsSinceSort_ < 0 || rebuildsSinceSort_ >= settings_.sortInterval)
        {
            sortGrains();
            rebuildsSinceSort_ = 0;
        }
        ++rebuildsSinceSort_;
    }
    list_.build(p, box_, skin_);
    nearPairsValid_ = false;
    if (exchange_)
    {
        exchange_->afterBuild(*this);
    }
    positionAtBuild_ = p.position;
    rebuildDue_ = false;
    sleepListsValid_ = false; // the rows of the list changed
    // Grains that can touch a wall before the next rebuild (they move less than half the skin).
    const double height = box_.length[verticalAxis];
    wallCandidates_.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (i >= ownedGrains()) // a ghost's owner computes its wall contacts
        {
            wallShear_[0][i].setZero();
            wallShear_[1][i].setZero();
            continue;
        }
        const double y = p.position[i][verticalAxis];
        const bool near =
            y - p.radius[i] < skin_ || (box_.topWall && height - y - p.radius[i] < skin_);
        if (near)
        {
            wallCandidates_.push_back(static_cast<int>(i));
        }
        else
        {
            wallShear_[0][i].setZero();
            wallShear_[1][i].setZero();
        }
    }
    maxDisplacement2_ = 0.0;
}

// The list's pairs closer than nearMargin = skin / 10 (surface to surface), found again whenever a
// grain has moved half of it since: until then no other pair of the list can touch, so the flat
// kernel checks these only. Its contacts, and their order, are those of the whole list: the
// forces are the same bits. A pair left out is open, and its spring is zeroed here, as the
// kernel would have at its next step. When nine in ten pairs are near (a packed bed), the kernel
// takes the whole list until its next build: then no check is needed.
template <int D> void Simulation<D>::updateNearPairs()
{
    const auto& p = particles_;
    const double nearMargin = 0.1 * skin_;
    if (nearPairsValid_ && nearPairsAreAll_)
    {
        return;
    }
    if (nearPairsValid_ && positionAtNearBuild_.size() == p.size())
    {
        const double* __restrict x = reinterpret_cast<const double*>(p.position.data());
        const double* __restrict x0 = reinterpret_cast<const double*>(positionAtNearBuild_.data());
        double move2 = 0.0;
        bool invalid = false;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            double e2 = 0.0;
            for (int a = 0; a < D; ++a)
            {
                const double e = x[D * i + a] - x0[D * i + a];
                e2 = a == 0 ? e * e : e2 + e * e;
            }
            invalid |= !(e2 == e2); // NaN: the list is made again, for the kernel to see it
            move2 = e2 > move2 ? e2 : move2;
        }
        const double allowed = 0.99 * nearMargin; // (a slack for the rounding of the distances)
        if (!invalid && 4.0 * move2 <= allowed * allowed)
        {
            return;
        }
    }
    const VecD* x = p.position.data();
    const double* r = p.radius.data();
    const auto& list = list_;
    nearPairs_.clear();
    for (std::size_t k = 0; k < list.pairs(); ++k)
    {
        const int i = list.row[k], j = list.partner[k];
        const double d2 = (x[i] - x[j] - list.shift[list.image[k]]).squaredNorm();
        const double near = r[i] + r[j] + nearMargin;
        if (!(d2 >= near * near)) // (NaN: kept, for the kernel to see)
        {
            nearPairs_.push_back(static_cast<int>(k));
        }
        else
        {
            list_.shear[k].setZero();
        }
    }
    nearPairsAreAll_ = nearPairs_.size() * 10 >= list.pairs() * 9;
    if (nearPairsAreAll_)
    {
        nearPairs_.resize(list.pairs());
        for (std::size_t k = 0; k < list.pairs(); ++k)
        {
            nearPairs_[k] = static_cast<int>(k);
        }
    }
    positionAtNearBuild_ = p.position;
    nearPairsValid_ = true;
    ++nearPairBuilds_;
}

template <int D> void Simulation<D>::checkFinite() const
{
    const auto& p = particles_;
    for (std::size_t i = 0; i < ownedGrains(); ++i)
    {
        if (!p.position[i].allFinite() || !p.velocity[i].allFinite())
        {
            std::ostringstream msg;
            msg << "grain " << p.id[i] << " has a non-finite position or velocity at t = " << time_
                << " s (step " << steps_ << "); the time step is probably too large "
                << "for the contact stiffness";
            throw NumericalError(msg.str());
        }
    }
}

template <int D> void Simulation<D>::halfKickAndDrift()
{
    if (settings_.sleeping.enabled && !sleepListsValid_)
    {
        refreshSleepLists();
    }
    if (!sleepers_.empty()) // sleeping grains keep their place
    {
        integrate<true, true>(awake_.data(), awake_.size());
    }
    else
    {
        integrate<false, true>(nullptr, ownedGrains());
    }
}

template <int D> void Simulation<D>::halfKick()
{
    if (settings_.sleeping.enabled && !sleepListsValid_)
    {
        refreshSleepLists();
    }
    if (!sleepers_.empty())
    {
        integrate<true, false>(awake_.data(), awake_.size());
    }
    else
    {
        integrate<false, false>(nullptr, ownedGrains());
    }
}

template <int D>
template <bool Listed, bool Drift>
void Simulation<D>::integrate(const int* grains, std::size_t count)
{
    maxDisplacement2_ = integrator::velocityVerlet<Listed, Drift>(
        particles_, grains, count, dt_, positionAtBuild_, maxDisplacement2_);
}

template <int D> void Simulation<D>::computeForces(bool advanceHistory)
{
    const double historyDt = advanceHistory ? dt_ : 0.0;
    auto& p = particles_;
    const VecD g = settings_.gravity;
    const std::size_t owned = ownedGrains();
    if (settings_.sleeping.enabled && !sleepListsValid_)
    {
        refreshSleepLists();
    }
    const bool anyAsleep = !sleepers_.empty();
    if (anyAsleep)
    {
        // A sleeping grain with an awake partner starts from its constant loads, and the pairs
        // and bonds with awake grains add the rest; the force of one without any is its
        // constant load already.
        for (const int i : awake_)
        {
            p.force[i] = p.mass[i] * g;
            p.torque[i] = Space<D>::zeroSpin();
        }
        for (const int i : borderSleepers_)
        {
            p.force[i] = restForce_[i];
            p.torque[i] = restTorque_[i];
        }
        contact_.visit(
            [&](const auto& law)
            {
                using Law = std::decay_t<decltype(law)>;
                ledgerOn_ ? pairForces<Law, true, true>(law, historyDt)
                          : pairForces<Law, true, false>(law, historyDt);
            });
    }
    else
    {
        // (on plain doubles, so that the compiler makes SIMD lanes of grains)
        constexpr int S = sizeof(SpinD) / sizeof(double);
        double* __restrict f = reinterpret_cast<double*>(p.force.data());
        double* __restrict t = reinterpret_cast<double*>(p.torque.data());
        const double* __restrict mass = p.mass.data();
        for (std::size_t i = 0; i < owned; ++i)
        {
            for (int a = 0; a < D; ++a)
            {
                f[D * i + a] = mass[i] * g[a];
            }
        }
        std::fill(f + D * owned, f + D * p.size(), 0.0); // ghosts: their pairs only
        std::fill(t, t + S * p.size(), 0.0);
        contact_.visit(
            [&](const auto& law)
            {
                using Law = std::decay_t<decltype(law)>;
                ledgerOn_ ? pairForces<Law, false, true>(law, historyDt)
                          : pairForcesFlat(law, historyDt);
            });
    }
    contact_.visit(
        [&](const auto& law)
        { anyAsleep || ledgerOn_ ? wallForces(law, historyDt) : wallForcesFlat(law, historyDt); });
    bondModel_.visit([&](const auto& law) { bondForces(law, historyDt); });
    if (exchange_)
    {
        exchange_->returnGhostForces(*this); // before the hooks: they act on owned grains
    }
    // Before a sleep check the hooks' share of the force is kept: a grain that falls asleep
    // keeps it as a constant load (the hooks skip sleeping grains).
    const bool beforeCheck =
        settings_.sleeping.enabled && (steps_ + 1) % settings_.sleeping.checkInterval == 0;
    if (beforeCheck)
    {
        for (const int i : awake_)
        {
            hookForce_[i] = p.force[i];
            hookTorque_[i] = p.torque[i];
        }
    }
    for (auto& hook : hooks_)
    {
        hook(*this);
    }
    if (beforeCheck)
    {
        for (const int i : awake_)
        {
            hookForce_[i] = p.force[i] - hookForce_[i];
            hookTorque_[i] = p.torque[i] - hookTorque_[i];
        }
    }
    if (anyAsleep)
    {
        updateSleepers();
    }
    forcesValid_ = true;
}

template <int D> void Simulation<D>::step()
{
    const bool sleeping = settings_.sleeping.enabled;
    fellAsleep_.clear();
    if (sleeping && asleep_.size() != particles_.size())
    {
        growSleepState(); // grains were added (awake); the others sleep on
    }
    if (!timeStepChecked_)
    {
        checkTimeStep();
        timeStepChecked_ = true;
    }
    if (!forcesValid_)
    {
        rebuild();
        computeForces(false);
    }
    else if (rebuildDue_)
    {
        rebuild();
    }
    halfKickAndDrift();
    bool moved = !(4.0 * maxDisplacement2_ <= skin_ * skin_); // more than half the skin, or NaN
    if (exchange_)
    {
        moved = exchange_->anyRank(moved);
    }
    if (moved)
    {
        rebuild();
    }
    else if (exchange_)
    {
        exchange_->updateGhosts(*this);
    }
    computeForces();
    halfKick();
    time_ += dt_;
    ++steps_;
    if (sleeping && steps_ % settings_.sleeping.checkInterval == 0)
    {
        fallAsleep();
    }
}

template <int D> void Simulation<D>::run(long steps)
{
    for (long s = 0; s < steps; ++s)
    {
        step();
    }
}

template <int D> Energy Simulation<D>::energy() const
{
    // The springs' energy by the contact law's concrete type (one dispatch for the loops).
    Energy e = contact_.visit([&](const auto& law) { return energyWith(law); });
    bondModel_.visit(
        [&](const auto& law)
        {
            const auto& p = particles_;
            for (const auto& b : bonds_)
            {
                if (!b.broken && static_cast<std::size_t>(b.i) < ownedGrains())
                {
                    const VecD d = box_.minimumImage(p.position[b.i], p.position[b.j]);
                    e.bonds += law.storedEnergy(b, p.radius[b.i], p.radius[b.j], d.normalized());
                }
            }
        });
    return e;
}

template <int D> template <class Law> Energy Simulation<D>::energyWith(const Law& law) const
{
    const auto& p = particles_;
    Energy e;
    for (std::size_t i = 0; i < ownedGrains(); ++i)
    {
        e.translational += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
        e.rotational += 0.5 / p.inverseInertia[i] * Space<D>::squaredNorm(p.angularVelocity[i]);
        e.gravitational -= p.mass[i] * settings_.gravity.dot(p.position[i]);
        const double y = p.position[i][verticalAxis];
        const double overlaps[2] = {p.radius[i] - y, p.radius[i] - (box_.length[verticalAxis] - y)};
        for (int wall = 0; wall < (box_.topWall ? 2 : 1); ++wall)
        {
            if (overlaps[wall] > 0.0)
            {
                e.elastic += law.elasticEnergy(overlaps[wall], wallShear_[wall][i]);
            }
        }
    }
    const auto& list = list_;
    for (std::size_t i = 0; i + 1 < list.offset.size(); ++i)
    {
        for (int k = list.offset[i]; k < list.offset[i + 1]; ++k)
        {
            const int j = list.partner[k];
            const VecD d = p.position[i] - p.position[j] - list.shift[list.image[k]];
            const double overlap = p.radius[i] + p.radius[j] - d.norm();
            if (overlap > 0.0)
            {
                e.elastic += law.elasticEnergy(overlap, list.shear[k]);
            }
        }
    }
    return e;
}

template <int D> double Simulation<D>::maxSpeed() const
{
    double v2 = 0.0;
    for (std::size_t i = 0; i < ownedGrains(); ++i)
    {
        v2 = std::max(v2, particles_.velocity[i].squaredNorm());
    }
    return std::sqrt(v2);
}

template <int D> std::vector<int> Simulation<D>::contactsPerGrain() const
{
    const auto& p = particles_;
    std::vector<int> count(p.size(), 0);
    const auto& list = list_;
    for (std::size_t i = 0; i + 1 < list.offset.size(); ++i)
    {
        for (int k = list.offset[i]; k < list.offset[i + 1]; ++k)
        {
            const int j = list.partner[k];
            const VecD d = p.position[i] - p.position[j] - list.shift[list.image[k]];
            if (d.norm() < p.radius[i] + p.radius[j])
            {
                ++count[i];
                ++count[j];
            }
        }
    }
    return count;
}

template <int D> std::size_t Simulation<D>::contacts() const
{
    std::size_t sum = 0;
    for (int c : contactsPerGrain())
    {
        sum += c;
    }
    return sum / 2;
}

// ---- Storage access (Simulation.H), for a domain decomposition and the bed file ----

template <int D> void Simulation<D>::chooseSkin(double smallestRadius)
{
    if (skin_ <= 0.0)
    {
        skin_ = settings_.skin > 0.0 ? settings_.skin : 0.1 * 2.0 * smallestRadius;
    }
}

template <int D> Simulation<D> Simulation<D>::copyWithoutGrains() const
{
    Simulation<D> out(box_, contact_, settings_);
    out.bondModel_ = bondModel_;
    out.skin_ = skin_;
    out.dt_ = dt_;
    out.timeStepChecked_ = timeStepChecked_;
    out.setTime(time_, steps_);
    return out;
}

// ---- end of storage access ----

template class Simulation<2>;
template class Simulation<3>;

} // namespace dem
