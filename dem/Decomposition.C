// Slabs along x over MPI ranks: migration of grains with their springs and bonds, ghost copies,
// the per-step ghost update and the return of ghost forces, and gathering to rank 0.
#include "Decomposition.H"

#include "Error.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>

namespace dem
{

namespace
{
// Every message is an array of doubles; ids travel as doubles, exact below 2^53.
struct Writer
{
    std::vector<double>& out;
    void put(double v) { out.push_back(v); }
    template <class Derived> void put(const Eigen::MatrixBase<Derived>& v)
    {
        for (Eigen::Index k = 0; k < v.size(); ++k)
        {
            out.push_back(v[k]);
        }
    }
};

struct Reader
{
    const std::vector<double>& in;
    std::size_t at = 0;
    double get() { return in[at++]; }
    std::int64_t id() { return static_cast<std::int64_t>(get()); }
    template <class V> void get(V& v)
    {
        if constexpr (std::is_same_v<V, double>)
        {
            v = get();
        }
        else
        {
            for (Eigen::Index k = 0; k < v.size(); ++k)
            {
                v[k] = get();
            }
        }
    }
};

double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

enum Tag : int
{
    tagMigrate = 701,
    tagGhosts = 702,
    tagUpdate = 703,
    tagForces = 704
};

// What a ghost needs: its identity, its inertia, its kinematic state and its wind state.
template <int D> void putGrain(Writer& w, const Particles<D>& p, std::size_t i, const Vec<D>& x)
{
    w.put(static_cast<double>(p.id[i]));
    w.put(static_cast<double>(p.group[i]));
    w.put(p.radius[i]);
    w.put(p.mass[i]);
    w.put(p.inverseMass[i]);
    w.put(p.inverseInertia[i]);
    w.put(x);
    w.put(p.velocity[i]);
    w.put(p.angularVelocity[i]);
    w.put(p.exposure[i]);
    w.put(static_cast<double>(p.entrained[i]));
    w.put(p.fluidVelocity[i]);
    w.put(p.dragImpulse[i]);
}

template <int D> void getGrain(Reader& r, Particles<D>& p)
{
    p.id.push_back(r.id());
    p.group.push_back(static_cast<Group>(static_cast<int>(r.get())));
    p.radius.push_back(r.get());
    p.mass.push_back(r.get());
    p.inverseMass.push_back(r.get());
    p.inverseInertia.push_back(r.get());
    Vec<D> x, v;
    Spin<D> w;
    r.get(x);
    r.get(v);
    r.get(w);
    p.position.push_back(x);
    p.velocity.push_back(v);
    p.angularVelocity.push_back(w);
    p.force.push_back(Vec<D>::Zero());
    p.torque.push_back(Space<D>::zeroSpin());
    p.exposure.push_back(r.get());
    p.entrained.push_back(static_cast<std::uint8_t>(r.get()));
    r.get(v);
    p.fluidVelocity.push_back(v);
    r.get(v);
    p.dragImpulse.push_back(v);
}

template <int D> void putBond(Writer& w, const BondRecord<D>& rec)
{
    const Bond<D>& b = rec.bond;
    w.put(static_cast<double>(rec.idI));
    w.put(static_cast<double>(rec.idJ));
    w.put(b.radius);
    w.put(b.normalStrength);
    w.put(b.shearStrength);
    w.put(b.normalForce);
    w.put(b.shearForce);
    w.put(b.moment);
    w.put(b.broken ? 1.0 : 0.0);
}

template <int D> BondRecord<D> getBond(Reader& r)
{
    BondRecord<D> rec;
    rec.idI = r.id();
    rec.idJ = r.id();
    Bond<D>& b = rec.bond;
    b.radius = r.get();
    b.normalStrength = r.get();
    b.shearStrength = r.get();
    b.normalForce = r.get();
    r.get(b.shearForce);
    r.get(b.moment);
    b.broken = r.get() != 0.0;
    return rec;
}

template <int D> void putContact(Writer& w, const ContactRecord<D>& c)
{
    w.put(static_cast<double>(c.idA));
    w.put(static_cast<double>(c.idB));
    w.put(c.shear);
}

template <int D> ContactRecord<D> getContact(Reader& r)
{
    ContactRecord<D> c;
    c.idA = r.id();
    c.idB = r.id();
    r.get(c.shear);
    return c;
}

// All ranks' arrays, concatenated in rank order, on rank 0.
std::vector<double> gatherToRoot(const std::vector<double>& local, MPI_Comm comm)
{
    int size = 1, rank = 0;
    MPI_Comm_size(comm, &size);
    MPI_Comm_rank(comm, &rank);
    int count = static_cast<int>(local.size());
    std::vector<int> counts(size, 0), displacements(size, 0);
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
    std::vector<double> all;
    if (rank == 0)
    {
        std::partial_sum(counts.begin(), counts.end() - 1, displacements.begin() + 1);
        all.resize(displacements.back() + counts.back());
    }
    MPI_Gatherv(local.data(), count, MPI_DOUBLE, all.data(), counts.data(), displacements.data(),
                MPI_DOUBLE, 0, comm);
    return all;
}
} // namespace

template <int D>
Decomposition<D>::Decomposition(Simulation<D>& sim, MPI_Comm comm, int slabsAlongZ,
                                bool balanced)
    : sim_(sim), comm_(comm)
{
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
    if (slabsAlongZ < 1 || (D == 2 && slabsAlongZ != 1) || size_ % slabsAlongZ != 0)
    {
        std::ostringstream msg;
        msg << "must be a divisor of the " << size_ << " ranks (1 in 2D), got " << slabsAlongZ;
        throw InputError("numerics/slabsAlongZ", msg.str());
    }
    if (size_ == 1)
    {
        return; // the serial engine, untouched
    }
    auto& p = sim.particles_;
    slabs_[1] = slabsAlongZ;
    slabs_[0] = size_ / slabsAlongZ;
    cell_[0] = rank_ % slabs_[0];
    cell_[1] = rank_ / slabs_[0];
    for (int a = 0; a < 2; ++a)
    {
        const double l = a == 0 ? sim.box_.length[0] : D == 3 ? sim.box_.length[spanwiseAxis] : 0.0;
        bounds_[a].resize(slabs_[a] + 1);
        for (int k = 0; k <= slabs_[a]; ++k)
        {
            bounds_[a][k] = l * k / slabs_[a];
        }
    }
    if (balanced && slabs_[0] > 1)
    {
        // Slab borders along x between the grains that split them into equal counts (every rank
        // holds all grains here, so all find the same borders).
        std::vector<double> x;
        x.reserve(p.size());
        for (const auto& xi : p.position)
        {
            x.push_back(sim.box_.wrap(xi)[0]);
        }
        std::sort(x.begin(), x.end());
        for (int k = 1; k < slabs_[0]; ++k)
        {
            const std::size_t at = x.size() * k / slabs_[0];
            bounds_[0][k] = at == 0 ? 0.0 : 0.5 * (x[at - 1] + x[at]);
        }
    }

    // Skin and cutoff from all grains, so that every rank rebuilds with the same ones.
    double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
    for (double r : p.radius)
    {
        smallest = std::min(smallest, r);
        largest = std::max(largest, r);
    }
    MPI_Allreduce(MPI_IN_PLACE, &smallest, 1, MPI_DOUBLE, MPI_MIN, comm_);
    MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, comm_);
    if (sim.skin_ <= 0.0)
    {
        sim.skin_ = sim.settings_.skin > 0.0 ? sim.settings_.skin : 0.1 * 2.0 * smallest;
    }
    cutoff_ = 2.0 * largest + sim.skin_;
    double narrowest[2] = {HUGE_VAL, HUGE_VAL};
    for (int a = 0; a < 2; ++a)
    {
        for (int k = 0; k < slabs_[a]; ++k)
        {
            narrowest[a] = std::min(narrowest[a], bounds_[a][k + 1] - bounds_[a][k]);
        }
    }
    if (narrowest[0] < cutoff_ || (slabs_[1] > 1 && narrowest[1] < cutoff_))
    {
        std::ostringstream msg;
        msg << "the part of each of the " << size_ << " ranks (" << slabs_[0] << " slabs along x, "
            << slabs_[1] << " along z; the narrowest " << narrowest[0] << " m";
        if (slabs_[1] > 1)
        {
            msg << " by " << narrowest[1] << " m";
        }
        msg << ") must be at least one neighbour cutoff (" << cutoff_
            << " m = largest diameter plus skin) wide; use fewer ranks";
        if (balanced)
        {
            msg << " or even slabs";
        }
        throw InputError("domain", msg.str());
    }
    // The parts around this one (across the periodic sides), each once: two slabs have the same
    // neighbour on both sides.
    for (int dz = slabs_[1] > 1 ? -1 : 0; dz <= (slabs_[1] > 1 ? 1 : 0); ++dz)
    {
        for (int dx = -1; dx <= 1; ++dx)
        {
            const int q = (cell_[0] + dx + slabs_[0]) % slabs_[0] +
                          slabs_[0] * ((cell_[1] + dz + slabs_[1]) % slabs_[1]);
            if (q != rank_ && std::find(neighbours_.begin(), neighbours_.end(), q) ==
                                  neighbours_.end())
            {
                neighbours_.push_back(q);
            }
        }
    }
    sendList_.resize(neighbours_.size());
    ghostBegin_.assign(neighbours_.size(), 0);
    ghostCount_.assign(neighbours_.size(), 0);

