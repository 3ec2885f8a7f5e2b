// Model selection by name (dem/models/): the tables list their models, an unknown name throws
// naming the key and the valid models, each model reads and checks its own coefficients, and a
// law selected by name is the one the engine's force loop uses.
#include "TestHelpers.H"

#include "Entrainment.H"
#include "models/BondModels.H"
#include "models/ContactModels.H"
#include "models/DragModels.H"
#include "models/LiftModels.H"
#include "models/TurbulenceModels.H"
#include "models/WindProfiles.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;
using namespace dem::test;

namespace
{
MapCoefficients contactCoeffs(double kn)
{
    MapCoefficients c("contact/linearSpringDashpotCoeffs");
    c.set("normalStiffness", kn).set("tangentialStiffness", 3e5);
    c.set("normalDampingRatio", 0.1).set("tangentialDampingRatio", 0.15).set("friction", 0.4);
    return c;
}

// The message of the InputError that f throws ("" if none).
template <class F> std::string inputError(F&& f, std::string* key = nullptr)
{
    try
    {
        f();
    }
    catch (const InputError& e)
    {
        if (key)
        {
            *key = e.key();
        }
        return e.what();
    }
    return "";
}
} // namespace

// Coefficients that record the keys a model reads.
class Recording : public MapCoefficients
{
public:
    using MapCoefficients::MapCoefficients;
    double number(const std::string& key) const override
    {
        read.push_back(key);
        return MapCoefficients::number(key);
    }
    std::pair<double, double> range(const std::string& key) const override
    {
        read.push_back(key);
        return MapCoefficients::range(key);
    }
    std::size_t choice(const std::string& key, const std::vector<std::string>& names) const override
    {
        read.push_back(key);
        return MapCoefficients::choice(key, names);
    }
    mutable std::vector<std::string> read;
};

// A model's keys() (the allowed keys of its <model>Coeffs) are exactly the keys its read() reads.
TEST(Models, EachModelDeclaresTheKeysItReads)
{
    Recording contact("c");
    contact.set("normalStiffness", 1e5).set("tangentialStiffness", 1e5);
    contact.set("normalDampingRatio", 0.2).set("tangentialDampingRatio", 0.2).set("friction", 0.3);
    LinearSpringDashpot::read(contact);
    EXPECT_EQ(contact.read, ContactModels::keysOf("linearSpringDashpot"));
    Recording bond("b");
    bond.setWord("stiffness", "youngsModulus");
    bond.set("youngsModulus", 1e6).set("stiffnessRatio", 1).set("normalStrength", 4e4, 5e4);
    bond.set("shearStrength", 4e4, 5e4);
    ParallelBond::read(bond);
    EXPECT_EQ(bond.read, BondModels::keysOf("parallelBond"));
    EXPECT_TRUE(DragModels::keysOf("schillerNaumann").empty());
    Recording partition("w");
    partition.set("grainShare", 0.7);
    DragPartition::read(partition);
    EXPECT_EQ(partition.read, WindProfiles::keysOf("dragPartition"));
    EXPECT_TRUE(ContactModels::keysOf("bogus").empty());
}

TEST(Models, TablesListTheirModels)
{
    EXPECT_EQ(ContactModels::names(), std::vector<std::string>{"linearSpringDashpot"});
    EXPECT_EQ(BondModels::names(), std::vector<std::string>{"parallelBond"});
    EXPECT_EQ(DragModels::names(),
              (std::vector<std::string>{"schillerNaumann", "diFelice", "gidaspow"}));
    EXPECT_EQ(TurbulenceModels::names(),
              (std::vector<std::string>{"none", "surfaceLayer", "kEpsilon"}));
    EXPECT_EQ(LiftModels::names(),
              (std::vector<std::string>{"none", "saffmanMei", "saffmanMeiMagnus", "zeng"}));
    EXPECT_EQ(WindProfiles::names(), (std::vector<std::string>{"logLaw", "dragPartition"}));
}

TEST(Models, AnUnknownNameNamesTheKeyAndTheValidModels)
{
    const MapCoefficients none;
    std::string key;
    const std::string what =
        inputError([&] { ContactModels::read("contact/model", "bogus", none); }, &key);
    EXPECT_EQ(key, "contact/model");
    EXPECT_NE(what.find("unknown model 'bogus'"), std::string::npos) << what;
    EXPECT_NE(what.find("valid models: linearSpringDashpot"), std::string::npos) << what;
    EXPECT_NE(inputError([&] { DragModels::read("wind/dragModel", "stokes", none); })
                  .find("valid models: schillerNaumann"),
              std::string::npos);
    EXPECT_NE(inputError([&] { BondModels::read("crust/bondModel", "glue", none); })
                  .find("valid models: parallelBond"),
              std::string::npos);
}

