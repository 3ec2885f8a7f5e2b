// The DEM decomposed in slabs along x over the MPI ranks of the run (CTest runs this program on 1,
// 2 and 3 ranks) against the same system run serially on every rank: same grains to round-off, a
// grain crossing the rank borders and the periodic boundary keeps its id, its spring and its bond,
// and a crust breaks the same number of bonds.
#include "Bed.H"
#include "Decomposition.H"
#include "Entrainment.H"
#include "Error.H"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <random>
#include <set>

using namespace dem;

namespace
{
constexpr double d = 200e-6;     // [m] Table 1
constexpr double density = 2650; // [kg/m^3]
constexpr double stiffnessScale = 1e-3;

int worldRank()
{
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}

int worldSize()
{
    int n = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
}

template <int D> Vec<D> vec(double x, double y, double z = 0.0)
{
    Vec<D> v = Vec<D>::Zero();
    v[0] = x;
    v[1] = y;
    if constexpr (D == 3)
    {
        v[2] = z;
    }
    return v;
}

template <int D> Box<D> box(double lx, double ly, double lz)
{
    Box<D> b;
    b.length = vec<D>(lx, ly, lz);
    return b;
}

// Grains on a lattice with random radii d (1 +- 0.05) and random velocities up to 0.5 m/s, thrown
// at each other and at the floor: many collisions in a few thousand steps.
template <int D> Simulation<D> shakenLattice(int nx, int ny, int nz)
{
    const double spacing = 1.1 * d;
    EngineSettings<D> s;
    s.stiffnessScale = stiffnessScale;
    Simulation<D> sim(box<D>(nx * spacing, 4 * ny * spacing, nz * spacing), ContactParameters{}, s);
    std::mt19937_64 rng(7);
    for (int k = 0; k < (D == 3 ? nz : 1); ++k)
    {
        for (int j = 0; j < ny; ++j)
        {
            for (int i = 0; i < nx; ++i)
            {
                const double r = 0.5 * d * (0.95 + 0.1 * uniform01(rng));
                const auto x =
                    vec<D>((i + 0.5) * spacing, (j + 0.6) * spacing, (k + 0.5) * spacing);
                const std::size_t g = sim.addGrain(x, r, density);
                for (int a = 0; a < D; ++a)
                {
                    sim.particles().velocity[g][a] = 0.5 * (2.0 * uniform01(rng) - 1.0);
                }
                sim.particles().velocity[g][verticalAxis] -= 0.3;
            }
        }
    }
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    return sim;
}

// The serial reference, sorted by id as gatherGrains returns it.
template <int D> Particles<D> serialGrains(const Simulation<D>& sim)
{
    // A decomposition over one rank leaves the engine alone; it only sorts and wraps.
    Simulation<D> copy = sim;
    Decomposition<D> self(copy, MPI_COMM_SELF);
    return self.gatherGrains();
}

struct Difference
{
    double position = 0.0; // [m]
    double velocity = 0.0; // [m/s]
    bool sameIds = false;
};

template <int D> Difference compare(const Particles<D>& a, const Particles<D>& b, const Box<D>& bx)
{
    Difference diff;
    diff.sameIds = a.id == b.id;
    if (!diff.sameIds)
    {
        return diff;
    }
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        diff.position =
            std::max(diff.position, bx.minimumImage(a.position[i], b.position[i]).norm());
        diff.velocity = std::max(diff.velocity, (a.velocity[i] - b.velocity[i]).norm());
    }
    return diff;
}

template <class T> class DecompositionTest : public ::testing::Test
{
};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(DecompositionTest, Dimensions);
} // namespace