    // The springs and bonds of the whole system, by id; then keep this rank's part of everything.
    contacts_ = localContacts();
    bonds_ = localBonds();
    std::vector<bool> remove(p.size(), false);
    std::unordered_set<std::int64_t> owned;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.position[i] = sim.box_.wrap(p.position[i]);
        remove[i] = ownerOf(p.position[i]) != rank_;
        if (!remove[i])
        {
            owned.insert(p.id[i]);
        }
    }
    p.removeIf(remove);
    eraseFlagged(sim.wallShear_[0], remove);
    eraseFlagged(sim.wallShear_[1], remove);
    auto notMine = [&](std::int64_t a, std::int64_t b) { return !owned.count(std::min(a, b)); };
    contacts_.erase(std::remove_if(contacts_.begin(), contacts_.end(),
                                   [&](const auto& c) { return notMine(c.idA, c.idB); }),
                    contacts_.end());
    bonds_.erase(std::remove_if(bonds_.begin(), bonds_.end(),
                                [&](const auto& b)
                                { return b.bond.broken || notMine(b.idI, b.idJ); }),
                 bonds_.end());
    stashed_ = true;
    sim.bonds_.clear();
    sim.list_.forgetHistory();
    sim.ghosts_ = 0;
    if (rank_ != 0)
    {
        sim.bondsBroken_ = 0; // the count is summed over the ranks
    }
    sim.setExchange(this);
}

