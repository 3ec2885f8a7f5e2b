// Sleeping grains (SleepSettings, docs/numerics.md): a calm bed falls asleep and stays where the
// awake bed is, a grain dropped on it wakes its neighbours and bounces as on the awake bed, a
// broken bond wakes its grains, a restart wakes every grain without changing the answer, and the
// settings are checked.
#include "Bed.H"
#include "BedFile.H"
#include "Entrainment.H"
#include "Error.H"
#include "TestHelpers.H"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <unistd.h>

using namespace dem;
using namespace dem::test;

namespace
{
// A small settled 2D bed (about 260 grains, 30 d wide, 8 d deep) made by the paper's procedure
// at the sandBed case's stiffness scale (1e-3) and left to calm down further, made once and
// copied for each test.
Simulation<2> smallBed()
{
    static const Simulation<2> bed = []
    {
        BedParameters b;
        b.length = 30;
        b.grains = 600;
        b.height = 60;
        b.cutHeight = 8;
        Simulation<2> sim = BedBuilder<2>(GrainParameters{}, b, ContactParameters{}, 1e-3).create();
        sim.setTimeStep(0.2 * sim.criticalTimeStep());
        sim.run(20000); // calmer than the procedure's 1e-4 m/s
        return sim;
    }();
    return bed;
}

// [m] the height of the bed's highest grain centre
double highestCentre(const Simulation<2>& sim)
{
    double top = 0.0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
    {
        top = std::max(top, sim.particles().position[i][verticalAxis]);
    }
    return top;
}

SleepSettings sleepingOn()
{
    SleepSettings s;
    s.enabled = true;
    return s;
}

double maxDistance(const Simulation<2>& a, const Simulation<2>& b)
{
    double d = 0.0;
    for (std::size_t i = 0; i < a.particles().size(); ++i)
    {
        d = std::max(d, (a.particles().position[i] - b.particles().position[i]).norm());
    }
    return d;
}

constexpr long calmSteps = 20000; // 5.4 ms at the bed's step, 20 quiet-check windows
} // namespace

TEST(Sleeping, IsOffByDefault)
{
    Simulation<2> sim = smallBed();
    EXPECT_FALSE(sim.sleeping().enabled);
    sim.run(2000);
    EXPECT_EQ(sim.sleepingGrains(), 0u);
    EXPECT_EQ(sim.fallsAsleep(), 0);
}

TEST(Sleeping, CalmBedFallsAsleepAndStaysWhereTheAwakeBedIs)
{
    Simulation<2> awake = smallBed();
    Simulation<2> sleeping = smallBed();
    sleeping.setSleeping(sleepingOn());
    awake.run(calmSteps);
    sleeping.run(calmSteps);

    const double n = static_cast<double>(sleeping.particles().size());
    const double fraction = sleeping.sleepingGrains() / n;
    EXPECT_GT(fraction, 0.9) << "fraction asleep after " << calmSteps << " steps";
    // The sleeping bed is where the awake one is, to 1e-5 of a diameter...
    EXPECT_LT(maxDistance(awake, sleeping), 1e-5 * diameter);
    std::cout << "asleep " << fraction << ", max distance "
              << maxDistance(awake, sleeping) / diameter << " d\n";
    // ... and holds the same energy: potential to 1e-9 of N m g d, elastic to 1e-3.
    const Energy ea = awake.energy(), es = sleeping.energy();
    EXPECT_LT(std::abs(ea.gravitational - es.gravitational),
              1e-9 * n * grainMass() * 9.81 * diameter);
    EXPECT_LT(std::abs(ea.elastic - es.elastic), 1e-3 * ea.elastic);
    // The kinetic energy is that of the few grains that roll on the floor (no rolling
    // resistance: they roll on for ever), which stay awake; the same in both beds to 1e-3.
    EXPECT_NEAR(es.kinetic(), ea.kinetic(), 1e-3 * ea.kinetic() + 1e-30);
}

