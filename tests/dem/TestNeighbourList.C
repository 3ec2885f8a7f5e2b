// The Verlet half list equals a brute-force search on random configurations, across the periodic
// boundaries too; contact history survives a rebuild; grains touch across the periodic boundary.
#include "TestHelpers.H"

#include <gtest/gtest.h>
#include <random>
#include <set>

using namespace dem;
using namespace dem::test;

template <class T> class Neighbours : public ::testing::Test
{
};
TYPED_TEST_SUITE(Neighbours, Dimensions);

namespace
{
template <int D> Particles<D> randomGrains(const Box<D>& b, int n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Particles<D> p;
    for (int i = 0; i < n; ++i)
    {
        Vec<D> x;
        for (int a = 0; a < D; ++a)
        {
            x[a] = u(rng) * b.length[a];
        }
        p.add(x, radius * (0.8 + 0.4 * u(rng)), density, Group::sand, i);
    }
    return p;
}

template <int D> std::set<std::pair<int, int>> listed(const NeighbourList<D>& list)
{
    std::set<std::pair<int, int>> s;
    for (std::size_t i = 0; i + 1 < list.offset.size(); ++i)
    {
        for (int k = list.offset[i]; k < list.offset[i + 1]; ++k)
        {
            const int j = list.partner[k];
            const bool fresh = s.insert({std::min<int>(i, j), std::max<int>(i, j)}).second;
            EXPECT_TRUE(fresh) << "pair " << i << "," << j << " listed twice";
        }
    }
    return s;
}
} // namespace

TYPED_TEST(Neighbours, HalfListEqualsBruteForce)
{
    constexpr int D = TypeParam::value;
    const auto b = box<D>(12 * diameter, 10 * diameter, 9 * diameter);
    const double skin = 0.3 * diameter;
    for (unsigned seed : {1u, 2u, 3u})
    {
        const auto p = randomGrains<D>(b, D == 2 ? 300 : 800, seed);
        NeighbourList<D> list;
        list.build(p, b, skin);
        std::set<std::pair<int, int>> brute;
        int acrossBoundary = 0;
        for (int i = 0; i < static_cast<int>(p.size()); ++i)
        {
            for (int j = i + 1; j < static_cast<int>(p.size()); ++j)
            {
                const double reach = p.radius[i] + p.radius[j] + skin;
                const Vec<D> d = b.minimumImage(p.position[i], p.position[j]);
                if (d.norm() < reach)
                {
                    brute.insert({i, j});
                    acrossBoundary += (p.position[i] - p.position[j]).norm() >= reach;
                }
            }
        }
        EXPECT_EQ(listed(list), brute) << "seed " << seed;
        EXPECT_GT(acrossBoundary, 0); // the configurations do test the periodic images
        // The stored image gives the minimum-image vector.
        for (int i = 0; i < static_cast<int>(p.size()); ++i)
        {
            for (int k = list.offset[i]; k < list.offset[i + 1]; ++k)
            {
                const int j = list.partner[k];
                const Vec<D> d = p.position[i] - p.position[j] - list.shift[list.image[k]];
                EXPECT_LT((d - b.minimumImage(p.position[i], p.position[j])).norm(), 1e-15);
            }
        }
    }
}

TYPED_TEST(Neighbours, HistorySurvivesARebuild)
{
    constexpr int D = TypeParam::value;
    const auto b = box<D>(12 * diameter, 10 * diameter, 9 * diameter);
    auto p = randomGrains<D>(b, 200, 5);
    NeighbourList<D> list;
    list.build(p, b, 0.3 * diameter);
    // Mark each pair's spring with a value that identifies the pair as seen from (i, j).
    auto mark = [](int i, int j)
    {
        Vec<D> v = Vec<D>::Zero();
        v[0] = 1e-9 * (i + 1);
        v[1] = 1e-12 * (j + 1);
        return v;
    };
    for (int i = 0; i < static_cast<int>(p.size()); ++i)
    {
        for (int k = list.offset[i]; k < list.offset[i + 1]; ++k)
        {
            list.shear[k] = mark(i, list.partner[k]);
        }
    }
    // Reverse the storage order of the grains, so every pair is listed the other way round.
    std::vector<std::size_t> reversed(p.size());
    for (std::size_t k = 0; k < p.size(); ++k)
    {
        reversed[k] = p.size() - 1 - k;
    }
    const int n = static_cast<int>(p.size());
    list.permute(reversed);
    p.permute(reversed);
    list.build(p, b, 0.3 * diameter);
    int checked = 0;
    for (int i = 0; i < n; ++i)
    {
        for (int k = list.offset[i]; k < list.offset[i + 1]; ++k)
        {
            const int oi = n - 1 - i, oj = n - 1 - list.partner[k]; // original indices
            const bool sameOrder = (list.shear[k] - mark(oi, oj)).norm() < 1e-20;
            const bool flipped = (list.shear[k] + mark(oj, oi)).norm() < 1e-20;
            EXPECT_TRUE(sameOrder || flipped) << "pair " << oi << "," << oj;
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
}

TYPED_TEST(Neighbours, GrainsTouchAcrossThePeriodicBoundary)
{
    constexpr int D = TypeParam::value;
    EngineSettings<D> s;
    s.gravity.setZero();
    const double width = 10 * diameter;
    ContactParameters c;
    c.normalDampingRatio = 0.0; // the force after one step is then kn * overlap alone
    Simulation<D> sim(box<D>(width, width, width), c, s);
    // Centres 0.9 d apart across x = 0 (overlap 0.1 d).
    sim.addGrain(vec<D>(0.4 * diameter, 5 * diameter, 5 * diameter), radius, density);
    sim.addGrain(vec<D>(width - 0.5 * diameter, 5 * diameter, 5 * diameter), radius, density);
    sim.setTimeStep(0.01 * sim.criticalTimeStep());
    sim.step();
    const auto& f = sim.particles().force;
    const double expected = 2e6 * 0.1 * diameter; // kn * overlap, at rest
    EXPECT_NEAR(f[0][0] / expected, 1.0, 1e-3);   // pushed to +x
    EXPECT_NEAR(f[1][0] / expected, -1.0, 1e-3);  // pushed to -x
    EXPECT_NEAR(f[0][1], 0.0, 1e-12);
}
