// Height-map (z-buffer) computation of the grains' exposed fractions.
#include "Exposure.H"

#include "Error.H"

#include <algorithm>
#include <cmath>

namespace dem
{

namespace
{
// The column k (unwrapped, possibly across a periodic side) among n: 0 .. n-1.
int wrapped(int k, int n)
{
    return ((k % n) + n) % n;
}
} // namespace

template <int D> ExposureMap<D>::ExposureMap(const Box<D>& box, double columnWidth) : box_(box)
{
    requirePositive("exposure/columnWidth", columnWidth);
    columns_[0] = std::max(1, static_cast<int>(std::ceil(box.length[0] / columnWidth)));
    width_ = box.length[0] / columns_[0];
    if constexpr (D == 3)
    {
        columns_[1] = std::max(1, static_cast<int>(std::ceil(box.length[2] / width_)));
    }
    topHeight_.assign(columns_[0] * columns_[1], -HUGE_VAL);
    owner_.assign(topHeight_.size(), -1);
    usedX_.assign(columns_[0], 0);
    stillTop_.assign(topHeight_.size(), -HUGE_VAL); // no still grain until computeStill
    stillOwner_.assign(topHeight_.size(), -1);
    for (int a = 0; a < 2; ++a)
    {
        blocks_[a] = (columns_[a] + blockColumns - 1) / blockColumns;
    }
    blockLowest_.assign(blocks_[0] * blocks_[1], -HUGE_VAL);
    blockColumnSet_.assign(blocks_[0], 0);
}

template <int D> void ExposureMap<D>::markUsed(int lo, int hi)
{
    const int n = columns_[0];
    int c = wrapped(lo, n);
    for (int k = lo; k <= hi && k < lo + n; ++k)
    {
        if (!usedX_[c])
        {
            usedX_[c] = 1;
            usedList_.push_back(c);
        }
        c = c + 1 == n ? 0 : c + 1;
    }
}

template <int D> void ExposureMap<D>::findBlockLowest()
{
    // Blocks without a used column hold -inf (no grain yet: nothing is below them); the others
    // the lowest top of their columns, empty ones -inf too.
    for (const int bx : blockColumnsSet_)
    {
        blockColumnSet_[bx] = 0;
        for (int bz = 0; bz < blocks_[1]; ++bz)
        {
            blockLowest_[bx + blocks_[0] * bz] = -HUGE_VAL;
        }
    }
    blockColumnsSet_.clear();
    for (const int x : usedList_)
    {
        const int bx = x / blockColumns;
        if (blockColumnSet_[bx])
        {
            continue;
        }
        blockColumnSet_[bx] = 1;
        blockColumnsSet_.push_back(bx);
        const int x1 = std::min(columns_[0], (bx + 1) * blockColumns);
        for (int bz = 0; bz < blocks_[1]; ++bz)
        {
            double lowest = HUGE_VAL;
            const int z1 = std::min(columns_[1], (bz + 1) * blockColumns);
            for (int kz = bz * blockColumns; kz < z1; ++kz)
            {
                const double* row = topHeight_.data() + columns_[0] * kz;
                for (int kx = bx * blockColumns; kx < x1; ++kx)
                {
                    lowest = std::min(lowest, row[kx]);
                }
            }
            blockLowest_[bx + blocks_[0] * bz] = lowest;
        }
    }
}

template <int D>
bool ExposureMap<D>::belowBlocks(const int (&lo)[2], const int (&hi)[2], double highest) const
{
    // the blocks of the columns lo .. hi, wrapped: at most two ranges along each axis
    for (int kz = lo[1]; kz <= hi[1];)
    {
        const int wz = wrapped(kz, columns_[1]);
        const int bz = wz / blockColumns;
        const double* lowest = blockLowest_.data() + blocks_[0] * bz;
        for (int kx = lo[0]; kx <= hi[0];)
        {
            const int wx = wrapped(kx, columns_[0]);
            const int bx = wx / blockColumns;
            if (!(lowest[bx] > highest))
            {
                return false;
            }
            kx +=
                std::min(blockColumns, columns_[0] - bx * blockColumns) - (wx - bx * blockColumns);
        }
        kz += std::min(blockColumns, columns_[1] - bz * blockColumns) - (wz - bz * blockColumns);
    }
    return true;
}

template <int D>
void ExposureMap<D>::span(const Particles<D>& p, std::size_t i, int (&lo)[2], int (&hi)[2]) const
{
    const double cz = D == 3 ? box_.length[2] / columns_[1] : 1.0;
    const double r = p.radius[i];
    const double x = p.position[i][0];
    const double z = D == 3 ? p.position[i][spanwiseAxis] : 0.0;
    lo[0] = static_cast<int>(std::floor((x - r) / width_ - 0.5)) + 1;
    hi[0] = static_cast<int>(std::floor((x + r) / width_ - 0.5));
    lo[1] = D == 3 ? static_cast<int>(std::floor((z - r) / cz - 0.5)) + 1 : 0;
    hi[1] = D == 3 ? static_cast<int>(std::floor((z + r) / cz - 0.5)) : 0;
}

template <int D>
bool ExposureMap<D>::hidden(const Particles<D>& p, std::size_t i, const int (&lo)[2],
                            const int (&hi)[2], double highest) const
{
    const double cz = D == 3 ? box_.length[2] / columns_[1] : 1.0;
    const double r = p.radius[i];
    const double x = p.position[i][0];
    const double z = D == 3 ? p.position[i][spanwiseAxis] : 0.0;
    for (int kz = lo[1]; kz <= hi[1]; ++kz)
    {
        const double dz = D == 3 ? (kz + 0.5) * cz - z : 0.0;
        const double chord2 = r * r - dz * dz;
        if (chord2 <= 0.0)
        {
            continue; // no column of this row inside the plan (add's h2 <= chord2)
        }
        // the row's columns inside the plan, and one more on each side against rounding
        const double half = std::sqrt(chord2);
        const int first = std::max(lo[0], static_cast<int>(std::floor((x - half) / width_ - 0.5)));
        const int last =
            std::min(hi[0], static_cast<int>(std::floor((x + half) / width_ - 0.5)) + 1);
        const int wz = wrapped(kz, columns_[1]);
        const double* row = topHeight_.data() + columns_[0] * wz;
        int c = wrapped(first, columns_[0]);
        for (int kx = first; kx <= last; ++kx)
        {
            if (!(row[c] > highest))
            {
                return false;
            }
            c = c + 1 == columns_[0] ? 0 : c + 1;
        }
    }
    return true;
}

template <int D> void ExposureMap<D>::add(const Particles<D>& p, std::size_t i)
{
    if (i < p.entrained.size() && p.entrained[i] == Flight::airborne)
    {
        return; // a grain in flight shades none of the bed below it (and owns no column)
    }
    // Visits every column whose centre lies in the plan of grain i, across the periodic sides.
    const double cz = D == 3 ? box_.length[2] / columns_[1] : 1.0;
    const double r = p.radius[i];
    const double x = p.position[i][0];
    const double y = p.position[i][verticalAxis];
    const double z = D == 3 ? p.position[i][spanwiseAxis] : 0.0;
    int lo[2], hi[2];
    span(p, i, lo, hi);
    const int x0 = lo[0], x1 = hi[0], z0 = lo[1], z1 = hi[1];
    markUsed(x0, x1);
    for (int kz = z0; kz <= z1; ++kz)
    {
        const double dz = D == 3 ? (kz + 0.5) * cz - z : 0.0;
        const int wz = wrapped(kz, columns_[1]);
        for (int kx = x0; kx <= x1; ++kx)
        {
            const double dx = (kx + 0.5) * width_ - x;
            const double h2 = r * r - dx * dx - dz * dz;
            if (h2 <= 0.0)
            {
                continue;
            }
            const int column = wrapped(kx, columns_[0]) + columns_[0] * wz;
            ++samples_[i];
            // The highest top owns the column; of equal tops, the grain of lower index (so that
            // computeOver, which adds the still grains first, gives what compute gives).
            const double top = y + std::sqrt(h2);
            if (top > topHeight_[column] ||
                (top == topHeight_[column] && static_cast<int>(i) < owner_[column]))
            {
                topHeight_[column] = top;
                owner_[column] = static_cast<int>(i);
            }
        }
    }
}

template <int D>
void ExposureMap<D>::fractions(std::size_t grains, std::vector<double>& fraction) const
{
    fraction.assign(grains, 0.0);
    auto count = [&](int owner)
    {
        if (owner >= 0)
        {
            fraction[owner] += 1.0;
        }
    };
    if (wholeMapUsed_)
    {
        std::for_each(owner_.begin(), owner_.end(), count);
    }
    else
    {
        for (int kz = 0; kz < columns_[1]; ++kz)
        {
            for (const int x : usedList_)
            {
                count(owner_[x + columns_[0] * kz]);
            }
        }
    }
    for (std::size_t i = 0; i < grains; ++i)
    {
        fraction[i] = samples_[i] > 0 ? fraction[i] / samples_[i] : 0.0;
    }
}

template <int D> void ExposureMap<D>::clear(std::size_t grains)
{
    if (wholeMapUsed_)
    {
        std::fill(topHeight_.begin(), topHeight_.end(), -HUGE_VAL);
        std::fill(owner_.begin(), owner_.end(), -1);
        wholeMapUsed_ = false;
    }
    else
    {
        for (int kz = 0; kz < columns_[1]; ++kz)
        {
            for (const int x : usedList_)
            {
                topHeight_[x + columns_[0] * kz] = -HUGE_VAL;
                owner_[x + columns_[0] * kz] = -1;
            }
        }
    }
    for (const int x : usedList_)
    {
        usedX_[x] = 0;
    }
    usedList_.clear();
    samples_.assign(grains, 0);
}

template <int D> void ExposureMap<D>::compute(const Particles<D>& p, std::vector<double>& fraction)
{
    clear(p.size());
    // Highest possible tops first, so that most buried grains find their columns topped already
    // and are left out (hidden): they would own none. The map does not depend on the order (each
    // column goes to the highest top, of equal tops to the lower index), so it is the map of
    // every grain, to the bit; y + sqrt(r r) bounds add()'s tops, whose rounding is monotonic.
    order_.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!(i < p.entrained.size() && p.entrained[i] == Flight::airborne))
        {
            const double r = p.radius[i];
            order_.emplace_back(-(p.position[i][verticalAxis] + std::sqrt(r * r)),
                                static_cast<int>(i));
        }
    }
    std::sort(order_.begin(), order_.end());
    buried_.assign(p.size(), 0);
    const double plan = box_.length[0] * (D == 3 ? box_.length[2] : 1.0);
    double covered = 0.0; // [m^2 in 3D, m in 2D] the plans of the grains passed
    bool blocksKnown = false;
    int lo[2], hi[2];
    for (const auto& [minusHighest, i] : order_)
    {
        const std::size_t g = static_cast<std::size_t>(i);
        span(p, g, lo, hi);
        if (!blocksKnown && covered > 2.0 * plan)
        {
            findBlockLowest();
            blocksKnown = true;
        }
        const double r = p.radius[g];
        covered += D == 3 ? M_PI * r * r : 2.0 * r;
        if ((blocksKnown && belowBlocks(lo, hi, -minusHighest)) ||
            hidden(p, g, lo, hi, -minusHighest))
        {
            buried_[g] = 1;
        }
        else
        {
            add(p, g);
        }
    }
    fractions(p.size(), fraction);
}

template <int D>
void ExposureMap<D>::computeStill(const Particles<D>& p, const std::vector<std::uint8_t>& still)
{
    clear(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (i < still.size() && still[i])
        {
            add(p, i);
        }
    }
    stillTop_ = topHeight_;
    stillOwner_ = owner_;
}

template <int D>
void ExposureMap<D>::computeOver(const Particles<D>& p, const std::vector<int>& moving,
                                 std::vector<double>& fraction)
{
    topHeight_ = stillTop_;
    owner_ = stillOwner_;
    wholeMapUsed_ = true; // (the still grains' columns are not among usedList_)
    samples_.resize(p.size(), 0);
    for (const int i : moving)
    {
        samples_[i] = 0; // counted again where it is now
        add(p, static_cast<std::size_t>(i));
    }
    fractions(p.size(), fraction);
}

template class ExposureMap<2>;
template class ExposureMap<3>;

} // namespace dem
