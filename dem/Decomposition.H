// Domain decomposition of the DEM over MPI ranks in slabs along x, and in 3D optionally also along
// z (a grid of slabsAlongZ rows of ranks / slabsAlongZ slabs; docs/parallel.md): each rank owns the
// grains whose x (and z) lie in its part and holds ghost copies of the grains within one
// neighbour cutoff of its part from the neighbouring ranks (up to 8 of them on a grid). A pair
// (contact or bond) is computed once, by the rank that owns the grain of the lower id; the force on
// the ghost is sent back to its owner. Grains that leave the slab move to the neighbour with their
// wall springs, the springs of the pairs they compute and their bonds. Built only with
// ENTRAIN_WITH_MPI.
//
// Usage: build the same whole system on every rank, set the time step, then
//   dem::Decomposition<D> parts(sim, MPI_COMM_WORLD); // keeps this rank's grains
//   sim.run(steps);                                  // collective: every rank steps
//   auto all = parts.gatherGrains();                 // every grain, by id, on rank 0
// On one rank the decomposition does nothing and the serial engine runs as it is.
#pragma once

#include "Simulation.H"

#include <mpi.h>

#include <cstdint>
#include <vector>

namespace dem
{

// A bond named by the ids of its grains (the pair vector is x_idI - x_idJ).
template <int D> struct BondRecord
{
    std::int64_t idI = 0, idJ = 0;
    Bond<D> bond;
};

// Messages and bytes this rank sent, by kind (docs/parallel.md, "What is exchanged").
struct Traffic
{
    long messages = 0;
    long bytes = 0;
    long migrated = 0;                // grains handed to another rank
    long rebuilds = 0;                // redistributions (migration + new ghosts)
    long ghostSteps = 0;              // steps with a ghost update only
    double waitSeconds = 0.0;         // [s] wall time in messages and reductions (incl. waiting)
    double redistributeSeconds = 0.0; // [s] wall time of migration + ghosts + list filtering
};

template <int D> class Decomposition final : public GhostExchange<D>
{
public:
    using VecD = Vec<D>;

    // Takes over sim, which holds the whole system identically on every rank (grains, bonds,
    // springs), and keeps this rank's part. Rank r has slab r % (ranks / slabsAlongZ) along x and
    // r / (ranks / slabsAlongZ) along z. Throws InputError if a part is narrower than one
    // neighbour cutoff (largest diameter + skin) or slabsAlongZ does not divide the ranks.
    // balanced: slab borders along x where they split the grains into equal counts (an uneven
    // bed), instead of at equal widths.
    Decomposition(Simulation<D>& sim, MPI_Comm comm, int slabsAlongZ = 1, bool balanced = false);
    // Detaches; sim keeps this rank's grains (ghosts dropped, with bonds to them).
    ~Decomposition() override;
    Decomposition(const Decomposition&) = delete;
    Decomposition& operator=(const Decomposition&) = delete;

    int rank() const { return rank_; }
    int ranks() const { return size_; }
    // [m] this rank's part: x from slabBegin to slabEnd, z (3D) from zBegin to zEnd.
    double slabBegin() const { return bounds_[0][cell_[0]]; }
    double slabEnd() const { return bounds_[0][cell_[0] + 1]; }
    double zBegin() const { return bounds_[1][cell_[1]]; }
    double zEnd() const { return bounds_[1][cell_[1] + 1]; }
    int slabsAlongZ() const { return slabs_[1]; }
    // The rank that owns a grain at x (inside the box).
    int ownerOf(const VecD& x) const;
    double cutoff() const { return cutoff_; } // [m] largest diameter + skin
    std::size_t ghosts() const { return sim_.ghosts(); }
    const Traffic& traffic() const { return traffic_; }

    // Sums over all ranks (collective).
    std::size_t globalGrains() const;
    std::size_t globalBondsBroken() const;
    std::size_t globalIntactBonds() const;

    // Collective; the result is on rank 0 (empty elsewhere). Grains sorted by id with positions
    // wrapped into the box; bonds sorted by (idI, idJ); springs with idA < idB, sorted.
    Particles<D> gatherGrains() const;
    std::vector<BondRecord<D>> gatherBonds() const;
    std::vector<ContactRecord<D>> gatherContacts() const;
    // The whole system as one serial simulation on rank 0 (grains by id with their wall springs,
    // bonds, springs, time, step count, broken bonds), for writing files; on the other ranks an
    // empty one. Collective.
    Simulation<D> gatherSimulation() const;
    // Every rank's values, concatenated in rank order, on rank 0 (empty elsewhere). Collective.
    std::vector<double> gather(const std::vector<double>& local) const;

    // GhostExchange: called by the engine.
    void redistribute(Simulation<D>& sim) override;
    void afterBuild(Simulation<D>& sim) override;
    void updateGhosts(Simulation<D>& sim) override;
    void returnGhostForces(Simulation<D>& sim) override;
    bool anyRank(bool flag) override;
    std::vector<double> allGather(const std::vector<double>& local) override;

private:
    Simulation<D>& sim_;
    MPI_Comm comm_;
    int rank_ = 0, size_ = 1;
    int slabs_[2] = {1, 1};                                    // parts along x and along z
    int cell_[2] = {0, 0};                                     // this rank's place among them
    std::vector<double> bounds_[2] = {{0.0, 0.0}, {0.0, 0.0}}; // [m] slab borders along x, z
    double cutoff_ = 0.0;                                      // [m]
    std::vector<int> neighbours_; // the ranks of the slabs on either side, once each
    // Per neighbour: the owned grains sent to it as ghosts, and where its ghosts sit here.
    std::vector<std::vector<int>> sendList_;
    std::vector<std::size_t> ghostBegin_, ghostCount_;
    // Springs and bonds by id between the moment the grains are renumbered and the next build.
    std::vector<ContactRecord<D>> contacts_;
    std::vector<BondRecord<D>> bonds_;
    bool stashed_ = false;
    Traffic traffic_;
    double redistributeStart_ = 0.0;

    // Distance [m] from x to the part of rank q across the periodic sides (the larger of the
    // distances along x and z).
    double distanceToPart(const VecD& x, int q) const;
    void stash();
    void migrate();
    void sendGhosts();
    // Sends send[k] to neighbours_[k] and returns what each neighbour sent, with this tag.
    std::vector<std::vector<double>> exchange(const std::vector<std::vector<double>>& send,
                                              int tag);
    std::vector<ContactRecord<D>> localContacts() const;
    std::vector<BondRecord<D>> localBonds() const;
};

} // namespace dem
