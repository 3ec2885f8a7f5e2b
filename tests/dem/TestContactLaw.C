// The contact kernels on numbers alone: restitution, dashpot, Coulomb cap, history rotation.
#include "models/contact/ContactLaw.H"

#include <Eigen/Core>
#include <gtest/gtest.h>

using namespace dem;

TEST(ContactLaw, RestitutionOfTheLinearDashpot)
{
    EXPECT_DOUBLE_EQ(contact::restitutionCoefficient(0.0), 1.0);
    // Table 1's beta = 0.2 gives e = 0.527 (DESIGN §4).
    EXPECT_NEAR(contact::restitutionCoefficient(0.2), 0.5266, 1e-4);
}

TEST(ContactLaw, DampingCoefficientIsTheFractionOfCritical)
{
    const double k = 2e6, m = 1e-8;
    EXPECT_DOUBLE_EQ(contact::dampingCoefficient(1.0, k, m), 2.0 * std::sqrt(k * m));
    EXPECT_DOUBLE_EQ(contact::dampingCoefficient(0.2, k, m), 0.4 * std::sqrt(k * m));
}

TEST(ContactLaw, TangentialForceIsCappedAtTheCoulombLimit)
{
    Eigen::Vector2d shear(1e-6, 0.0);
    const Eigen::Vector2d normal(0.0, 1.0), slip(0.0, 0.0);
    const double ks = 2e6, limit = 0.5; // spring alone would give 2 N
    const Eigen::Vector2d f = contact::tangentialForce(shear, normal, slip, 1e-8, ks, 0.0, limit);
    EXPECT_NEAR(f.norm(), limit, 1e-12);
    EXPECT_LT(f.x(), 0.0);
    // The spring is reset to the length that carries the capped force.
    EXPECT_NEAR(ks * shear.norm(), limit, 1e-12);
}

TEST(ContactLaw, HistoryTurnsWithTheContactKeepingItsLength)
{
    Eigen::Vector3d shear(1e-7, 1e-7, 0.0); // partly along the new normal
    const Eigen::Vector3d normal(0.0, 1.0, 0.0), slip = Eigen::Vector3d::Zero();
    contact::tangentialForce(shear, normal, slip, 1e-8, 2e6, 0.0, 1e9);
    EXPECT_NEAR(shear.dot(normal), 0.0, 1e-20);
    EXPECT_NEAR(shear.norm(), std::sqrt(2.0) * 1e-7, 1e-18);
}

TEST(ContactLaw, SpringIncrementsWithTheSlip)
{
    Eigen::Vector2d shear = Eigen::Vector2d::Zero();
    const Eigen::Vector2d normal(0.0, 1.0), slip(0.01, 0.0);
    const double dt = 1e-8, ks = 2e6;
    const Eigen::Vector2d f = contact::tangentialForce(shear, normal, slip, dt, ks, 0.0, 1e9);
    EXPECT_NEAR(shear.x(), 1e-10, 1e-24);
    EXPECT_NEAR(f.x(), -ks * 1e-10, 1e-16);
}
