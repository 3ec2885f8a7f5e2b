// Bed creation, figures, crust installation and the bed file.
#include "Bed.H"
#include "BedFile.H"
#include "BedMotion.H"
#include "Exposure.H"
#include "TestHelpers.H"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <iterator>
#include <unistd.h>

using namespace dem;
using namespace dem::test;

namespace
{
// A narrow bed made by the paper's procedure (40 d wide instead of 320 d, grains in
// proportion), made once and copied for each test.
BedParameters narrowBedParameters()
{
    BedParameters b;
    b.length = 40;
    b.grains = 1000;
    return b;
}

Simulation<2> narrowBed()
{
    static const Simulation<2> bed =
        BedBuilder<2>(GrainParameters{}, narrowBedParameters(), ContactParameters{}, 1.0).create();
    return bed;
}

// A file in the temporary folder, unique to this process (test runs may overlap).
std::string tempPath(const std::string& name)
{
    return ::testing::TempDir() + std::to_string(::getpid()) + "-" + name;
}

std::vector<char> bytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::vector<char>((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
}
} // namespace

TEST(Bed, NarrowPaperBedIsCalmAndDense)
{
    const BedParameters b = narrowBedParameters();
    const auto sim = narrowBed();
    const BedSummary s = summarise(sim, diameter, 0.5);
    EXPECT_LE(s.maxSpeed, b.calmSpeed);
    // The paper reports ~0.5; this procedure gives 0.41-0.43 in 2D (docs/bed.md explains why):
    // between the hexagonal limit 0.395 and random loose packing of discs (0.47).
    EXPECT_GT(s.porosity, 0.395);
    EXPECT_LT(s.porosity, 0.47);
    std::cout << "narrow bed: " << s.grains << " grains, porosity " << s.porosity
              << ", coordination " << s.coordination << ", surface " << s.surfaceHeight / diameter
              << " d\n";
    // The cut at H0 = 12 d leaves a surface near 12 d.
    EXPECT_NEAR(s.surfaceHeight / diameter, 12.0, 1.0);
    EXPECT_GT(s.coordination, 2.5);
    EXPECT_GT(s.grains, 300);
    for (const auto& x : sim.particles().position)
    {
        EXPECT_LE(x[verticalAxis], b.cutHeight * diameter + 0.5 * diameter);
    }
}

TEST(Bed, Small3DBedIsARandomSpherePackingWithItsSurfaceAtTheCut)
{
    // 8 d x 8 d of floor, 900 grains placed 60 d high (twice what the cut keeps), cut at 6 d: a
    // shallow bed whose porosity must lie within that of random packings of spheres, 0.36 (close)
    // to 0.44 (loose), and whose plan-weighted surface sits within half a diameter of the cut.
    BedParameters b;
    b.length = 8;
    b.width = 8;
    b.height = 60;
    b.cutHeight = 6;
    b.grains = 900;
    const auto sim = BedBuilder<3>(GrainParameters{}, b, ContactParameters{}, 1.0).create();
    const BedSummary s = summarise(sim, diameter, 1.0);
    std::cout << "3D bed: " << s.grains << " grains, porosity " << s.porosity << ", coordination "
              << s.coordination << ", surface " << s.surfaceHeight / diameter << " d\n";
    EXPECT_LE(s.maxSpeed, b.calmSpeed);
    EXPECT_GT(s.porosity, 0.36);
    EXPECT_LT(s.porosity, 0.44);
    EXPECT_NEAR(s.surfaceHeight / diameter, b.cutHeight, 0.5);
    EXPECT_GT(s.coordination, 4.0);
}

TEST(Bed, ZeroPlaneIsTheSurfaceMinusPDiameters)
{
    // A row of touching grains on the floor: every grain is a surface grain, its top at d.
    Simulation<2> sim(box<2>(20 * diameter, 20 * diameter), ContactParameters{});
    for (int k = 0; k < 20; ++k)
    {
        sim.addGrain(vec<2>((k + 0.5) * diameter, radius), radius, density);
    }
    sim.refreshNeighbours();
    for (double p : {0.0, 0.5, 1.0})
    {
        const BedSummary s = summarise(sim, diameter, p);
        EXPECT_EQ(s.surfaceGrains, 20);
        EXPECT_NEAR(s.surfaceHeight / diameter, 1.0, 1e-12);
        EXPECT_NEAR(s.zeroPlane / diameter, 1.0 - p, 1e-12);
    }
}

TEST(Bed, SurfaceHeightIsThePlanAverageOfTheVisibleTops)
{
    // A row of touching grains on the floor (tops at d) under a row of grains every 2 d (tops
    // at 3 d), each upper grain over the contact of two floor grains: the upper grains cover
    // half the plan and the floor grains, each half hidden, the other half, so the surface is
    // at 2 d. An unweighted mean of the 30 visible grains would give 5/3 d.
    Simulation<2> sim(box<2>(20 * diameter, 20 * diameter), ContactParameters{});
    for (int k = 0; k < 20; ++k)
    {
        sim.addGrain(vec<2>((k + 0.5) * diameter, radius), radius, density);
    }
    for (int k = 0; k < 20; k += 2)
    {
        sim.addGrain(vec<2>((k + 1.0) * diameter, 2.5 * diameter), radius, density);
    }
    sim.refreshNeighbours();
    const BedSummary s = summarise(sim, diameter, 1.0);
    EXPECT_EQ(s.surfaceGrains, 30);
    EXPECT_NEAR(s.surfaceHeight / diameter, 2.0, 1e-12);
    EXPECT_NEAR(s.zeroPlane / diameter, 1.0, 1e-12);
}

TEST(Bed, CrustIsTheTopCTDiametersWithBondsBetweenTouchingCrustGrains)
{
    auto sim = narrowBed();
    const BedSummary before = summarise(sim, diameter, 0.5);
    CrustParameters crust;
    crust.thickness = 3;
    crust.strength = 100;
    GrainParameters g;
    const double rb = installCrust(sim, crust, g, before.surfaceHeight, 7);
    const double weight = grainMass() * 9.81;
    EXPECT_NEAR(crust.bond.meanNormalStrength() * M_PI * rb * rb / (100 * weight), 1.0, 1e-12);
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const bool inCrust = p.position[i][verticalAxis] > before.surfaceHeight - 3 * diameter;
        EXPECT_EQ(p.group[i] == Group::crust, inCrust);
    }
    ASSERT_GT(sim.bonds().size(), 0u);
    for (const auto& b : sim.bonds())
    {
        EXPECT_EQ(p.group[b.i], Group::crust);
        EXPECT_EQ(p.group[b.j], Group::crust);
        const double gap = sim.box().minimumImage(p.position[b.i], p.position[b.j]).norm() -
                           p.radius[b.i] - p.radius[b.j];
        EXPECT_LT(gap, crust.bondGap * diameter);
        EXPECT_GE(b.normalStrength, 4e4);
        EXPECT_LE(b.normalStrength, 5e4);
    }
    // Roughly one bond per crust grain and more (coordination above 2).
    const BedSummary after = summarise(sim, diameter, 0.5);
    EXPECT_GT(after.bonds, after.crustGrains);
}

