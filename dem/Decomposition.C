// Slabs along x over MPI ranks: migration of grains with their springs and bonds, ghost copies,
// the per-step ghost update and the return of ghost forces, and gathering to rank 0.
#include "Decomposition.H"

#include "Error.H"

#include <algorithm>
#include <cassert>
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
// Every message is an array of doubles; ids, groups and flags travel as doubles, exact below 2^53.
template <class T> constexpr bool isNumber = std::is_arithmetic_v<T> || std::is_enum_v<T>;

// Doubles in a value of a per-grain field: one for a number, one per component for a vector.
template <class T> constexpr std::size_t components()
{
    if constexpr (isNumber<T>)
    {
        return 1;
    }
    else
    {
        return static_cast<std::size_t>(T::SizeAtCompileTime);
    }
}

struct Writer
{
    std::vector<double>& out;
    template <class T> void put(const T& v)
    {
        if constexpr (std::is_enum_v<T>)
        {
            out.push_back(static_cast<double>(static_cast<std::underlying_type_t<T>>(v)));
        }
        else if constexpr (std::is_arithmetic_v<T>)
        {
            out.push_back(static_cast<double>(v));
        }
        else
        {
            for (Eigen::Index k = 0; k < v.size(); ++k)
            {
                out.push_back(v[k]);
            }
        }
    }
};