TEST(Sleeping, BedUnderAGentleWindSleepsWithTheDragAndExposureOfTheAwakeBed)
{
    // The wind's hook on a sleeping bed visits the awake grains only and keeps the sleeping
    // grains' part of the exposure map: the drag, the exposure and the bed must still be those
    // of the awake bed under the same wind.
    Simulation<2> awake = smallBed();
    Simulation<2> sleeping = smallBed();
    sleeping.setSleeping(sleepingOn());
    const double surface = highestCentre(awake);
    // A wind far below the threshold: the exposed grains lean on their neighbours and stay.
    const LogLawWind wind{0.05, 0.4, diameter / 30.0, surface - radius};
    // (The map is remade every step, so that it can be compared with one made at the end.)
    WindDrag<2> awakeDrag(wind, FluidProperties{}, 0.1 * diameter, 1, awake.box());
    WindDrag<2> sleepingDrag(wind, FluidProperties{}, 0.1 * diameter, 1, sleeping.box());
    awake.addForceHook([&](Simulation<2>& sm) { awakeDrag.apply(sm); });
    sleeping.addForceHook([&](Simulation<2>& sm) { sleepingDrag.apply(sm); });
    EntrainmentMonitor<2> awakeMonitor(surface + radius), sleepingMonitor(surface + radius);
    for (long k = 0; k < calmSteps; ++k)
    {
        awake.step();
        sleeping.step();
        awakeMonitor.check(awake);
        sleepingMonitor.check(sleeping);
    }
    const double n = static_cast<double>(sleeping.particles().size());
    EXPECT_GT(sleeping.sleepingGrains() / n, 0.9);
    EXPECT_LT(maxDistance(awake, sleeping), 1e-5 * diameter);
    const double dragAwake = awakeDrag.totalForce(awake)[0];
    const double dragSleeping = sleepingDrag.totalForce(sleeping)[0];
    EXPECT_GT(dragAwake, 0.0);
    EXPECT_NEAR(dragSleeping / dragAwake, 1.0, 1e-4);
    // The map kept in parts is the map made from scratch from where the grains were at the last
    // step's force evaluation (the drift of the step's end is below 1e-12 d here).
    ExposureMap<2> fresh(sleeping.box(), 0.1 * diameter);
    std::vector<double> exposure;
    fresh.compute(sleeping.particles(), exposure);
    int exposed = 0;
    for (std::size_t i = 0; i < exposure.size(); ++i)
    {
        EXPECT_NEAR(sleeping.particles().exposure[i], exposure[i], 1e-12) << "grain " << i;
        EXPECT_EQ(sleeping.particles().exposure[i] > 0.0, awake.particles().exposure[i] > 0.0);
        exposed += exposure[i] > 0.0;
    }
    EXPECT_GT(exposed, 10);
    EXPECT_EQ(sleepingMonitor.events().size(), awakeMonitor.events().size());
    std::cout << "asleep " << sleeping.sleepingGrains() / n << ", drag " << dragSleeping << " N ("
              << dragAwake << " N awake), " << exposed << " grains exposed\n";
}

TEST(Sleeping, DragPartitionWakesTheGrainsInTheWindWhenItsFactorChanges)
{
    // With wind/profile dragPartition a sleeping grain keeps a drag made with the factor s of its
    // last awake step; a change of s wakes every sleeping grain that feels the wind (as a change
    // of u* does), so the sleeping bed follows the awake one under the same partitioned wind.
    Simulation<2> awake = smallBed();
    Simulation<2> sleeping = smallBed();
    sleeping.setSleeping(sleepingOn());
    const double surface = highestCentre(awake);
    // u* = 0.3 m/s: the log law would lift grains; partitioned it is far below the threshold.
    const LogLawWind wind{0.3, 0.4, diameter / 30.0, surface - radius};
    const double area = awake.box().length[0] * diameter;
    auto share = [](double g)
    { return DragPartition::read(MapCoefficients("wind").set("grainShare", g)); };
    WindDrag<2> awakeDrag(wind, FluidProperties{}, 0.1 * diameter, 10, awake.box());
    WindDrag<2> sleepingDrag(wind, FluidProperties{}, 0.1 * diameter, 10, sleeping.box());
    awakeDrag.setProfile(share(1.0), area);
    sleepingDrag.setProfile(share(1.0), area);
    awake.addForceHook([&](Simulation<2>& sm) { awakeDrag.apply(sm); });
    sleeping.addForceHook([&](Simulation<2>& sm) { sleepingDrag.apply(sm); });
    awake.run(calmSteps);
    sleeping.run(calmSteps);
    const auto& p = sleeping.particles();
    auto inTheWindAsleep = [&]
    {
        int n = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            n += sleeping.asleep(i) && WindDrag<2>::feelsWind(p, i);
        }
        return n;
    };
    const double n = static_cast<double>(p.size());
    const int asleepInWind = inTheWindAsleep();
    std::cout << "asleep " << sleeping.sleepingGrains() / n << ", of them in the wind "
              << asleepInWind << "; s = " << sleepingDrag.partitionFactor() << " (awake bed "
              << awakeDrag.partitionFactor() << "), max distance "
              << maxDistance(awake, sleeping) / diameter << " d\n";
    EXPECT_GT(sleeping.sleepingGrains() / n, 0.5);
    EXPECT_LT(sleepingDrag.partitionFactor(), 0.2);
    EXPECT_NEAR(sleepingDrag.partitionFactor() / awakeDrag.partitionFactor(), 1.0, 1e-6);
    EXPECT_LT(maxDistance(awake, sleeping), 1e-5 * diameter);
    EXPECT_NEAR(sleepingDrag.totalForce(sleeping)[0] / awakeDrag.totalForce(awake)[0], 1.0, 1e-4);
    ASSERT_GT(asleepInWind, 0) << "no grain in the wind fell asleep: nothing to wake";
    // Half the share: s changes at the next exposure update, and every grain in the wind wakes.
    const double before = sleepingDrag.partitionFactor();
    sleepingDrag.setProfile(share(0.5), area);
    const long wakeUps = sleeping.wakeUps();
    sleeping.run(10);
    EXPECT_LT(sleepingDrag.partitionFactor(), 0.8 * before);
    EXPECT_EQ(inTheWindAsleep(), 0);
    EXPECT_GE(sleeping.wakeUps() - wakeUps, asleepInWind);
}

