// Height-map (z-buffer) computation of the grains' exposed fractions.
#include "Exposure.H"

#include "Error.H"

#include <algorithm>
#include <cmath>

namespace dem
{

template <int D> ExposureMap<D>::ExposureMap(const Box<D>& box, double columnWidth) : box_(box)
{
    requirePositive("exposure/columnWidth", columnWidth);
    columns_[0] = std::max(1, static_cast<int>(std::ceil(box.length[0] / columnWidth)));
    width_ = box.length[0] / columns_[0];
    if constexpr (D == 3)
    {
        columns_[1] = std::max(1, static_cast<int>(std::ceil(box.length[2] / width_)));
    }
    topHeight_.resize(columns_[0] * columns_[1]);
    owner_.resize(topHeight_.size());
    stillTop_.assign(topHeight_.size(), -HUGE_VAL); // no still grain until computeStill
    stillOwner_.assign(topHeight_.size(), -1);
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
    const int x0 = static_cast<int>(std::floor((x - r) / width_ - 0.5)) + 1;
    const int x1 = static_cast<int>(std::floor((x + r) / width_ - 0.5));
    const int z0 = D == 3 ? static_cast<int>(std::floor((z - r) / cz - 0.5)) + 1 : 0;
    const int z1 = D == 3 ? static_cast<int>(std::floor((z + r) / cz - 0.5)) : 0;
    for (int kz = z0; kz <= z1; ++kz)
    {
        const double dz = D == 3 ? (kz + 0.5) * cz - z : 0.0;
        const int wz = ((kz % columns_[1]) + columns_[1]) % columns_[1];
        for (int kx = x0; kx <= x1; ++kx)
        {
            const double dx = (kx + 0.5) * width_ - x;
            const double h2 = r * r - dx * dx - dz * dz;
            if (h2 <= 0.0)
            {
                continue;
            }
            const int column = ((kx % columns_[0]) + columns_[0]) % columns_[0] + columns_[0] * wz;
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
    for (int owner : owner_)
    {
        if (owner >= 0)
        {
            fraction[owner] += 1.0;
        }
    }
    for (std::size_t i = 0; i < grains; ++i)
    {
        fraction[i] = samples_[i] > 0 ? fraction[i] / samples_[i] : 0.0;
    }
}

template <int D> void ExposureMap<D>::clear(std::size_t grains)
{
    std::fill(topHeight_.begin(), topHeight_.end(), -HUGE_VAL);
    std::fill(owner_.begin(), owner_.end(), -1);
    samples_.assign(grains, 0);
}

template <int D> void ExposureMap<D>::compute(const Particles<D>& p, std::vector<double>& fraction)
{
    clear(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        add(p, i);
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
