// Coulomb friction with the wall: a sliding grain decelerates at mu g; on an incline with large
// mu a sphere rolls without slipping at (5/7) g sin(theta).
#include "TestHelpers.H"

#include <gtest/gtest.h>

using namespace dem;
using namespace dem::test;

template <class T> class Friction : public ::testing::Test
{
};
TYPED_TEST_SUITE(Friction, Dimensions);

namespace
{
// A grain resting on the floor at its equilibrium overlap m g / kn.
template <int D> Simulation<D> grainOnFloor(const ContactParameters& c, const EngineSettings<D>& s)
{
    Simulation<D> sim(box<D>(20 * diameter, 10 * diameter), c, s);
    const double sink = -grainMass() * s.gravity[verticalAxis] / c.normalStiffness;
    sim.addGrain(vec<D>(10 * diameter, radius - sink, 10 * diameter), radius, density);
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    return sim;
}
} // namespace

TYPED_TEST(Friction, SlidingGrainDeceleratesAtMuG)
{
    constexpr int D = TypeParam::value;
    ContactParameters c; // Table 1: mu = 0.3
    auto sim = grainOnFloor<D>(c, EngineSettings<D>{});
    const double v0 = 0.1; // [m/s]
    sim.particles().velocity[0][0] = v0;
    // Sliding lasts until v = r omega, at v = 5/7 v0 after t = 2 v0 / (7 mu g) = 9.7 ms.
    sim.run(static_cast<long>(1e-3 / sim.timeStep()));
    const double t1 = sim.time(), v1 = sim.particles().velocity[0][0];
    sim.run(static_cast<long>(4e-3 / sim.timeStep()));
    const double t2 = sim.time(), v2 = sim.particles().velocity[0][0];
    const double deceleration = (v1 - v2) / (t2 - t1);
    EXPECT_NEAR(deceleration / (0.3 * 9.81), 1.0, 0.01);
}

TYPED_TEST(Friction, SphereRollsDownAnInclineAtFiveSeventhsGSinTheta)
{
    constexpr int D = TypeParam::value;
    ContactParameters c;
    c.friction = 1.0; // rolling needs mu >= (2/7) tan(theta) = 0.10
    EngineSettings<D> s;
    const double theta = 20.0 * M_PI / 180.0;
    s.gravity.setZero();
    s.gravity[0] = 9.81 * std::sin(theta);
    s.gravity[verticalAxis] = -9.81 * std::cos(theta);
    auto sim = grainOnFloor<D>(c, s);
    sim.run(static_cast<long>(2e-3 / sim.timeStep()));
    const double acceleration = sim.particles().velocity[0][0] / sim.time();
    EXPECT_NEAR(acceleration / (5.0 / 7.0 * 9.81 * std::sin(theta)), 1.0, 0.01);
    // No slip: the contact point is at rest, v = r omega.
    const auto& w = sim.particles().angularVelocity[0];
    double spin;
    if constexpr (D == 2)
    {
        spin = -w;
    }
    else
    {
        spin = -w[2];
    }
    EXPECT_NEAR(spin * radius / sim.particles().velocity[0][0], 1.0, 0.01);
}