TEST(Models, LinearSpringDashpotReadsAndChecksItsCoefficients)
{
    const auto law = std::get<LinearSpringDashpot>(
        ContactModels::read("contact/model", "linearSpringDashpot", contactCoeffs(1e5)));
    EXPECT_EQ(law.coeffs().normalStiffness, 1e5);
    EXPECT_EQ(law.coeffs().tangentialStiffness, 3e5);
    EXPECT_EQ(law.coeffs().friction, 0.4);
    std::string key;
    MapCoefficients bad = contactCoeffs(-1.0);
    inputError([&] { LinearSpringDashpot::read(bad); }, &key);
    EXPECT_EQ(key, "contact/linearSpringDashpotCoeffs/normalStiffness");
    MapCoefficients missing("contact");
    missing.set("normalStiffness", 1e5);
    inputError([&] { LinearSpringDashpot::read(missing); }, &key);
    EXPECT_EQ(key, "contact/tangentialStiffness");
}

TEST(Models, ParallelBondRefusesAnInvertedStrengthRange)
{
    MapCoefficients c("crust/parallelBondCoeffs");
    c.set("youngsModulus", 1e6).set("stiffnessRatio", 1).set("shearStrength", 4e4, 5e4);
    c.set("normalStrength", 5e4, 4e4);
    std::string key;
    const std::string what = inputError([&] { ParallelBond::read(c); }, &key);
    EXPECT_EQ(key, "crust/parallelBondCoeffs/normalStrength");
    EXPECT_NE(what.find("min <= max"), std::string::npos) << what;
    c.set("normalStrength", 4e4, 5e4);
    const ParallelBond law = ParallelBond::read(c);
    EXPECT_EQ(law.meanNormalStrength(), 4.5e4);
    EXPECT_DOUBLE_EQ(law.normalStiffness(1e-4, 1e-4), 1e6 / 2e-4); // E / L
}

template <class T> class SelectedLaw : public ::testing::Test
{
};
TYPED_TEST_SUITE(SelectedLaw, Dimensions);

// Two grains pressed together at rest: the spring energy is kn stiffnessScale overlap^2 / 2 and
// the normal force kn stiffnessScale overlap, with the kn of the coefficients the law was read
// from (not the default's 2e6).
TYPED_TEST(SelectedLaw, TheEngineUsesTheLawReadByName)
{
    constexpr int D = TypeParam::value;
    const double kn = 1e5, scale = 0.5, overlap = 1e-3 * diameter;
    MapCoefficients coeffs = contactCoeffs(kn);
    coeffs.set("normalDampingRatio", 0.0); // no dashpot: the force is the spring's alone
    const ContactModel law = ContactModels::read("contact/model", "linearSpringDashpot", coeffs);
    EngineSettings<D> s;
    s.gravity.setZero();
    s.stiffnessScale = scale;
    Simulation<D> sim(box<D>(40 * diameter, 40 * diameter, 40 * diameter), law, s);
    const double mid = 20 * diameter;
    sim.addGrain(vec<D>(mid - 0.5 * (diameter - overlap), mid, mid), radius, density);
    sim.addGrain(vec<D>(mid + 0.5 * (diameter - overlap), mid, mid), radius, density);
    EXPECT_EQ(sim.normalStiffness(), kn * scale);
    EXPECT_STREQ(sim.contact().name(), "linearSpringDashpot");
    sim.refreshNeighbours();
    const double energy = 0.5 * kn * scale * overlap * overlap;
    EXPECT_NEAR(sim.energy().elastic, energy, 1e-12 * energy);
    // One step of a thousandth of the stable limit moves the grains by about 1e-7 of the overlap.
    sim.setTimeStep(1e-3 * sim.criticalTimeStep());
    sim.step();
    const double expected = kn * scale * overlap;
    EXPECT_NEAR(-sim.particles().force[0][0], expected, 1e-5 * expected);
    EXPECT_NEAR(sim.particles().force[1][0], expected, 1e-5 * expected);
}