template <int D> Decomposition<D>::~Decomposition()
{
    if (size_ > 1)
    {
        // Left behind: this rank's grains alone, as a serial simulation of its part.
        std::vector<bool> ghost(sim_.particles_.size(), false);
        std::fill(ghost.begin() + sim_.ownedGrains(), ghost.end(), true);
        sim_.ghosts_ = 0;
        sim_.removeGrains(ghost);
        sim_.setExchange(nullptr);
    }
}

template <int D> int Decomposition<D>::ownerOf(const VecD& x) const
{
    if (size_ == 1)
    {
        return 0;
    }
    // The slab whose interval [bounds[k], bounds[k + 1]) holds c, the outer ones open-ended.
    auto slabOf = [](const std::vector<double>& bounds, double c)
    {
        return static_cast<int>(std::upper_bound(bounds.begin() + 1, bounds.end() - 1, c) -
                                (bounds.begin() + 1));
    };
    const int ix = slabOf(bounds_[0], x[0]);
    const int iz = slabs_[1] > 1 ? slabOf(bounds_[1], x[spanwiseAxis]) : 0;
    return ix + slabs_[0] * iz;
}

template <int D> double Decomposition<D>::distanceToPart(const VecD& x, int q) const
{
    // Along each divided axis the distance to q's interval across the periodic side; the larger.
    auto along = [&](double coordinate, int axis, const std::vector<double>& bounds, int k)
    {
        const double l = sim_.box_.length[axis];
        double d = coordinate - 0.5 * (bounds[k] + bounds[k + 1]);
        d -= l * std::round(d / l);
        return std::max(0.0, std::abs(d) - 0.5 * (bounds[k + 1] - bounds[k]));
    };
    double distance = along(x[0], 0, bounds_[0], q % slabs_[0]);
    if (slabs_[1] > 1)
    {
        distance =
            std::max(distance, along(x[spanwiseAxis], spanwiseAxis, bounds_[1], q / slabs_[0]));
    }
    return distance;
}

