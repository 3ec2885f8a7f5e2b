// A small vector of D plain doubles with the few operations the contact laws use (the Eigen
// fixed-size vector's names: dot, squaredNorm, Zero). The vectorised pair kernel
// (ForceLoops.H, pairForcesFlat) runs the laws on it: every operation is an inline function on
// the components, so once inlined the loop body is scalar arithmetic on doubles that the
// compiler turns into SIMD lanes over the pairs. Each operation does the arithmetic of its Eigen
// counterpart in the same order ((x x + y y) + z z), so both give the same bits.
#pragma once

namespace dem
{

template <int D> struct PlainVec
{
    double c[D];

    static PlainVec Zero()
    {
        PlainVec v;
        for (int a = 0; a < D; ++a)
        {
            v.c[a] = 0.0;
        }
        return v;
    }
    double operator[](int a) const { return c[a]; }
    double& operator[](int a) { return c[a]; }

    double dot(const PlainVec& o) const
    {
        double s = c[0] * o.c[0];
        for (int a = 1; a < D; ++a)
        {
            s += c[a] * o.c[a];
        }
        return s;
    }
    double squaredNorm() const { return dot(*this); }

    PlainVec& operator+=(const PlainVec& o)
    {
        for (int a = 0; a < D; ++a)
        {
            c[a] += o.c[a];
        }
        return *this;
    }
    PlainVec& operator-=(const PlainVec& o)
    {
        for (int a = 0; a < D; ++a)
        {
            c[a] -= o.c[a];
        }
        return *this;
    }
    PlainVec& operator*=(double s)
    {
        for (int a = 0; a < D; ++a)
        {
            c[a] *= s;
        }
        return *this;
    }
    PlainVec operator-() const
    {
        PlainVec v;
        for (int a = 0; a < D; ++a)
        {
            v.c[a] = -c[a];
        }
        return v;
    }
    friend PlainVec operator+(PlainVec u, const PlainVec& w) { return u += w; }
    friend PlainVec operator-(PlainVec u, const PlainVec& w) { return u -= w; }
    friend PlainVec operator*(double s, const PlainVec& u)
    {
        PlainVec v;
        for (int a = 0; a < D; ++a)
        {
            v.c[a] = s * u.c[a];
        }
        return v;
    }
    friend PlainVec operator*(const PlainVec& u, double s)
    {
        PlainVec v;
        for (int a = 0; a < D; ++a)
        {
            v.c[a] = u.c[a] * s;
        }
        return v;
    }
    friend PlainVec operator/(const PlainVec& u, double s)
    {
        PlainVec v;
        for (int a = 0; a < D; ++a)
        {
            v.c[a] = u.c[a] / s;
        }
        return v;
    }
};

// The spin algebra of Space<D> on plain doubles: a scalar about z in 2D, a vector in 3D.
template <int D> struct PlainSpace;

template <> struct PlainSpace<2>
{
    using Vec = PlainVec<2>;
    using Spin = double;
    static constexpr int spinSize = 1;
    static Vec spinCross(Spin omega, const Vec& r)
    {
        return Vec{{-omega * r.c[1], omega * r.c[0]}};
    }
    static Spin cross(const Vec& r, const Vec& f) { return r.c[0] * f.c[1] - r.c[1] * f.c[0]; }
    static Spin loadSpin(const double* s) { return s[0]; }
};

template <> struct PlainSpace<3>
{
    using Vec = PlainVec<3>;
    using Spin = PlainVec<3>;
    static constexpr int spinSize = 3;
    static Vec cross(const Vec& a, const Vec& b)
    {
        return Vec{{a.c[1] * b.c[2] - a.c[2] * b.c[1], a.c[2] * b.c[0] - a.c[0] * b.c[2],
                    a.c[0] * b.c[1] - a.c[1] * b.c[0]}};
    }
    static Vec spinCross(const Spin& omega, const Vec& r) { return cross(omega, r); }
    static Spin loadSpin(const double* s) { return Spin{{s[0], s[1], s[2]}}; }
};

} // namespace dem
