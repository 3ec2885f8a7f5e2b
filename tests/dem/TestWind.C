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

TYPED_TEST(WindTest, LiftActsInTheLogLawsShearOnTheExposedGrains)
{
    // A held grain on a held one: the exposed top grain feels the drag of the log law's wind at
    // its centre and, with wind/liftModel saffmanMei, the shear lift in that wind's shear
    // u* / (kappa (y - y0)) there; the drag is unchanged by the lift.
    constexpr int D = TypeParam::value;
    const LogLawWind wind{0.3, 0.4, diameter / 30.0, 0.0};
    auto topForce = [&](const LiftModel& model)
    {
        EngineSettings<D> s;
        s.gravity.setZero();
        Simulation<D> sim(box<D>(10 * diameter, 20 * diameter, 10 * diameter), ContactParameters{},
                          s);
        sim.addGrain(vec<D>(5 * diameter, radius, 5 * diameter), radius, density);
        const auto top =
            sim.addGrain(vec<D>(5 * diameter, 3 * radius, 5 * diameter), radius, density);
        sim.fixGrain(0);
        sim.fixGrain(top);
        WindDrag<D> hook(wind, FluidProperties{}, 0.05 * diameter, 1, sim.box());
        hook.setLift(model);
        sim.addForceHook([&](Simulation<D>& sm) { hook.apply(sm); });
        sim.setTimeStep(0.2 * sim.criticalTimeStep());
        sim.step();
        return Vec<D>(sim.particles().force[top]);
    };
    const Vec<D> withoutLift = topForce(NoLift{}), withLift = topForce(SaffmanMei{});
    const FluidProperties f;
    const double y = 3 * radius, u = wind.velocity(y), shear = wind.shear(y);
    EXPECT_NEAR(shear, 0.3 / (0.4 * y), 1e-9 * shear);
    const double re = diameter * u / f.kinematicViscosity, beta = diameter * shear / (2 * u);
    const double expected = 1.615 * f.density * std::sqrt(f.kinematicViscosity) * diameter *
                            diameter * std::sqrt(shear) * u * SaffmanMei::correction(re, beta);
    EXPECT_NEAR(withLift[verticalAxis] / expected, 1.0, 1e-9);
    EXPECT_EQ(withoutLift[verticalAxis], 0.0);
    EXPECT_EQ(withLift[0], withoutLift[0]);
    // zeng: the bed grain (not entrained) feels the wall's lift at its slip, the log law's u
    const Vec<D> wall = topForce(ZengWall{});
    const double zeng =
        0.5 * f.density * u * u * M_PI * diameter * diameter / 4.0 * ZengWall::coefficient(re);
    EXPECT_NEAR(wall[verticalAxis] / zeng, 1.0, 1e-9);
    EXPECT_EQ(wall[0], withoutLift[0]);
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

TYPED_TEST(WindTest, AGrainInFlightShadesNoBedGrain)
{
    // A held bed grain and, one diameter above it (not touching), a held grain over it: in the
    // bed the upper grain hides the lower one; airborne it does not, and both feel the wind;
    // landed it is in the bed again and hides it.
    constexpr int D = TypeParam::value;
    EngineSettings<D> s;
    s.gravity.setZero();
    Simulation<D> sim(box<D>(10 * diameter, 20 * diameter, 10 * diameter), ContactParameters{}, s);
    const auto bed = sim.addGrain(vec<D>(5 * diameter, radius, 5 * diameter), radius, density);
    const auto over = sim.addGrain(vec<D>(5 * diameter, 4 * radius, 5 * diameter), radius, density);
    sim.fixGrain(bed);
    sim.fixGrain(over);
    const LogLawWind wind{0.5, 0.4, diameter / 30.0, 0.0};
    WindDrag<D> hook(wind, FluidProperties{}, 0.05 * diameter, 1, sim.box());
    sim.addForceHook([&](Simulation<D>& sm) { hook.apply(sm); });
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    auto& p = sim.particles();
    const FluidProperties f;
    const double u = wind.velocity(radius);
    const double bedDrag = grainMass() * u / drag::relaxationTime(density, diameter, f) *
                           drag::schillerNaumann(diameter * u / f.kinematicViscosity);
    for (const std::uint8_t flight : {Flight::inBed, Flight::airborne, Flight::landed})
    {
        p.entrained[over] = flight;
        sim.step();
        const bool shaded = flight != Flight::airborne;
        EXPECT_EQ(p.exposure[bed], shaded ? 0.0 : 1.0) << "flight " << int(flight);
        EXPECT_NEAR(p.force[bed][0], shaded ? 0.0 : bedDrag, 1e-9 * bedDrag)
            << "flight " << int(flight);
        EXPECT_GT(p.force[over][0], bedDrag) << "flight " << int(flight); // higher: more wind
    }
}

TYPED_TEST(WindTest, AGrainThatComesToRestIsInTheBedAgainAndRecordedOnce)
{
    // A scripted grain (held, moving at its set velocity) under gravity: it takes off through
    // the surface (recorded, airborne); at rest it has landed, wherever it is; moving again
    // above the surface it is airborne again without a second record. At rest means |v| and
    // |omega| r at most 0.1 sqrt(g d).
    constexpr int D = TypeParam::value;
    EngineSettings<D> s;
    Simulation<D> sim(box<D>(10 * diameter, 40 * diameter, 10 * diameter), ContactParameters{}, s);
    const double surface = 10 * diameter;
    sim.addGrain(vec<D>(5 * diameter, surface - radius, 5 * diameter), radius, density);
    sim.fixGrain(0);
    auto& p = sim.particles();
    p.velocity[0][verticalAxis] = 0.1;
    sim.setTimeStep(0.5 * sim.criticalTimeStep());
    EntrainmentMonitor<D> monitor(surface);
    const double rest = 0.1 * std::sqrt(s.gravity.norm() * diameter);
    auto advance = [&](double duration)
    {
        const double end = sim.time() + duration;
        while (sim.time() < end)
        {
            sim.step();
            monitor.check(sim);
        }
    };
    advance(2 * diameter / 0.1);
    ASSERT_EQ(monitor.events().size(), 1u);
    EXPECT_EQ(p.entrained[0], Flight::airborne);
    p.velocity[0][verticalAxis] = 1.01 * rest; // slow, but not at rest
    advance(10 * sim.timeStep());
    EXPECT_EQ(p.entrained[0], Flight::airborne);
    p.velocity[0][verticalAxis] = 0.99 * rest; // at rest, above the surface
    advance(10 * sim.timeStep());
    EXPECT_EQ(p.entrained[0], Flight::landed);
    p.velocity[0][verticalAxis] = 0.0;
    p.angularVelocity[0] = Space<D>::zeroSpin();
    if constexpr (D == 2)
    {
        p.angularVelocity[0] = 1.01 * rest / radius; // spinning in place is not at rest
    }
    else
    {
        p.angularVelocity[0][2] = 1.01 * rest / radius;
    }
    advance(10 * sim.timeStep());
    EXPECT_EQ(p.entrained[0], Flight::airborne);
    EXPECT_EQ(monitor.events().size(), 1u); // off again: recorded once
    p.angularVelocity[0] = Space<D>::zeroSpin();
    advance(10 * sim.timeStep());
    EXPECT_EQ(p.entrained[0], Flight::landed);
    p.velocity[0][verticalAxis] = -0.2; // falls back into the bed and rises out of it again
    advance(diameter / 0.2);
    p.velocity[0][verticalAxis] = 0.2;
    advance(2 * diameter / 0.2);
    EXPECT_EQ(p.entrained[0], Flight::airborne);
    EXPECT_EQ(monitor.events().size(), 1u);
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

namespace
{
// A row of n fixed grains at rest in a box Lx = 20 d (Lz = 4 d in 3D), no gravity, 2 d apart so
// that each owns its own columns (all exposed), at the heights (2 + 0.37 k) d above the zero
// plane y = 0.
template <int D> Simulation<D> rowOfGrains(int n, double lx = 20 * diameter)
{
    EngineSettings<D> s;
    s.gravity.setZero();
    Simulation<D> sim(box<D>(lx, 40 * diameter, 4 * diameter), ContactParameters{}, s);
    for (int k = 0; k < n; ++k)
    {
        sim.addGrain(vec<D>((1 + 2 * k) * diameter, (2 + 0.37 * k) * diameter, 2 * diameter),
                     radius, density);
        sim.fixGrain(k);
    }
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    return sim;
}

template <int D> double planArea(const Box<D>& b)
{
    return D == 2 ? b.length[0] * diameter : b.length[0] * b.length[D - 1];
}

DragPartition partition(double grainShare)
{
    return DragPartition::read(
        MapCoefficients("wind/dragPartitionCoeffs").set("grainShare", grainShare));
}

// [N] Schiller–Naumann drag on a grain at rest in the wind u [m/s] (paper eq. 3-4)
double dragAtRest(double u)
{
    const FluidProperties f;
    return grainMass() * u / drag::relaxationTime(density, diameter, f) *
           drag::schillerNaumann(diameter * u / f.kinematicViscosity);
}
} // namespace

// Drag partition (models/profile/DragPartition.H): the exposed grains of a bed at rest carry
// grainShare rho u*^2 A between them, to round-off, in the nonlinear range of Schiller–Naumann
// (Re 3-6 at the solution).
TYPED_TEST(WindTest, DragPartitionBedGrainsCarryTheStressOfTheAir)
{
    constexpr int D = TypeParam::value;
    const int n = 10;
    const LogLawWind wind{0.5, 0.4, diameter / 30.0, 0.0};
    const FluidProperties fluid;
    for (const double share : {1.0, 0.5})
    {
        auto sim = rowOfGrains<D>(n);
        const double area = planArea(sim.box());
        WindDrag<D> dragHook(wind, fluid, 0.1 * diameter, 10, sim.box());
        dragHook.setProfile(partition(share), area);
        sim.addForceHook([&](Simulation<D>& s) { dragHook.apply(s); });
        sim.step();
        const auto& p = sim.particles();
        double sum = 0.0, logLaw = 0.0, largestRe = 0.0, smallestRe = HUGE_VAL;
        const double factor = dragHook.partitionFactor();
        for (int k = 0; k < n; ++k)
        {
            ASSERT_GT(p.exposure[k], 0.0);
            sum += p.force[k][0];
            const double u = wind.velocity(p.position[k][verticalAxis]);
            logLaw += dragAtRest(u);
            // each grain feels the drag of s u_log at its centre
            EXPECT_NEAR(p.force[k][0] / dragAtRest(factor * u), 1.0, 1e-13);
            EXPECT_EQ(p.force[k][verticalAxis], 0.0);
            const double re = diameter * factor * u / fluid.kinematicViscosity;
            largestRe = std::max(largestRe, re);
            smallestRe = std::min(smallestRe, re);
        }
        const double target = share * fluid.density * wind.uStar * wind.uStar * area;
        EXPECT_GT(logLaw, 2 * target);         // the paper's drag takes more than the air gives ...
        EXPECT_NEAR(sum / target, 1.0, 1e-12); // ... the partitioned drag exactly what it gives
        EXPECT_GT(smallestRe, 1.0);            // (above Schiller–Naumann's step at Re = 1)
        EXPECT_NEAR(dragHook.lastPartition().logLawDrag / logLaw, 1.0, 1e-12);
        EXPECT_EQ(dragHook.firstPartition().factor, factor);
        EXPECT_LT(dragHook.lastPartition().evaluations, 20);
        std::cout << "    " << D << "D, grain share " << share << ": s = " << factor << ", log law "
                  << logLaw / target << " of the target, sum - target " << sum / target - 1
                  << " relative, Re " << smallestRe << " to " << largestRe << ", "
                  << dragHook.lastPartition().evaluations << " evaluations\n";
    }
}

// When the log law's own drag of the exposed grains is below grainShare rho u*^2 A (one grain
// under a wide box), s = 1: the grain feels the log law.
TYPED_TEST(WindTest, DragPartitionLeavesTheLogLawWhenItCarriesLessThanTheAir)
{
    constexpr int D = TypeParam::value;
    const LogLawWind wind{0.5, 0.4, diameter / 30.0, 0.0};
    auto sim = rowOfGrains<D>(1, 200 * diameter);
    const double area = planArea(sim.box());
    WindDrag<D> dragHook(wind, FluidProperties{}, 0.1 * diameter, 10, sim.box());
    dragHook.setProfile(partition(1.0), area);
    sim.addForceHook([&](Simulation<D>& s) { dragHook.apply(s); });
    sim.step();
    const double logLaw = dragAtRest(wind.velocity(sim.particles().position[0][verticalAxis]));
    const double target = FluidProperties{}.density * wind.uStar * wind.uStar * area;
    EXPECT_LT(logLaw, target);
    EXPECT_EQ(dragHook.partitionFactor(), 1.0);
    EXPECT_NEAR(sim.particles().force[0][0] / logLaw, 1.0, 1e-13);
}

// An entrained grain flies above the roughness layer: it feels the unreduced log law at its
// height, and it is not counted in the bed's balance.
TYPED_TEST(WindTest, DragPartitionLeavesEntrainedGrainsInTheFullLogLaw)
{
    constexpr int D = TypeParam::value;
    const int n = 10;
    const LogLawWind wind{0.5, 0.4, diameter / 30.0, 0.0};
    auto sim = rowOfGrains<D>(n);
    const auto flying =
        sim.addGrain(vec<D>(4 * diameter, 12 * diameter, 2 * diameter), radius, density);
    sim.fixGrain(flying);
    sim.particles().entrained[flying] = 1;
    const double area = planArea(sim.box());
    WindDrag<D> dragHook(wind, FluidProperties{}, 0.1 * diameter, 10, sim.box());
    dragHook.setProfile(partition(1.0), area);
    sim.addForceHook([&](Simulation<D>& s) { dragHook.apply(s); });
    sim.step();
    const auto& p = sim.particles();
    const double full = dragAtRest(wind.velocity(12 * diameter));
    EXPECT_LT(dragHook.partitionFactor(), 0.5);
    EXPECT_NEAR(p.force[flying][0] / full, 1.0, 1e-13);
    double bed = 0.0;
    for (int k = 0; k < n; ++k)
    {
        bed += p.force[k][0];
    }
    const double target = FluidProperties{}.density * wind.uStar * wind.uStar * area;
    EXPECT_NEAR(bed / target, 1.0, 1e-12);
}

// logLaw, the default, is the paper's wind: the same forces as a drag without a profile set.
TYPED_TEST(WindTest, LogLawProfileIsThePapersWind)
{
    constexpr int D = TypeParam::value;
    const LogLawWind wind{0.5, 0.4, diameter / 30.0, 0.0};
    auto plain = rowOfGrains<D>(10);
    auto logLaw = rowOfGrains<D>(10);
    WindDrag<D> plainHook(wind, FluidProperties{}, 0.1 * diameter, 10, plain.box());
    WindDrag<D> logLawHook(wind, FluidProperties{}, 0.1 * diameter, 10, logLaw.box());
    logLawHook.setProfile(LogLaw{}, planArea(logLaw.box()));
    plain.addForceHook([&](Simulation<D>& s) { plainHook.apply(s); });
    logLaw.addForceHook([&](Simulation<D>& s) { logLawHook.apply(s); });
    plain.step();
    logLaw.step();
    EXPECT_EQ(logLawHook.partitionFactor(), 1.0);
    for (int k = 0; k < 10; ++k)
    {
        EXPECT_EQ(plain.particles().force[k][0], logLaw.particles().force[k][0]);
        const double u = wind.velocity(plain.particles().position[k][verticalAxis]);
        EXPECT_NEAR(plain.particles().force[k][0] / dragAtRest(u), 1.0, 1e-13);
    }
}

// The solve itself, on sums of known shape: a linear one (Stokes drag: exact in one step), a
// power law between 1 and 1.687, and a sum with a step (the root lies in the step).
TEST(DragPartitionSolve, FindsTheFactorOfKnownSums)
{
    const auto linear = DragPartition::solve([](double s) { return 8.0 * s; }, 2.0);
    EXPECT_NEAR(linear.factor, 0.25, 1e-15);
    EXPECT_EQ(linear.logLawDrag, 8.0);
    EXPECT_NEAR(linear.drag, 2.0, 2e-14);
    auto power = [](double s) { return 3.0 * s + 5.0 * std::pow(s, 1.687); };
    for (double target : {1e-6, 0.1, 2.0, 7.9})
    {
        const auto r = DragPartition::solve(power, target);
        EXPECT_NEAR(r.drag / target, 1.0, 1e-14) << target;
        EXPECT_NEAR(power(r.factor) / target, 1.0, 1e-14) << target;
        EXPECT_LT(r.evaluations, 12) << target;
    }
    EXPECT_EQ(DragPartition::solve(power, 8.0).factor, 1.0);  // the sum at s = 1 is 8
    EXPECT_EQ(DragPartition::solve(power, 20.0).factor, 1.0); // below the target: s = 1
    EXPECT_EQ(DragPartition::solve(power, 0.0).factor, 1.0);  // no wind
    // a step from 1 to 1.15 at s = 0.5 (Schiller–Naumann's at Re = 1): a target inside it
    const auto step = [](double s) { return s * (s < 0.5 ? 1.0 : 1.15); };
    const auto r = DragPartition::solve(step, 0.52);
    EXPECT_NEAR(r.factor, 0.5, 1e-13);
    EXPECT_LT(r.evaluations, 205);
}

TEST(DragPartitionCoefficients, GrainShareIsOneByDefaultAndInZeroToOne)
{
    EXPECT_EQ(DragPartition::read(MapCoefficients("wind/dragPartitionCoeffs")).grainShare(), 1.0);
    EXPECT_EQ(partition(0.3).grainShare(), 0.3);
    for (double bad : {0.0, -0.1, 1.0 + 1e-12})
    {
        try
        {
            partition(bad);
            FAIL() << "grainShare " << bad << " accepted";
        }
        catch (const InputError& e)
        {
            EXPECT_EQ(e.key(), "wind/dragPartitionCoeffs/grainShare");
            EXPECT_NE(std::string(e.what()).find("(0, 1]"), std::string::npos) << e.what();
        }
    }
    EXPECT_EQ(WindProfiles::keysOf("dragPartition"), std::vector<std::string>{"grainShare"});
    EXPECT_TRUE(WindProfiles::keysOf("logLaw").empty());
}
