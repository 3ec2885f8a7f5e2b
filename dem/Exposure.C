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
}

template <int D> void ExposureMap<D>::compute(const Particles<D>& p, std::vector<double>& fraction)
{
    std::fill(topHeight_.begin(), topHeight_.end(), -HUGE_VAL);
    std::fill(owner_.begin(), owner_.end(), -1);
    samples_.assign(p.size(), 0);
    const double cz = D == 3 ? box_.length[2] / columns_[1] : 1.0;

    // Visits every column whose centre lies in the plan of grain i, across the periodic sides.
    auto forColumns = [&](std::size_t i, auto&& visit)
    {
        const double r = p.radius[i];
        const double x = p.position[i][0];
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
                const int wx = ((kx % columns_[0]) + columns_[0]) % columns_[0];
                visit(wx + columns_[0] * wz, std::sqrt(h2));
            }
        }
    };

    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double y = p.position[i][verticalAxis];
        forColumns(i,
                   [&](int column, double halfChord)
                   {
                       ++samples_[i];
                       const double top = y + halfChord;
                       if (top > topHeight_[column])
                       {
                           topHeight_[column] = top;
                           owner_[column] = static_cast<int>(i);
                       }
                   });
    }
    fraction.assign(p.size(), 0.0);
    for (int owner : owner_)
    {
        if (owner >= 0)
        {
            fraction[owner] += 1.0;
        }
    }
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        fraction[i] = samples_[i] > 0 ? fraction[i] / samples_[i] : 0.0;
    }
}

template class ExposureMap<2>;
template class ExposureMap<3>;

} // namespace dem