TEST(Bed, BondToSandAlsoGluesTheCrustBaseToTheSandBelowIt)
{
    const double surface = summarise(narrowBed(), diameter, 0.5).surfaceHeight;
    CrustParameters crust;
    crust.thickness = 1.5;
    crust.strength = 100;
    auto free = narrowBed();
    installCrust(free, crust, GrainParameters{}, surface, 7);
    crust.bondToSand = true;
    auto anchored = narrowBed();
    installCrust(anchored, crust, GrainParameters{}, surface, 7);
    const auto& p = anchored.particles();
    std::size_t crustCrust = 0, crustSand = 0;
    for (const auto& b : anchored.bonds())
    {
        const int crustEnds = (p.group[b.i] == Group::crust) + (p.group[b.j] == Group::crust);
        ASSERT_GE(crustEnds, 1) << "a bond between two sand grains";
        (crustEnds == 2 ? crustCrust : crustSand) += 1;
        const double gap = anchored.box().minimumImage(p.position[b.i], p.position[b.j]).norm() -
                           p.radius[b.i] - p.radius[b.j];
        EXPECT_LT(gap, crust.bondGap * diameter);
    }
    // The crust-crust bonds are the same as without anchoring; the anchors come on top, about
    // one per crust grain at the base.
    EXPECT_EQ(crustCrust, free.bonds().size());
    EXPECT_GT(crustSand, 0u);
    // every sand grain touching a crust grain is bonded to it
    std::size_t touching = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        for (std::size_t j = 0; j < p.size(); ++j)
        {
            if (p.group[i] == Group::crust && p.group[j] == Group::sand &&
                anchored.box().minimumImage(p.position[i], p.position[j]).norm() - p.radius[i] -
                        p.radius[j] <
                    crust.bondGap * diameter)
            {
                ++touching;
            }
        }
    }
    EXPECT_EQ(crustSand, touching);
}

