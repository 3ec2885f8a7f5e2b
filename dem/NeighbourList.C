// Cell-list construction of the Verlet half list and transfer of the contact history.
#include "NeighbourList.H"

#include "Error.H"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

namespace dem
{

namespace
{
// Half stencil: the own cell (partners with a larger index only) and the neighbour cells whose
// offset is lexicographically positive in (z, y, x), so that each pair of cells is visited once.
template <int D> std::vector<std::array<int, 3>> halfStencil()
{
    std::vector<std::array<int, 3>> s;
    const int zRange = D == 3 ? 1 : 0;
    for (int dz = -zRange; dz <= zRange; ++dz)
    {
        for (int dy = -1; dy <= 1; ++dy)
        {
            for (int dx = -1; dx <= 1; ++dx)
            {
                const bool positive = dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0)));
                if (positive)
                {
                    s.push_back({dx, dy, dz});
                }
            }
        }
    }
    return s;
}
} // namespace

template <int D>
void NeighbourList<D>::binGrains(const Particles<D>& p, const Box<D>& box, double cutoff)
{
    for (int a = 0; a < D; ++a)
    {
        cells_[a] = std::max(1, static_cast<int>(box.length[a] / cutoff));
        if (isPeriodicAxis<D>(a) && cells_[a] < 3)
        {
            std::ostringstream msg;
            msg << "the periodic length along axis " << a << " (" << box.length[a]
                << " m) must be at least three neighbour cutoffs (3 x " << cutoff
                << " m = largest diameter plus skin)";
            throw InputError("domain", msg.str());
        }
        cellSize_[a] = box.length[a] / cells_[a];
    }
    // Along y the cells cover only the grains' range, not the box: a bed fills the bottom of a
    // tall box, and a lone grain in a tall 3D box would otherwise cost a sweep over millions of
    // empty cells at every rebuild.
    origin_ = 0.0;
    if (!p.position.empty())
    {
        double low = p.position[0][verticalAxis], high = low;
        for (const auto& x : p.position)
        {
            low = std::min(low, x[verticalAxis]);
            high = std::max(high, x[verticalAxis]);
        }
        origin_ = low;
        cells_[verticalAxis] = std::max(
            1, std::min(cells_[verticalAxis], static_cast<int>((high - low) / cutoff) + 1));
        cellSize_[verticalAxis] = std::max(cutoff, (high - low) / cells_[verticalAxis]);
    }
    int nCells = 1;
    for (int a = 0; a < D; ++a)
    {
        nCells *= cells_[a];
    }

    const int n = static_cast<int>(p.size());
    grainCell_.resize(n);
    cellStart_.assign(nCells + 1, 0);
    for (int i = 0; i < n; ++i)
    {
        int c = 0;
        int stride = 1;
        for (int a = 0; a < D; ++a)
        {
            const double from = a == verticalAxis ? origin_ : 0.0;
            int k = static_cast<int>((p.position[i][a] - from) / cellSize_[a]);
            k = std::clamp(k, 0, cells_[a] - 1); // wrapped grains sit in range; walls clamp y
            c += k * stride;
            stride *= cells_[a];
        }
        grainCell_[i] = c;
        ++cellStart_[c + 1];
    }
    for (int c = 0; c < nCells; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    cellGrains_.resize(n);
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (int i = 0; i < n; ++i) // in index order, so each cell's grains are sorted
    {
        cellGrains_[fill[grainCell_[i]]++] = i;
    }
}

template <int D> const Vec<D>* NeighbourList<D>::oldHistory(int i, int j, bool& flipped) const
{
    const int oldRows = static_cast<int>(oldOffset_.size()) - 1;
    if (i < oldRows)
    {
        for (int k = oldOffset_[i]; k < oldOffset_[i + 1]; ++k)
        {
            if (oldPartner_[k] == j)
            {
                flipped = false;
                return &oldShear_[k];
            }
        }
    }
    if (j < oldRows)
    {
        for (int k = oldOffset_[j]; k < oldOffset_[j + 1]; ++k)
        {
            if (oldPartner_[k] == i)
            {
                flipped = true;
                return &oldShear_[k];
            }
        }
    }
    return nullptr;
}

template <int D> void NeighbourList<D>::build(const Particles<D>& p, const Box<D>& box, double skin)
{
    const int n = static_cast<int>(p.size());
    double maxRadius = 0.0;
    for (double r : p.radius)
    {
        maxRadius = std::max(maxRadius, r);
    }
    binGrains(p, box, 2.0 * maxRadius + skin);

    for (int code = 0; code < static_cast<int>(shift.size()); ++code)
    {
        shift[code] = VecD::Zero();
        shift[code][0] = (code % 3 - 1) * box.length[0];
        if constexpr (D == 3)
        {
            shift[code][2] = (code / 3 - 1) * box.length[2];
        }
    }

    oldOffset_.swap(offset);
    oldPartner_.swap(partner);
    oldShear_.swap(shear);
    offset.assign(n + 1, 0);
    partner.clear();
    row.clear();
    image.clear();
    shear.clear();
    sqrtEffectiveMass.clear();

    static const auto stencil = halfStencil<D>();
    for (int i = 0; i < n; ++i)
    {
        int cellOf[3] = {0, 0, 0};
        int rest = grainCell_[i];
        for (int a = 0; a < D; ++a)
        {
            cellOf[a] = rest % cells_[a];
            rest /= cells_[a];
        }
        const VecD& xi = p.position[i];
        const double ri = p.radius[i];
        for (const auto& o : stencil)
        {
            int c[3] = {cellOf[0] + o[0], cellOf[1] + o[1], cellOf[2] + o[2]};
            if (c[1] < 0 || c[1] >= cells_[1])
            {
                continue; // beyond a wall
            }
            int s[3] = {0, 0, 0};
            for (int a = 0; a < D; a += 2) // periodic axes x and z
            {
                if (c[a] < 0)
                {
                    c[a] += cells_[a];
                    s[a] = -1;
                }
                else if (c[a] >= cells_[a])
                {
                    c[a] -= cells_[a];
                    s[a] = 1;
                }
            }
            const int code = D == 2 ? s[0] + 1 : (s[0] + 1) + 3 * (s[2] + 1);
            int cell = c[0] + cells_[0] * c[1];
            if constexpr (D == 3)
            {
                cell += cells_[0] * cells_[1] * c[2];
            }
            const bool ownCell = o[0] == 0 && o[1] == 0 && o[2] == 0;
            for (int k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k)
            {
                const int j = cellGrains_[k];
                if (ownCell && j <= i)
                {
                    continue;
                }
                const VecD d = xi - (p.position[j] + shift[code]);
                const double reach = ri + p.radius[j] + skin;
                if (d.squaredNorm() < reach * reach)
                {
                    partner.push_back(j);
                    row.push_back(i);
                    image.push_back(static_cast<std::uint8_t>(code));
                    bool flipped = false;
                    const VecD* old = oldHistory(i, j, flipped);
                    shear.push_back(old ? (flipped ? VecD(-*old) : *old) : VecD(VecD::Zero()));
                    const double mi = p.mass[i], mj = p.mass[j];
                    sqrtEffectiveMass.push_back(std::sqrt(mi * mj / (mi + mj)));
                }
            }
        }
        offset[i + 1] = static_cast<int>(partner.size());
    }
    ++builds_;
}

template <int D> void NeighbourList<D>::permute(const std::vector<std::size_t>& order)
{
    // Grains added since the last build (or before any) have no row yet: empty rows.
    const int oldRows = std::max(static_cast<int>(offset.size()) - 1, 0);
    int rows = oldRows;
    for (std::size_t k : order)
    {
        rows = std::max(rows, static_cast<int>(k) + 1);
    }
    std::vector<int> newIndex(rows, -1);
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        newIndex[order[k]] = static_cast<int>(k);
    }
    std::vector<int> newOffset(order.size() + 1, 0);
    std::vector<int> newPartner, newRow;
    std::vector<std::uint8_t> newImage;
    std::vector<VecD> newShear;
    std::vector<double> newMass;
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        const int i = static_cast<int>(order[k]);
        if (i >= oldRows)
        {
            newOffset[k + 1] = static_cast<int>(newPartner.size());
            continue;
        }
        for (int e = offset[i]; e < offset[i + 1]; ++e)
        {
            if (newIndex[partner[e]] >= 0)
            {
                newPartner.push_back(newIndex[partner[e]]);
                newRow.push_back(static_cast<int>(k));
                newImage.push_back(image[e]);
                newShear.push_back(shear[e]);
                newMass.push_back(sqrtEffectiveMass[e]);
            }
        }
        newOffset[k + 1] = static_cast<int>(newPartner.size());
    }
    offset.swap(newOffset);
    partner.swap(newPartner);
    row.swap(newRow);
    image.swap(newImage);
    shear.swap(newShear);
    sqrtEffectiveMass.swap(newMass);
    oldOffset_.clear();
    oldPartner_.clear();
    oldShear_.clear();
}

template class NeighbourList<2>;
template class NeighbourList<3>;

} // namespace dem
