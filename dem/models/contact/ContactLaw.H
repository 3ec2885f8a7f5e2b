// The arithmetic of contacts as small pure functions on numbers and vectors, so that it reads
// like the physics and can be tested on numbers alone: the spring–dashpot normal force, its
// restitution and duration, and the tangential spring with Coulomb limit (Cundall & Strack 1979).
// The contact models (models/contact/) compose their laws from these.
#pragma once

#include <cmath>

namespace dem
{

namespace contact
{

// Dashpot coefficient [N s/m] giving the damping ratio of a two-body oscillator.
inline double dampingCoefficient(double dampingRatio, double stiffness, double effectiveMass)
{
    return 2.0 * dampingRatio * std::sqrt(stiffness * effectiveMass);
}

inline double effectiveMass(double m1, double m2)
{
    return m1 * m2 / (m1 + m2);
}

// Magnitude of the normal force [N], positive when repulsive. approachSpeed > 0 while closing.
// The force is not clipped at zero: clipping would change the restitution away from
// restitutionCoefficient() below, which is what the damping ratio is meant to set.
inline double normalForce(double stiffness, double damping, double overlap, double approachSpeed)
{
    return stiffness * overlap + damping * approachSpeed;
}

// Coefficient of normal restitution of the linear spring–dashpot for a damping ratio β < 1.
inline double restitutionCoefficient(double dampingRatio)
{
    return std::exp(-M_PI * dampingRatio / std::sqrt(1.0 - dampingRatio * dampingRatio));
}

// Duration [s] of a normal contact: half a period of the damped oscillator.
inline double contactDuration(double stiffness, double effectiveMass, double dampingRatio)
{
    const double omega0 = std::sqrt(stiffness / effectiveMass);
    return M_PI / (omega0 * std::sqrt(1.0 - dampingRatio * dampingRatio));
}

// Tangential force from the spring history, updated in place.
//   shear            accumulated tangential displacement [m] (the contact's history)
//   normal           unit contact normal
//   slipVelocity     tangential relative velocity of the contact points [m/s]
//   coulombLimit     μ·max(Fn, 0) [N]
// The history is first turned into the current tangent plane (keeping its length), then
// incremented; when the trial force exceeds the Coulomb limit the force is capped and the
// spring is reset to the length that the capped force implies (sliding).
template <class VecT>
inline VecT tangentialForce(VecT& shear, const VecT& normal, const VecT& slipVelocity, double dt,
                            double stiffness, double damping, double coulombLimit)
{
    const double length2 = shear.squaredNorm();
    const double along = normal.dot(shear);
    // The turn per step is tiny: when the spring's component along the normal is below 1e-6 of
    // its length, rescaling would change it by less than 1e-12 and is skipped (no sqrt).
    if (along * along > 1e-12 * length2)
    {
        shear -= normal * along;
        const double projected2 = shear.squaredNorm();
        if (projected2 > 0.0)
        {
            shear *= std::sqrt(length2 / projected2);
        }
    }
    shear += slipVelocity * dt;
    VecT force = -stiffness * shear - damping * slipVelocity;
    const double force2 = force.squaredNorm();
    if (force2 > coulombLimit * coulombLimit)
    {
        force *= coulombLimit / std::sqrt(force2);
        shear = stiffness > 0.0 ? VecT(-(force + damping * slipVelocity) / stiffness)
                                : VecT(VecT::Zero());
    }
    return force;
}

} // namespace contact
} // namespace dem