TEST(Bed, AFixedBottomHoldsTheBaseAndTheBedCannotSlideAsAWhole)
{
    // A small bed (300 grains, 20 d, stiffness scale 1e-3) pushed along x by a body force of
    // 0.5 of each grain's weight, above the Coulomb friction of the flat floor (0.3): on the
    // floor the whole bed moves off; with bed/fixedBottom 1 d the grains whose bottom lies within
    // 1 d of the floor are held (exactly those) and the bed above them stays put.
    BedParameters b;
    b.length = 20;
    b.grains = 300;
    b.cutHeight = 6;
    static const Simulation<2> bed =
        BedBuilder<2>(GrainParameters{}, b, ContactParameters{}, 1e-3).create();
    auto meanSpeed = [&](double depth, long& held)
    {
        Simulation<2> sim = bed;
        held = holdBottom(sim, depth * diameter);
        const auto& p = sim.particles();
        long expected = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const bool base =
                depth > 0 && p.position[i][verticalAxis] - p.radius[i] <= depth * diameter;
            expected += base;
            EXPECT_EQ(p.inverseMass[i] == 0.0, base) << "grain " << i;
        }
        EXPECT_EQ(held, expected);
        EXPECT_EQ(summarise(sim, diameter, 0.5).fixedGrains, held);
        const std::vector<Vec<2>> start = p.position;
        sim.addForceHook(
            [](Simulation<2>& s)
            {
                auto& q = s.particles();
                for (std::size_t i = 0; i < q.size(); ++i)
                {
                    q.force[i][0] += 0.5 * q.mass[i] * 9.81;
                }
            });
        sim.setTimeStep(0.2 * sim.criticalTimeStep());
        sim.run(static_cast<long>(0.05 / sim.timeStep()));
        // [m/s] the mean velocity along x at the end of the lower half of the bed (centres below
        // 3 d; at the surface a grain may roll out of its pocket)
        double speed = 0.0;
        long lower = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (p.inverseMass[i] == 0.0)
            {
                EXPECT_EQ(p.position[i][0], start[i][0]) << "held grain " << i << " moved";
            }
            if (p.position[i][verticalAxis] < 3 * diameter)
            {
                speed += p.velocity[i][0];
                ++lower;
            }
        }
        return speed / lower;
    };
    long none = 0, held = 0;
    const double free = meanSpeed(0.0, none), fixed = meanSpeed(1.0, held);
    std::cout << "the lower half's mean velocity along x after 0.05 s: " << free
              << " m/s on the floor, " << fixed << " m/s on a held base of " << held << " grains\n";
    EXPECT_EQ(none, 0);
    EXPECT_GT(held, 15); // about one layer of a 20 d bed
    // on the floor at least what sliding gives, (0.5 - 0.3) g t
    EXPECT_GT(free, 0.2 * 9.81 * 0.05);
    EXPECT_LT(std::abs(fixed), 0.01 * free);
    EXPECT_THROW(
        {
            BedParameters deep = b;
            deep.fixedBottom = 6;
            deep.validate();
        },
        InputError);
}

TEST(Bed, CrustPlatesAreCutByOpenCracksAndNoBondCrossesOne)
{
    // The 40 d bed, a crust CT 3 D, CS 100 G in plates of 10 d with cracks 1.5 d wide: no crust
    // grain has its centre within 0.75 d of a cut (x = 0, 10, 20, 30 d), no bond joins two
    // plates, every plate has bonds, and only crust grains were removed. With bondToSand and
    // baseStrength 300 G the crust-sand bonds have the radius of 300 G, sqrt(3) times the crust's.
    auto sim = narrowBed();
    const long before = static_cast<long>(sim.particles().size());
    const BedSummary sand = summarise(sim, diameter, 0.5);
    CrustParameters crust;
    crust.thickness = 3;
    crust.strength = 100;
    crust.plateLength = 10;
    crust.crackWidth = 1.5;
    crust.bondToSand = true;
    crust.baseStrength = 300;
    long removed = -1;
    const double rb =
        installCrust(sim, crust, GrainParameters{}, sand.surfaceHeight, 7, 9.81, &removed);
    const auto& p = sim.particles();
    EXPECT_EQ(static_cast<long>(p.size()), before - removed);
    EXPECT_GT(removed, 4 * 2); // about 1.5 x 3 grains per crack, four cracks
    const double base = sand.surfaceHeight - 3 * diameter;
    long belowBase = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double x = p.position[i][0] / diameter;
        const double toCut = std::abs(x - 10 * std::round(x / 10));
        if (p.group[i] == Group::crust)
        {
            EXPECT_GE(toCut, 0.75) << "a crust grain in a crack at x = " << x << " d";
        }
        belowBase += p.position[i][verticalAxis] <= base;
    }
    long sandBelow = 0;
    for (std::size_t i = 0; i < narrowBed().particles().size(); ++i)
    {
        sandBelow += narrowBed().particles().position[i][verticalAxis] <= base;
    }
    EXPECT_EQ(belowBase, sandBelow); // the sand below the crust untouched
    std::vector<long> bondsOfPlate(4, 0);
    long toSand = 0;
    for (const auto& b : sim.bonds())
    {
        const bool sandEnd = p.group[b.i] == Group::sand || p.group[b.j] == Group::sand;
        if (sandEnd)
        {
            ++toSand;
            EXPECT_NEAR(b.radius / rb, std::sqrt(3.0), 1e-12);
            continue;
        }
        EXPECT_EQ(b.radius, rb);
        const long a = crust.plateOf(p.position[b.i][0] / diameter);
        const long c = crust.plateOf(p.position[b.j][0] / diameter);
        EXPECT_EQ(a, c) << "a bond across a crack";
        ++bondsOfPlate[std::clamp(a, 0L, 3L)];
    }
    EXPECT_GT(toSand, 0);
    for (long n : bondsOfPlate)
    {
        EXPECT_GT(n, 10);
    }
    // a crack narrower than a grain, or as wide as a plate, and a plate longer than the bed
    CrustParameters bad = crust;
    bad.crackWidth = 0.5;
    EXPECT_THROW(bad.validate(), InputError);
    bad.crackWidth = 10;
    EXPECT_THROW(bad.validate(), InputError);
    auto other = narrowBed();
    bad = crust;
    bad.plateLength = 50;
    EXPECT_THROW(installCrust(other, bad, GrainParameters{}, sand.surfaceHeight, 7), InputError);
}

