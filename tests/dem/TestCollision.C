// Head-on collision of two grains: restitution and contact duration against the analytic
// solution of the linear spring–dashpot, e = exp(-pi b / sqrt(1 - b^2)) and t_c = pi / omega_d.
#include "TestHelpers.H"

#include <gtest/gtest.h>

using namespace dem;
using namespace dem::test;

template <class T> class Collision : public ::testing::Test
{
};
TYPED_TEST_SUITE(Collision, Dimensions);

namespace
{
struct Outcome
{
    double restitution;
    double duration; // [s]
};

template <int D> Outcome collide(double beta)
{
    ContactParameters c;
    c.normalDampingRatio = beta;
    EngineSettings<D> s;
    s.gravity.setZero();
    Simulation<D> sim(box<D>(40 * diameter, 40 * diameter, 40 * diameter), c, s);
    const double v0 = 0.1; // [m/s] each grain, towards the other
    const double mid = 20 * diameter;
    sim.addGrain(vec<D>(mid - 0.51 * diameter, mid, mid), radius, density); // gap 0.02 d
    sim.addGrain(vec<D>(mid + 0.51 * diameter, mid, mid), radius, density);
    sim.particles().velocity[0][0] = v0;
    sim.particles().velocity[1][0] = -v0;

    const double mEff = 0.5 * grainMass();
    const double tc = contact::contactDuration(c.normalStiffness, mEff, beta);
    sim.setTimeStep(tc / 2000.0);
    long inContact = 0;
    bool touched = false;
    for (long step = 0; step < 1000000; ++step)
    {
        sim.step();
        const auto& x = sim.particles().position;
        const bool touching = (x[1] - x[0]).norm() < diameter;
        inContact += touching;
        touched = touched || touching;
        if (touched && !touching)
        {
            break;
        }
    }
    const auto& v = sim.particles().velocity;
    return {(v[1][0] - v[0][0]) / (2 * v0), inContact * sim.timeStep()};
}
} // namespace

TYPED_TEST(Collision, RestitutionAndDurationMatchTheDampedOscillator)
{
    constexpr int D = TypeParam::value;
    for (double beta : {0.05, 0.2, 0.5})
    {
        const Outcome o = collide<D>(beta);
        const double e = contact::restitutionCoefficient(beta);
        const double tc = contact::contactDuration(2e6, 0.5 * grainMass(), beta);
        EXPECT_NEAR(o.restitution / e, 1.0, 0.01) << "beta = " << beta;
        EXPECT_NEAR(o.duration / tc, 1.0, 0.01) << "beta = " << beta;
    }
}
