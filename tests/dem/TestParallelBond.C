// Parallel bonds: a bonded pair breaks in tension at sigma_c A, in shear at tau_c A and in
// bending at M = sigma_c I_b / r_b, then interacts by contact only; a bonded chain deflects as an
// Euler–Bernoulli cantilever; the bond radius follows from the crust strength.
#include "TestHelpers.H"

#include <gtest/gtest.h>

using namespace dem;
using namespace dem::test;

template <class T> class ParallelBondTest : public ::testing::Test
{
};
TYPED_TEST_SUITE(ParallelBondTest, Dimensions);

namespace
{
constexpr double strength = 4.5e4; // [Pa] sigma_c = tau_c, one value so the break is exact
constexpr double bondRadius = 0.5 * radius;

// Two touching grains, bonded, both held kinematically (fixed grains keep the velocity given).
template <int D> Simulation<D> bondedPair()
{
    EngineSettings<D> s;
    s.gravity.setZero();
    Simulation<D> sim(box<D>(20 * diameter, 20 * diameter, 20 * diameter), ContactParameters{}, s);
    sim.addGrain(vec<D>(10 * diameter, 10 * diameter, 10 * diameter), radius, density);
    sim.addGrain(vec<D>(9 * diameter, 10 * diameter, 10 * diameter), radius, density);
    sim.addBond(0, 1, bondRadius, strength, strength);
    sim.fixGrain(0);
    sim.fixGrain(1);
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    return sim;
}

// Runs until the bond breaks; returns the value of load(bond) one step before.
template <int D, class Load> double loadAtBreak(Simulation<D>& sim, Load load)
{
    double last = 0.0;
    for (long step = 0; step < 10000000 && !sim.bonds()[0].broken; ++step)
    {
        last = load(sim.bonds()[0]);
        sim.step();
    }
    EXPECT_TRUE(sim.bonds()[0].broken);
    EXPECT_EQ(sim.bondsBroken(), 1u);
    // the break's record: its step's time, the grains' ids, the mode, the bond's midpoint
    EXPECT_EQ(sim.bondBreaks().size(), 1u);
    if (!sim.bondBreaks().empty())
    {
        const BondBreak<D>& e = sim.bondBreaks()[0];
        EXPECT_NEAR(e.time, sim.time() - sim.timeStep(), 1e-12);
        EXPECT_EQ(e.i, sim.particles().id[0]);
        EXPECT_EQ(e.j, sim.particles().id[1]);
        EXPECT_EQ(e.failure, sim.bonds()[0].failure);
        const Vec<D> mid = 0.5 * (sim.particles().position[0] + sim.particles().position[1]);
        EXPECT_LT((e.position - mid).norm(), 0.01 * diameter);
    }
    return last;
}
} // namespace

TYPED_TEST(ParallelBondTest, BreaksInTensionAtSigmaCTimesArea)
{
    constexpr int D = TypeParam::value;
    auto sim = bondedPair<D>();
    sim.particles().velocity[0][0] = 0.01; // [m/s] grain 0 pulled away along the bond axis
    const double f = loadAtBreak(sim, [](const Bond<D>& b) { return -b.normalForce; });
    EXPECT_NEAR(f / (strength * bond::area(bondRadius)), 1.0, 0.005);
    EXPECT_EQ(sim.bonds()[0].failure, BondFailure::tension);
    // After the break the grains are apart: no force at all.
    sim.step();
    EXPECT_NEAR(sim.particles().force[0].norm(), 0.0, 1e-30);
}

TYPED_TEST(ParallelBondTest, BreaksInShearAtTauCTimesArea)
{
    constexpr int D = TypeParam::value;
    auto sim = bondedPair<D>();
    sim.particles().velocity[0][1] = 0.01; // across the bond axis, no spin
    const double f = loadAtBreak(sim, [](const Bond<D>& b) { return b.shearForce.norm(); });
    EXPECT_NEAR(f / (strength * bond::area(bondRadius)), 1.0, 0.005);
    EXPECT_EQ(sim.bonds()[0].failure, BondFailure::shear);
}

