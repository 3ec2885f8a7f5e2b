// The stable time step: a step above it is refused with a message that gives the limit, and the
// stiffness scale moves the limit as 1/sqrt(scale).
#include "Error.H"
#include "TestHelpers.H"

#include <gtest/gtest.h>

using namespace dem;
using namespace dem::test;

template <class T> class TimeStep : public ::testing::Test
{
};
TYPED_TEST_SUITE(TimeStep, Dimensions);

namespace
{
template <int D> Simulation<D> pair(double stiffnessScale = 1.0)
{
    EngineSettings<D> s;
    s.stiffnessScale = stiffnessScale;
    Simulation<D> sim(box<D>(20 * diameter, 20 * diameter), ContactParameters{}, s);
    sim.addGrain(vec<D>(5 * diameter, radius, 5 * diameter), radius, density);
    sim.addGrain(vec<D>(6 * diameter, radius, 5 * diameter), radius, density);
    return sim;
}
} // namespace

TYPED_TEST(TimeStep, LimitFollowsTheTangentialModeOfTheLightestGrain)
{
    constexpr int D = TypeParam::value;
    auto sim = pair<D>();
    // kn = ks: the tangential mode (omega^2 = 7 ks / m) is the stiffest; beta = 0.2.
    const double omega = std::sqrt(7.0 * 2e6 / grainMass());
    const double expected = 2.0 / omega * (std::sqrt(1.04) - 0.2);
    EXPECT_NEAR(sim.criticalTimeStep() / expected, 1.0, 1e-12);
    EXPECT_NEAR(pair<D>(0.01).criticalTimeStep() / expected, 10.0, 1e-9);
}

TYPED_TEST(TimeStep, AStepAboveTheLimitIsRefusedWithTheLimitInTheMessage)
{
    constexpr int D = TypeParam::value;
    auto sim = pair<D>();
    const double limit = sim.criticalTimeStep();
    EXPECT_NO_THROW(sim.setTimeStep(0.99 * limit));
    try
    {
        sim.setTimeStep(1.01 * limit);
        FAIL() << "a time step above the stable limit was accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.key(), "deltaT");
        const std::string what = e.what();
        EXPECT_NE(what.find("stable limit"), std::string::npos) << what;
        std::ostringstream limitText;
        limitText << limit;
        EXPECT_NE(what.find(limitText.str()), std::string::npos) << what;
    }
}

TYPED_TEST(TimeStep, AGrainAddedLaterIsCheckedBeforeTheNextStep)
{
    constexpr int D = TypeParam::value;
    auto sim = pair<D>();
    sim.setTimeStep(0.9 * sim.criticalTimeStep());
    sim.addGrain(vec<D>(10 * diameter, 5 * diameter, 5 * diameter), 0.25 * radius, density);
    EXPECT_THROW(sim.step(), InputError); // the small grain lowers the limit
}

TYPED_TEST(TimeStep, ANonFiniteGrainStopsTheRunNamingIt)
{
    constexpr int D = TypeParam::value;
    auto sim = pair<D>();
    sim.setTimeStep(0.5 * sim.criticalTimeStep());
    sim.run(10);
    sim.particles().velocity[1][0] = std::nan("");
    try
    {
        sim.run(5);
        FAIL() << "a NaN velocity went unnoticed";
    }
    catch (const NumericalError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("grain " + std::to_string(sim.particles().id[1])), std::string::npos)
            << what;
        EXPECT_NE(what.find("non-finite"), std::string::npos) << what;
        EXPECT_LE(sim.steps(), 11); // caught at the step it appeared
    }
}