TEST(BedFile, RoundTripsBitIdenticallyWithItsHistory)
{
    auto sim = narrowBed();
    CrustParameters crust;
    crust.thickness = 2;
    crust.strength = 100;
    installCrust(sim, crust, GrainParameters{}, summarise(sim, diameter, 0.5).surfaceHeight, 3);
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    sim.run(100); // some spring history and bond load
    sim.refreshNeighbours();
    const BedFileInfo info{2, diameter, density, 1, 0, 0, ""};
    const std::string a = tempPath("bedA.dat"), b = tempPath("bedB.dat");
    writeBed(a, sim, info);
    auto copy = readBed<2>(a, ContactParameters{}, EngineSettings<2>{});
    writeBed(b, copy, info);
    EXPECT_EQ(bytes(a), bytes(b));
    EXPECT_EQ(copy.particles().size(), sim.particles().size());
    EXPECT_EQ(copy.bonds().size(), sim.bonds().size());
    EXPECT_EQ(copy.contactHistory().size(), sim.contactHistory().size());
    // Continuing both gives the same trajectory, bit for bit.
    copy.setTimeStep(sim.timeStep());
    sim.run(200);
    copy.run(200);
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
    {
        ASSERT_EQ(sim.particles().position[i], copy.particles().position[i]) << "grain " << i;
    }
}

TEST(BedFile, BrokenFilesGiveClearErrors)
{
    Simulation<2> sim(box<2>(10 * diameter, 10 * diameter), ContactParameters{});
    for (int k = 0; k < 5; ++k)
    {
        sim.addGrain(vec<2>((k + 0.5) * 2 * diameter, radius), radius, density);
    }
    sim.refreshNeighbours();
    const std::string path = tempPath("bedC.dat");
    writeBed(path, sim, BedFileInfo{2, diameter, density, 1, 0, 0, ""});
    const auto good = bytes(path);
    auto expectError = [&](const std::vector<char>& content, const std::string& words)
    {
        const std::string bad = tempPath("bedBad.dat");
        std::ofstream(bad, std::ios::binary).write(content.data(), content.size());
        try
        {
            readBed<2>(bad, ContactParameters{}, EngineSettings<2>{});
            ADD_FAILURE() << "no error for a file that should give '" << words << "'";
        }
        catch (const BedFileError& e)
        {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
        }
    };
    expectError({}, "empty");
    expectError(std::vector<char>(good.begin(), good.begin() + good.size() / 2), "checksum");
    auto flipped = good;
    flipped[good.size() / 2] ^= 0x5a;
    expectError(flipped, "checksum");
    const std::string text = "FoamFile { version 2.0; }";
    expectError(std::vector<char>(text.begin(), text.end()), "not a bed file");
    try
    {
        readBed<3>(path, ContactParameters{}, EngineSettings<3>{});
        ADD_FAILURE() << "a 2D bed was read as 3D";
    }
    catch (const BedFileError& e)
    {
        EXPECT_NE(std::string(e.what()).find("2D bed"), std::string::npos) << e.what();
    }
    EXPECT_NEAR(readBedInfo(path).nominalDiameter, diameter, 0.0);
}

