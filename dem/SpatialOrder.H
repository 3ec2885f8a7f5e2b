// Spatial ordering of the grains: an order along the Morton (Z-order) space-filling curve, so
// that grains close in space are close in memory and the pair loop finds a grain's partners in
// the cache lines it has just read (docs/performance.md, "Grain order").
#pragma once

#include "Space.H"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace dem
{

namespace spatialOrder
{

// The bits of v spread out to every D-th bit: bit b of v goes to bit D b.
template <int D> std::uint64_t spreadBits(std::uint64_t v)
{
    std::uint64_t spread = 0;
    constexpr int bits = 64 / D;
    for (int b = 0; b < bits; ++b)
    {
        spread |= ((v >> b) & 1u) << (D * b);
    }
    return spread;
}

// The Morton key of cell coordinates c (each below 2^(64/D)): their bits interleaved.
template <int D> std::uint64_t mortonKey(const std::uint64_t (&c)[D])
{
    std::uint64_t key = 0;
    for (int a = 0; a < D; ++a)
    {
        key |= spreadBits<D>(c[a]) << a;
    }
    return key;
}

// The order of grains 0 .. count-1 along the curve through cubic cells of the given edge [m]
// (positions at or below 0 in the first cell), then grains count .. x.size()-1 as they are: new
// index k is old index order[k]. Grains in one cell keep their order (a stable sort).
template <int D>
std::vector<std::size_t> mortonOrder(const std::vector<Vec<D>>& x, std::size_t count, double cell)
{
    constexpr std::uint64_t largest = (std::uint64_t(1) << (64 / D)) - 1;
    std::vector<std::uint64_t> key(count);
    for (std::size_t i = 0; i < count; ++i)
    {
        std::uint64_t c[D];
        for (int a = 0; a < D; ++a)
        {
            const double k = std::floor(x[i][a] / cell);
            c[a] = k <= 0.0 ? 0 : k >= double(largest) ? largest : static_cast<std::uint64_t>(k);
        }
        key[i] = mortonKey<D>(c);
    }
    std::vector<std::size_t> order(x.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count),
                     [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    return order;
}

} // namespace spatialOrder

} // namespace dem
