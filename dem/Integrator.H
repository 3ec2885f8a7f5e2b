// The time integration of the engine: velocity Verlet for translation and rotation, as a half
// kick (v += dt/2 F/m, omega += dt/2 T/I) followed, in the first half of a step, by the drift
// (x += dt v). Pure functions on the grain storage; Simulation calls them around its force loops.
#pragma once

#include "Particles.H"

#include <cstddef>
#include <limits>
#include <vector>

namespace dem
{
namespace integrator
{

// velocityVerlet (below) for grains 0 .. count-1, on the arrays as plain doubles so that the
// compiler makes SIMD lanes of grains; the same arithmetic as the listed loop below, in the same
// order.
template <bool Drift, int D>
double velocityVerletAll(Particles<D>& p, std::size_t count, double dt,
                         const std::vector<Vec<D>>& positionAtBuild, double maxMove2)
{
    constexpr int S = sizeof(Spin<D>) / sizeof(double);
    const double h = 0.5 * dt;
    double* __restrict v = reinterpret_cast<double*>(p.velocity.data());
    double* __restrict w = reinterpret_cast<double*>(p.angularVelocity.data());
    const double* __restrict f = reinterpret_cast<const double*>(p.force.data());
    const double* __restrict t = reinterpret_cast<const double*>(p.torque.data());
    const double* __restrict inverseMass = p.inverseMass.data();
    const double* __restrict inverseInertia = p.inverseInertia.data();
    for (std::size_t i = 0; i < count; ++i)
    {
        const double a = h * inverseMass[i], b = h * inverseInertia[i];
        for (int c = 0; c < D; ++c)
        {
            v[D * i + c] += a * f[D * i + c];
        }
        for (int c = 0; c < S; ++c)
        {
            w[S * i + c] += b * t[S * i + c];
        }
    }
    if constexpr (Drift)
    {
        double* __restrict x = reinterpret_cast<double*>(p.position.data());
        const double* __restrict x0 = reinterpret_cast<const double*>(positionAtBuild.data());
        bool invalid = false;
        for (std::size_t i = 0; i < count; ++i)
        {
            double move2 = 0.0;
            for (int c = 0; c < D; ++c)
            {
                x[D * i + c] += dt * v[D * i + c];
                const double e = x[D * i + c] - x0[D * i + c];
                move2 = c == 0 ? e * e : move2 + e * e;
            }
            invalid |= !(move2 == move2); // NaN: the rebuild's check must see it
            maxMove2 = move2 > maxMove2 ? move2 : maxMove2;
        }
        if (invalid)
        {
            return std::numeric_limits<double>::quiet_NaN();
        }
    }
    return maxMove2;
}

// The half kick (and with Drift the drift) of the listed grains (Listed) or of grains
// 0 .. count-1, over a step dt. Returns the largest squared displacement from positionAtBuild of
// a drifted grain, or maxMove2 if larger (NaN positions give NaN, so that a rebuild checks them).
template <bool Listed, bool Drift, int D>
double velocityVerlet(Particles<D>& p, const int* grains, std::size_t count, double dt,
                      const std::vector<Vec<D>>& positionAtBuild, double maxMove2)
{
    const double h = 0.5 * dt;
    if constexpr (!Listed)
    {
        return velocityVerletAll<Drift>(p, count, dt, positionAtBuild, maxMove2);
    }
    for (std::size_t k = 0; k < count; ++k)
    {
        const std::size_t i = Listed ? static_cast<std::size_t>(grains[k]) : k;
        p.velocity[i] += h * p.inverseMass[i] * p.force[i];
        p.angularVelocity[i] += h * p.inverseInertia[i] * p.torque[i];
        if constexpr (Drift)
        {
            p.position[i] += dt * p.velocity[i];
            const double move2 = (p.position[i] - positionAtBuild[i]).squaredNorm();
            if (!(move2 <= maxMove2)) // also true for NaN, which then forces the check at rebuild
            {
                maxMove2 = move2;
            }
        }
    }
    return maxMove2;
}

} // namespace integrator
} // namespace dem