namespace
{
// Reads the file's bytes in the order of format versions 1 to 3, independently of BedFile.C.
class ByteCursor
{
public:
    explicit ByteCursor(std::vector<char> data) : data_(std::move(data)) {}
    template <class T> T get()
    {
        T v;
        EXPECT_LE(at_ + sizeof(T), data_.size());
        std::memcpy(&v, data_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return v;
    }
    template <int Components> Eigen::Matrix<double, Components, 1> vector()
    {
        Eigen::Matrix<double, Components, 1> v;
        for (int a = 0; a < Components; ++a)
        {
            v[a] = get<double>();
        }
        return v;
    }
    template <int D> Spin<D> spin()
    {
        if constexpr (D == 2)
        {
            return get<double>();
        }
        else
        {
            return vector<3>();
        }
    }
    void skip(std::size_t n) { at_ += n; }
    std::size_t left() const { return data_.size() - at_; }

private:
    std::vector<char> data_;
    std::size_t at_ = 0;
};

template <int D> Spin<D> uniformSpin(double s)
{
    if constexpr (D == 2)
    {
        return s;
    }
    else
    {
        return Spin<D>::Constant(s);
    }
}

template <int D> void checkGrainRecordLayout()
{
    Simulation<D> sim(box<D>(10 * diameter, 10 * diameter), ContactParameters{});
    sim.addGrain(vec<D>(2 * diameter, radius, 3 * diameter), radius, density);
    sim.addGrain(vec<D>(5 * diameter, 4 * diameter, 5 * diameter), 0.9 * radius, density,
                 Group::crust);
    sim.fixGrain(0);
    sim.refreshNeighbours();
    auto& p = sim.particles();
    // Distinct values in every saved field, and in the unsaved ones, which must not appear.
    for (std::size_t i = 0; i < 2; ++i)
    {
        for (int a = 0; a < D; ++a)
        {
            p.velocity[i][a] = 0.1 * (i + 1) + 0.01 * a;
            p.force[i][a] = 1e-6 * (i + 2) + 1e-7 * a;
            sim.wallShear(0)[i][a] = 1e-9 * (i + 3) + 1e-10 * a;
            sim.wallShear(1)[i][a] = 1e-9 * (i + 5) + 1e-10 * a;
            p.fluidVelocity[i][a] = 99.0;
        }
        p.angularVelocity[i] = uniformSpin<D>(3.0 + i);
        p.torque[i] = uniformSpin<D>(1e-9 * (i + 1));
        p.exposure[i] = 0.5;
    }
    const std::string path = tempPath("bedLayout" + std::to_string(D) + ".dat");
    writeBed(path, sim, BedFileInfo{D, diameter, density, 1, 0, 0, "r"});

    ByteCursor c(bytes(path));
    c.skip(8 + 4 + 4 + 8 + 8 + 8 + 8 + 8 + 4 + 1); // magic .. bonds, the recipe "r"
    c.skip(8 + 8 * D + 1 + 8 + 8 + 8);             // contacts, box, top wall, time, steps, broken
    for (std::size_t i = 0; i < 2; ++i)
    {
        SCOPED_TRACE("grain " + std::to_string(i));
        EXPECT_EQ(c.get<std::int64_t>(), p.id[i]);
        EXPECT_EQ(c.get<std::uint8_t>(), static_cast<std::uint8_t>(p.group[i]));
        EXPECT_EQ(c.get<double>(), p.radius[i]);
        EXPECT_EQ(c.get<double>(), p.mass[i]);
        EXPECT_EQ(c.get<std::uint8_t>(), i == 0 ? 1 : 0); // fixed
        EXPECT_EQ(c.vector<D>(), p.position[i]);
        EXPECT_EQ(c.vector<D>(), p.velocity[i]);
        EXPECT_EQ(c.spin<D>(), p.angularVelocity[i]);
        EXPECT_EQ(c.vector<D>(), p.force[i]);
        EXPECT_EQ(c.spin<D>(), p.torque[i]);
        EXPECT_EQ(c.vector<D>(), sim.wallShear(0)[i]);
        EXPECT_EQ(c.vector<D>(), sim.wallShear(1)[i]);
    }
    // What follows the grains: no contact, no bond, the bond parameters and (version 3) the bond
    // stiffness choice, the checksum.
    c.skip(6 * 8 + 1 + 8);
    EXPECT_EQ(c.left(), 0u);

    // Read back: the saved fields as written, the others as in a grain just added.
    const auto back = readBed<D>(path, ContactParameters{}, EngineSettings<D>{});
    const auto& q = back.particles();
    ASSERT_EQ(q.size(), 2u);
    EXPECT_EQ(q.inverseMass[0], 0.0);
    EXPECT_EQ(q.inverseInertia[0], 0.0);
    EXPECT_EQ(q.inverseMass[1], p.inverseMass[1]);
    EXPECT_EQ(q.inverseInertia[1], p.inverseInertia[1]);
    EXPECT_EQ(q.exposure[1], 0.0);
    EXPECT_EQ(q.fluidVelocity[1], Vec<D>::Zero().eval());
    EXPECT_EQ(q.velocity[1], p.velocity[1]);
    // Grain 0 is near a wall: the rebuild after reading keeps its wall springs (grain 1's go).
    EXPECT_EQ(back.wallShear(1)[0], sim.wallShear(1)[0]);
}
} // namespace

// The bed file's grain record is the saved fields of the table of per-grain fields in its order;
// this pins that order to the one of format versions 1 to 3, byte by byte, so that a field added
// to the table or moved in it cannot change the format unnoticed.
TEST(BedFile, GrainRecordHasTheLayoutOfVersions1To3)
{
    checkGrainRecordLayout<2>();
    checkGrainRecordLayout<3>();
}

TEST(BedBuilder, RecipeNamesTheKeyThatChangesTheGrains)
{
    const GrainParameters g;
    const BedParameters b;
    const ContactParameters c;
    const std::string made = BedBuilder<2>(g, b, c, 1e-3).recipe();
    EXPECT_EQ(made, BedBuilder<2>(g, b, c, 1e-3).recipe());
    EXPECT_TRUE(firstDifference(made, made).key.empty());
    EXPECT_NE(made.find("particles/diameter 2e-04\n"), std::string::npos) << made;
    EXPECT_EQ(made.find("bed/width"), std::string::npos) << "a 2D bed has no width: " << made;
    EXPECT_NE(BedBuilder<3>(g, b, c, 1e-3).recipe().find("bed/width 8\n"), std::string::npos);
    EXPECT_EQ(made.find("bed/maxSettleTime"), std::string::npos)
        << "it bounds a settle without changing a calm one: " << made;

    auto expectDifference = [&](const std::string& now, const std::string& key,
                                const std::string& was, const std::string& is)
    {
        const RecipeDifference d = firstDifference(made, now);
        EXPECT_EQ(d.key, key);
        EXPECT_EQ(d.made, was);
        EXPECT_EQ(d.now, is);
    };
    BedParameters cut = b;
    cut.cutHeight = 10;
    expectDifference(BedBuilder<2>(g, cut, c, 1e-3).recipe(), "bed/cutHeight", "12", "10");
    BedParameters fewer = b;
    fewer.grains = 2000;
    expectDifference(BedBuilder<2>(g, fewer, c, 1e-3).recipe(), "bed/grains", "8000", "2000");
    GrainParameters spread = g;
    spread.diameterSpread = 0.2;
    expectDifference(BedBuilder<2>(spread, b, c, 1e-3).recipe(), "particles/diameterSpread", "0.1",
                     "0.2");
    ContactParameters rough = c;
    rough.friction = 0.5;
    expectDifference(BedBuilder<2>(g, b, rough, 1e-3).recipe(), "contact/friction", "0.3", "0.5");
    expectDifference(BedBuilder<2>(g, b, c, 1e-2).recipe(), "numerics/stiffnessScale", "0.001",
                     "0.01");
    BedParameters longer = b;
    longer.maxSettleTime = 5;
    EXPECT_TRUE(firstDifference(made, BedBuilder<2>(g, longer, c, 1e-3).recipe()).key.empty());
    expectDifference(BedBuilder<3>(g, b, c, 1e-3).recipe(), "dimension", "2", "3");
    // a key that only one of them has (a recipe of another version)
    expectDifference("dimension 2\n", "particles/diameter", "2e-04", "(none)");
    const RecipeDifference added = firstDifference("dimension 2\n", made);
    EXPECT_EQ(added.key, "particles/diameter");
    EXPECT_EQ(added.made, "(none)");
    EXPECT_EQ(added.now, "2e-04");
}

namespace
{
// A version-1 file: the same content without the recipe (the format before it was recorded) and
// without the bond stiffness choice (the last byte before the checksum, from version 3).
std::vector<char> versionOne(const std::vector<char>& v3, std::size_t recipeLength)
{
    const std::size_t recipeAt = 8 + 4 + 4 + 5 * 8; // magic, version, dimension, five facts
    std::vector<char> v1(v3.begin(), v3.begin() + recipeAt);
    v1.insert(v1.end(), v3.begin() + recipeAt + 4 + recipeLength, v3.end() - 8 - 1);
    const std::uint32_t one = 1;
    std::memcpy(v1.data() + 8, &one, 4);
    std::uint64_t h = 1469598103934665603ULL; // FNV-1a, as the file's checksum
    for (char c : v1)
    {
        h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    }
    v1.insert(v1.end(), reinterpret_cast<const char*>(&h), reinterpret_cast<const char*>(&h) + 8);
    return v1;
}
} // namespace

TEST(BedFile, RecordsTheRecipeAndStillReadsVersionOneFiles)
{
    auto sim = narrowBed();
    BedFileInfo info{2, diameter, density, 1, 0, 0, ""};
    info.recipe =
        BedBuilder<2>(GrainParameters{}, narrowBedParameters(), ContactParameters{}, 1.0).recipe();
    const std::string path = tempPath("bedRecipe.dat"), old = tempPath("bedVersion1.dat");
    writeBed(path, sim, info);
    EXPECT_EQ(readBedInfo(path).recipe, info.recipe);

    const auto v1 = versionOne(bytes(path), info.recipe.size());
    std::ofstream(old, std::ios::binary).write(v1.data(), v1.size());
    const BedFileInfo read = readBedInfo(old);
    EXPECT_TRUE(read.recipe.empty());
    EXPECT_EQ(read.seed, info.seed);
    EXPECT_EQ(read.grains, static_cast<long>(sim.particles().size()));
    const auto a = readBed<2>(path, ContactParameters{}, EngineSettings<2>{});
    const auto b = readBed<2>(old, ContactParameters{}, EngineSettings<2>{});
    ASSERT_EQ(a.particles().size(), b.particles().size());
    for (std::size_t i = 0; i < a.particles().size(); ++i)
    {
        ASSERT_EQ(a.particles().position[i], b.particles().position[i]) << "grain " << i;
    }
    EXPECT_EQ(a.contactHistory().size(), b.contactHistory().size());
}

// A restart keeps the crust's bond stiffness choice (format version 3): a bed whose bonds have the
// contacts' modulus reads back with it, and so with their stiffness.
TEST(BedFile, KeepsTheBondStiffnessChoice)
{
    auto sim = narrowBed();
    BondParameters bp;
    bp.stiffness = BondStiffness::contact;
    sim.setBondModel(bp);
    const std::string path = tempPath("bedStiffness.dat");
    writeBed(path, sim, BedFileInfo{2, diameter, density, 1, 0, 0, ""});
    const auto back = readBed<2>(path, ContactParameters{}, EngineSettings<2>{});
    const ParallelBond* law = back.bondModel().as<ParallelBond>();
    ASSERT_NE(law, nullptr);
    EXPECT_EQ(law->coeffs().stiffness, BondStiffness::contact);
    EXPECT_EQ(back.bondNormalStiffness(radius, radius), sim.bondNormalStiffness(radius, radius));
    EXPECT_NEAR(back.bondNormalStiffness(radius, radius) * M_PI * radius * radius,
                back.contact().normalStiffness(), 1e-9 * back.contact().normalStiffness());
}

template <class T> class ExposureTest : public ::testing::Test
{
};
TYPED_TEST_SUITE(ExposureTest, Dimensions);

TYPED_TEST(ExposureTest, CoveredGrainIsHiddenTopOfAPileIsExposed)
{
    constexpr int D = TypeParam::value;
    const double w = 10 * diameter;
    Particles<D> p;
    // A buried grain under a lid of grains, and a pile of three with one on top.
    p.add(vec<D>(2 * diameter, radius, 2 * diameter), radius, density, Group::sand, 0);
    for (int a = -1; a <= 1; ++a)
    {
        for (int b = (D == 3 ? -1 : 0); b <= (D == 3 ? 1 : 0); ++b)
        {
            p.add(vec<D>((2 + 0.9 * a) * diameter, 3 * radius, (2 + 0.9 * b) * diameter), radius,
                  density, Group::sand, 1);
        }
    }
    const std::size_t top =
        p.add(vec<D>(7 * diameter, 3 * radius, 7 * diameter), radius, density, Group::sand, 2);
    const std::size_t base =
        p.add(vec<D>(7 * diameter, radius, 7 * diameter), radius, density, Group::sand, 3);
    ExposureMap<D> map(box<D>(w, w, w), 0.05 * diameter);
    std::vector<double> f;
    map.compute(p, f);
    EXPECT_EQ(f[0], 0.0);            // fully covered: no drag
    EXPECT_NEAR(f[top], 1.0, 1e-12); // top of the pile: all of it visible
    EXPECT_EQ(f[base], 0.0);         // right under it
    EXPECT_GT(f[1], 0.0);            // the lid is visible
}

namespace
{

// Draws in [0, 1) from a linear congruential generator: the same numbers on every platform.
struct Draws
{
    unsigned state;
    double operator()()
    {
        state = state * 1664525u + 1013904223u;
        return (state >> 8) / double(1u << 24);
    }
};

// A random heap of `count` overlapping grains: x in [x0, x1), y in [0, height), z in [0, w),
// radii radius (low + spread u).
template <int D>
void addHeap(Particles<D>& p, Draws& uniform, int count, double x0, double x1, double height,
             double w, double low, double spread)
{
    for (int i = 0; i < count; ++i)
    {
        const double r = radius * (low + spread * uniform());
        p.add(vec<D>(x0 + (x1 - x0) * uniform(), height * uniform(), w * uniform()), r, density,
              Group::sand, i);
    }
}

} // namespace

TYPED_TEST(ExposureTest, MapOfStillGrainsWithTheMovingOnesAddedIsTheWholeMap)
{
    // computeStill + computeOver (a bed mostly asleep) against compute, on a random heap of
    // overlapping grains across the periodic sides; then a moving grain moves and the kept map
    // of the still ones still gives the whole map.
    constexpr int D = TypeParam::value;
    const double w = 12 * diameter;
    Particles<D> p;
    Draws uniform{12345u};
    addHeap(p, uniform, D == 3 ? 400 : 60, 0.0, w, 4 * diameter, w, 0.7, 0.6);
    std::vector<std::uint8_t> still(p.size());
    std::vector<int> moving;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        still[i] = uniform() < 0.8;
        if (!still[i])
        {
            moving.push_back(static_cast<int>(i));
        }
    }
    ASSERT_FALSE(moving.empty());
    ExposureMap<D> whole(box<D>(w, w, w), 0.1 * diameter), parts(box<D>(w, w, w), 0.1 * diameter);
    std::vector<double> expected, got;
    parts.computeStill(p, still);
    for (int round = 0; round < 2; ++round)
    {
        whole.compute(p, expected);
        parts.computeOver(p, moving, got);
        ASSERT_EQ(got.size(), expected.size());
        int exposed = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            EXPECT_EQ(got[i], expected[i]) << "grain " << i << ", round " << round;
            exposed += expected[i] > 0.0;
        }
        EXPECT_GT(exposed, 5);
        EXPECT_EQ(parts.owners(), whole.owners());
        p.position[moving[0]][verticalAxis] += 5 * diameter; // lifted above the heap
        p.position[moving[0]][0] += 0.37 * diameter;
    }
}

