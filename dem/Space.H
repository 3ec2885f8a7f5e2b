// Dimension traits: the one place where 2D and 3D differ in their algebra.
// 2D is a monolayer of spheres in the x–y plane (DESIGN §4): vectors have two components and the
// spin is a scalar about z; 3D uses full vectors. Every engine template is written against these.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace dem
{

template <int D> struct Space;

template <> struct Space<2>
{
    using Vec = Eigen::Vector2d;
    using Spin = double; // [rad/s] angular velocity about z (or a torque about z [N m])

    static Spin zeroSpin() { return 0.0; }
    // omega x r for a spin about z
    static Vec spinCross(Spin omega, const Vec& r) { return Vec(-omega * r.y(), omega * r.x()); }
    // z component of r x f
    static Spin cross(const Vec& r, const Vec& f) { return r.x() * f.y() - r.y() * f.x(); }
    static double squaredNorm(Spin s) { return s * s; }
};

template <> struct Space<3>
{
    using Vec = Eigen::Vector3d;
    using Spin = Eigen::Vector3d;

    static Spin zeroSpin() { return Spin::Zero(); }
    static Vec spinCross(const Spin& omega, const Vec& r) { return omega.cross(r); }
    static Spin cross(const Vec& r, const Vec& f) { return r.cross(f); }
    static double squaredNorm(const Spin& s) { return s.squaredNorm(); }
};

template <int D> using Vec = typename Space<D>::Vec;
template <int D> using Spin = typename Space<D>::Spin;

// Index of the vertical axis (gravity acts along -y) and of the spanwise axis in 3D.
constexpr int verticalAxis = 1;
constexpr int spanwiseAxis = 2;

// Periodic axes: x always, z in 3D; y is bounded by walls.
template <int D> constexpr bool isPeriodicAxis(int axis)
{
    return axis != verticalAxis;
}

} // namespace dem
