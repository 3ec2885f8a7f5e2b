// Time stepping, contact forces and diagnostics of the DEM engine.
#include "Simulation.H"

#include "Error.H"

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
Simulation<D>::Simulation(const Box<D>& box, const ContactParameters& contact,
                          const EngineSettings<D>& settings)
    : box_(box), contact_(contact), settings_(settings)
{
    contact_.validate();
    requirePositive("numerics/stiffnessScale", settings_.stiffnessScale);
    if (settings_.sleeping.enabled)
    {
        settings_.sleeping.validate();
    }
    for (int a = 0; a < D; ++a)
    {
        requirePositive("domain/length", box_.length[a]);
    }
    kn_ = contact_.normalStiffness * settings_.stiffnessScale;
    ks_ = contact_.tangentialStiffness * settings_.stiffnessScale;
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
}

template <int D> void Simulation<D>::setStiffnessScale(double scale)
{
    requirePositive("numerics/stiffnessScale", scale);
    const double springRatio = settings_.stiffnessScale / scale;
    settings_.stiffnessScale = scale;
    kn_ = contact_.normalStiffness * scale;
    ks_ = contact_.tangentialStiffness * scale;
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

template <int D> void Simulation<D>::setBondParameters(const BondParameters& b)
{
    b.validate();
    bondParameters_ = b;
    timeStepChecked_ = false;
}

template <int D> double Simulation<D>::bondNormalStiffness(double ri, double rj) const
{
    return bondParameters_.youngsModulus / (ri + rj); // kn_b = E / L, L the centre distance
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
    rebuild();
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
        bondShear = std::max(bondShear, kb / bondParameters_.stiffnessRatio * bond::area(b.radius));
        bondBending = std::max(bondBending, kb * bond::secondMoment(b.radius) / (r * r));
    }
    const double normal = limit(2.0 * (kn_ + bondNormal) / lightest, contact_.normalDampingRatio);
    const double tangential =
        limit(7.0 * (ks_ + bondShear) / lightest, contact_.tangentialDampingRatio);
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
            << " s of these contacts (kn = " << kn_ << " N/m, ks = " << ks_
            << " N/m on the lightest grain); use deltaT <= " << limit
            << " s or a smaller timeStepFactor";
        throw InputError("deltaT", msg.str());
    }
}

template <int D> void Simulation<D>::rebuild()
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
    list_.build(p, box_, skin_);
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
    auto& p = particles_;
    const double h = 0.5 * dt_;
    double maxMove2 = maxDisplacement2_;
    for (std::size_t k = 0; k < count; ++k)
    {
        const std::size_t i = Listed ? static_cast<std::size_t>(grains[k]) : k;
        p.velocity[i] += h * p.inverseMass[i] * p.force[i];
        p.angularVelocity[i] += h * p.inverseInertia[i] * p.torque[i];
        if constexpr (Drift)
        {
            p.position[i] += dt_ * p.velocity[i];
            const double move2 = (p.position[i] - positionAtBuild_[i]).squaredNorm();
            if (!(move2 <= maxMove2)) // also true for NaN, which then forces the check at rebuild
            {
                maxMove2 = move2;
            }
        }
    }
    maxDisplacement2_ = maxMove2;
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
        pairForces<true>(historyDt);
    }
    else
    {
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            p.force[i] = i < owned ? VecD(p.mass[i] * g) : VecD(VecD::Zero()); // ghosts: pairs
            p.torque[i] = Space<D>::zeroSpin();
        }
        pairForces<false>(historyDt);
    }
    wallForces(historyDt);
    bondForces(historyDt);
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

