// Small builders shared by the engine tests: a box, Table 1 grains, a simulation.
#pragma once

#include "Simulation.H"

#include <gtest/gtest.h>
#include <type_traits>

namespace dem::test
{

// The dimensions every engine test runs in (typed tests).
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;

constexpr double diameter = 200e-6; // [m] Table 1
constexpr double radius = 0.5 * diameter;
constexpr double density = 2650.0; // [kg/m^3] Table 1

template <int D> Box<D> box(double lx, double ly, double lz = 0.0)
{
    Box<D> b;
    b.length[0] = lx;
    b.length[1] = ly;
    if constexpr (D == 3)
    {
        b.length[2] = lz > 0.0 ? lz : lx;
    }
    return b;
}

template <int D> Vec<D> vec(double x, double y, double z = 0.0)
{
    Vec<D> v;
    v[0] = x;
    v[1] = y;
    if constexpr (D == 3)
    {
        v[2] = z;
    }
    return v;
}

inline double grainMass()
{
    return Particles<2>::sphereMass(radius, density);
}

} // namespace dem::test
