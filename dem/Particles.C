// Grain storage: adding, removing and reordering grains with all arrays kept in step.
#include "Particles.H"

#include <cassert>
#include <cmath>

namespace dem
{

template <int D> double Particles<D>::sphereMass(double r, double density)
{
    return density * 4.0 / 3.0 * M_PI * r * r * r;
}

template <int D>
std::size_t Particles<D>::add(const VecD& x, double r, double density, Group g,
                              std::int64_t globalId)
{
    const double m = sphereMass(r, density);
    position.push_back(x);
    velocity.push_back(VecD::Zero());
    angularVelocity.push_back(Space<D>::zeroSpin());
    force.push_back(VecD::Zero());
    torque.push_back(Space<D>::zeroSpin());
    radius.push_back(r);
    mass.push_back(m);
    inverseMass.push_back(1.0 / m);
    inverseInertia.push_back(1.0 / (0.4 * m * r * r));
    group.push_back(g);
    id.push_back(globalId);
    exposure.push_back(0.0);
    entrained.push_back(0);
    fluidVelocity.push_back(VecD::Zero());
    dragImpulse.push_back(VecD::Zero());
    return size() - 1;
}

template <int D> void Particles<D>::reserve(std::size_t n)
{
    position.reserve(n);
    velocity.reserve(n);
    angularVelocity.reserve(n);
    force.reserve(n);
    torque.reserve(n);
    radius.reserve(n);
    mass.reserve(n);
    inverseMass.reserve(n);
    inverseInertia.reserve(n);
    group.reserve(n);
    id.reserve(n);
    exposure.reserve(n);
    entrained.reserve(n);
    fluidVelocity.reserve(n);
    dragImpulse.reserve(n);
}

template <int D> void Particles<D>::clear()
{
    std::vector<bool> all(size(), true);
    removeIf(all);
}

namespace
{
template <class T> void reorder(std::vector<T>& v, const std::vector<std::size_t>& order)
{
    std::vector<T> out;
    out.reserve(order.size());
    for (std::size_t k : order)
    {
        out.push_back(v[k]);
    }
    v.swap(out);
}
} // namespace

template <int D> void Particles<D>::removeIf(const std::vector<bool>& remove)
{
    assert(remove.size() == size());
    eraseFlagged(position, remove);
    eraseFlagged(velocity, remove);
    eraseFlagged(angularVelocity, remove);
    eraseFlagged(force, remove);
    eraseFlagged(torque, remove);
    eraseFlagged(radius, remove);
    eraseFlagged(mass, remove);
    eraseFlagged(inverseMass, remove);
    eraseFlagged(inverseInertia, remove);
    eraseFlagged(group, remove);
    eraseFlagged(id, remove);
    eraseFlagged(exposure, remove);
    eraseFlagged(entrained, remove);
    eraseFlagged(fluidVelocity, remove);
    eraseFlagged(dragImpulse, remove);
}

template <int D> void Particles<D>::permute(const std::vector<std::size_t>& order)
{
    assert(order.size() == size());
    reorder(position, order);
    reorder(velocity, order);
    reorder(angularVelocity, order);
    reorder(force, order);
    reorder(torque, order);
    reorder(radius, order);
    reorder(mass, order);
    reorder(inverseMass, order);
    reorder(inverseInertia, order);
    reorder(group, order);
    reorder(id, order);
    reorder(exposure, order);
    reorder(entrained, order);
    reorder(fluidVelocity, order);
    reorder(dragImpulse, order);
}

template class Particles<2>;
template class Particles<3>;

} // namespace dem