struct Reader
{
    const std::vector<double>& in;
    std::size_t at = 0;
    double get() { return in[at++]; }
    std::int64_t id() { return static_cast<std::int64_t>(get()); }
    template <class T> void get(T& v)
    {
        if constexpr (std::is_enum_v<T>)
        {
            v = static_cast<T>(static_cast<std::underlying_type_t<T>>(get()));
        }
        else if constexpr (std::is_arithmetic_v<T>)
        {
            v = static_cast<T>(get());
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

template <class Values> using ValueOf = typename std::decay_t<Values>::value_type;

// The fields of grain i that carry the flag (GrainField), in table order: what a migrating grain
// takes along (migrates) or what its ghost needs (ghosted).
template <int D>
void putGrain(Writer& w, const Simulation<D>& sim, std::size_t i, GrainField::Flag which)
{
    sim.forEachGrainField(
        [&](const auto& values, const GrainField& field)
        {
            if (field.has(which))
            {
                w.put(values[i]);
            }
        });
}

// Appends the grain putGrain wrote with the same flag; the fields without it start at zero.
template <int D> void getGrain(Reader& r, Simulation<D>& sim, GrainField::Flag which)
{
    sim.forEachGrainField(
        [&](auto& values, const GrainField& field)
        {
            values.push_back(zeroValue<ValueOf<decltype(values)>>());
            if (field.has(which))
            {
                r.get(values.back());
            }
        });
}

template <int D> std::size_t doublesPerGrain(const Simulation<D>& sim, GrainField::Flag which)
{
    std::size_t n = 0;
    sim.forEachGrainField(
        [&](const auto& values, const GrainField& field)
        {
            if (field.has(which))
            {
                n += components<ValueOf<decltype(values)>>();
            }
        });
    return n;
}

// Removes the flagged grains from every per-grain array, and nothing else: the decomposition holds
// the bonds and springs by id while it renumbers grains.
template <int D> void eraseGrains(Simulation<D>& sim, const std::vector<bool>& remove)
{
    sim.forEachGrainField([&](auto& values, const GrainField&) { eraseFlagged(values, remove); });
}

// Before the grains are renumbered: the bonds and springs are with the decomposition (by id), and
// no ghost is left.
template <int D> void releaseBondsAndSprings(Simulation<D>& sim)
{
    sim.setGhosts(0);
    sim.bonds().clear();
    sim.forgetContactHistory();
}

// What a ghost gathered during a step, added to its owner's value (GrainField::summed).
template <class T> void addTo(T& owner, const T& ghost)
{
    if constexpr (std::is_enum_v<T>)
    {
        assert(!"a field of enumerated values cannot be summed");
        (void)owner;
        (void)ghost;
    }
    else
    {
        owner += ghost;
    }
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
Decomposition<D>::Decomposition(Simulation<D>& sim, MPI_Comm comm, int slabsAlongZ, bool balanced)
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
    if (sim.sortInterval() > 0)
    {
        // (here, before the system is cut up: setExchange would refuse it after)
        std::ostringstream msg;
        msg << "must be 0 (or absent) with a domain decomposition over MPI ranks, got "
            << sim.sortInterval() << ": the spatial sort renumbers the grains, which the ranks "
            << "number themselves; set it to 0 or run on one rank";
        throw InputError("numerics/sortInterval", msg.str());
    }
    auto& p = sim.particles();
    slabs_[1] = slabsAlongZ;
    slabs_[0] = size_ / slabsAlongZ;
    cell_[0] = rank_ % slabs_[0];
    cell_[1] = rank_ / slabs_[0];
    for (int a = 0; a < 2; ++a)
    {
        const double l = a == 0   ? sim.box().length[0]
                         : D == 3 ? sim.box().length[spanwiseAxis]
                                  : 0.0;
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
            x.push_back(sim.box().wrap(xi)[0]);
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
    sim.chooseSkin(smallest);
    cutoff_ = 2.0 * largest + sim.skin();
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
            if (q != rank_ &&
                std::find(neighbours_.begin(), neighbours_.end(), q) == neighbours_.end())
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
        p.position[i] = sim.box().wrap(p.position[i]);
        remove[i] = ownerOf(p.position[i]) != rank_;
        if (!remove[i])
        {
            owned.insert(p.id[i]);
        }
    }
    eraseGrains(sim, remove);
    auto notMine = [&](std::int64_t a, std::int64_t b) { return !owned.count(std::min(a, b)); };
    contacts_.erase(std::remove_if(contacts_.begin(), contacts_.end(),
                                   [&](const auto& c) { return notMine(c.idA, c.idB); }),
                    contacts_.end());
    bonds_.erase(std::remove_if(bonds_.begin(), bonds_.end(),
                                [&](const auto& b)
                                { return b.bond.broken || notMine(b.idI, b.idJ); }),
                 bonds_.end());
    stashed_ = true;
    releaseBondsAndSprings(sim);
    if (rank_ != 0)
    {
        sim.setBondsBroken(0);    // the count is summed over the ranks
        sim.bondBreaks().clear(); // (and the record of the breaks gathered from them)
    }
    sim.setExchange(this);
}

template <int D> Decomposition<D>::~Decomposition()
{
    if (size_ > 1)
    {
        // Left behind: this rank's grains alone, as a serial simulation of its part.
        std::vector<bool> ghost(sim_.particles().size(), false);
        std::fill(ghost.begin() + sim_.ownedGrains(), ghost.end(), true);
        sim_.setGhosts(0);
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
        const double l = sim_.box().length[axis];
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
    if (sim_.neighbours().offset.size() != sim_.particles().size() + 1)
    {
        return {}; // no list of these grains yet
    }
    return sim_.contactHistory();
}

template <int D> std::vector<BondRecord<D>> Decomposition<D>::localBonds() const
{
    const auto& p = sim_.particles();
    std::vector<BondRecord<D>> out;
    out.reserve(sim_.bonds().size());
    for (const auto& b : sim_.bonds())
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
    std::vector<bool> ghost(sim.particles().size(), false);
    std::fill(ghost.begin() + sim.ownedGrains(), ghost.end(), true);
    eraseGrains(sim, ghost);
    releaseBondsAndSprings(sim);
    migrate();
    sendGhosts();
}

template <int D> void Decomposition<D>::migrate()
{
    const auto& p = sim_.particles();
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
            putGrain(w, sim_, i, GrainField::migrates);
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
    eraseGrains(sim_, remove);

    const auto in = exchange(out, tagMigrate);
    for (const auto& buffer : in)
    {
        Reader r{buffer};
        const auto grains = static_cast<long>(r.get());
        for (long g = 0; g < grains; ++g)
        {
            getGrain(r, sim_, GrainField::migrates);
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
    const auto& p = sim_.particles();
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
                putGrain(w, sim_, i, GrainField::ghosted);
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
            getGrain(r, sim_, GrainField::ghosted);
        }
        ghostCount_[k] = p.size() - ghostBegin_[k];
    }
    sim_.setGhosts(p.size() - owned);
}

template <int D> void Decomposition<D>::afterBuild(Simulation<D>& sim)
{
    const auto& p = sim.particles();
    const int owned = static_cast<int>(sim.ownedGrains());
    std::unordered_map<std::int64_t, int> index;
    index.reserve(2 * p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        index[p.id[i]] = static_cast<int>(i);
    }

    // Keep the pairs whose lower-id grain is owned here: each pair is computed on one rank.
    sim.keepPairs([&](int i, int j) { return (p.id[i] < p.id[j] ? i : j) < owned; });

    // Springs by id. A pair no longer in the list has moved apart: its spring is gone, as in a
    // serial rebuild.
    for (const auto& c : contacts_)
    {
        const auto a = index.find(c.idA), b = index.find(c.idB);
        if (a == index.end() || b == index.end())
        {
            continue;
        }
        sim.setSpring(a->second, b->second, c.shear); // false: the pair moved apart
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
        sim.bonds().push_back(bond);
    }
    contacts_.clear();
    bonds_.clear();
    stashed_ = false;
    traffic_.redistributeSeconds += now() - redistributeStart_;
}

template <int D> void Decomposition<D>::updateGhosts(Simulation<D>& sim)
{
    // Field by field: each message holds one field of all the grains sent, then the next.
    constexpr auto update = GrainField::followsOwner;
    const std::size_t perGrain = doublesPerGrain(sim, update);
    std::vector<std::vector<double>> out(neighbours_.size());
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
    {
        Writer w{out[k]};
        out[k].reserve(sendList_[k].size() * perGrain);
        sim.forEachGrainField(
            [&](const auto& values, const GrainField& field)
            {
                if (field.has(update))
                {
                    for (int i : sendList_[k])
                    {
                        w.put(values[i]);
                    }
                }
            });
    }
    const auto in = exchange(out, tagUpdate);
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
    {
        Reader r{in[k]};
        sim.forEachGrainField(
            [&](auto& values, const GrainField& field)
            {
                if (field.has(update))
                {
                    for (std::size_t g = ghostBegin_[k]; g < ghostBegin_[k] + ghostCount_[k]; ++g)
                    {
                        r.get(values[g]);
                    }
                }
            });
    }
    ++traffic_.ghostSteps;
}

template <int D> void Decomposition<D>::returnGhostForces(Simulation<D>& sim)
{
    // Field by field, as in updateGhosts.
    constexpr auto summed = GrainField::summed;
    const std::size_t perGrain = doublesPerGrain(sim, summed);
    std::vector<std::vector<double>> out(neighbours_.size());
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
    {
        Writer w{out[k]};
        out[k].reserve(ghostCount_[k] * perGrain);
        sim.forEachGrainField(
            [&](const auto& values, const GrainField& field)
            {
                if (field.has(summed))
                {
                    for (std::size_t g = ghostBegin_[k]; g < ghostBegin_[k] + ghostCount_[k]; ++g)
                    {
                        w.put(values[g]);
                    }
                }
            });
    }
    const auto in = exchange(out, tagForces);
    for (std::size_t k = 0; k < neighbours_.size(); ++k)
    {
        Reader r{in[k]};
        sim.forEachGrainField(
            [&](auto& values, const GrainField& field)
            {
                if (field.has(summed))
                {
                    for (int i : sendList_[k])
                    {
                        ValueOf<decltype(values)> ghost;
                        r.get(ghost);
                        addTo(values[i], ghost);
                    }
                }
            });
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

template <int D> std::vector<double> Decomposition<D>::allGather(const std::vector<double>& local)
{
    const double start = now();
    int count = static_cast<int>(local.size());
    std::vector<int> counts(size_, 0), displacements(size_, 0);
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
    std::partial_sum(counts.begin(), counts.end() - 1, displacements.begin() + 1);
    std::vector<double> all(displacements.back() + counts.back());
    MPI_Allgatherv(local.data(), count, MPI_DOUBLE, all.data(), counts.data(), displacements.data(),
                   MPI_DOUBLE, comm_);
    ++traffic_.messages;
    traffic_.bytes += static_cast<long>(local.size() * sizeof(double));
    traffic_.waitSeconds += now() - start;
    return all;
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

template <int D>
std::vector<double> Decomposition<D>::gather(const std::vector<double>& local) const
{
    return gatherToRoot(local, comm_);
}

template <int D> Simulation<D> Decomposition<D>::gatherSimulation() const
{
    // The grains with their wall springs, sorted by id.
    std::vector<double> local;
    Writer w{local};
    for (std::size_t i = 0; i < sim_.ownedGrains(); ++i)
    {
        putGrain(w, sim_, i, GrainField::migrates);
    }
    const auto all = gatherToRoot(local, comm_);
    const auto bonds = gatherBonds();
    const auto contacts = gatherContacts();
    const std::size_t broken = globalBondsBroken();

    Simulation<D> whole = sim_.copyWithoutGrains();
    if (rank_ != 0)
    {
        return whole;
    }
    Reader r{all};
    while (r.at < all.size())
    {
        getGrain(r, whole, GrainField::migrates);
    }
    auto& q = whole.particles();
    for (auto& x : q.position)
    {
        x = whole.box().wrap(x);
    }
    std::vector<std::size_t> order(q.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return q.id[a] < q.id[b]; });
    whole.forEachGrainField([&](auto& values, const GrainField&) { reorder(values, order); });
    std::unordered_map<std::int64_t, int> index;
    for (std::size_t i = 0; i < q.size(); ++i)
    {
        index[q.id[i]] = static_cast<int>(i);
    }
    for (const auto& rec : bonds)
    {
        Bond<D> b = rec.bond;
        b.i = index.at(rec.idI);
        b.j = index.at(rec.idJ);
        whole.bonds().push_back(b);
    }
    whole.setBondsBroken(broken);
    whole.restoreState(contacts);
    return whole;
}

template class Decomposition<2>;
template class Decomposition<3>;

} // namespace dem
