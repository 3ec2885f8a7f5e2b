// Exposure of grains to the wind: a grain is exposed when part of its upper surface is visible
// from above (DESIGN §4). Computed with a height map: the box's plan (x in 2D, x–z in 3D) is cut
// into columns narrower than a grain; in each column the grain whose upper surface is highest
// there owns the column. A grain's exposed fraction is the share of its plan (its chord in 2D,
// its projected disc in 3D) that it owns. Airborne grains (particles().entrained, Flight) are not
// in the map: a grain flying over the bed takes no drag off the grains below it.
#pragma once

#include "Box.H"
#include "Particles.H"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace dem
{

template <int D> class ExposureMap
{
public:
    // columnWidth [m]: width of a column, e.g. a tenth of the smallest diameter (a grain
    // narrower than a column may own none and read as hidden).
    ExposureMap(const Box<D>& box, double columnWidth);

    // Fills fraction[i] in [0, 1] for every grain.
    void compute(const Particles<D>& p, std::vector<double>& fraction);

    // The same map in two parts, for a bed whose grains are mostly at rest: computeStill keeps
    // the map of the grains with still[i] != 0 (they must not move until it is made again);
    // computeOver then adds the grains of `moving` (every other grain) to a copy of it and fills
    // fraction as compute does, at a cost of the moving grains and the columns only.
    void computeStill(const Particles<D>& p, const std::vector<std::uint8_t>& still);
    void computeOver(const Particles<D>& p, const std::vector<int>& moving,
                     std::vector<double>& fraction);

    double columnWidth() const { return width_; }

    // After compute: the grain owning each column (-1 where no grain lies under the column).
    const std::vector<int>& owners() const { return owner_; }
    // After compute: how many grains it found buried, and so did not put into the map.
    std::size_t buriedGrains() const
    {
        return static_cast<std::size_t>(std::count(buried_.begin(), buried_.end(), 1));
    }

private:
    Box<D> box_;
    double width_;
    int columns_[2] = {1, 1};       // along x, and along z in 3D
    std::vector<double> topHeight_; // [m] highest surface in each column
    std::vector<int> owner_;        // grain owning each column, -1 if none
    std::vector<int> samples_;      // columns inside each grain's plan
    // computeStill: the map of the still grains alone
    std::vector<double> stillTop_;
    std::vector<int> stillOwner_;
    // compute: the grains in the map, highest top first, and which of them were left out
    std::vector<std::pair<double, int>> order_;
    std::vector<std::uint8_t> buried_;
    // and, once the grains added cover the plan twice over, the lowest top of each block of
    // blockColumns x blockColumns columns: a grain below all the blocks it reaches is hidden
    // (the tops only rise), without a look at its columns.
    static constexpr int blockColumns = 4;
    int blocks_[2] = {1, 1};
    std::vector<double> blockLowest_;
    std::vector<int> blockColumnsSet_;         // the block columns (along x) last set
    std::vector<std::uint8_t> blockColumnSet_; // and per block column, whether it is one
    void findBlockLowest();
    // The columns along x that the map may hold a grain in (the others are empty), so that a
    // rank's map costs what its own grains reach, not the whole plan; the whole map after
    // computeOver, which copies the still grains' map.
    std::vector<std::uint8_t> usedX_;
    std::vector<int> usedList_;
    bool wholeMapUsed_ = false;
    void markUsed(int lo, int hi);
    bool belowBlocks(const int (&lo)[2], const int (&hi)[2], double highest) const;

    void clear(std::size_t grains); // an empty map, no column counted
    // Puts grain i into the map (top heights and owners), counting its columns.
    void add(const Particles<D>& p, std::size_t i);
    void fractions(std::size_t grains, std::vector<double>& fraction) const;
    // The columns of grain i's plan (unwrapped: they may lie across a periodic side).
    void span(const Particles<D>& p, std::size_t i, int (&lo)[2], int (&hi)[2]) const;
    // True when every column of grain i's plan already has a top above `highest`, the highest
    // top the grain can have: it would own none of them, whatever is added after it.
    bool hidden(const Particles<D>& p, std::size_t i, const int (&lo)[2], const int (&hi)[2],
                double highest) const;
};

} // namespace dem
