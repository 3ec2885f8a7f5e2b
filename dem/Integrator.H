// The time integration of the engine: velocity Verlet for translation and rotation, as a half
// kick (v += dt/2 F/m, omega += dt/2 T/I) followed, in the first half of a step, by the drift
// (x += dt v). Pure functions on the grain storage; Simulation calls them around its force loops.
#pragma once

#include "Particles.H"

#include <cstddef>
#include <vector>

namespace dem
{
namespace integrator
{

// The half kick (and with Drift the drift) of the listed grains (Listed) or of grains
// 0 .. count-1, over a step dt. Returns the largest squared displacement from positionAtBuild of
// a drifted grain, or maxMove2 if larger (NaN positions give NaN, so that a rebuild checks them).
template <bool Listed, bool Drift, int D>
double velocityVerlet(Particles<D>& p, const int* grains, std::size_t count, double dt,
                      const std::vector<Vec<D>>& positionAtBuild, double maxMove2)
{
    const double h = 0.5 * dt;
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