template <int D> std::vector<ContactRecord<D>> Decomposition<D>::localContacts() const
{
    const auto& list = sim_.list_;
    const auto& p = sim_.particles_;
    if (list.offset.size() != p.size() + 1)
    {
        return {}; // no list of these grains yet
    }
    return sim_.contactHistory();
}

template <int D> std::vector<BondRecord<D>> Decomposition<D>::localBonds() const
{
    const auto& p = sim_.particles_;
    std::vector<BondRecord<D>> out;
    out.reserve(sim_.bonds_.size());
    for (const auto& b : sim_.bonds_)
    {
        out.push_back({p.id[b.i], p.id[b.j], b});
    }
    return out;
}

template <int D> void Decomposition<D>::stash()
{
    if (stashed_)
    {
        return;
    }
    contacts_ = localContacts();
    bonds_.clear();
    for (const auto& b : localBonds())
    {
        if (!b.bond.broken) // a broken bond is only counted (bondsBroken)
        {
            bonds_.push_back(b);
        }
    }
    stashed_ = true;
}

template <int D> void Decomposition<D>::redistribute(Simulation<D>& sim)
{
    redistributeStart_ = now();
    stash();
    ++traffic_.rebuilds;
    auto& p = sim.particles_;
    const std::size_t owned = sim.ownedGrains();
    std::vector<bool> ghost(p.size(), false);
    std::fill(ghost.begin() + owned, ghost.end(), true);
    p.removeIf(ghost);
    eraseFlagged(sim.wallShear_[0], ghost);
    eraseFlagged(sim.wallShear_[1], ghost);
    sim.ghosts_ = 0;
    sim.bonds_.clear();
    sim.list_.forgetHistory();
    migrate();
    sendGhosts();
}

template <int D> void Decomposition<D>::migrate()
{
    auto& p = sim_.particles_;
    const std::size_t slots = neighbours_.size();
    std::vector<std::vector<int>> leavers(slots);
    std::unordered_map<std::int64_t, int> leaving; // id -> neighbour slot
    std::vector<bool> remove(p.size(), false);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const int q = ownerOf(p.position[i]);
        if (q == rank_)
        {
            continue;
        }
        const auto slot =
            std::find(neighbours_.begin(), neighbours_.end(), q) - neighbours_.begin();
        if (slot == static_cast<long>(slots))
        {
            std::ostringstream msg;
            msg << "grain " << p.id[i] << " moved from the part of rank " << rank_
                << " past a whole part (to rank " << q << ") between two rebuilds";
            throw NumericalError(msg.str());
        }
        leavers[slot].push_back(static_cast<int>(i));
        leaving[p.id[i]] = static_cast<int>(slot);
        remove[i] = true;
    }
    // A spring or a bond travels with the grain of the lower id, which computes it.
    std::vector<std::vector<ContactRecord<D>>> contactsOut(slots);
    std::vector<std::vector<BondRecord<D>>> bondsOut(slots);
    {
        std::vector<ContactRecord<D>> stay;
        for (const auto& c : contacts_)
        {
            const auto it = leaving.find(std::min(c.idA, c.idB));
            (it == leaving.end() ? stay : contactsOut[it->second]).push_back(c);
        }
        contacts_.swap(stay);
        std::vector<BondRecord<D>> stayBonds;
        for (const auto& b : bonds_)
        {
            const auto it = leaving.find(std::min(b.idI, b.idJ));
            (it == leaving.end() ? stayBonds : bondsOut[it->second]).push_back(b);
        }
        bonds_.swap(stayBonds);
    }
    std::vector<std::vector<double>> out(slots);
    for (std::size_t k = 0; k < slots; ++k)
    {
        Writer w{out[k]};
        w.put(static_cast<double>(leavers[k].size()));
        for (int i : leavers[k])
        {
            putGrain(w, p, i, p.position[i]);
            w.put(p.force[i]);
            w.put(p.torque[i]);
            w.put(sim_.wallShear_[0][i]);
            w.put(sim_.wallShear_[1][i]);
        }
        w.put(static_cast<double>(contactsOut[k].size()));
        for (const auto& c : contactsOut[k])
        {
            putContact(w, c);
        }
        w.put(static_cast<double>(bondsOut[k].size()));
        for (const auto& b : bondsOut[k])
        {
            putBond(w, b);
        }
        traffic_.migrated += static_cast<long>(leavers[k].size());
    }
    p.removeIf(remove);
    eraseFlagged(sim_.wallShear_[0], remove);
    eraseFlagged(sim_.wallShear_[1], remove);

    const auto in = exchange(out, tagMigrate);
    for (const auto& buffer : in)
    {
        Reader r{buffer};
        const auto grains = static_cast<long>(r.get());
        for (long g = 0; g < grains; ++g)
        {
            getGrain(r, p);
            r.get(p.force.back());
            r.get(p.torque.back());
            VecD s0, s1;
            r.get(s0);
            r.get(s1);
            sim_.wallShear_[0].push_back(s0);
            sim_.wallShear_[1].push_back(s1);
        }
        const auto springs = static_cast<long>(r.get());
        for (long c = 0; c < springs; ++c)
        {
            contacts_.push_back(getContact<D>(r));
        }
        const auto bonds = static_cast<long>(r.get());
        for (long b = 0; b < bonds; ++b)
        {
            bonds_.push_back(getBond<D>(r));
        }
    }
}