TEST(Models, SchillerNaumannIsTheDragLawsCorrection)
{
    const SchillerNaumann law;
    EXPECT_EQ(law.correction(0.5), 1.0);
    EXPECT_NEAR(law.correction(10.0), 1.0 + 0.15 * std::pow(10.0, 0.687), 1e-12);
    EXPECT_FALSE(NoTurbulence::active);
    EXPECT_TRUE((NoTurbulence{}.fluctuation<3>(Vec<3>::Zero(), 0.0, 1.0).isZero()));
}

// The drag laws of the porous bed (models/drag/DiFelice.H, Gidaspow.H): the total fluid force on a
// grain over Stokes drag, f(Re, eps).
TEST(Models, GidaspowGivesErgunsPressureDropInAUniformBed)
{
    // n grains per volume, each pulled by 3 pi mu d (u_f - u_p) f: the force per volume is
    // Ergun's -dp/dx = 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 rho (1-eps) U^2 / (eps^3 d) at the
    // superficial velocity U = eps (u_f - u_p), for every eps below 0.8 and Re.
    const Gidaspow law;
    const double mu = 1.225 * 1.5e-5, rho = 1.225, d = 200e-6;
    for (const double eps : {0.36, 0.45, 0.6, 0.79})
    {
        for (const double re : {0.1, 1.0, 10.0, 100.0})
        {
            const double slip = re * mu / (rho * d);
            const double n = (1.0 - eps) / (M_PI * d * d * d / 6.0);
            const double perVolume = n * 3.0 * M_PI * mu * d * slip * law.correction(re, eps);
            const double u = eps * slip;
            const double ergun =
                150.0 * mu * (1 - eps) * (1 - eps) * u / (eps * eps * eps * d * d) +
                1.75 * rho * (1 - eps) * u * u / (eps * eps * eps * d);
            EXPECT_NEAR(perVolume, ergun, 1e-12 * ergun) << "eps " << eps << ", Re " << re;
        }
    }
    // Above 0.8 Wen & Yu's, which is Schiller–Naumann's at eps = 1.
    EXPECT_NEAR(law.correction(10.0, 1.0), SchillerNaumann{}.correction(10.0), 1e-12);
}

TEST(Models, DiFeliceLimitsAndErgun)
{
    const DiFelice law;
    // eps = 1, Re -> 0: C_d Re / 24 -> 4.8^2 / 24 = 0.96 of Stokes drag (Dallavalle's C_d).
    EXPECT_NEAR(law.correction(0.0, 1.0), 0.96, 1e-12);
    // The formula, at one point: Re 10, eps 0.5 (Re_p = 5).
    const double rep = 5.0, chi = 3.7 - 0.65 * std::exp(-0.5 * std::pow(1.5 - std::log10(rep), 2));
    const double cd = std::pow(0.63 + 4.8 / std::sqrt(rep), 2);
    EXPECT_NEAR(law.correction(10.0, 0.5), cd * 10.0 * std::pow(0.5, 2.0 - chi) / 24.0 / 0.5,
                1e-12);
    // Against Ergun in a packed bed at eps = 0.45 and Re 0.1: what docs/coupling.md quotes
    // (Di Felice's law was fitted to suspensions; it falls short of Ergun in packed beds).
    const double eps = 0.45, re = 0.1;
    const double ratio = 18.0 * (1 - eps) * law.correction(re, eps) * eps * eps * eps /
                         (150.0 * (1 - eps) * (1 - eps) * eps);
    EXPECT_GT(ratio, 0.7);
    EXPECT_LT(ratio, 0.9);
}

// The shear lift (models/lift/SaffmanMei.H) against Saffman's analytic value and Mei's correction,
// in air of rho = 1.2 kg/m^3, nu = 1.5e-5 m^2/s (mu = 1.8e-5 Pa s).
TEST(Models, SaffmanMeiLiftIsSaffmansAtSmallReynoldsNumbers)
{
    const FluidProperties air{1.2, 1.5e-5};
    const SaffmanMei lift;
    // a = 50 um, G = 1000 1/s, u_r = 5 mm/s: Re = 0.033, Re_G^(1/2) / Re = 24 (Saffman's regime):
    // F = 6.46 mu a^2 u_r (G / nu)^(1/2) = 1.187e-11 N (Saffman 1968), Mei's factor 1.0002
    // (beta = 10)
    const double saffman = 6.46 * 1.8e-5 * 50e-6 * 50e-6 * 5e-3 * std::sqrt(1000 / 1.5e-5);
    EXPECT_NEAR(saffman, 1.187e-11, 0.001e-11);
    const Vec<2> f = lift.force<2>(100e-6, Vec<2>(5e-3, 0.0), 1000.0, air);
    EXPECT_NEAR(f[1] / saffman, 1.0, 0.005);
    EXPECT_EQ(f[0], 0.0);
    EXPECT_NEAR(SaffmanMei::correction(0.0, 1e-6), 1.0, 1e-3);
}

