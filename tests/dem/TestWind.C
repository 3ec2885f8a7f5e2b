// Prescribed wind and drag: the log law, a free grain relaxing to the wind (Stokes and
// Schiller–Naumann regimes), drag only on exposed grains, and take-off detection.
#include "Entrainment.H"
#include "TestHelpers.H"

#include <gtest/gtest.h>

using namespace dem;
using namespace dem::test;

template <class T> class WindTest : public ::testing::Test
{
};
TYPED_TEST_SUITE(WindTest, Dimensions);

TEST(LogLaw, ValueAtGivenHeightsAndZeroBelowTheRoughness)
{
    LogLawWind w{0.3, 0.4, diameter / 30.0, 0.002};
    EXPECT_NEAR(w.velocity(0.002 + w.roughness * std::exp(1.0)), 0.3 / 0.4, 1e-12);
    EXPECT_NEAR(w.velocity(0.002 + 0.01), 0.3 / 0.4 * std::log(0.01 / w.roughness), 1e-12);
    EXPECT_EQ(w.velocity(0.002 + w.roughness), 0.0);
    EXPECT_EQ(w.velocity(0.002 + 0.5 * w.roughness), 0.0);
    EXPECT_EQ(w.velocity(0.001), 0.0);
}

TEST(Drag, RelaxationTimeOfTable1)
{
    // DESIGN §4: T_p = 2650 (2e-4)^2 / (18 1.225 1.5e-5) = 0.32 s.
    EXPECT_NEAR(drag::relaxationTime(2650, 200e-6, FluidProperties{}), 0.3205, 1e-4);
    EXPECT_EQ(drag::schillerNaumann(0.5), 1.0);
    EXPECT_NEAR(drag::schillerNaumann(10.0), 1.0 + 0.15 * std::pow(10.0, 0.687), 1e-12);
}

namespace
{
// A lone grain (always exposed) at a fixed height without gravity: the wind it sees is uniform.
template <int D> Simulation<D> loneGrain(double windSpeed, LogLawWind& wind)
{
    EngineSettings<D> s;
    s.gravity.setZero();
    s.stiffnessScale = 1e-6; // no contacts: only to allow a long step
    Simulation<D> sim(box<D>(20 * diameter, 40 * diameter, 20 * diameter), ContactParameters{}, s);
    sim.addGrain(vec<D>(10 * diameter, 20 * diameter, 10 * diameter), radius, density);
    wind = LogLawWind{0.1, 0.4, diameter / 30.0, 0.0};
    wind.uStar = windSpeed * wind.kappa / std::log(20 * diameter / wind.roughness);
    return sim;
}
} // namespace

TYPED_TEST(WindTest, StokesGrainRelaxesExponentiallyWithTp)
{
    constexpr int D = TypeParam::value;
    LogLawWind wind;
    const double u = 0.02; // [m/s] Re = d u / nu = 0.27 < 1
    auto sim = loneGrain<D>(u, wind);
    WindDrag<D> dragHook(wind, FluidProperties{}, 0.1 * diameter, 1, sim.box());
    sim.addForceHook([&](Simulation<D>& s) { dragHook.apply(s); });
    const double tp = drag::relaxationTime(density, diameter, FluidProperties{});
    sim.setTimeStep(std::min(0.5 * sim.criticalTimeStep(), tp / 20000));
    for (double t : {0.5 * tp, tp, 2 * tp})
    {
        sim.run(static_cast<long>(std::round((t - sim.time()) / sim.timeStep())));
        const double v = sim.particles().velocity[0][0];
        const double fitted = -sim.time() / std::log(1.0 - v / u);
        EXPECT_NEAR(fitted / tp, 1.0, 0.005) << "at t = " << sim.time();
    }
    EXPECT_NEAR(sim.particles().velocity[0][verticalAxis], 0.0, 1e-15);
}

TYPED_TEST(WindTest, SchillerNaumannGrainFollowsTheODE)
{
    constexpr int D = TypeParam::value;
    LogLawWind wind;
    const double u = 3.0; // [m/s] Re up to 40
    auto sim = loneGrain<D>(u, wind);
    WindDrag<D> dragHook(wind, FluidProperties{}, 0.1 * diameter, 1, sim.box());
    sim.addForceHook([&](Simulation<D>& s) { dragHook.apply(s); });
    const FluidProperties f;
    const double tp = drag::relaxationTime(density, diameter, f);
    sim.setTimeStep(std::min(0.5 * sim.criticalTimeStep(), tp / 20000));
    // Independent reference: RK4 of dv/dt = (u - v) f(Re) / T_p with a fine step.
    auto rhs = [&](double v) {
        return (u - v) / tp *
               drag::schillerNaumann(diameter * std::abs(u - v) / f.kinematicViscosity);
    };
    double v = 0.0, t = 0.0;
    const double h = tp / 1e5;
    for (double target : {0.2 * tp, tp})
    {
        while (t < target - 0.5 * h)
        {
            const double k1 = rhs(v), k2 = rhs(v + 0.5 * h * k1), k3 = rhs(v + 0.5 * h * k2),
                         k4 = rhs(v + h * k3);
            v += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
            t += h;
        }
        sim.run(static_cast<long>(std::round((target - sim.time()) / sim.timeStep())));
        EXPECT_NEAR(sim.particles().velocity[0][0] / v, 1.0, 0.005) << "at t = " << t;
    }
}