// (a) A shaken lattice (2D: 25 x 12 = 300 grains; 3D: 13 x 4 x 4 = 208; a column of grains
// sits on the border of two ranks) gives the same grains on
// N ranks as serially. The forces on a grain are summed in another order on N ranks, so the runs
// part by round-off (1e-16 d), which the collisions amplify: after 3000 steps the largest
// difference measured is 4e-12 d (2D, 2 ranks); asserted: 1e-10 d and 1e-8 of the largest speed.
TYPED_TEST(DecompositionTest, SameGrainsAsSerial)
{
    constexpr int D = TypeParam::value;
    const long steps = 3000;
    auto reference = D == 2 ? shakenLattice<D>(25, 12, 1) : shakenLattice<D>(13, 4, 4);
    auto sim = reference;
    reference.run(steps);
    Decomposition<D> parts(sim, MPI_COMM_WORLD);
    sim.run(steps);
    const auto all = parts.gatherGrains();
    const std::size_t total = parts.globalGrains();
    long migrated = parts.traffic().migrated;
    MPI_Allreduce(MPI_IN_PLACE, &migrated, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    if (worldRank() != 0)
    {
        return;
    }
    const auto expected = serialGrains(reference);
    EXPECT_EQ(total, expected.size());
    const auto diff = compare(all, expected, sim.box());
    ASSERT_TRUE(diff.sameIds);
    std::cout << "    " << worldSize() << " ranks, " << D << "D: largest difference "
              << diff.position / d << " d, " << diff.velocity << " m/s (max speed "
              << reference.maxSpeed() << " m/s), " << migrated << " migrations\n";
    EXPECT_LT(diff.position, 1e-10 * d);
    EXPECT_LT(diff.velocity, 1e-8 * reference.maxSpeed());
    if (worldSize() > 1)
    {
        EXPECT_GT(migrated, 0) << "no grain crossed a rank border: the test shows too little";
    }
}

// (a') The same in 3D on a grid of slabs along x and z (slabsAlongZ 2: on 2 ranks two slabs
// along z, on 4 ranks 2 x 2): up to 8 neighbours, grains migrating along z and diagonally.
TEST(DecompositionGrid, SameGrainsAsSerialOnAnXzGrid)
{
    constexpr int D = 3;
    if (worldSize() % 2 != 0)
    {
        GTEST_SKIP() << "a grid of two slabs along z needs an even number of ranks";
    }
    const long steps = 3000;
    auto reference = shakenLattice<D>(13, 4, 8);
    auto sim = reference;
    reference.run(steps);
    Decomposition<D> parts(sim, MPI_COMM_WORLD, 2);
    EXPECT_EQ(parts.slabsAlongZ(), 2);
    EXPECT_EQ(parts.ownerOf(sim.particles().position[0]), worldRank());
    sim.run(steps);
    const auto all = parts.gatherGrains();
    long migrated = parts.traffic().migrated;
    MPI_Allreduce(MPI_IN_PLACE, &migrated, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    if (worldRank() != 0)
    {
        return;
    }
    const auto diff = compare(all, serialGrains(reference), sim.box());
    ASSERT_TRUE(diff.sameIds);
    std::cout << "    " << worldSize() << " ranks on an x-z grid: largest difference "
              << diff.position / d << " d, " << migrated << " migrations\n";
    EXPECT_LT(diff.position, 1e-10 * d);
    EXPECT_LT(diff.velocity, 1e-8 * reference.maxSpeed());
    EXPECT_GT(migrated, 0);
}

// (a'') An uneven bed (the grains of the left 60 % of a shaken lattice only): balanced slabs
// split the grains into equal counts (within one lattice column) where even slabs would leave
// the right-hand ranks almost empty, and the run still follows the serial one.
TEST(DecompositionBalance, BalancedSlabsHoldEqualCountsAndFollowTheSerialRun)
{
    constexpr int D = 2;
    auto reference = shakenLattice<D>(40, 8, 1);
    std::vector<bool> right(reference.particles().size());
    for (std::size_t i = 0; i < right.size(); ++i)
    {
        right[i] = reference.particles().position[i][0] > 0.6 * reference.box().length[0];
    }
    reference.removeGrains(right);
    auto sim = reference;
    const long steps = 2000;
    reference.run(steps);
    Decomposition<D> parts(sim, MPI_COMM_WORLD, 1, true);
    long owned = static_cast<long>(sim.ownedGrains()), fewest = owned, most = owned;
    MPI_Allreduce(MPI_IN_PLACE, &fewest, 1, MPI_LONG, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &most, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
    EXPECT_LE(most - fewest, 8) << "one lattice column is 8 grains";
    sim.run(steps);
    const auto all = parts.gatherGrains();
    if (worldRank() != 0)
    {
        return;
    }
    const auto diff = compare(all, serialGrains(reference), sim.box());
    ASSERT_TRUE(diff.sameIds);
    std::cout << "    " << worldSize() << " balanced slabs: " << fewest << " to " << most
              << " grains per rank, largest difference " << diff.position / d << " d\n";
    EXPECT_LT(diff.position, 1e-10 * d);
}

TEST(DecompositionGrid, RefusesSlabsAlongZThatDoNotDivideTheRanks)
{
    auto sim = shakenLattice<3>(13, 4, 8);
    EXPECT_THROW({ Decomposition<3> parts(sim, MPI_COMM_WORLD, worldSize() + 1); }, InputError);
    auto flat = shakenLattice<2>(25, 12, 1);
    EXPECT_THROW({ Decomposition<2> parts(flat, MPI_COMM_WORLD, 2); }, InputError);
}

// (b) Kinematic grains moving at 5 m/s lap the periodic box three times (crossing every rank
// border three times): a pair sliding on each other (one spins) keeps its spring, a bonded pair
// keeps its bond, and both match the serial run at every check.
TYPED_TEST(DecompositionTest, CrossingGrainsKeepSpringAndBond)
{
    constexpr int D = TypeParam::value;
    const double u = 5.0; // [m/s]
    EngineSettings<D> s;
    s.gravity.setZero();
    s.stiffnessScale = stiffnessScale;
    const double lx = 12 * d;
    auto make = [&]
    {
        Simulation<D> sim(box<D>(lx, 20 * d, 6 * d), ContactParameters{}, s);
        const double r = 0.5 * d;
        // The sliding pair: grain 1 rests on grain 0 (overlap 1e-3 d), grain 0 spins.
        sim.addGrain(vec<D>(0.2 * lx, 5 * d, 3 * d), r, density);
        sim.addGrain(vec<D>(0.2 * lx, 5 * d + 0.999 * d, 3 * d), r, density);
        // The bonded pair, side by side along x 0.01 d apart; grain 3 is free and pulled along by
        // the bond.
        sim.addGrain(vec<D>(0.7 * lx, 10 * d, 3 * d), r, density);
        sim.addGrain(vec<D>(0.7 * lx + 1.01 * d, 10 * d, 3 * d), r, density);
        sim.addBond(2, 3, 0.3 * r, 1e12, 1e12);
        for (int g : {0, 1, 2})
        {
            sim.fixGrain(g); // kinematic: keeps the velocity given
        }
        auto& p = sim.particles();
        for (int g = 0; g < 4; ++g)
        {
            p.velocity[g][0] = u;
        }
        p.velocity[3][0] = 1.001 * u; // the bond oscillates in tension and compression
        if constexpr (D == 2)
        {
            p.angularVelocity[0] = 50.0; // [rad/s]
        }
        else
        {
            p.angularVelocity[0] = vec<3>(0.0, 0.0, 50.0);
        }
        sim.setTimeStep(0.2 * sim.criticalTimeStep());
        return sim;
    };
    auto reference = make();
    auto sim = make();
    Decomposition<D> parts(sim, MPI_COMM_WORLD);
    const long steps = static_cast<long>(3.0 * lx / u / sim.timeStep());
    double worstShear = 0.0, worstBond = 0.0, smallestShear = 1e30, largestBond = 0.0;
    bool idsKept = true, bondKept = true;
    for (long done = 0; done < steps; done += 50)
    {
        reference.run(50);
        sim.run(50);
        const auto grains = parts.gatherGrains();
        const auto springs = parts.gatherContacts();
        const auto bonds = parts.gatherBonds();
        if (worldRank() != 0)
        {
            continue;
        }
        idsKept = idsKept && grains.id == std::vector<std::int64_t>{0, 1, 2, 3};
        const auto refSprings = reference.contactHistory();
        if (springs.size() != 1 || refSprings.size() != 1)
        {
            smallestShear = 0.0;
            continue;
        }
        const double sign = refSprings[0].idA == springs[0].idA ? 1.0 : -1.0;
        worstShear = std::max(worstShear, (springs[0].shear - sign * refSprings[0].shear).norm());
        smallestShear = std::min(smallestShear, springs[0].shear.norm());
        bondKept = bondKept && bonds.size() == 1 && !bonds[0].bond.broken;
        if (bonds.size() == 1)
        {
            const auto& b = reference.bonds()[0];
            worstBond = std::max(worstBond, std::abs(bonds[0].bond.normalForce - b.normalForce));
            largestBond = std::max(largestBond, std::abs(b.normalForce));
        }
    }
    long migrated = parts.traffic().migrated;
    MPI_Allreduce(MPI_IN_PLACE, &migrated, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    if (worldRank() != 0)
    {
        return;
    }
    EXPECT_TRUE(idsKept);
    EXPECT_TRUE(bondKept);
    // The spring is at the Coulomb limit mu fn / ks while sliding: never reset on the way.
    const double slidingSpring = 0.3 * 1e-3 * d; // mu overlap kn / ks with kn = ks
    EXPECT_GT(smallestShear, 0.5 * slidingSpring);
    EXPECT_LT(worstShear, 1e-9 * slidingSpring);
    EXPECT_GT(largestBond, 0.0);
    EXPECT_LT(worstBond, 1e-9 * largestBond);
    if (worldSize() > 1)
    {
        // Four grains, three laps, each lap crossing every rank border.
        EXPECT_GE(migrated, 4 * 3 * worldSize() - 4);
    }
}

// (c) A bonded crust (2D hexagonal lattice, 6 rows, every neighbour bonded, also across the
// periodic boundary) hit by grains at x = 0, Lx/3, Lx/2 and 2Lx/3, the rank borders of 2 and 3
// ranks: the same bonds break as serially.
TEST(DecompositionCrust, SameBondsBreakAsSerial)
{
    constexpr int D = 2;
    const int columns = 39, rows = 6;
    const double lx = 40 * d, spacing = lx / columns;
    auto make = [&]
    {
        EngineSettings<D> s;
        s.stiffnessScale = stiffnessScale;
        Simulation<D> sim(box<D>(lx, 30 * d, 0.0), ContactParameters{}, s);
        for (int j = 0; j < rows; ++j)
        {
            for (int i = 0; i < columns; ++i)
            {
                const double x = (i + 0.5 * (j % 2)) * spacing;
                sim.addGrain(vec<D>(x, 0.5 * d + j * spacing * std::sqrt(0.75)), 0.5 * d, density);
            }
        }
        const double top = 0.5 * d + (rows - 1) * spacing * std::sqrt(0.75) + 0.5 * d;
        CrustParameters crust;
        crust.thickness = 100.0; // every grain is crust
        crust.strength = 10.0;
        crust.bondGap = 0.05;
        installCrust(sim, crust, GrainParameters{}, top, 3);
        for (double x : {0.0, lx / 3, lx / 2, 2 * lx / 3})
        {
            const auto g = sim.addGrain(vec<D>(x + 0.01 * d, top + 2 * d), 0.5 * d, density);
            sim.particles().velocity[g][verticalAxis] = -3.0;
        }
        sim.setTimeStep(0.2 * sim.criticalTimeStep());
        return sim;
    };
    auto reference = make();
    auto sim = make();
    const std::size_t installed = reference.bonds().size();
    Decomposition<D> parts(sim, MPI_COMM_WORLD);
    const long steps = 1500;
    reference.run(steps);
    sim.run(steps);
    const std::size_t broken = parts.globalBondsBroken();
    const std::size_t intact = parts.globalIntactBonds();
    const auto bonds = parts.gatherBonds();
    if (worldRank() != 0)
    {
        return;
    }
    // Bonds across the periodic boundary and the two-rank border exist and some of them break.
    const auto& p = reference.particles();
    long brokenAcross = 0, across = 0;
    std::set<std::pair<std::int64_t, std::int64_t>> serialIntact, parallelIntact;
    for (const auto& b : reference.bonds())
    {
        const double xi = reference.box().wrap(p.position[b.i])[0];
        const double xj = reference.box().wrap(p.position[b.j])[0];
        const bool straddles = (xi < lx / 2) != (xj < lx / 2) || std::abs(xi - xj) > lx / 2;
        across += straddles;
        brokenAcross += straddles && b.broken;
        if (!b.broken)
        {
            serialIntact.insert({p.id[b.i], p.id[b.j]});
        }
    }
    for (const auto& b : bonds)
    {
        if (!b.bond.broken)
        {
            parallelIntact.insert({b.idI, b.idJ});
        }
    }
    std::cout << "    " << worldSize() << " ranks: " << installed << " bonds, " << across
              << " across the two-rank borders, " << broken << " broken (" << brokenAcross
              << " across), serially " << reference.bondsBroken() << "\n";
    EXPECT_GT(installed, 3u * columns * (rows - 1));
    EXPECT_GT(across, 0);
    EXPECT_GT(brokenAcross, 0);
    EXPECT_GT(reference.bondsBroken(), 10u);
    EXPECT_EQ(broken, reference.bondsBroken());
    EXPECT_EQ(intact, reference.intactBonds());
    EXPECT_TRUE(parallelIntact == serialIntact);
}

// (d) The drag-partition wind (wind/profile dragPartition): its factor s is solved over every
// rank's exposed grains, gathered in the order of their ids, so it is the same on every rank and
// the same as serially, to the last bit while the grains are the same. A row of fixed grains at
// rest at 40 heights across the rank borders: at every exposure update the factor equals the
// serial one exactly, and the drag summed over the ranks is rho u*^2 A to 1e-12. Then the shaken
// lattice under the same wind: the first factor is the serial one exactly, and after 1000 steps
// (round-off grown through the collisions) to 1e-9.
TYPED_TEST(DecompositionTest, DragPartitionFactorIsTheSameOnEveryRankAndAsSerial)
{
    constexpr int D = TypeParam::value;
    const LogLawWind wind{0.5, 0.4, d / 30.0, 0.0};
    const FluidProperties fluid;
    const DragPartition profile =
        DragPartition::read(MapCoefficients("wind/dragPartitionCoeffs").set("grainShare", 1.0));
    auto area = [](const Box<D>& b)
    { return D == 2 ? b.length[0] * d : b.length[0] * b.length[D - 1]; };
    auto attach = [&](Simulation<D>& sim, std::unique_ptr<WindDrag<D>>& drag)
    {
        drag = std::make_unique<WindDrag<D>>(wind, fluid, 0.1 * d, 10, sim.box());
        drag->setProfile(profile, area(sim.box()));
        WindDrag<D>* hook = drag.get();
        sim.addForceHook([hook](Simulation<D>& s) { hook->apply(s); });
    };
    auto sameOnEveryRank = [](double x)
    {
        double lowest = x, highest = x;
        MPI_Allreduce(MPI_IN_PLACE, &lowest, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
        MPI_Allreduce(MPI_IN_PLACE, &highest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
        return lowest == highest;
    };

    // The row: 40 grains 1.5 d apart in x (each exposed), heights 2 d to 7 d.
    const int n = 40;
    EngineSettings<D> s;
    s.gravity.setZero();
    s.stiffnessScale = stiffnessScale;
    Simulation<D> row(box<D>(n * 1.5 * d, 30 * d, 4 * d), ContactParameters{}, s);
    for (int k = 0; k < n; ++k)
    {
        row.addGrain(vec<D>((k + 0.5) * 1.5 * d, (2 + 5.0 * ((k * 7) % n) / n) * d, 2 * d), 0.5 * d,
                     density);
        row.fixGrain(k);
    }
    row.setTimeStep(0.2 * row.criticalTimeStep());
    Simulation<D> serialRow = row;
    std::unique_ptr<WindDrag<D>> serialDrag, parallelDrag;
    attach(serialRow, serialDrag);
    attach(row, parallelDrag);
    Decomposition<D> rowParts(row, MPI_COMM_WORLD);
    const double target = fluid.density * wind.uStar * wind.uStar * area(row.box());
    for (int update = 0; update < 3; ++update)
    {
        serialRow.run(10);
        row.run(10);
        double sum = parallelDrag->totalForce(row)[0];
        MPI_Allreduce(MPI_IN_PLACE, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
        EXPECT_EQ(parallelDrag->partitionFactor(), serialDrag->partitionFactor());
        EXPECT_TRUE(sameOnEveryRank(parallelDrag->partitionFactor()));
        EXPECT_NEAR(sum / target, 1.0, 1e-12);
        EXPECT_NEAR(serialDrag->totalForce(serialRow)[0] / target, 1.0, 1e-12);
        if (update == 0 && worldRank() == 0)
        {
            std::cout << "    " << worldSize() << " ranks, " << D
                      << "D row: s = " << parallelDrag->partitionFactor() << " (serially "
                      << serialDrag->partitionFactor() << "), drag summed over the ranks "
                      << sum / target << " rho u*^2 A, " << row.ownedGrains()
                      << " grains on rank 0\n";
        }
    }
    EXPECT_LT(serialDrag->partitionFactor(), 0.5);

    // The shaken lattice: grains in motion, colliding across the borders.
    auto lattice = D == 2 ? shakenLattice<D>(25, 12, 1) : shakenLattice<D>(13, 4, 4);
    Simulation<D> serialLattice = lattice;
    std::unique_ptr<WindDrag<D>> serialLatticeDrag, latticeDrag;
    attach(serialLattice, serialLatticeDrag);
    attach(lattice, latticeDrag);
    Decomposition<D> latticeParts(lattice, MPI_COMM_WORLD);
    serialLattice.step();
    lattice.step();
    EXPECT_EQ(latticeDrag->firstPartition().factor, serialLatticeDrag->firstPartition().factor);
    EXPECT_LT(serialLatticeDrag->firstPartition().factor, 1.0);
    serialLattice.run(999);
    lattice.run(999);
    const double serialFactor = serialLatticeDrag->partitionFactor();
    const double parallelFactor = latticeDrag->partitionFactor();
    EXPECT_TRUE(sameOnEveryRank(parallelFactor));
    EXPECT_NEAR(parallelFactor / serialFactor, 1.0, 1e-9);
    if (worldRank() == 0)
    {
        std::cout << "    " << worldSize() << " ranks, " << D
                  << "D lattice: s = " << serialLatticeDrag->firstPartition().factor
                  << " at the start (the same), " << parallelFactor
                  << " after 1000 steps (serially " << serialFactor << ", relative difference "
                  << parallelFactor / serialFactor - 1 << ")\n";
    }
}

// A slab narrower than one neighbour cutoff is refused with the reason.
TEST(DecompositionInput, RefusesSlabsNarrowerThanTheCutoff)
{
    if (worldSize() < 2)
    {
        GTEST_SKIP() << "one rank has no slabs";
    }
    Simulation<2> sim(box<2>(1.5 * d * worldSize(), 10 * d, 0.0), ContactParameters{});
    for (int i = 0; i < 3; ++i)
    {
        sim.addGrain(vec<2>((0.5 + i) * d, d), 0.5 * d * (i == 0 ? 1.0 : 0.9), density);
    }
    sim.particles().radius[0] = 0.8 * d; // cutoff 1.6 d + skin > slab 1.5 d
    EXPECT_THROW({ Decomposition<2> parts(sim, MPI_COMM_WORLD); }, InputError);
}

// The spatial sort (numerics/sortInterval) renumbers the grains, which the ranks number
// themselves: refused with an InputError naming the key, before the system is cut up; one rank
// is the serial engine and keeps it.
TEST(DecompositionInput, RefusesTheSpatialSortBeforeCuttingTheSystem)
{
    EngineSettings<2> s;
    s.sortInterval = 10;
    Simulation<2> sim(box<2>(20 * d * worldSize(), 10 * d, 0.0), ContactParameters{}, s);
    for (int i = 0; i < 10 * worldSize(); ++i)
    {
        sim.addGrain(vec<2>((0.5 + 2 * i) * d, d), 0.5 * d, density);
    }
    const std::size_t grains = sim.particles().size();
    if (worldSize() < 2)
    {
        Decomposition<2> self(sim, MPI_COMM_WORLD);
        EXPECT_EQ(sim.particles().size(), grains);
        return;
    }
    try
    {
        Decomposition<2> parts(sim, MPI_COMM_WORLD);
        ADD_FAILURE() << "a decomposition with sortInterval 10 was accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.key(), "numerics/sortInterval");
        EXPECT_NE(std::string(e.what()).find("must be 0"), std::string::npos) << e.what();
    }
    EXPECT_EQ(sim.particles().size(), grains); // every grain still there, on every rank
}

// GoogleTest under MPI: every rank runs every test; only rank 0 prints; the run fails if any
// rank failed.
int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    ::testing::InitGoogleTest(&argc, argv);
    if (worldRank() != 0)
    {
        auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
        delete listeners.Release(listeners.default_result_printer());
    }
    int failed = RUN_ALL_TESTS();
    MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Finalize();
    return failed;
}