TEST(Sleeping, DroppedGrainWakesItsNeighboursAndBouncesAsOnTheAwakeBed)
{
    Simulation<2> sleeping = smallBed();
    sleeping.setSleeping(sleepingOn());
    sleeping.run(calmSteps);
    ASSERT_GT(sleeping.sleepingGrains(), 0.9 * sleeping.particles().size());

    // The top grain of the bed, and a grain dropped onto it from one diameter above.
    const auto& p = sleeping.particles();
    std::size_t top = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        top = p.position[i].y() > p.position[top].y() ? i : top;
    }
    ASSERT_TRUE(sleeping.asleep(top));
    Simulation<2> awake = sleeping;
    awake.setSleeping(SleepSettings{}); // the same state, every grain awake and integrated

    const Vec<2> start = p.position[top] + vec<2>(0.3 * radius, 1.5 * diameter);
    for (Simulation<2>* sim : {&sleeping, &awake})
    {
        sim->addGrain(start, radius, density);
    }
    const std::size_t dropped = p.size() - 1;
    const long wakeUpsBefore = sleeping.wakeUps();
    bool topWoke = false;
    double apart = 0.0;       // [m] largest distance of the dropped grain between the two runs
    const long steps = 30000; // 8 ms: fall (2.5 ms), impact, the grain comes to rest
    for (long s = 0; s < steps; ++s)
    {
        sleeping.step();
        awake.step();
        topWoke = topWoke || !sleeping.asleep(top);
        apart = std::max(
            apart,
            (sleeping.particles().position[dropped] - awake.particles().position[dropped]).norm());
    }
    EXPECT_TRUE(topWoke) << "the grain hit should wake";
    EXPECT_GT(sleeping.wakeUps() - wakeUpsBefore, 1) << "the impact wakes more than the grain hit";
    // The dropped grain follows the same path as on the awake bed, and every grain ends where it
    // does there, within 1 % of a diameter (the grains woken by the impact start from rest
    // instead of their residual micro-motion, and the others keep their place).
    EXPECT_LT(apart, 0.01 * diameter);
    EXPECT_LT(maxDistance(sleeping, awake), 0.01 * diameter);
    std::cout << "dropped grain: apart " << apart / diameter << " d, all grains "
              << maxDistance(sleeping, awake) / diameter << " d, woken "
              << sleeping.wakeUps() - wakeUpsBefore << "\n";
    // Once the impact has died out, the bed falls asleep again.
    long more = 0;
    for (; more < 200000 && sleeping.sleepingGrains() < 0.9 * p.size(); more += 1000)
    {
        sleeping.run(1000);
    }
    EXPECT_GT(sleeping.sleepingGrains(), 0.9 * p.size()) << "the bed falls asleep again";
    std::cout << "asleep again " << sleeping.sleepingGrains() << " of " << p.size() << " after "
              << more << " more steps\n";
}