TYPED_TEST(WindTest, OnlyExposedGrainsFeelTheWind)
{
    constexpr int D = TypeParam::value;
    EngineSettings<D> s;
    s.gravity.setZero();
    Simulation<D> sim(box<D>(10 * diameter, 20 * diameter, 10 * diameter), ContactParameters{}, s);
    // A grain buried under a lid, and a stack of two: the top one is exposed.
    const auto buried = sim.addGrain(vec<D>(2 * diameter, radius, 2 * diameter), radius, density);
    for (int a = -1; a <= 1; ++a)
    {
        for (int b = (D == 3 ? -1 : 0); b <= (D == 3 ? 1 : 0); ++b)
        {
            sim.addGrain(vec<D>((2 + 0.9 * a) * diameter, 3 * radius, (2 + 0.9 * b) * diameter),
                         radius, density);
        }
    }
    const auto base = sim.addGrain(vec<D>(7 * diameter, radius, 7 * diameter), radius, density);
    const auto top = sim.addGrain(vec<D>(7 * diameter, 3 * radius, 7 * diameter), radius, density);
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
    {
        sim.fixGrain(i); // hold them where they are; only the force matters here
    }
    const LogLawWind wind{0.5, 0.4, diameter / 30.0, 0.0};
    WindDrag<D> dragHook(wind, FluidProperties{}, 0.05 * diameter, 1, sim.box());
    sim.addForceHook([&](Simulation<D>& sm) { dragHook.apply(sm); });
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    sim.step();
    const auto& p = sim.particles();
    const FluidProperties f;
    const double u = wind.velocity(3 * radius);
    const double expected = grainMass() * u / drag::relaxationTime(density, diameter, f) *
                            drag::schillerNaumann(diameter * u / f.kinematicViscosity);
    EXPECT_EQ(sim.particles().exposure[buried], 0.0);
    EXPECT_EQ(sim.particles().exposure[base], 0.0);
    EXPECT_NEAR(p.force[top][0] / expected, 1.0, 1e-9); // full drag (grains do not touch)
    EXPECT_NEAR(p.force[buried][0], 0.0, 1e-12 * expected);
    EXPECT_NEAR(p.force[base][0], 0.0, 1e-12 * expected);
}

TYPED_TEST(WindTest, TakeoffIsRecordedOnceWithItsSpeedAndAngle)
{
    constexpr int D = TypeParam::value;
    EngineSettings<D> s;
    s.gravity.setZero();
    Simulation<D> sim(box<D>(10 * diameter, 40 * diameter, 10 * diameter), ContactParameters{}, s);
    const double surface = 10 * diameter;
    sim.addGrain(vec<D>(5 * diameter, surface - radius, 5 * diameter), radius, density);
    sim.fixGrain(0); // a scripted trajectory: constant velocity (u, w) = (0.3, 0.1) m/s
    sim.particles().velocity[0][0] = 0.3;
    sim.particles().velocity[0][verticalAxis] = 0.1;
    sim.setTimeStep(0.5 * sim.criticalTimeStep());
    EntrainmentMonitor<D> monitor(surface);
    // Its bottom (y - r), at surface - d, crosses the surface after rising by d: at t = d / w.
    const double crossing = diameter / 0.1;
    while (sim.time() < 2 * crossing)
    {
        sim.step();
        monitor.check(sim);
    }
    ASSERT_EQ(monitor.events().size(), 1u);
    const auto& e = monitor.events()[0];
    EXPECT_NEAR(e.time, crossing, 1.01 * sim.timeStep());
    EXPECT_NEAR(e.speed, std::sqrt(0.3 * 0.3 + 0.1 * 0.1), 1e-12);
    EXPECT_NEAR(e.angleDeg, std::atan2(0.1, 0.3) * 180 / M_PI, 1e-9);
    EXPECT_EQ(e.id, sim.particles().id[0]);
}

TYPED_TEST(WindTest, FreeGrainsOnlyCountsABondedGrainOnceItsBondIsBroken)
{
    constexpr int D = TypeParam::value;
    EngineSettings<D> s;
    s.gravity.setZero();
    for (const bool freeOnly : {false, true})
    {
        Simulation<D> sim(box<D>(10 * diameter, 40 * diameter, 10 * diameter), ContactParameters{},
                          s);
        const double surface = 10 * diameter;
        // two touching grains, bonded, rising together at 0.1 m/s (scripted)
        for (int k = 0; k < 2; ++k)
        {
            sim.addGrain(
                vec<D>((4 + 2 * radius / diameter * k) * diameter, surface - radius, 5 * diameter),
                radius, density);
            sim.fixGrain(k);
            sim.particles().velocity[k][verticalAxis] = 0.1;
        }
        sim.setBondModel(BondParameters{});
        sim.addBond(0, 1, 0.1 * radius, 4e4, 4e4);
        sim.setTimeStep(0.5 * sim.criticalTimeStep());
        EntrainmentMonitor<D> monitor(surface, freeOnly);
        const double crossing = diameter / 0.1;
        while (sim.time() < 2 * crossing)
        {
            sim.step();
            monitor.check(sim);
        }
        EXPECT_EQ(monitor.events().size(), freeOnly ? 0u : 2u) << "freeGrainsOnly " << freeOnly;
        sim.bonds()[0].broken = true; // (as the bond law breaks it)
        sim.step();
        monitor.check(sim);
        ASSERT_EQ(monitor.events().size(), 2u) << "freeGrainsOnly " << freeOnly;
        if (freeOnly)
        {
            EXPECT_GT(monitor.events()[0].time, 2 * crossing); // recorded at the break
        }
    }
}