TYPED_TEST(ExposureTest, LeavingOutTheBuriedGrainsChangesNothing)
{
    // compute leaves out the grains it finds hidden (ExposureMap::compute); the map of every
    // grain (computeStill of all, computeOver of none) must be the same to the bit, on a deep
    // random heap across the periodic sides, with a plan whose columns do not fill whole blocks.
    constexpr int D = TypeParam::value;
    const double w = 11.3 * diameter;
    Particles<D> p;
    Draws uniform{271u};
    addHeap(p, uniform, D == 3 ? 3000 : 300, 0.0, w, 10 * diameter, w, 0.9, 0.2);
    p.entrained.assign(p.size(), Flight::inBed);
    p.entrained[7] = Flight::airborne; // not in the map
    ExposureMap<D> culled(box<D>(w, w, w), 0.1 * diameter), every(box<D>(w, w, w), 0.1 * diameter);
    std::vector<double> got, expected;
    culled.compute(p, got);
    every.computeStill(p, std::vector<std::uint8_t>(p.size(), 1));
    every.computeOver(p, {}, expected);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        ASSERT_EQ(got[i], expected[i]) << "grain " << i;
    }
    EXPECT_EQ(culled.owners(), every.owners());
    EXPECT_GT(culled.buriedGrains(), p.size() / 2); // most of a deep heap is buried
    const auto exposed = std::count_if(got.begin(), got.end(), [](double f) { return f > 0.0; });
    EXPECT_GT(static_cast<std::size_t>(exposed) + culled.buriedGrains(), p.size() / 2);
}

