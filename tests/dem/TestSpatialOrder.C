// The spatial sort (SpatialOrder.H, EngineSettings::sortInterval):
//   - the Morton key interleaves the bits of the cell coordinates, axis 0 lowest;
//   - on a grid of 8 x 8 (x 8) cells the order visits every aligned block of 2 x 2 (x 2) cells in
//     one go, whatever order the grains came in, and leaves the grains after `count` in place;
//   - a run that re-sorts at every rebuild is the run that does not, grain by grain (by id):
//     pairs of grains, some bonded, sliding and bouncing on the floor, each grain touching at
//     most one other, so that no force is a sum whose order the renumbering changes; the springs
//     and bonds went with their grains, or the trajectories would part.
#include "SpatialOrder.H"
#include "TestHelpers.H"

#include <algorithm>
#include <cstdint>
#include <gtest/gtest.h>
#include <map>
#include <numeric>
#include <random>
#include <vector>

using namespace dem;
using namespace dem::test;

TEST(SpatialOrder, MortonKeyInterleavesTheCellBits)
{
    using spatialOrder::mortonKey;
    EXPECT_EQ(mortonKey<3>({1, 0, 0}), 1u);
    EXPECT_EQ(mortonKey<3>({0, 1, 0}), 2u);
    EXPECT_EQ(mortonKey<3>({0, 0, 1}), 4u);
    EXPECT_EQ(mortonKey<3>({3, 0, 0}), 9u);  // 0b1001
    EXPECT_EQ(mortonKey<3>({2, 3, 1}), 30u); // x 010, y 011, z 001: 0b011110
    EXPECT_EQ(mortonKey<2>({1, 1}), 3u);
    EXPECT_EQ(mortonKey<2>({2, 0}), 4u);
    EXPECT_EQ(mortonKey<2>({0xffffffffu, 0}), 0x5555555555555555u);
}

template <class T> class SpatialSort : public ::testing::Test
{
};
TYPED_TEST_SUITE(SpatialSort, Dimensions);

TYPED_TEST(SpatialSort, VisitsEachBlockOfCellsInOneGo)
{
    constexpr int D = TypeParam::value;
    const double cell = 1e-3;
    std::vector<Vec<D>> x;
    for (int k = 0; k < (D == 3 ? 8 : 1); ++k)
    {
        for (int j = 0; j < 8; ++j)
        {
            for (int i = 0; i < 8; ++i)
            {
                x.push_back(vec<D>((i + 0.5) * cell, (j + 0.5) * cell, (k + 0.5) * cell));
            }
        }
    }
    std::mt19937_64 random(3);
    std::shuffle(x.begin(), x.end(), random);
    const std::size_t count = x.size();
    x.push_back(vec<D>(0.5 * cell, 0.5 * cell, 0.5 * cell)); // two grains not sorted
    x.push_back(vec<D>(0.5 * cell, 0.5 * cell, 0.5 * cell));
    const auto order = spatialOrder::mortonOrder<D>(x, count, cell);
    ASSERT_EQ(order.size(), x.size());
    EXPECT_EQ(order[count], count);
    EXPECT_EQ(order[count + 1], count + 1);
    std::vector<std::size_t> seen(order.begin(), order.end());
    std::sort(seen.begin(), seen.end());
    for (std::size_t k = 0; k < seen.size(); ++k)
    {
        ASSERT_EQ(seen[k], k); // a permutation
    }
    constexpr int block = D == 3 ? 8 : 4; // 2 x 2 (x 2) cells
    for (std::size_t start = 0; start < count; start += block)
    {
        for (int a = 0; a < D; ++a)
        {
            double low = 1e300, high = -1e300;
            for (int k = 0; k < block; ++k)
            {
                low = std::min(low, x[order[start + k]][a]);
                high = std::max(high, x[order[start + k]][a]);
            }
            EXPECT_NEAR(high - low, cell, 1e-12) << "block at " << start << ", axis " << a;
            EXPECT_NEAR(std::fmod(low - 0.5 * cell, 2 * cell), 0.0, 1e-12); // aligned
        }
    }
}

namespace
{

// Pairs of touching grains, the lower on the floor, sliding and spinning; every third pair
// bonded. Added right to left, so that the sort reverses the order.
template <int D> Simulation<D> slidingPairs(int sortInterval)
{
    EngineSettings<D> s;
    s.stiffnessScale = 1e-3;
    s.sortInterval = sortInterval;
    const int pairs = 24;
    const double pitch = 6 * diameter; // the pairs do not meet
    Simulation<D> sim(box<D>(pairs * pitch, 30 * diameter, 2 * pitch), ContactParameters{}, s);
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int k = pairs - 1; k >= 0; --k)
    {
        const double x = (k + 0.5) * pitch, z = (k % 2 + 0.5) * pitch;
        const std::size_t low = sim.addGrain(vec<D>(x, radius, z), radius, density);
        const std::size_t high =
            sim.addGrain(vec<D>(x + 0.1 * radius, 2.999 * radius, z), radius, density);
        for (std::size_t g : {low, high})
        {
            sim.particles().velocity[g][0] = 0.05 * unit(random); // [m/s]
            sim.particles().velocity[g][D - 1] += 0.02 * unit(random);
        }
        if (k % 3 == 0)
        {
            sim.addBond(low, high, 0.5 * radius, 1e12, 1e12);
        }
    }
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    return sim;
}

} // namespace

TYPED_TEST(SpatialSort, RunMatchesTheUnsortedRunGrainByGrain)
{
    constexpr int D = TypeParam::value;
    Simulation<D> sorted = slidingPairs<D>(1), plain = slidingPairs<D>(0);
    const long steps = 20000;
    sorted.run(steps);
    plain.run(steps);
    EXPECT_GT(sorted.renumberings(), 1);
    EXPECT_GT(sorted.neighbours().builds(), 2);
    EXPECT_EQ(plain.renumberings(), 0);
    const auto& p = plain.particles();
    const auto& q = sorted.particles();
    ASSERT_EQ(p.size(), q.size());
    std::map<std::int64_t, std::size_t> where;
    std::size_t moved = 0;
    for (std::size_t k = 0; k < q.size(); ++k)
    {
        where[q.id[k]] = k;
        moved += q.id[k] != p.id[k];
    }
    EXPECT_GT(moved, q.size() / 2); // the sort did renumber
    double travelled = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const std::size_t k = where.at(p.id[i]);
        EXPECT_EQ(p.position[i], q.position[k]) << "grain id " << p.id[i];
        EXPECT_EQ(p.velocity[i], q.velocity[k]);
        EXPECT_EQ(p.angularVelocity[i], q.angularVelocity[k]);
        travelled = std::max(travelled, std::abs(p.velocity[i][0]));
    }
    EXPECT_GT(travelled, 1e-3); // still sliding: springs and friction at work
    EXPECT_EQ(sorted.contacts(), plain.contacts());
    ASSERT_EQ(sorted.bonds().size(), plain.bonds().size());
    for (std::size_t b = 0; b < plain.bonds().size(); ++b)
    {
        const auto& bp = plain.bonds()[b];
        const auto& bs = sorted.bonds()[b];
        EXPECT_EQ(p.id[bp.i], q.id[bs.i]);
        EXPECT_EQ(p.id[bp.j], q.id[bs.j]);
        EXPECT_FALSE(bs.broken);
    }
}
