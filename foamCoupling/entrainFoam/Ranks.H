// The ranks of a run (docs/parallel.md). `entrainFoam -parallel` under mpirun decomposes the DEM
// in slabs along x over OpenFOAM's ranks (dem::Decomposition, on a copy of MPI_COMM_WORLD so that
// its messages never meet OpenFOAM's); this class holds the decomposition and gives the solver
// the few collective operations it needs: sums and maxima over the ranks, the events of all
// ranks and the whole system on the master for the files, and a per-rank load report. In a
// serial run each of them is the identity and no MPI call is made.
#pragma once

#include "Entrainment.H"
#include "Error.H"
#include "Simulation.H"
#ifdef ENTRAIN_WITH_MPI
#include "Decomposition.H"
#endif

#include "Pstream.H"
#include "PstreamReduceOps.H"

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace entrain
{

template <int D> class Ranks
{
public:
    // Keeps this rank's part of sim, which holds the whole system on every rank; slabsAlongZ
    // (numerics/slabsAlongZ, 3D) divides the ranks into a grid of slabs along x and z.
    // balanced (numerics/balanceSlabs): slab borders along x at equal grain counts.
    explicit Ranks(dem::Simulation<D>& sim, int slabsAlongZ = 1, bool balanced = false) : sim_(sim)
    {
        if (!Foam::Pstream::parRun() || Foam::Pstream::nProcs() == 1)
        {
            return;
        }
#ifdef ENTRAIN_WITH_MPI
        MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
        parts_ = std::make_unique<dem::Decomposition<D>>(sim, comm_, slabsAlongZ, balanced);
#else
        (void)slabsAlongZ;
        (void)balanced;
        throw dem::InputError("parallel", "this entrainFoam was built without MPI "
                                          "(ENTRAIN_WITH_MPI=OFF): run it without -parallel");
#endif
    }
    ~Ranks()
    {
#ifdef ENTRAIN_WITH_MPI
        if (parts_)
        {
            parts_.reset();
            MPI_Comm_free(&comm_);
        }
#endif
    }
    Ranks(const Ranks&) = delete;
    Ranks& operator=(const Ranks&) = delete;

    bool parallel() const
    {
        return static_cast<bool>(parts_);
    }

    // crust/freeGrainsOnly needs every bond of a grain on the grain's rank, which a decomposition
    // does not give (a bond lives on the rank of its lower-id grain): refused on N ranks.
    void requireOwnBonds(bool freeGrainsOnly) const
    {
        if (parallel() && freeGrainsOnly)
        {
            throw dem::InputError("crust/freeGrainsOnly",
                                  "counts a grain only once all its bonds are broken, which "
                                  "needs every bond of a grain on its own rank: run this case on "
                                  "one rank, or switch it off (docs/entrainment.md)");
        }
    }
    bool master() const
    {
        return Foam::Pstream::master();
    }
    int count() const
    {
        return Foam::Pstream::nProcs();
    }

    std::size_t sum(std::size_t local) const
    {
        Foam::label n = static_cast<Foam::label>(local);
        Foam::reduce(n, Foam::sumOp<Foam::label>());
        return static_cast<std::size_t>(n);
    }
    double sum(double local) const
    {
        Foam::reduce(local, Foam::sumOp<Foam::scalar>());
        return local;
    }
    double max(double local) const
    {
        Foam::reduce(local, Foam::maxOp<Foam::scalar>());
        return local;
    }
    bool any(bool local) const
    {
        Foam::reduce(local, Foam::orOp<bool>());
        return local;
    }
    std::size_t bondsBroken() const
    {
        return sum(sim_.bondsBroken());
    }

    // The whole system, for writing files: in a parallel run gathered on the master (elsewhere
    // empty, and nothing may be written there); in a serial run sim itself. Collective.
    const dem::Simulation<D>& whole()
    {
#ifdef ENTRAIN_WITH_MPI
        if (parts_)
        {
            gathered_.emplace(parts_->gatherSimulation());
            return *gathered_;
        }
#endif
        return sim_;
    }

    // The events of all ranks on the master, by time and then grain id (the serial order).
    std::vector<dem::TakeoffEvent<D>>
    allEvents(const std::vector<dem::TakeoffEvent<D>>& local) const
    {
        return gatherRecords(
            local,
            [](const dem::TakeoffEvent<D>& e, std::vector<double>& out)
            {
                out.insert(out.end(),
                           {e.time, static_cast<double>(e.id), static_cast<double>(e.group)});
                for (int a = 0; a < D; ++a)
                {
                    out.insert(out.end(), {e.position[a], e.velocity[a]});
                }
                out.insert(out.end(), {e.speed, e.angleDeg});
            },
            [](const std::vector<double>& in, std::size_t& k)
            {
                dem::TakeoffEvent<D> e;
                e.time = in[k++];
                e.id = static_cast<std::int64_t>(in[k++]);
                e.group = static_cast<dem::Group>(static_cast<int>(in[k++]));
                for (int a = 0; a < D; ++a)
                {
                    e.position[a] = in[k++];
                    e.velocity[a] = in[k++];
                }
                e.speed = in[k++];
                e.angleDeg = in[k++];
                return e;
            },
            [](const auto& a, const auto& b)
            { return a.time < b.time || (a.time == b.time && a.id < b.id); });
    }

    // Every rank's broken bonds on the master, in the order they broke (by time, then ids).
    std::vector<dem::BondBreak<D>> allBondBreaks(const std::vector<dem::BondBreak<D>>& local) const
    {
        return gatherRecords(
            local,
            [](const dem::BondBreak<D>& e, std::vector<double>& out)
            {
                out.insert(out.end(), {e.time, static_cast<double>(e.i), static_cast<double>(e.j),
                                       static_cast<double>(e.failure)});
                for (int a = 0; a < D; ++a)
                {
                    out.push_back(e.position[a]);
                }
            },
            [](const std::vector<double>& in, std::size_t& k)
            {
                dem::BondBreak<D> e;
                e.time = in[k++];
                e.i = static_cast<std::int64_t>(in[k++]);
                e.j = static_cast<std::int64_t>(in[k++]);
                e.failure = static_cast<dem::BondFailure>(static_cast<int>(in[k++]));
                for (int a = 0; a < D; ++a)
                {
                    e.position[a] = in[k++];
                }
                return e;
            },
            [](const auto& a, const auto& b)
            {
                return a.time < b.time || (a.time == b.time && a.i < b.i) ||
                       (a.time == b.time && a.i == b.i && a.j < b.j);
            });
    }

    // The rank that owns a grain at x (0 in a serial run).
    int ownerOf(const dem::Vec<D>& x) const
    {
#ifdef ENTRAIN_WITH_MPI
        if (parts_)
        {
            return parts_->ownerOf(x);
        }
#endif
        (void)x;
        return 0;
    }

    // One line per rank on the master: its part, grains, ghosts and time in messages.
    std::string loadReport(double wallTime) const
    {
        std::string report;
#ifdef ENTRAIN_WITH_MPI
        if (parts_)
        {
            const dem::Traffic& t = parts_->traffic();
            const std::vector<double> mine{double(Foam::Pstream::myProcNo()),
                                           parts_->slabBegin(),
                                           parts_->slabEnd(),
                                           parts_->zBegin(),
                                           parts_->zEnd(),
                                           double(sim_.ownedGrains()),
                                           double(parts_->ghosts()),
                                           t.waitSeconds,
                                           t.redistributeSeconds,
                                           double(t.migrated),
                                           double(t.bytes),
                                           wallTime};
            const std::vector<double> all = parts_->gather(mine);
            for (std::size_t k = 0; k + mine.size() <= all.size(); k += mine.size())
            {
                const double* r = &all[k];
                char z[64] = "";
                if (parts_->slabsAlongZ() > 1)
                {
                    std::snprintf(z, sizeof z, ", z %.4g..%.4g m", r[3], r[4]);
                }
                char line[384];
                std::snprintf(line, sizeof line,
                              "  rank %d: x %.4g..%.4g m%s, %ld grains, %ld ghosts, %.3g s in "
                              "messages (%.0f %% of %.3g s), %.3g s redistributing, %ld migrated, "
                              "%.3g MB sent\n",
                              int(r[0]), r[1], r[2], z, long(r[5]), long(r[6]), r[7],
                              r[11] > 0 ? 100 * r[7] / r[11] : 0.0, r[11], r[8], long(r[9]),
                              r[10] / 1e6);
                report += line;
            }
        }
#else
        (void)wallTime;
#endif
        return report;
    }

private:
    // Every rank's records on the master, sorted by `before` (the serial order): pack appends a
    // record's numbers to a rank's message, unpack reads one record from the gathered numbers at
    // k and moves k past it. A serial run sorts its own records.
    template <class Record, class Pack, class Unpack, class Before>
    std::vector<Record> gatherRecords(const std::vector<Record>& local, Pack pack, Unpack unpack,
                                      Before before) const
    {
        (void)pack; // (used only with MPI)
        (void)unpack;
        std::vector<Record> all;
#ifdef ENTRAIN_WITH_MPI
        if (parts_)
        {
            std::vector<double> out;
            for (const Record& r : local)
            {
                pack(r, out);
            }
            const std::vector<double> in = parts_->gather(out);
            for (std::size_t k = 0; k < in.size();)
            {
                all.push_back(unpack(in, k));
            }
        }
        else
#endif
        {
            all = local;
        }
        std::stable_sort(all.begin(), all.end(), before);
        return all;
    }

    dem::Simulation<D>& sim_;
#ifdef ENTRAIN_WITH_MPI
    MPI_Comm comm_ = MPI_COMM_NULL;
    std::unique_ptr<dem::Decomposition<D>> parts_;
#endif
    std::optional<dem::Simulation<D>> gathered_;
};

} // namespace entrain