TYPED_TEST(ParallelBondTest, BreaksInBendingAtSigmaCIOverR)
{
    constexpr int D = TypeParam::value;
    auto sim = bondedPair<D>();
    // Opposite spins about z: the contact points do not slip, the bond only bends.
    if constexpr (D == 2)
    {
        sim.particles().angularVelocity[0] = 10.0;
        sim.particles().angularVelocity[1] = -10.0;
    }
    else
    {
        sim.particles().angularVelocity[0][2] = 10.0;
        sim.particles().angularVelocity[1][2] = -10.0;
    }
    const double m = loadAtBreak(sim,
                                 [](const Bond<D>& b)
                                 {
                                     if constexpr (D == 2)
                                     {
                                         return std::abs(b.moment);
                                     }
                                     else
                                     {
                                         return b.moment.norm();
                                     }
                                 });
    const double expected = strength * bond::secondMoment(bondRadius) / bondRadius;
    EXPECT_NEAR(m / expected, 1.0, 0.005);
    EXPECT_LT(sim.bonds()[0].shearForce.norm(), 1e-3 * strength * bond::area(bondRadius));
    EXPECT_EQ(sim.bonds()[0].failure, BondFailure::bending);
}

TEST(ParallelBond, BreaksInTwistAtTauCJOverR)
{
    // 3D: opposite spins about the bond's axis (x) twist it; it breaks when |Mt| r_b / J = tau_c.
    auto sim = bondedPair<3>();
    sim.particles().angularVelocity[0][0] = 10.0;
    sim.particles().angularVelocity[1][0] = -10.0;
    const double m = loadAtBreak(sim, [](const Bond<3>& b) { return b.moment.norm(); });
    EXPECT_NEAR(m / (strength * bond::polarMoment(bondRadius) / bondRadius), 1.0, 0.005);
    EXPECT_EQ(sim.bonds()[0].failure, BondFailure::twist);
}

TYPED_TEST(ParallelBondTest, AfterBreakingTheContactLawAloneActs)
{
    constexpr int D = TypeParam::value;
    auto sim = bondedPair<D>();
    sim.particles().velocity[0][0] = 0.01;
    loadAtBreak(sim, [](const Bond<D>& b) { return -b.normalForce; });
    // Push the grains back into each other: the force is the contact's kn * overlap (+ damping).
    sim.particles().velocity[0][0] = -0.01;
    const double gap =
        (sim.particles().position[0] - sim.particles().position[1]).norm() - diameter;
    sim.run(static_cast<long>((gap + 1e-7) / 0.01 / sim.timeStep()));
    const double overlap =
        diameter - (sim.particles().position[0] - sim.particles().position[1]).norm();
    ASSERT_GT(overlap, 0.0);
    const double mEff = 0.5 * grainMass();
    const double expected = 2e6 * overlap + 2 * 0.2 * std::sqrt(2e6 * mEff) * 0.01;
    EXPECT_NEAR(sim.particles().force[0][0] / expected, 1.0, 1e-3);
    EXPECT_EQ(sim.intactBonds(), 0u);
}