TYPED_TEST(ExposureTest, AReusedMapForgetsTheColumnsOfTheLastGrains)
{
    // The map resets only the columns its last grains reached (a rank's map costs what its own
    // grains cover): computed for a heap in one part of the plan, then for a heap elsewhere and
    // across the periodic seam, it must give what a new map gives, owners included; and again
    // after a sleeping-bed update (computeOver), which fills the whole map.
    constexpr int D = TypeParam::value;
    const double w = 10.7 * diameter;
    Draws uniform{99u};
    Particles<D> first, second;
    addHeap(first, uniform, D == 3 ? 600 : 80, 0.1 * w, 0.4 * w, 3 * diameter, w, 0.9, 0.2);
    addHeap(second, uniform, D == 3 ? 600 : 80, 0.8 * w, 1.2 * w, 3 * diameter, w, 0.9, 0.2);
    ExposureMap<D> reused(box<D>(w, w, w), 0.1 * diameter);
    std::vector<double> got, expected;
    reused.compute(first, got);
    reused.computeStill(first, std::vector<std::uint8_t>(first.size(), 1));
    for (int round = 0; round < 2; ++round)
    {
        reused.compute(second, got);
        ExposureMap<D> fresh(box<D>(w, w, w), 0.1 * diameter);
        fresh.compute(second, expected);
        EXPECT_EQ(got, expected) << "round " << round;
        EXPECT_EQ(reused.owners(), fresh.owners()) << "round " << round;
        reused.computeOver(first, {}, got); // the whole map, from the still grains' copy
    }
}