template <int D>
template <bool Sleeping>
void Simulation<D>::pairForces(double historyDt)
{
    auto& p = particles_;
    auto& list = list_;
    const int n = static_cast<int>(p.size());
    const double twoBetaN = 2.0 * contact_.normalDampingRatio;
    const double twoBetaS = 2.0 * contact_.tangentialDampingRatio;
    const double mu = contact_.friction;
    const double kn = kn_, ks = ks_, dt = historyDt;
    const double dampN = twoBetaN * std::sqrt(kn), dampS = twoBetaS * std::sqrt(ks);

    const VecD* x = p.position.data();
    const VecD* v = p.velocity.data();
    const SpinD* w = p.angularVelocity.data();
    const double* r = p.radius.data();
    VecD* f = p.force.data();
    SpinD* t = p.torque.data();
    const std::uint8_t* asleep = asleep_.data();
    std::uint8_t* wake = wakeRequest_.data();
    const double wakeSpeed2 = settings_.sleeping.speed * settings_.sleeping.speed;

    // Sleeping: only the rows that hold a pair with an awake grain.
    const int rows = Sleeping ? static_cast<int>(activeRows_.size()) : n;
    for (int row = 0; row < rows; ++row)
    {
        const int i = Sleeping ? activeRows_[row] : row;
        const int begin = list.offset[i], end = list.offset[i + 1];
        if (begin == end)
        {
            continue;
        }
        [[maybe_unused]] const bool iAsleep = Sleeping && asleep[i];
        const VecD xi = x[i];
        const VecD vi = v[i];
        const SpinD wi = w[i];
        const double ri = r[i];
        VecD fi = VecD::Zero();
        SpinD ti = Space<D>::zeroSpin();
        for (int k = begin; k < end; ++k)
        {
            const int j = list.partner[k];
            if constexpr (Sleeping)
            {
                if (iAsleep && asleep[j])
                {
                    continue; // both at rest: a constant load, kept in restForce_
                }
            }
            const VecD d = xi - x[j] - list.shift[list.image[k]];
            const double reach = ri + r[j];
            const double d2 = d.squaredNorm();
            if (d2 >= reach * reach)
            {
                if ((list.shear[k].array() != 0.0).any())
                {
                    list.shear[k].setZero();
                }
                continue;
            }
            if constexpr (Sleeping)
            {
                // A touching awake grain faster than the sleeping speed wakes its partner.
                if (iAsleep && v[j].squaredNorm() > wakeSpeed2)
                {
                    wake[i] = 1;
                }
                else if (asleep[j] && vi.squaredNorm() > wakeSpeed2)
                {
                    wake[j] = 1;
                }
            }
            const double inverseDistance = 1.0 / std::sqrt(d2);
            const VecD nrm = d * inverseDistance; // from j to i
            const double overlap = reach - d2 * inverseDistance;
            const double sqrtMass = list.sqrtEffectiveMass[k];

            const SpinD armSpin = ri * wi + r[j] * w[j];
            const VecD vRel = vi - v[j] - Space<D>::spinCross(armSpin, nrm);
            const double vn = vRel.dot(nrm);
            const VecD vt = vRel - vn * nrm;

            const double fn = contact::normalForce(kn, dampN * sqrtMass, overlap, -vn);
            const VecD ft = contact::tangentialForce(list.shear[k], nrm, vt, dt, ks,
                                                     dampS * sqrtMass, mu * std::max(fn, 0.0));
            const VecD fc = fn * nrm + ft;
            fi += fc;
            f[j] -= fc;
            const SpinD nxf = Space<D>::cross(nrm, ft);
            ti -= ri * nxf;
            t[j] -= r[j] * nxf;
        }
        f[i] += fi;
        t[i] += ti;
    }
}

template <int D>
void Simulation<D>::wallContact(int i, int wall, const VecD& velocity, const SpinD& spin,
                                VecD& shear, double historyDt, const WallDamping& damping,
                                VecD& force, SpinD& torque) const
{
    const auto& p = particles_;
    const double y = p.position[i][verticalAxis];
    const double ri = p.radius[i];
    const double overlap = wall == 0 ? ri - y : ri - (box_.length[verticalAxis] - y);
    force = VecD::Zero();
    torque = Space<D>::zeroSpin();
    if (overlap <= 0.0)
    {
        shear.setZero();
        return;
    }
    VecD nrm = VecD::Zero(); // from the wall into the box
    nrm[verticalAxis] = wall == 0 ? 1.0 : -1.0;
    const double sqrtMass = std::sqrt(p.mass[i]); // the wall does not move
    const double dampN = damping.normal * sqrtMass, dampS = damping.tangential * sqrtMass;
    const VecD vRel = velocity - Space<D>::spinCross(ri * spin, nrm);
    const double vn = vRel.dot(nrm);
    const VecD vt = vRel - vn * nrm;
    const double fn = contact::normalForce(kn_, dampN, overlap, -vn);
    const VecD ft = contact::tangentialForce(shear, nrm, vt, historyDt, ks_, dampS,
                                             contact_.friction * std::max(fn, 0.0));
    force = fn * nrm + ft;
    torque = -ri * Space<D>::cross(nrm, ft);
}