TYPED_TEST(ParallelBondTest, ChainDeflectsAsAnEulerBernoulliCantilever)
{
    constexpr int D = TypeParam::value;
    EngineSettings<D> s;
    s.gravity.setZero();
    const int bonds = 10;
    const double spacing = 1.001 * diameter; // a hair apart: bonds only, no contacts
    Simulation<D> sim(box<D>(40 * diameter, 40 * diameter, 40 * diameter), ContactParameters{}, s);
    BondParameters bp;
    bp.youngsModulus = 1e8; // [Pa] stiffer than Table 1 so the test is short; physics the same
    sim.setBondModel(bp);
    for (int k = 0; k <= bonds; ++k)
    {
        sim.addGrain(vec<D>(5 * diameter + k * spacing, 20 * diameter, 20 * diameter), radius,
                     density);
        if (k > 0)
        {
            sim.addBond(k - 1, k, bondRadius, 1e12, 1e12);
        }
    }
    sim.fixGrain(0); // the clamp
    const double length = bonds * spacing;
    const double inertia = bond::secondMoment(bondRadius);
    const double load = 1e-3 * 3.0 * bp.youngsModulus * inertia / (length * length); // tip 1e-3 L
    // Tip load and a viscous damping that brings the chain to rest.
    const double rate = 2.0 * std::sqrt(3.0 * bp.youngsModulus * inertia / std::pow(length, 3) /
                                        (0.25 * bonds * grainMass()));
    sim.addForceHook(
        [&](Simulation<D>& sm)
        {
            auto& p = sm.particles();
            p.force[bonds][verticalAxis] -= load;
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                p.force[i] -= rate * p.mass[i] * p.velocity[i];
                p.torque[i] -= rate * 0.4 * p.mass[i] * radius * radius * p.angularVelocity[i];
            }
        });
    sim.setTimeStep(0.5 * sim.criticalTimeStep());
    const double period = 2 * M_PI / (0.5 * rate);
    sim.run(static_cast<long>(10 * period / sim.timeStep()));
    const double deflection = 20 * diameter - sim.particles().position[bonds][verticalAxis];
    // Each bond is a rotational spring E I_b / L with L = 2r = d; the chain's pitch is 1.001 d.
    const double eulerBernoulli = load * std::pow(length, 3) / (3.0 * bp.youngsModulus * inertia);
    EXPECT_NEAR(deflection / eulerBernoulli, 1.0, 0.05);
    EXPECT_LT(sim.maxSpeed(), 1e-3 * deflection / period); // at rest: static deflection
}

namespace
{
// A straight chain of `bonds` + 1 touching grains along x, each bonded to the next, grain 0 held
// (the clamp), at the shipped settings of the crust cases: Table 1 contacts at stiffness scale
// 1e-3, the time step at 0.2 of the stable limit, the bond radius of CS = 100 G and Table 1's
// strengths; no gravity. `load` acts on the last grain; a viscous damping of `rate` [1/s] on
// every grain brings the chain to rest. Returns the last grain's displacement at rest.
// omega [1/s]: the chain's lowest mode under the load; the damping is critical for it.
template <int D>
Vec<D> chainAtRest(const BondParameters& bp, int bonds, const Vec<D>& load, double omega)
{
    const double rate = 2.0 * omega, restTime = 20.0 / omega;
    EngineSettings<D> s;
    s.gravity.setZero();
    s.stiffnessScale = 1e-3;
    Simulation<D> sim(box<D>(40 * diameter, 40 * diameter, 40 * diameter), ContactParameters{}, s);
    sim.setBondModel(bp);
    const double rb = bondRadiusFromStrength(100.0, grainMass() * 9.81, bp.meanNormalStrength());
    for (int k = 0; k <= bonds; ++k)
    {
        sim.addGrain(vec<D>(5 * diameter + k * diameter, 20 * diameter, 20 * diameter), radius,
                     density);
        if (k > 0)
        {
            sim.addBond(k - 1, k, rb, bp.normalStrengthMin, bp.shearStrengthMin);
        }
    }
    sim.fixGrain(0);
    const Vec<D> start = sim.particles().position[bonds];
    sim.addForceHook(
        [&](Simulation<D>& sm)
        {
            auto& p = sm.particles();
            p.force[bonds] += load;
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                p.force[i] -= rate * p.mass[i] * p.velocity[i];
                p.torque[i] -= rate * 0.4 * p.mass[i] * radius * radius * p.angularVelocity[i];
            }
        });
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    sim.run(static_cast<long>(restTime / sim.timeStep()));
    EXPECT_EQ(sim.intactBonds(), static_cast<std::size_t>(bonds)); // elastic: none broke
    const Vec<D> moved = sim.particles().position[bonds] - start;
    EXPECT_LT(sim.maxSpeed() / omega, 1e-3 * moved.norm()); // at rest
    return moved;
}