template <int D> void Decomposition<D>::sendGhosts()
{
    auto& p = sim_.particles_;
    const std::size_t owned = p.size();
    std::vector<std::vector<double>> out(neighbours_.size());
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
    {
        sendList_[k].clear();
        Writer w{out[k]};
        for (std::size_t i = 0; i < owned; ++i)
        {
            if (distanceToPart(p.position[i], neighbours_[k]) < cutoff_)
            {
                sendList_[k].push_back(static_cast<int>(i));
                putGrain(w, p, i, p.position[i]);
            }
        }
    }
    const auto in = exchange(out, tagGhosts);
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
    {
        ghostBegin_[k] = p.size();
        Reader r{in[k]};
        while (r.at < in[k].size())
        {
            getGrain(r, p);
            sim_.wallShear_[0].push_back(VecD::Zero());
            sim_.wallShear_[1].push_back(VecD::Zero());
        }
        ghostCount_[k] = p.size() - ghostBegin_[k];
    }
    sim_.ghosts_ = p.size() - owned;
}

template <int D> void Decomposition<D>::afterBuild(Simulation<D>& sim)
{
    auto& p = sim.particles_;
    auto& list = sim.list_;
    const int owned = static_cast<int>(sim.ownedGrains());
    std::unordered_map<std::int64_t, int> index;
    index.reserve(2 * p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        index[p.id[i]] = static_cast<int>(i);
    }

    // Keep the pairs whose lower-id grain is owned here: each pair is computed on one rank.
    const int rows = static_cast<int>(list.offset.size()) - 1;
    int kept = 0;
    for (int i = 0, begin = 0; i < rows; ++i)
    {
        const int end = list.offset[i + 1];
        for (int k = begin; k < end; ++k)
        {
            const int j = list.partner[k];
            const int lower = p.id[i] < p.id[j] ? i : j;
            if (lower < owned)
            {
                list.partner[kept] = j;
                list.image[kept] = list.image[k];
                list.shear[kept] = list.shear[k];
                list.sqrtEffectiveMass[kept] = list.sqrtEffectiveMass[k];
                ++kept;
            }
        }
        begin = end;
        list.offset[i + 1] = kept;
    }
    list.partner.resize(kept);
    list.image.resize(kept);
    list.shear.resize(kept);
    list.sqrtEffectiveMass.resize(kept);

    // Springs by id. A pair no longer in the list has moved apart: its spring is gone, as in a
    // serial rebuild.
    for (const auto& c : contacts_)
    {
        const auto a = index.find(c.idA), b = index.find(c.idB);
        if (a == index.end() || b == index.end())
        {
            continue;
        }
        list.setSpring(a->second, b->second, c.shear); // false: the pair moved apart
    }
    for (const auto& rec : bonds_)
    {
        const auto a = index.find(rec.idI), b = index.find(rec.idJ);
        if (a == index.end() || b == index.end())
        {
            std::ostringstream msg;
            msg << "the bond between grains " << rec.idI << " and " << rec.idJ
                << " is longer than the ghost cutoff (" << cutoff_ << " m) and not broken";
            throw NumericalError(msg.str());
        }
        Bond<D> bond = rec.bond;
        bond.i = a->second;
        bond.j = b->second;
        sim.bonds_.push_back(bond);
    }
    contacts_.clear();
    bonds_.clear();
    stashed_ = false;
    traffic_.redistributeSeconds += now() - redistributeStart_;
}

