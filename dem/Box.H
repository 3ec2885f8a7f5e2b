// The simulation box: [0, Lx) x [0, Ly] (x [0, Lz) in 3D). x and z are periodic, y is bounded by
// the bottom wall at y = 0 and the top wall at y = Ly (DESIGN §4).
#pragma once

#include "Space.H"

#include <cmath>

namespace dem
{

template <int D> struct Box
{
    Vec<D> length = Vec<D>::Ones(); // [m]
    bool topWall = true;            // a reflective wall at y = Ly

    // Image of x inside [0, L) along the periodic axes.
    Vec<D> wrap(Vec<D> x) const
    {
        for (int a = 0; a < D; ++a)
        {
            if (isPeriodicAxis<D>(a))
            {
                x[a] -= length[a] * std::floor(x[a] / length[a]);
                if (x[a] >= length[a]) // rounding of a value just below 0
                {
                    x[a] = 0.0;
                }
            }
        }
        return x;
    }

    // Shortest vector from b to a across the periodic boundaries.
    Vec<D> minimumImage(const Vec<D>& a, const Vec<D>& b) const
    {
        Vec<D> d = a - b;
        for (int axis = 0; axis < D; ++axis)
        {
            if (isPeriodicAxis<D>(axis))
            {
                d[axis] -= length[axis] * std::round(d[axis] / length[axis]);
            }
        }
        return d;
    }

    double volume() const { return length.prod(); }
};

} // namespace dem