// The bond's modulus [Pa] of each stiffness choice at the chain's settings: E, or the contacts'
// kn L / (pi r^2) with kn at stiffness scale 1e-3.
double chainModulus(const BondParameters& bp)
{
    return bp.stiffness == BondStiffness::contact ? 2e6 * 1e-3 * diameter / (M_PI * radius * radius)
                                                  : bp.youngsModulus;
}

BondParameters withStiffness(BondStiffness choice)
{
    BondParameters bp; // Table 1: E = 1e6 Pa, strengths 4e4..5e4 Pa
    bp.stiffness = choice;
    return bp;
}
} // namespace

// A chain of touching grains bends as an Euler–Bernoulli cantilever of the bond's E I_b: the
// contacts (central forces, no rolling resistance) take no part in bending, since the bond turns
// about its axis's midpoint and the centres keep their distance. Tip load for a deflection of
// 1e-3 of the length; each bond is a rotational spring E I_b / L at its midpoint, so the chain of
// n bonds deflects as a beam of length n L to 1/(4 n^2) (0.7 % for 6 bonds).
TYPED_TEST(ParallelBondTest, ATouchingChainAtTheShippedSettingsBendsAsABeamOfTheBondsModulus)
{
    constexpr int D = TypeParam::value;
    const int bonds = 6;
    const double length = bonds * diameter;
    const double rb = bondRadiusFromStrength(100.0, grainMass() * 9.81, 4.5e4);
    const double inertia = bond::secondMoment(rb);
    for (BondStiffness choice : {BondStiffness::youngsModulus, BondStiffness::contact})
    {
        const BondParameters bp = withStiffness(choice);
        const double e = chainModulus(bp);
        const double k = 3.0 * e * inertia / std::pow(length, 3); // [N/m] at the tip
        const double load = 1e-3 * length * k;
        const double omega = std::sqrt(k / (0.25 * bonds * grainMass()));
        Vec<D> down = Vec<D>::Zero();
        down[verticalAxis] = -load;
        const Vec<D> moved = chainAtRest<D>(bp, bonds, down, omega);
        const double eulerBernoulli = load / k;
        EXPECT_NEAR(-moved[verticalAxis] / eulerBernoulli, 1.0, 0.02)
            << "stiffness " << ParallelBond::stiffnessNames()[static_cast<int>(choice)];
        // the largest tensile stress, at the clamp, is far below sigma_c: an elastic response
        EXPECT_LT(load * length * rb / inertia, 1e-2 * bp.normalStrengthMin);
    }
}

// Along its axis the same chain is two springs: in tension the bonds alone (n L / (E A_b)); in
// compression the bonds and the contacts in parallel (n / (kn + kn_b A_b)), since touching grains
// push on each other through the contact law. With the paper's E the bond is some 1600 times
// softer than the scaled contact at CS 100 G; with the contacts' modulus, (r / r_b)^2 = 130 times.
TYPED_TEST(ParallelBondTest,
           ATouchingChainIsHeldInTensionByItsBondsAndInCompressionAlsoByItsContacts)
{
    constexpr int D = TypeParam::value;
    const int bonds = 6;
    const double rb = bondRadiusFromStrength(100.0, grainMass() * 9.81, 4.5e4);
    const double kn = 2e6 * 1e-3; // [N/m] the scaled contact
    for (BondStiffness choice : {BondStiffness::youngsModulus, BondStiffness::contact})
    {
        const BondParameters bp = withStiffness(choice);
        const double bond = chainModulus(bp) / diameter * bond::area(rb); // [N/m] kn_b A_b
        for (double sign : {1.0, -1.0})
        {
            const double spring = sign > 0 ? bond : bond + kn; // one link
            const double k = spring / bonds;
            // a stretch of 1e-4 d per link
            const double load = 1e-4 * diameter * spring;
            const double omega = std::sqrt(k / (0.5 * bonds * grainMass()));
            Vec<D> pull = Vec<D>::Zero();
            pull[0] = sign * load;
            const Vec<D> moved = chainAtRest<D>(bp, bonds, pull, omega);
            EXPECT_NEAR(moved[0] / (sign * load / k), 1.0, 0.01)
                << (sign > 0 ? "tension" : "compression") << ", stiffness "
                << ParallelBond::stiffnessNames()[static_cast<int>(choice)];
        }
    }
}