// The bed's motion over a run (dem::BedMotion): the crust's mean travel is the integral of its
// velocity, unwrapped across the periodic seam (a sheet may slide further than the box); sand
// held by the fixed bottom is not counted, free sand is.
template <class T> class BedMotionTest : public ::testing::Test
{
};
TYPED_TEST_SUITE(BedMotionTest, Dimensions);

TYPED_TEST(BedMotionTest, FollowsTheCrustAcrossTheSeamAndLeavesHeldSandOut)
{
    constexpr int D = TypeParam::value;
    EngineSettings<D> s;
    s.gravity.setZero();
    s.stiffnessScale = 1e-4; // (no grain touches another: only the time step's limit)
    const double length = 10 * diameter;
    Simulation<D> sim(box<D>(length, 20 * diameter, length), ContactParameters{}, s);
    sim.addGrain(vec<D>(2 * diameter, 10 * diameter, 2 * diameter), radius, density, Group::crust);
    sim.addGrain(vec<D>(6 * diameter, 14 * diameter, 6 * diameter), radius, density, Group::crust);
    sim.addGrain(vec<D>(2 * diameter, 2 * diameter, 2 * diameter), radius, density); // free sand
    sim.addGrain(vec<D>(6 * diameter, radius, 6 * diameter), radius, density);       // held sand
    sim.fixGrain(3);
    sim.particles().velocity[0][0] = 0.5; // [m/s]
    sim.particles().velocity[1][0] = 0.3;
    sim.particles().velocity[2][0] = 0.1;
    sim.setTimeStep(2e-6);
    BedMotion<D> motion;
    const long steps = 5000; // 0.01 s: the first crust grain crosses the seam twice
    for (long k = 0; k < steps; ++k)
    {
        sim.step();
        motion.add(sim, sim.timeStep());
    }
    const double t = steps * 2e-6;
    const auto n = motion.count(sim);
    EXPECT_EQ(n[BedMotion<D>::crust], 2.0);
    EXPECT_EQ(n[BedMotion<D>::sand], 1.0); // the held grain is not counted
    EXPECT_NEAR(motion.travelSum(BedMotion<D>::crust) / 2.0, 0.4 * t, 1e-12);
    EXPECT_GT(0.5 * t, length); // further than the box
    EXPECT_NEAR(motion.travelSum(BedMotion<D>::sand), 0.1 * t, 1e-12);
    EXPECT_NEAR(motion.lastVelocitySum(BedMotion<D>::crust), 0.8, 1e-12);
}
