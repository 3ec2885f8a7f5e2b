// Grain storage: adding, removing and reordering grains with all arrays kept in step, through the
// table of fields (Particles::forEachField).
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
    forEachField(
        [](auto& values, const GrainField&)
        { values.push_back(zeroValue<typename std::decay_t<decltype(values)>::value_type>()); });
    const std::size_t i = size() - 1;
    position[i] = x;
    radius[i] = r;
    group[i] = g;
    id[i] = globalId;
    setMass(i, sphereMass(r, density));
    return i;
}

template <int D> void Particles<D>::setMass(std::size_t i, double m)
{
    mass[i] = m;
    inverseMass[i] = 1.0 / m;
    inverseInertia[i] = 1.0 / (0.4 * m * radius[i] * radius[i]);
}

template <int D> void Particles<D>::reserve(std::size_t n)
{
    forEachField([n](auto& values, const GrainField&) { values.reserve(n); });
}

template <int D> void Particles<D>::clear()
{
    forEachField([](auto& values, const GrainField&) { values.clear(); });
}

template <int D> void Particles<D>::removeIf(const std::vector<bool>& remove)
{
    assert(remove.size() == size());
    forEachField([&](auto& values, const GrainField&) { eraseFlagged(values, remove); });
}

template <int D> void Particles<D>::permute(const std::vector<std::size_t>& order)
{
    assert(order.size() == size());
    forEachField([&](auto& values, const GrainField&) { reorder(values, order); });
}

template class Particles<2>;
template class Particles<3>;

} // namespace dem
