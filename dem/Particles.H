// Grain storage as a structure of arrays: one std::vector per property, indexed by the local
// grain index. Physics lives elsewhere; this class only holds the data and keeps the derived
// arrays (mass, inverse mass, inverse inertia) consistent with radius and density.
#pragma once

#include "Space.H"

#include <cstdint>
#include <vector>

namespace dem
{

// Group of a grain. Sand grains interact by contacts only; crust grains may also be bonded.
enum class Group : std::uint8_t
{
    sand = 0,
    crust = 1
};

template <int D> class Particles
{
public:
    using VecD = Vec<D>;
    using SpinD = Spin<D>;

    std::vector<VecD> position;         // [m]
    std::vector<VecD> velocity;         // [m/s]
    std::vector<SpinD> angularVelocity; // [rad/s]
    std::vector<VecD> force;            // [N] accumulated during a step
    std::vector<SpinD> torque;          // [N m]
    std::vector<double> radius;         // [m]
    std::vector<double> mass;           // [kg] of a sphere, also in 2D (DESIGN §4)
    std::vector<double> inverseMass;    // [1/kg]
    std::vector<double> inverseInertia; // [1/(kg m^2)] of a solid sphere, I = 2/5 m r^2
    std::vector<Group> group;
    std::vector<std::int64_t> id; // global id, unique and stable for the life of a grain
    // The wind's state of each grain (dem/Entrainment.H), carried with it to another rank:
    std::vector<double> exposure;        // [-] share of the grain's plan seen from above
    std::vector<std::uint8_t> entrained; // 1 once the grain has taken off
    std::vector<VecD> fluidVelocity;     // [m/s] coupled modes: the flow at the grain's centre
    std::vector<VecD> dragImpulse;       // [N s] coupled modes: drag impulse since last cleared

    std::size_t size() const { return position.size(); }
    bool empty() const { return position.empty(); }

    // Adds a grain of the given radius [m] and density [kg/m^3] at rest; returns its index.
    std::size_t add(const VecD& x, double r, double density, Group g, std::int64_t globalId);

    void reserve(std::size_t n);
    void clear();
    // Removes the grains whose flag is true, keeping the order of the others.
    void removeIf(const std::vector<bool>& remove);
    // Reorders every array so that new index k holds old index order[k].
    void permute(const std::vector<std::size_t>& order);

    static double sphereMass(double r, double density);
};

// Removes the elements of v whose flag in remove is set, keeping the order of the others.
template <class T> void eraseFlagged(std::vector<T>& v, const std::vector<bool>& remove)
{
    std::size_t out = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
    {
        if (!remove[i])
        {
            v[out++] = v[i];
        }
    }
    v.resize(out);
}

} // namespace dem