template <int D> void Simulation<D>::wallForces(double historyDt)
{
    auto& p = particles_;
    const int walls = box_.topWall ? 2 : 1;
    const bool anyAsleep = !sleepers_.empty();
    const WallDamping damping = wallDamping();
    const double height = box_.length[verticalAxis];
    for (const int i : wallCandidates_)
    {
        if (anyAsleep && asleep_[i])
        {
            continue; // in restForce_
        }
        const double y = p.position[i][verticalAxis], ri = p.radius[i];
        for (int wall = 0; wall < walls; ++wall)
        {
            if ((wall == 0 ? ri - y : ri - (height - y)) <= 0.0) // the common case: no contact
            {
                wallShear_[wall][i].setZero();
                continue;
            }
            VecD force;
            SpinD torque;
            wallContact(i, wall, p.velocity[i], p.angularVelocity[i], wallShear_[wall][i],
                        historyDt, damping, force, torque);
            p.force[i] += force;
            p.torque[i] += torque;
        }
    }
}

template <int D> void Simulation<D>::bondForces(double historyDt)
{
    auto& p = particles_;
    const double youngs = bondParameters_.youngsModulus;
    const double shearRatio = 1.0 / bondParameters_.stiffnessRatio;
    const bool anyAsleep = !sleepers_.empty();
    for (auto& b : bonds_)
    {
        if (b.broken)
        {
            continue;
        }
        const int i = b.i, j = b.j;
        if (anyAsleep && asleep_[i] && asleep_[j])
        {
            continue; // a bond between grains at rest carries a constant load (restForce_)
        }
        const double ri = p.radius[i], rj = p.radius[j];
        const VecD d = box_.minimumImage(p.position[i], p.position[j]);
        const VecD nrm = d.normalized(); // from j to i
        const SpinD armSpin = ri * p.angularVelocity[i] + rj * p.angularVelocity[j];
        const VecD vRel = p.velocity[i] - p.velocity[j] - Space<D>::spinCross(armSpin, nrm);
        const double vn = vRel.dot(nrm);
        const VecD vt = vRel - vn * nrm;

        const double kn = youngs / (ri + rj); // [Pa/m] per area, E / L
        const double ks = kn * shearRatio;
        const double area = bond::area(b.radius);
        const double inertia = bond::secondMoment(b.radius);

        b.normalForce -= kn * area * vn * historyDt;
        // Keep the shear force in the current tangent plane, with its length.
        const double fs2 = b.shearForce.squaredNorm();
        if (fs2 > 0.0)
        {
            b.shearForce -= nrm * nrm.dot(b.shearForce);
            const double projected2 = b.shearForce.squaredNorm();
            if (projected2 > 0.0)
            {
                b.shearForce *= std::sqrt(fs2 / projected2);
            }
        }
        b.shearForce -= ks * area * vt * historyDt;

        const SpinD turn = (p.angularVelocity[i] - p.angularVelocity[j]) * historyDt;
        double bending = 0.0, twist = 0.0;
        if constexpr (D == 2)
        {
            b.moment -= kn * inertia * turn; // all in-plane turning bends the bond
            bending = std::abs(b.moment);
        }
        else
        {
            const double twistTurn = turn.dot(nrm);
            const VecD oldTwist = b.moment.dot(nrm) * nrm;
            VecD bend = b.moment - oldTwist;
            bend -= kn * inertia * (turn - twistTurn * nrm);
            const VecD twistMoment = oldTwist - ks * bond::polarMoment(b.radius) * twistTurn * nrm;
            b.moment = bend + twistMoment;
            bending = bend.norm();
            twist = twistMoment.norm();
        }

        const double sigma = bond::tensileStress(b.normalForce, bending, b.radius);
        const double tau = bond::shearStress(b.shearForce.norm(), twist, b.radius);
        if (sigma > b.normalStrength || tau > b.shearStrength)
        {
            b.broken = true;
            b.normalForce = 0.0;
            b.shearForce.setZero();
            b.moment = Space<D>::zeroSpin();
            ++bondsBroken_;
            if (anyAsleep) // the grains of a broken bond wake up
            {
                wakeGrain(i);
                wakeGrain(j);
            }
            continue;
        }
        const VecD f = b.normalForce * nrm + b.shearForce;
        p.force[i] += f;
        p.force[j] -= f;
        const SpinD nxf = Space<D>::cross(nrm, b.shearForce);
        p.torque[i] += -ri * nxf + b.moment;
        p.torque[j] += -rj * nxf - b.moment;
    }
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
                e.elastic += 0.5 * kn_ * overlaps[wall] * overlaps[wall] +
                             0.5 * ks_ * wallShear_[wall][i].squaredNorm();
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
                e.elastic +=
                    0.5 * kn_ * overlap * overlap + 0.5 * ks_ * list.shear[k].squaredNorm();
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
    out.bondParameters_ = bondParameters_;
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