template <int D> void Decomposition<D>::updateGhosts(Simulation<D>& sim)
{
    auto& p = sim.particles_;
    std::vector<std::vector<double>> out(neighbours_.size());
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
    {
        Writer w{out[k]};
        out[k].reserve(sendList_[k].size() * (2 * D + (D == 2 ? 1 : 3)));
        for (int i : sendList_[k])
        {
            w.put(p.position[i]);
            w.put(p.velocity[i]);
            w.put(p.angularVelocity[i]);
        }
    }
    const auto in = exchange(out, tagUpdate);
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
    {
        Reader r{in[k]};
        for (std::size_t g = ghostBegin_[k]; g < ghostBegin_[k] + ghostCount_[k]; ++g)
        {
            r.get(p.position[g]);
            r.get(p.velocity[g]);
            r.get(p.angularVelocity[g]);
        }
    }
    ++traffic_.ghostSteps;
}

template <int D> void Decomposition<D>::returnGhostForces(Simulation<D>& sim)
{
    auto& p = sim.particles_;
    std::vector<std::vector<double>> out(neighbours_.size());
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
    {
        Writer w{out[k]};
        out[k].reserve(ghostCount_[k] * (D + (D == 2 ? 1 : 3)));
        for (std::size_t g = ghostBegin_[k]; g < ghostBegin_[k] + ghostCount_[k]; ++g)
        {
            w.put(p.force[g]);
            w.put(p.torque[g]);
        }
    }
    const auto in = exchange(out, tagForces);
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
    {
        Reader r{in[k]};
        for (int i : sendList_[k])
        {
            VecD f;
            Spin<D> t;
            r.get(f);
            r.get(t);
            p.force[i] += f;
            p.torque[i] += t;
        }
    }
}

template <int D> bool Decomposition<D>::anyRank(bool flag)
{
    const double start = now();
    int local = flag ? 1 : 0, any = 0;
    MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_LOR, comm_);
    traffic_.waitSeconds += now() - start;
    return any != 0;
}

template <int D>
std::vector<std::vector<double>>
Decomposition<D>::exchange(const std::vector<std::vector<double>>& send, int tag)
{
    const double start = now();
    const std::size_t n = neighbours_.size();
    std::vector<MPI_Request> requests(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        MPI_Isend(send[k].data(), static_cast<int>(send[k].size()), MPI_DOUBLE, neighbours_[k], tag,
                  comm_, &requests[k]);
        ++traffic_.messages;
        traffic_.bytes += static_cast<long>(send[k].size() * sizeof(double));
    }
    std::vector<std::vector<double>> received(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        MPI_Status status;
        MPI_Probe(neighbours_[k], tag, comm_, &status);
        int count = 0;
        MPI_Get_count(&status, MPI_DOUBLE, &count);
        received[k].resize(count);
        MPI_Recv(received[k].data(), count, MPI_DOUBLE, neighbours_[k], tag, comm_,
                 MPI_STATUS_IGNORE);
    }
    MPI_Waitall(static_cast<int>(n), requests.data(), MPI_STATUSES_IGNORE);
    traffic_.waitSeconds += now() - start;
    return received;
}

template <int D> std::size_t Decomposition<D>::globalGrains() const
{
    unsigned long n = sim_.ownedGrains();
    MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_UNSIGNED_LONG, MPI_SUM, comm_);
    return n;
}

template <int D> std::size_t Decomposition<D>::globalBondsBroken() const
{
    unsigned long n = sim_.bondsBroken();
    MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_UNSIGNED_LONG, MPI_SUM, comm_);
    return n;
}

template <int D> std::size_t Decomposition<D>::globalIntactBonds() const
{
    unsigned long n = 0;
    if (stashed_)
    {
        for (const auto& b : bonds_)
        {
            n += !b.bond.broken;
        }
    }
    else
    {
        n = sim_.intactBonds();
    }
    MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_UNSIGNED_LONG, MPI_SUM, comm_);
    return n;
}

template <int D> double Decomposition<D>::globalCriticalTimeStep() const
{
    double dt = sim_.criticalTimeStep();
    MPI_Allreduce(MPI_IN_PLACE, &dt, 1, MPI_DOUBLE, MPI_MIN, comm_);
    return dt;
}