TEST(Sleeping, BrokenBondWakesItsGrains)
{
    // Two grains at rest on the floor, glued by a bond across a small gap. A hook wakes grain a
    // at one step; at the same step the bond is made to break (strength below its stress) or
    // kept. Grain b, asleep and touching nothing but the floor, must wake exactly when the bond
    // breaks: the force tolerance is huge so that no load change can wake it.
    for (const bool breaks : {true, false})
    {
        Simulation<2> sim(box<2>(20 * diameter, 20 * diameter), ContactParameters{});
        const std::size_t a = sim.addGrain(vec<2>(5 * diameter, radius), radius, density);
        const std::size_t b =
            sim.addGrain(vec<2>(6.005 * diameter, radius), radius, density, Group::crust);
        sim.setBondModel(BondParameters{});
        sim.addBond(a, b, 0.1 * radius, 4e4, 4e4);
        SleepSettings s = sleepingOn();
        s.forceTolerance = 1e6;
        s.checkInterval = 10;
        s.quietChecks = 5;
        sim.setSleeping(s);
        sim.setTimeStep(0.2 * sim.criticalTimeStep());
        long wakeAt = -1;
        sim.addForceHook(
            [&](Simulation<2>& m)
            {
                if (m.steps() + 1 == wakeAt)
                {
                    m.wakeGrain(a);
                    if (breaks)
                    {
                        m.bonds()[0].normalStrength = -1e30; // any stress exceeds it
                    }
                }
            });
        sim.run(20000);
        ASSERT_TRUE(sim.asleep(a) && sim.asleep(b));
        wakeAt = sim.steps() + 2;
        sim.run(3);
        EXPECT_FALSE(sim.asleep(a));
        EXPECT_EQ(sim.bondsBroken(), breaks ? 1u : 0u);
        EXPECT_EQ(sim.asleep(b), !breaks)
            << (breaks ? "a broken bond wakes its grains" : "an intact bond keeps b asleep");
    }
}

TEST(Sleeping, RestartWakesEveryGrainAndKeepsTheAnswer)
{
    Simulation<2> straight = smallBed();
    straight.setSleeping(sleepingOn());
    straight.run(calmSteps);
    ASSERT_GT(straight.sleepingGrains(), 0u);

    const std::string path = ::testing::TempDir() + std::to_string(::getpid()) + "-sleep.dat";
    straight.refreshNeighbours(); // the writers save a state right after a list build
    BedFileInfo info;
    info.nominalDiameter = diameter;
    info.density = density;
    writeBed(path, straight, info);
    EngineSettings<2> settings;
    settings.stiffnessScale = straight.stiffnessScale();
    settings.sleeping = sleepingOn();
    Simulation<2> restarted = readBed<2>(path, ContactParameters{}, settings);
    std::remove(path.c_str());
    restarted.setTimeStep(straight.timeStep());
    EXPECT_EQ(restarted.sleepingGrains(), 0u) << "a restart starts with every grain awake";

    straight.run(calmSteps);
    restarted.run(calmSteps);
    EXPECT_GT(restarted.sleepingGrains(), 0.9 * restarted.particles().size());
    EXPECT_LT(maxDistance(straight, restarted), 1e-5 * diameter);
    std::cout << "restarted run: max distance " << maxDistance(straight, restarted) / diameter
              << " d\n";
}

namespace
{
class NoExchange final : public GhostExchange<2>
{
public:
    void redistribute(Simulation<2>&) override {}
    void afterBuild(Simulation<2>&) override {}
    void updateGhosts(Simulation<2>&) override {}
    void returnGhostForces(Simulation<2>&) override {}
    bool anyRank(bool flag) override { return flag; }
    std::vector<double> allGather(const std::vector<double>& local) override { return local; }
};
} // namespace

TEST(Sleeping, IsRefusedWithADecompositionAndChecksItsSettings)
{
    NoExchange exchange;
    Simulation<2> sim(box<2>(10 * diameter, 10 * diameter), ContactParameters{});
    sim.setSleeping(sleepingOn());
    try
    {
        sim.setExchange(&exchange);
        FAIL() << "a decomposition with sleeping grains must be refused";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.key(), "numerics/sleeping");
    }
    sim.setSleeping(SleepSettings{});
    sim.setExchange(&exchange);
    EXPECT_THROW(sim.setSleeping(sleepingOn()), InputError);
    sim.setExchange(nullptr);

    SleepSettings bad = sleepingOn();
    bad.speed = -1e-5;
    try
    {
        sim.setSleeping(bad);
        FAIL() << "a negative sleeping speed must be refused";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.key(), "numerics/sleepingCoeffs/speed");
    }
    bad = sleepingOn();
    bad.quietChecks = 0;
    EXPECT_THROW(sim.setSleeping(bad), InputError);
}