TEST(Models, SaffmanMeiLiftHasMeisCorrectionAtFiniteReynoldsNumbers)
{
    const FluidProperties air{1.2, 1.5e-5};
    const SaffmanMei lift;
    // a = 100 um, G = 200 1/s, u_r = 0.3 m/s: Re = 4, beta = 0.0667, Mei's f = 0.6985 of
    // Saffman's 1.274e-9 N: 8.90e-10 N
    EXPECT_NEAR(SaffmanMei::correction(4.0, 0.2e-3 * 200 / 0.6), 0.6985, 5e-4);
    const Vec<3> f = lift.force<3>(200e-6, Vec<3>(0.3, 0.0, 0.0), 200.0, air);
    EXPECT_NEAR(f[1], 8.90e-10, 0.01e-10);
    EXPECT_EQ(f[2], 0.0);
    // Re > 40: 0.0524 (beta Re)^(1/2); Mei's two branches meet within 16 % at Re = 40 (beta 0.1:
    // 0.121 below, 0.105 above; his fit is not continuous there)
    EXPECT_NEAR(SaffmanMei::correction(50.0, 0.1), 0.0524 * std::sqrt(5.0), 1e-12);
    EXPECT_NEAR(SaffmanMei::correction(40.0, 0.1) / (0.0524 * std::sqrt(4.0)), 1.0, 0.2);
}

TEST(Models, SaffmanMeiLiftPushesALaggingGrainTowardsTheFasterAir)
{
    const FluidProperties air{1.2, 1.5e-5};
    const SaffmanMei lift;
    const double d = 200e-6;
    // slower than the air in a wind that grows upwards: up; faster than the air: down; the shear
    // reversed: reversed; no slip or no shear: none
    EXPECT_GT((lift.force<2>(d, Vec<2>(1.0, 0.0), 4000.0, air)[1]), 0.0);
    EXPECT_LT((lift.force<2>(d, Vec<2>(-1.0, 0.0), 4000.0, air)[1]), 0.0);
    EXPECT_LT((lift.force<2>(d, Vec<2>(1.0, 0.0), -4000.0, air)[1]), 0.0);
    EXPECT_TRUE((lift.force<2>(d, Vec<2>::Zero(), 4000.0, air).isZero()));
    EXPECT_TRUE((lift.force<2>(d, Vec<2>(1.0, 0.0), 0.0, air).isZero()));
    // a vertical slip in the same shear gives a streamwise force (u_r x omega): -u_r,y G
    const Vec<2> rising = lift.force<2>(d, Vec<2>(0.0, -0.5), 4000.0, air);
    EXPECT_GT(rising[0], 0.0);
    EXPECT_EQ(rising[1], 0.0);
    EXPECT_FALSE(NoLift::active);
    EXPECT_TRUE((NoLift{}.force<3>(d, Vec<3>(1.0, 0.0, 0.0), 4000.0, air).isZero()));
}