template <int D> double Decomposition<D>::globalMax(double local) const
{
    MPI_Allreduce(MPI_IN_PLACE, &local, 1, MPI_DOUBLE, MPI_MAX, comm_);
    return local;
}

template <int D> Particles<D> Decomposition<D>::gatherGrains() const
{
    return gatherSimulation().particles();
}

template <int D> std::vector<BondRecord<D>> Decomposition<D>::gatherBonds() const
{
    std::vector<double> local;
    Writer w{local};
    for (const auto& b : stashed_ ? bonds_ : localBonds())
    {
        putBond(w, b);
    }
    const auto all = gatherToRoot(local, comm_);
    std::vector<BondRecord<D>> out;
    Reader r{all};
    while (r.at < all.size())
    {
        out.push_back(getBond<D>(r));
    }
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b)
              { return std::make_pair(a.idI, a.idJ) < std::make_pair(b.idI, b.idJ); });
    return out;
}

template <int D> std::vector<ContactRecord<D>> Decomposition<D>::gatherContacts() const
{
    std::vector<double> local;
    Writer w{local};
    for (auto c : stashed_ ? contacts_ : localContacts())
    {
        if (c.idA > c.idB)
        {
            std::swap(c.idA, c.idB);
            c.shear = -c.shear;
        }
        putContact(w, c);
    }
    const auto all = gatherToRoot(local, comm_);
    std::vector<ContactRecord<D>> out;
    Reader r{all};
    while (r.at < all.size())
    {
        out.push_back(getContact<D>(r));
    }
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b)
              { return std::make_pair(a.idA, a.idB) < std::make_pair(b.idA, b.idB); });
    return out;
}

template <int D> std::vector<double> Decomposition<D>::gather(const std::vector<double>& local) const
{
    return gatherToRoot(local, comm_);
}

template <int D> Simulation<D> Decomposition<D>::gatherSimulation() const
{
    // The grains with their wall springs, sorted by id.
    const auto& p = sim_.particles_;
    std::vector<double> local;
    Writer w{local};
    for (std::size_t i = 0; i < sim_.ownedGrains(); ++i)
    {
        putGrain(w, p, i, sim_.box_.wrap(p.position[i]));
        w.put(p.force[i]);
        w.put(p.torque[i]);
        w.put(sim_.wallShear_[0][i]);
        w.put(sim_.wallShear_[1][i]);
    }
    const auto all = gatherToRoot(local, comm_);
    const auto bonds = gatherBonds();
    const auto contacts = gatherContacts();
    const std::size_t broken = globalBondsBroken();

    Simulation<D> whole(sim_.box_, sim_.contact_, sim_.settings_);
    if (rank_ != 0)
    {
        return whole;
    }
    auto& q = whole.particles_;
    std::vector<VecD> shear[2];
    Reader r{all};
    while (r.at < all.size())
    {
        getGrain(r, q);
        r.get(q.force.back());
        r.get(q.torque.back());
        for (auto& s : shear)
        {
            s.emplace_back();
            r.get(s.back());
        }
    }
    std::vector<std::size_t> order(q.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return q.id[a] < q.id[b]; });
    q.permute(order);
    for (int wall = 0; wall < 2; ++wall)
    {
        for (std::size_t k = 0; k < order.size(); ++k)
        {
            whole.wallShear_[wall].push_back(shear[wall][order[k]]);
        }
    }
    std::unordered_map<std::int64_t, int> index;
    for (std::size_t i = 0; i < q.size(); ++i)
    {
        index[q.id[i]] = static_cast<int>(i);
    }
    whole.setBondModel(sim_.bondModel());
    for (const auto& rec : bonds)
    {
        Bond<D> b = rec.bond;
        b.i = index.at(rec.idI);
        b.j = index.at(rec.idJ);
        whole.bonds_.push_back(b);
    }
    whole.bondsBroken_ = broken;
    whole.skin_ = sim_.skin_;
    whole.dt_ = sim_.dt_;
    whole.timeStepChecked_ = sim_.timeStepChecked_;
    whole.setTime(sim_.time_, sim_.steps_);
    whole.restoreState(contacts);
    return whole;
}

template class Decomposition<2>;
template class Decomposition<3>;

} // namespace dem
