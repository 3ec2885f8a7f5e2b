// Verlet neighbour list built from a cell list: a half list (each pair once) of grains closer than
// r_i + r_j + skin, stored in compressed rows, with the periodic image of each partner and the
// contact history (tangential spring) of each pair. The history survives rebuilds: a pair that is
// in both the old and the new list keeps its spring.
#pragma once

#include "Box.H"
#include "Particles.H"

#include <cstdint>
#include <vector>

namespace dem
{

template <int D> class NeighbourList
{
public:
    using VecD = Vec<D>;

    // Rows: pairs of grain i are entries offset[i] .. offset[i+1]-1.
    std::vector<int> offset;
    std::vector<int> partner;
    std::vector<int> row; // the row (grain i) of each pair, for loops over the pairs alone
    // The pair vector is x_i - (x_partner + shift[image]).
    std::vector<std::uint8_t> image;
    std::vector<VecD> shear; // [m] tangential spring of the pair, zero when not touching
    std::vector<double> sqrtEffectiveMass; // [sqrt(kg)] of the pair, for the dashpots

    // Periodic shifts by image code: sx+1 in 2D, (sx+1) + 3 (sz+1) in 3D, with sx, sz in {-1, 0,
    // 1}.
    std::array<VecD, D == 2 ? 3 : 9> shift;

    // Builds the list for grains at the given positions (already wrapped into the box) and
    // carries the history over from the previous list. Throws InputError if the box is too
    // small along a periodic axis for the cutoff (fewer than three cells).
    void build(const Particles<D>& p, const Box<D>& box, double skin);

    std::size_t pairs() const { return partner.size(); }
    std::size_t builds() const { return builds_; }

    // Sets the tangential spring of the pair (i, j), listed in either grain's row (the spring
    // is the one seen from i); false if the pair is not in the list.
    bool setSpring(int i, int j, const VecD& spring)
    {
        for (int pass = 0; pass < 2; ++pass)
        {
            const int row = pass == 0 ? i : j, other = pass == 0 ? j : i;
            for (int k = offset[row]; k < offset[row + 1]; ++k)
            {
                if (partner[k] == other)
                {
                    shear[k] = pass == 0 ? spring : VecD(-spring);
                    return true;
                }
            }
        }
        return false;
    }

    // Empties the list so that the next build carries no spring over by index (the grains were
    // renumbered; the caller restores the springs by grain id).
    void forgetHistory()
    {
        offset.clear();
        partner.clear();
        row.clear();
        image.clear();
        shear.clear();
        sqrtEffectiveMass.clear();
    }

    // Keeps the pairs (i, j) for which keep(i, j) is true, with their springs, in their order
    // (a decomposition keeps the pairs this rank computes).
    template <class Keep> void keepPairs(const Keep& keep)
    {
        const int rows = static_cast<int>(offset.size()) - 1;
        int kept = 0;
        for (int i = 0, begin = 0; i < rows; ++i)
        {
            const int end = offset[i + 1];
            for (int k = begin; k < end; ++k)
            {
                if (keep(i, partner[k]))
                {
                    partner[kept] = partner[k];
                    row[kept] = i;
                    image[kept] = image[k];
                    shear[kept] = shear[k];
                    sqrtEffectiveMass[kept] = sqrtEffectiveMass[k];
                    ++kept;
                }
            }
            begin = end;
            offset[i + 1] = kept;
        }
        partner.resize(kept);
        row.resize(kept);
        image.resize(kept);
        shear.resize(kept);
        sqrtEffectiveMass.resize(kept);
    }

    // Reorders the rows after the grains were reordered: new index k is old index order[k].
    void permute(const std::vector<std::size_t>& order);

private:
    std::array<int, D> cells_{};
    std::array<double, D> cellSize_{};
    double origin_ = 0.0; // [m] y of the lowest cell's bottom (the lowest grain's centre)
    std::vector<int> cellStart_;
    std::vector<int> cellGrains_;
    std::vector<int> grainCell_;
    // The previous list, kept to transfer the history.
    std::vector<int> oldOffset_, oldPartner_;
    std::vector<VecD> oldShear_;
    std::size_t builds_ = 0;

    void binGrains(const Particles<D>& p, const Box<D>& box, double cutoff);
    const VecD* oldHistory(int i, int j, bool& flipped) const;
};

} // namespace dem