TEST(Models, MagnusLiftHasRubinowAndKellersLimitAndOesterlesCoefficient)
{
    // Oesterlé & Bui Dinh: C_LR(Re_R = 1, Re = 10) = 0.1375, C_LR(20, 50) = 0.4228 (their formula;
    // the design note's T4), tending to Re_R / Re as Re -> 0.
    EXPECT_NEAR(SaffmanMeiMagnus::coefficient(1.0, 10.0), 0.1375, 5e-4);
    EXPECT_NEAR(SaffmanMeiMagnus::coefficient(20.0, 50.0), 0.4228, 5e-4);
    EXPECT_NEAR(SaffmanMeiMagnus::coefficient(1e-6, 1e-5) / 0.1, 1.0, 1e-3);
    // Creeping flow: F = pi a^3 rho Omega x (u_p - u_f) (Rubinow & Keller 1961). A grain moving
    // downwind through still air (slip -v e_x) with backspin omega_z > 0 is pushed up.
    const FluidProperties air{1.2, 1.5e-5};
    const double d = 20e-6, a = d / 2, v = 1e-3, omega = 50.0;
    const Vec<2> up = SaffmanMeiMagnus::rotationForce<2>(d, Vec<2>(-v, 0.0), 0.0, omega, air);
    const double rk = M_PI * a * a * a * air.density * omega * v;
    EXPECT_NEAR(up[1] / rk, 1.0, 2e-3);
    EXPECT_NEAR(up[0], 0.0, 1e-12 * rk);
    // The same in 3D about z; a spin about the wind's own axis gives no force.
    const Vec<3> up3 =
        SaffmanMeiMagnus::rotationForce<3>(d, Vec<3>(-v, 0.0, 0.0), 0.0, Vec<3>(0, 0, omega), air);
    EXPECT_NEAR(up3[1] / rk, 1.0, 2e-3);
    EXPECT_TRUE(
        (SaffmanMeiMagnus::rotationForce<3>(d, Vec<3>(-v, 0.0, 0.0), 0.0, Vec<3>(omega, 0, 0), air)
             .isZero()));
    // A grain at rest that does not spin, in the wind's shear: Omega = +G/2 e_z, pushed down;
    // spinning with the air (omega_z = -G/2): no rotation lift.
    const double g = 4000.0;
    EXPECT_LT((SaffmanMeiMagnus::rotationForce<2>(200e-6, Vec<2>(1.0, 0.0), g, 0.0, air)[1]), 0.0);
    EXPECT_TRUE(
        (SaffmanMeiMagnus::rotationForce<2>(200e-6, Vec<2>(1.0, 0.0), g, -g / 2, air).isZero()));
    // saffmanMeiMagnus = saffmanMei + the rotation lift
    const Vec<2> slip(1.0, 0.1);
    const Vec<2> both = SaffmanMeiMagnus{}.force<2>(200e-6, slip, g, air, LiftGrain<2>{30.0, true});
    const Vec<2> sum = SaffmanMei{}.force<2>(200e-6, slip, g, air) +
                       SaffmanMeiMagnus::rotationForce<2>(200e-6, slip, g, 30.0, air);
    EXPECT_NEAR((both - sum).norm(), 0.0, 1e-15 * sum.norm());
}

TEST(Models, ZengWallLiftMeetsLeightonAndAcrivosAndZengsSimulations)
{
    // C_L -> 5.87 as Re -> 0: F = 9.22 rho G^2 a^4 for U = G a (Leighton & Acrivos 1985).
    EXPECT_NEAR(ZengWall::coefficient(0.0), 2 * 9.22 / M_PI, 0.01);
    const FluidProperties air{1.2, 1.5e-5};
    const double a = 5e-6, g = 10.0, u = g * a; // Re = 6.7e-6
    const Vec<2> f = ZengWall{}.force<2>(2 * a, Vec<2>(u, 0.0), g, air);
    EXPECT_NEAR(f[1] / (9.22 * air.density * g * g * a * a * a * a), 1.0, 0.01);
    EXPECT_EQ(f[0], 0.0);
    // Zeng et al.'s simulations at a gap of 0.005 d (their Table I): within 6 %.
    for (const auto& [re, cl] : {std::pair{2.0, 2.653}, {10.0, 1.305}, {200.0, 0.3384}})
    {
        EXPECT_NEAR(ZengWall::coefficient(re) / cl, 1.0, 0.06) << "Re " << re;
    }
    // Up whichever way the air passes; an airborne grain has Saffman-Mei with Magnus instead.
    const Vec<2> back = ZengWall{}.force<2>(200e-6, Vec<2>(-0.3, 0.0), 1000.0, air);
    EXPECT_GT(back[1], 0.0);
    EXPECT_EQ(back[1], (ZengWall{}.force<2>(200e-6, Vec<2>(0.3, 0.0), 1000.0, air)[1]));
    const LiftGrain<3> flying{Vec<3>(0, 0, 20.0), true};
    const Vec<3> slip(0.3, 0.05, 0.0);
    EXPECT_EQ((ZengWall{}.force<3>(200e-6, slip, 1000.0, air, flying)),
              (SaffmanMeiMagnus{}.force<3>(200e-6, slip, 1000.0, air, flying)));
}
