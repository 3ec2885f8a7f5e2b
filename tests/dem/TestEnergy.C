// Without damping and friction the contact law is conservative: the total energy (kinetic,
// rotational, gravitational, elastic) of a bouncing packing stays constant over 1e5 steps.
#include "TestHelpers.H"

#include <gtest/gtest.h>
#include <random>

using namespace dem;
using namespace dem::test;

template <class T> class EnergyBalance : public ::testing::Test
{
};
TYPED_TEST_SUITE(EnergyBalance, Dimensions);

TYPED_TEST(EnergyBalance, IsConservedWithoutDampingOrFriction)
{
    constexpr int D = TypeParam::value;
    ContactParameters c;
    c.normalDampingRatio = 0.0;
    c.tangentialDampingRatio = 0.0;
    c.friction = 0.0;
    const double width = 6 * 1.005 * diameter; // 4 grains and a gap, periodic
    Simulation<D> sim(box<D>(width, 6 * diameter, width), c);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> speed(-1.0, 1.0); // [m/s]
    // A lattice of grains 0.005 d apart, the first layer on the floor, moving in random directions.
    for (int layer = 0; layer < 3; ++layer)
    {
        for (int col = 0; col < 4; ++col)
        {
            for (int row = 0; row < (D == 3 ? 4 : 1); ++row)
            {
                const auto i = sim.addGrain(vec<D>((col + 0.5) * 1.005 * diameter,
                                                   (1.005 * layer + 0.5) * diameter,
                                                   (row + 0.5) * 1.005 * diameter),
                                            radius, density);
                for (int a = 0; a < D; ++a)
                {
                    sim.particles().velocity[i][a] = speed(rng);
                }
            }
        }
    }
    // Velocity Verlet conserves a shadow energy; the measured one fluctuates during contacts by
    // O((omega dt)^2): 1e-4 at 0.05 of the limit, 5e-6 at 0.02, 4e-7 at 0.005 (docs/numerics.md).
    sim.setTimeStep(0.005 * sim.criticalTimeStep());
    const double e0 = sim.energy().total();
    double worst = 0.0;
    for (int block = 0; block < 100; ++block)
    {
        sim.run(1000);
        worst = std::max(worst, std::abs(sim.energy().total() - e0) / e0);
    }
    EXPECT_LT(worst, 1e-6);
    EXPECT_GT(sim.neighbours().builds(), 1u); // grains moved: the list was rebuilt on the way
}
