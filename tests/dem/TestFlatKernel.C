// The vectorised pair kernel and integrator (Simulation::pairForcesFlat, velocityVerletAll) are
// the general loops rewritten on plain doubles: the same arithmetic in the same order, so they
// give the same bits (docs/performance.md, "The vectorised kernels"). A bed of grains falling,
// colliding, sliding and piling up across the periodic sides is run three ways for the same
// steps: by the vectorised loops (the default), by the general pair loop (the energy ledger on,
// which only adds sums), and by the general pair loop and the listed integrator (sleeping grains
// on, with a quiet count no grain reaches). DEM trajectories are chaotic, so any change of
// rounding in any step would grow into a visible difference: equal bits after 25000 steps is the
// check that both kernels compute the same forces.
#include "TestHelpers.H"

#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>
#include <memory>
#include <random>
#include <vector>

using namespace dem;
using namespace dem::test;

namespace
{

enum class Path
{
    vectorised,
    generalPairs,
    generalPairsAndIntegrator
};

// Grains on a jittered lattice with random velocities and spins, diameters +-5 %. Squeezed: no
// gravity, and the top wall presses on the lattice's top row.
template <int D> std::unique_ptr<Simulation<D>> fallingBed(Path path, bool squeezed = false)
{
    EngineSettings<D> s;
    s.stiffnessScale = 1e-3;
    s.gravity *= squeezed ? 0.0 : 100.0; // the grains pile up within the run
    if (path == Path::generalPairsAndIntegrator)
    {
        s.sleeping.enabled = true;
        s.sleeping.quietChecks = 100000000; // 5e9 steps
    }
    ContactParameters c;
    const int nx = D == 3 ? 10 : 20, ny = D == 3 ? 6 : 30, nz = D == 3 ? 10 : 1;
    const double pitch = 1.05 * diameter;
    const double height = squeezed ? ny * pitch : 60 * diameter;
    auto run = std::make_unique<Simulation<D>>(box<D>(nx * pitch, height, nz * pitch), c, s);
    Simulation<D>& sim = *run;
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int k = 0; k < nz; ++k)
    {
        for (int j = 0; j < ny; ++j)
        {
            for (int i = 0; i < nx; ++i)
            {
                const double r = radius * (1 + 0.05 * unit(random));
                const std::size_t g = sim.particles().size();
                sim.addGrain(vec<D>((i + 0.5 + 0.02 * unit(random)) * pitch, (j + 0.6) * pitch,
                                    (k + 0.5 + 0.02 * unit(random)) * pitch),
                             r, density);
                for (int a = 0; a < D; ++a)
                {
                    sim.particles().velocity[g][a] = 0.05 * unit(random); // [m/s]
                }
                if constexpr (D == 3)
                {
                    sim.particles().angularVelocity[g] =
                        Spin<D>(100 * unit(random), 100 * unit(random), 100 * unit(random));
                }
                else
                {
                    sim.particles().angularVelocity[g] = 100 * unit(random); // [1/s]
                }
            }
        }
    }
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    sim.keepLedger(path == Path::generalPairs);
    return run;
}

template <class Values> bool sameBits(const Values& a, const Values& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

} // namespace

template <class T> class FlatKernel : public ::testing::Test
{
};
TYPED_TEST_SUITE(FlatKernel, Dimensions);

TYPED_TEST(FlatKernel, GivesTheBitsOfTheGeneralLoops)
{
    constexpr int D = TypeParam::value;
    std::unique_ptr<Simulation<D>> runs[3] = {fallingBed<D>(Path::vectorised),
                                              fallingBed<D>(Path::generalPairs),
                                              fallingBed<D>(Path::generalPairsAndIntegrator)};
    const auto start = runs[0]->particles().position;
    std::size_t mostContacts = 0;
    double fewestNear = 1.0; // the smallest share of the list the flat kernel checked
    for (int step = 0; step < 25000; ++step)
    {
        for (auto& sim : runs)
        {
            sim->step();
        }
        mostContacts = std::max(mostContacts, runs[0]->contacts());
        fewestNear = std::min(fewestNear,
                              double(runs[0]->nearPairs()) / double(runs[0]->neighbours().pairs()));
    }
    // The kernel left out the pairs that could not touch, and found its near pairs again as the
    // grains moved, more often than the list was built.
    EXPECT_LT(fewestNear, 0.5);
    EXPECT_GT(runs[0]->nearPairBuilds(), 2 * runs[0]->neighbours().builds());
    // Enough contacts for several of the kernel's blocks of 256 pairs, so that a grain's row
    // spans two blocks somewhere.
    EXPECT_GT(mostContacts, 512u) << "after " << runs[0]->time() << " s";
    EXPECT_EQ(runs[2]->sleepingGrains(), 0u);
    const auto& p = runs[0]->particles();
    for (int k = 1; k < 3; ++k)
    {
        SCOPED_TRACE(k == 1 ? "general pair loop" : "general pair loop and listed integrator");
        const auto& q = runs[k]->particles();
        EXPECT_TRUE(sameBits(p.position, q.position));
        EXPECT_TRUE(sameBits(p.velocity, q.velocity));
        EXPECT_TRUE(sameBits(p.angularVelocity, q.angularVelocity));
        EXPECT_TRUE(sameBits(p.force, q.force));
        EXPECT_EQ(runs[0]->contacts(), runs[k]->contacts());
    }
    // and the grains did move: the check is not one of grains at rest
    double moved = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        moved = std::max(moved, (p.position[i] - start[i]).norm());
    }
    EXPECT_GT(moved, 2 * diameter);
}

// The flat wall loop (wallForcesFlat) against the general one, with both walls pressing: the
// lattice's top row starts in the top wall.
TYPED_TEST(FlatKernel, WallsGiveTheBitsOfTheGeneralLoop)
{
    constexpr int D = TypeParam::value;
    std::unique_ptr<Simulation<D>> runs[2] = {fallingBed<D>(Path::vectorised, true),
                                              fallingBed<D>(Path::generalPairs, true)};
    std::size_t mostOnTop = 0, mostOnBottom = 0;
    for (int step = 0; step < 5000; ++step)
    {
        for (auto& sim : runs)
        {
            sim->step();
        }
        std::size_t onWall[2] = {0, 0};
        for (int wall = 0; wall < 2; ++wall)
        {
            for (const auto& spring : runs[0]->wallShear(wall))
            {
                onWall[wall] += spring.squaredNorm() > 0.0;
            }
        }
        mostOnBottom = std::max(mostOnBottom, onWall[0]);
        mostOnTop = std::max(mostOnTop, onWall[1]);
    }
    EXPECT_GT(mostOnBottom, 2u);
    EXPECT_GT(mostOnTop, 10u);
    const auto& p = runs[0]->particles();
    const auto& q = runs[1]->particles();
    EXPECT_TRUE(sameBits(p.position, q.position));
    EXPECT_TRUE(sameBits(p.velocity, q.velocity));
    EXPECT_TRUE(sameBits(p.angularVelocity, q.angularVelocity));
    // The forces by value: without gravity, a grain with listed pairs but no contact keeps the
    // -0.0 of m g in the flat loop and gets +0.0 from the general loop's sum of its row.
    EXPECT_TRUE(p.force == q.force);
    EXPECT_TRUE(p.torque == q.torque);
    for (int wall = 0; wall < 2; ++wall)
    {
        EXPECT_TRUE(sameBits(runs[0]->wallShear(wall), runs[1]->wallShear(wall)));
    }
}
