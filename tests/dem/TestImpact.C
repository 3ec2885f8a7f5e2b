// A grain launched at 10 m/s into a layer of grains on the floor: it does not tunnel through the
// grains or the wall, the deepest overlap stays a small fraction of a diameter, and the collision
// does not create energy — at full stiffness and at the softest stiffness scale, in 2D and 3D.
#include "TestHelpers.H"

#include <gtest/gtest.h>

using namespace dem;
using namespace dem::test;

template <class T> class Impact : public ::testing::Test
{
};
TYPED_TEST_SUITE(Impact, Dimensions);

TYPED_TEST(Impact, FastGrainDoesNotTunnel)
{
    constexpr int D = TypeParam::value;
    for (double scale : {1.0, 1e-3})
    {
        EngineSettings<D> s;
        s.stiffnessScale = scale;
        const double width = 10 * diameter;
        Simulation<D> sim(box<D>(width, 40 * diameter, width), ContactParameters{}, s);
        // A touching layer on the floor (a square lattice in 3D).
        for (int a = 0; a < 10; ++a)
        {
            for (int b = 0; b < (D == 3 ? 10 : 1); ++b)
            {
                sim.addGrain(vec<D>((a + 0.5) * diameter, radius, (b + 0.5) * diameter), radius,
                             density);
            }
        }
        const std::size_t fast =
            sim.addGrain(vec<D>(5 * diameter, 3 * diameter, 5 * diameter), radius, density);
        sim.particles().velocity[fast][verticalAxis] = -10.0; // [m/s]
        sim.setTimeStep(0.2 * sim.criticalTimeStep());
        const double before = sim.energy().total();
        double lowest = HUGE_VAL, deepest = 0.0;
        const double layerTop = diameter;
        for (long step = 0; step < 200000 && sim.time() < 2e-3; ++step)
        {
            sim.step();
            const auto& p = sim.particles();
            lowest = std::min(lowest, p.position[fast][verticalAxis]);
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                ASSERT_TRUE(p.position[i].allFinite());
                ASSERT_GT(p.position[i][verticalAxis], 0.0)
                    << "grain " << i << " went through the floor";
                if (i != fast)
                {
                    const double gap =
                        sim.box().minimumImage(p.position[fast], p.position[i]).norm();
                    deepest = std::max(deepest, diameter - gap);
                }
            }
        }
        // It stays above the layer's centres (it never passes between or through them) ...
        EXPECT_GT(lowest, radius + 0.5 * radius) << "scale " << scale;
        EXPECT_GT(lowest, layerTop - 0.5 * diameter);
        // ... the deepest overlap is small: v sqrt(m_eff/k) at impact, 0.004 d at full stiffness
        EXPECT_LT(deepest, (scale == 1.0 ? 0.01 : 0.2) * diameter) << "scale " << scale;
        // ... and the damped collisions lose energy.
        EXPECT_LT(sim.energy().total(), before) << "scale " << scale;
    }
}