// stiffness contact: kn_b = kn / (pi min(ri, rj)^2), following the stiffness scale; the paper's
// E / L does not move with it.
TEST(ParallelBond, StiffnessContactFollowsTheContactsAndTheirScale)
{
    EngineSettings<2> s;
    s.stiffnessScale = 1e-3;
    Simulation<2> sim(box<2>(20 * diameter, 20 * diameter), ContactParameters{}, s);
    const double ri = radius, rj = 0.8 * radius;
    sim.setBondModel(withStiffness(BondStiffness::youngsModulus));
    EXPECT_NEAR(sim.bondNormalStiffness(ri, rj), 1e6 / (ri + rj), 1e-6 * 1e6 / (ri + rj));
    sim.setStiffnessScale(1e-2);
    EXPECT_NEAR(sim.bondNormalStiffness(ri, rj), 1e6 / (ri + rj), 1e-6 * 1e6 / (ri + rj));
    sim.setBondModel(withStiffness(BondStiffness::contact));
    const double matched = 2e6 * 1e-2 / (M_PI * rj * rj);
    EXPECT_NEAR(sim.bondNormalStiffness(ri, rj) / matched, 1.0, 1e-12);
    sim.setStiffnessScale(1e-3);
    EXPECT_NEAR(sim.bondNormalStiffness(ri, rj) / (0.1 * matched), 1.0, 1e-12);
    EXPECT_NEAR(sim.bondModel().shearStiffness(ri, rj), sim.bondNormalStiffness(ri, rj), 1e-9);
}

// The choice is read from parallelBondCoeffs/stiffness; youngsModulus beside stiffness contact
// is refused (it would be ignored).
TEST(ParallelBond, ReadsTheStiffnessChoiceAndRefusesAModulusItWouldIgnore)
{
    MapCoefficients c("crust/parallelBondCoeffs");
    c.set("stiffnessRatio", 1).set("normalStrength", 4e4, 5e4).set("shearStrength", 4e4, 5e4);
    c.set("youngsModulus", 1e6);
    EXPECT_EQ(ParallelBond::read(c).coeffs().stiffness, BondStiffness::youngsModulus);
    c.setWord("stiffness", "youngsModulus");
    EXPECT_EQ(ParallelBond::read(c).coeffs().youngsModulus, 1e6);
    c.setWord("stiffness", "contact");
    try
    {
        ParallelBond::read(c);
        ADD_FAILURE() << "youngsModulus with stiffness contact was accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("crust/parallelBondCoeffs/youngsModulus"),
                  std::string::npos)
            << e.what();
    }
    MapCoefficients m("crust/parallelBondCoeffs");
    m.set("stiffnessRatio", 1).set("normalStrength", 4e4, 5e4).set("shearStrength", 4e4, 5e4);
    m.setWord("stiffness", "contact");
    EXPECT_EQ(ParallelBond::read(m).coeffs().stiffness, BondStiffness::contact);
    m.setWord("stiffness", "glue");
    EXPECT_THROW(ParallelBond::read(m), InputError);
}

TEST(ParallelBond, RadiusFromCrustStrength)
{
    const double weight = grainMass() * 9.81; // G [N]
    const BondParameters bp;                  // Table 1: sigma_c in 4e4..5e4 Pa
    for (double cs : {100.0, 500.0})
    {
        const double rb = bondRadiusFromStrength(cs, weight, bp.meanNormalStrength());
        EXPECT_NEAR(bp.meanNormalStrength() * M_PI * rb * rb / (cs * weight), 1.0, 1e-12);
    }
    // DESIGN §4: for CS = 100 the bond radius is about 0.09 r.
    EXPECT_NEAR(bondRadiusFromStrength(100, weight, 4.5e4) / radius, 0.087, 0.002);
    EXPECT_EQ(bondRadiusFromStrength(0, weight, 4.5e4), 0.0);
}
