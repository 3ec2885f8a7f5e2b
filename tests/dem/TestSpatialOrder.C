// The spatial sort (SpatialOrder.H, EngineSettings::sortInterval):
//   - the Morton key interleaves the bits of the cell coordinates, axis 0 lowest;
//   - on a grid of 8 x 8 (x 8) cells the order visits every aligned block of 2 x 2 (x 2) cells in
//     one go, whatever order the grains came in, and leaves the grains after `count` in place;
//   - a run that re-sorts at every rebuild is the run that does not, grain by grain (by id):
//     pairs of grains, some bonded, sliding and bouncing on the floor, each grain touching at
//     most one other, so that no force is a sum whose order the renumbering changes; the springs
//     and bonds went with their grains, or the trajectories would part;
//   - the same under the prescribed wind with gusts (numerics/sortInterval of entrainFoam): the
//     drag hook (WindDrag) and the take-off monitor (EntrainmentMonitor, freeGrainsOnly) give the
//     same drag to each grain id at every step and the same take-offs (ids, times, velocities);
//   - a renumber hook is called with the permutation of every sort and removal, and values
//     following it stay with their grains;
//   - a state saved mid-run and read back (refreshNeighbours and restoreState keep the order)
//     continues with the sorts of the uninterrupted run, bit for bit, on a heap whose forces are
//     sums that the order changes.
#include "Bed.H"
#include "BedFile.H"
#include "Entrainment.H"
#include "SpatialOrder.H"
#include "TestHelpers.H"
#include "models/Coefficients.H"
#include "models/TurbulenceModels.H"

#include <algorithm>
#include <cstdint>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using namespace dem;
using namespace dem::test;

TEST(SpatialOrder, MortonKeyInterleavesTheCellBits)
{
    using spatialOrder::mortonKey;
    EXPECT_EQ(mortonKey<3>({1, 0, 0}), 1u);
    EXPECT_EQ(mortonKey<3>({0, 1, 0}), 2u);
    EXPECT_EQ(mortonKey<3>({0, 0, 1}), 4u);
    EXPECT_EQ(mortonKey<3>({3, 0, 0}), 9u);  // 0b1001
    EXPECT_EQ(mortonKey<3>({2, 3, 1}), 30u); // x 010, y 011, z 001: 0b011110
    EXPECT_EQ(mortonKey<2>({1, 1}), 3u);
    EXPECT_EQ(mortonKey<2>({2, 0}), 4u);
    EXPECT_EQ(mortonKey<2>({0xffffffffu, 0}), 0x5555555555555555u);
}

template <class T> class SpatialSort : public ::testing::Test
{
};
TYPED_TEST_SUITE(SpatialSort, Dimensions);

TYPED_TEST(SpatialSort, VisitsEachBlockOfCellsInOneGo)
{
    constexpr int D = TypeParam::value;
    const double cell = 1e-3;
    std::vector<Vec<D>> x;
    for (int k = 0; k < (D == 3 ? 8 : 1); ++k)
    {
        for (int j = 0; j < 8; ++j)
        {
            for (int i = 0; i < 8; ++i)
            {
                x.push_back(vec<D>((i + 0.5) * cell, (j + 0.5) * cell, (k + 0.5) * cell));
            }
        }
    }
    std::mt19937_64 random(3);
    std::shuffle(x.begin(), x.end(), random);
    const std::size_t count = x.size();
    x.push_back(vec<D>(0.5 * cell, 0.5 * cell, 0.5 * cell)); // two grains not sorted
    x.push_back(vec<D>(0.5 * cell, 0.5 * cell, 0.5 * cell));
    const auto order = spatialOrder::mortonOrder<D>(x, count, cell);
    ASSERT_EQ(order.size(), x.size());
    EXPECT_EQ(order[count], count);
    EXPECT_EQ(order[count + 1], count + 1);
    std::vector<std::size_t> seen(order.begin(), order.end());
    std::sort(seen.begin(), seen.end());
    for (std::size_t k = 0; k < seen.size(); ++k)
    {
        ASSERT_EQ(seen[k], k); // a permutation
    }
    constexpr int block = D == 3 ? 8 : 4; // 2 x 2 (x 2) cells
    for (std::size_t start = 0; start < count; start += block)
    {
        for (int a = 0; a < D; ++a)
        {
            double low = 1e300, high = -1e300;
            for (int k = 0; k < block; ++k)
            {
                low = std::min(low, x[order[start + k]][a]);
                high = std::max(high, x[order[start + k]][a]);
            }
            EXPECT_NEAR(high - low, cell, 1e-12) << "block at " << start << ", axis " << a;
            EXPECT_NEAR(std::fmod(low - 0.5 * cell, 2 * cell), 0.0, 1e-12); // aligned
        }
    }
}

namespace
{

// Pairs of touching grains, the lower on the floor, sliding and spinning; every third pair
// bonded. Added right to left, so that the sort reverses the order.
template <int D> Simulation<D> slidingPairs(int sortInterval)
{
    EngineSettings<D> s;
    s.stiffnessScale = 1e-3;
    s.sortInterval = sortInterval;
    const int pairs = 24;
    const double pitch = 6 * diameter; // the pairs do not meet
    Simulation<D> sim(box<D>(pairs * pitch, 30 * diameter, 2 * pitch), ContactParameters{}, s);
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int k = pairs - 1; k >= 0; --k)
    {
        const double x = (k + 0.5) * pitch, z = (k % 2 + 0.5) * pitch;
        const std::size_t low = sim.addGrain(vec<D>(x, radius, z), radius, density);
        const std::size_t high =
            sim.addGrain(vec<D>(x + 0.1 * radius, 2.999 * radius, z), radius, density);
        for (std::size_t g : {low, high})
        {
            sim.particles().velocity[g][0] = 0.05 * unit(random); // [m/s]
            sim.particles().velocity[g][D - 1] += 0.02 * unit(random);
        }
        if (k % 3 == 0)
        {
            sim.addBond(low, high, 0.5 * radius, 1e12, 1e12);
        }
    }
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    return sim;
}

} // namespace

TYPED_TEST(SpatialSort, RunMatchesTheUnsortedRunGrainByGrain)
{
    constexpr int D = TypeParam::value;
    Simulation<D> sorted = slidingPairs<D>(1), plain = slidingPairs<D>(0);
    const long steps = 20000;
    sorted.run(steps);
    plain.run(steps);
    EXPECT_GT(sorted.renumberings(), 1);
    EXPECT_GT(sorted.neighbours().builds(), 2);
    EXPECT_EQ(plain.renumberings(), 0);
    const auto& p = plain.particles();
    const auto& q = sorted.particles();
    ASSERT_EQ(p.size(), q.size());
    std::map<std::int64_t, std::size_t> where;
    std::size_t moved = 0;
    for (std::size_t k = 0; k < q.size(); ++k)
    {
        where[q.id[k]] = k;
        moved += q.id[k] != p.id[k];
    }
    EXPECT_GT(moved, q.size() / 2); // the sort did renumber
    double travelled = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const std::size_t k = where.at(p.id[i]);
        EXPECT_EQ(p.position[i], q.position[k]) << "grain id " << p.id[i];
        EXPECT_EQ(p.velocity[i], q.velocity[k]);
        EXPECT_EQ(p.angularVelocity[i], q.angularVelocity[k]);
        travelled = std::max(travelled, std::abs(p.velocity[i][0]));
    }
    EXPECT_GT(travelled, 1e-3); // still sliding: springs and friction at work
    EXPECT_EQ(sorted.contacts(), plain.contacts());
    ASSERT_EQ(sorted.bonds().size(), plain.bonds().size());
    for (std::size_t b = 0; b < plain.bonds().size(); ++b)
    {
        const auto& bp = plain.bonds()[b];
        const auto& bs = sorted.bonds()[b];
        EXPECT_EQ(p.id[bp.i], q.id[bs.i]);
        EXPECT_EQ(p.id[bp.j], q.id[bs.j]);
        EXPECT_FALSE(bs.broken);
    }
}

namespace
{

// Pairs on the floor, each a held grain with a free one resting on its upwind side at an angle
// of 20-35 degrees from the top, 12 d apart: the wind (u* 0.3 m/s, about twice the free grains'
// weight at their height) pushes each free grain over its held one, through the surface at 1.95
// r above the floor (its bottom starts below it), and down the other side. Every third pair is
// bonded by a bond of a few hundred pascals, which the wind breaks. Added right to left, so
// that the sort reverses the order.
template <int D> Simulation<D> windblownPairs(int sortInterval)
{
    EngineSettings<D> s;
    s.stiffnessScale = 1e-3;
    s.sortInterval = sortInterval;
    const int pairs = 16;
    const double pitch = 12 * diameter;
    Simulation<D> sim(box<D>(pairs * pitch, 40 * diameter, 2 * pitch), ContactParameters{}, s);
    std::mt19937_64 random(11);
    for (int k = pairs - 1; k >= 0; --k)
    {
        const double x = (k + 0.5) * pitch, z = (k % 2 + 0.5) * pitch;
        const double angle = (20.0 + 15.0 * uniform01(random)) * M_PI / 180.0;
        const std::size_t held = sim.addGrain(vec<D>(x, radius, z), radius, density);
        const double reach = 1.999 * radius; // (touching)
        const std::size_t free =
            sim.addGrain(vec<D>(x - reach * std::sin(angle), radius + reach * std::cos(angle), z),
                         radius, density);
        sim.fixGrain(held);
        if (k % 3 == 0)
        {
            sim.addBond(held, free, 0.3 * radius, 200.0 + 600.0 * uniform01(random), 1e12);
        }
    }
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    return sim;
}

// A run of windblownPairs with the drag hook (surfaceLayer gusts) and the take-off monitor: the
// drag of each grain id at the last step (what the hook added to its force), and the events.
template <int D> struct WindRun
{
    Simulation<D> sim;
    WindDrag<D> drag;
    EntrainmentMonitor<D> monitor;
    std::map<std::int64_t, Vec<D>> lastDrag;
    std::vector<Vec<D>> before;

    explicit WindRun(int sortInterval)
        : sim(windblownPairs<D>(sortInterval)),
          drag(LogLawWind{0.3, 0.4, diameter / 30.0, 0.0}, FluidProperties{}, 0.1 * diameter, 5,
               sim.box()),
          monitor(1.95 * radius, true)
    {
        drag.setModels(
            SchillerNaumann{},
            SurfaceLayer::read(MapCoefficients().set("sampleInterval", 1e-4).set("seed", 4)));
    }
    // (after construction: the hook holds this run's members)
    void start()
    {
        sim.addForceHook(
            [this](Simulation<D>& s)
            {
                before = s.particles().force;
                drag.apply(s);
                const auto& p = s.particles();
                for (std::size_t i = 0; i < p.size(); ++i)
                {
                    lastDrag[p.id[i]] = p.force[i] - before[i];
                }
            });
    }
    void step()
    {
        sim.step();
        monitor.check(sim);
    }
};

} // namespace

TYPED_TEST(SpatialSort, WindAndTakeoffsMatchTheUnsortedRunGrainByGrain)
{
    constexpr int D = TypeParam::value;
    WindRun<D> sorted(1), plain(0);
    sorted.start();
    plain.start();
    const long steps = 30000;
    long dragSteps = 0, different = 0, crowded = 0;
    for (long n = 0; n < steps; ++n)
    {
        sorted.step();
        plain.step();
        // (the premise: no grain touches two others, so no force is a sum the order changes)
        for (int c : plain.sim.contactsPerGrain())
        {
            crowded += c > 1;
        }
        bool blowing = false;
        for (const auto& [id, f] : plain.lastDrag)
        {
            different += sorted.lastDrag.at(id) != f;
            blowing = blowing || f.squaredNorm() > 0.0;
        }
        dragSteps += blowing;
    }
    EXPECT_EQ(crowded, 0);
    EXPECT_EQ(different, 0) << "grain-steps whose drag differs from the unsorted run's";
    EXPECT_EQ(dragSteps, steps); // the wind blew at every step
    EXPECT_GT(sorted.sim.renumberings(), 2);
    EXPECT_GT(sorted.drag.gustSamples(), 10);
    EXPECT_GT(sorted.sim.bondsBroken(), 0u);
    EXPECT_EQ(sorted.sim.bondsBroken(), plain.sim.bondsBroken());
    std::size_t moved = 0;
    for (std::size_t k = 0; k < plain.sim.particles().size(); ++k)
    {
        moved += sorted.sim.particles().id[k] != plain.sim.particles().id[k];
    }
    EXPECT_GT(moved, plain.sim.particles().size() / 2); // the sort did renumber
    // The take-offs, in the files' order (time, then id): the same grains at the same steps.
    auto byTimeAndId = [](std::vector<TakeoffEvent<D>> events)
    {
        std::sort(events.begin(), events.end(),
                  [](const auto& a, const auto& b)
                  { return std::tie(a.time, a.id) < std::tie(b.time, b.id); });
        return events;
    };
    const auto a = byTimeAndId(plain.monitor.events()), b = byTimeAndId(sorted.monitor.events());
    std::cout << "    " << a.size() << " take-offs, " << plain.sim.bondsBroken()
              << " bonds broken, " << sorted.sim.renumberings() << " renumberings\n";
    EXPECT_GE(a.size(), 6u); // most free grains cross the surface (the bonded ones once free)
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t e = 0; e < a.size(); ++e)
    {
        EXPECT_EQ(a[e].id, b[e].id);
        EXPECT_EQ(a[e].time, b[e].time);
        EXPECT_EQ(a[e].velocity, b[e].velocity);
        EXPECT_EQ(a[e].position, b[e].position);
    }
}

TYPED_TEST(SpatialSort, RenumberHooksFollowTheSortAndTheRemovals)
{
    constexpr int D = TypeParam::value;
    Simulation<D> sim = slidingPairs<D>(1);
    // Values kept by grain index outside the grain table (here each grain's id), following the
    // hook, and the checks that each call was a renumbering of the table it was called after.
    std::vector<std::int64_t> kept = sim.particles().id;
    long calls = 0, notSelections = 0;
    sim.addRenumberHook(
        [&](const std::vector<std::size_t>& order)
        {
            ++calls;
            std::vector<std::size_t> seen(order);
            std::sort(seen.begin(), seen.end());
            notSelections += std::adjacent_find(seen.begin(), seen.end()) != seen.end() ||
                             (!seen.empty() && seen.back() >= kept.size());
            reorder(kept, order);
        });
    sim.run(5000);
    EXPECT_EQ(calls, sim.renumberings());
    EXPECT_GT(calls, 1);
    EXPECT_EQ(kept, sim.particles().id);
    EXPECT_NE(kept.front(), 0); // (added right to left: the sort moved the first grain)
    // A removal is a renumbering too: every third grain goes.
    std::vector<bool> remove(sim.particles().size(), false);
    for (std::size_t i = 0; i < remove.size(); i += 3)
    {
        remove[i] = true;
    }
    const long sortsBefore = sim.renumberings();
    sim.removeGrains(remove);
    EXPECT_EQ(calls, sortsBefore + 1);
    EXPECT_EQ(kept, sim.particles().id);
    sim.run(5000);
    EXPECT_GT(sim.renumberings(), sortsBefore);
    EXPECT_EQ(kept, sim.particles().id);
    EXPECT_EQ(notSelections, 0);
}

namespace
{

// Grains on a lattice, nearly touching, with random radii and velocities, falling onto the floor
// under a strong gravity: a heap where many grains touch several others, so that a force is a
// sum whose order the grains' numbering decides. Added in reverse lattice order.
template <int D> Simulation<D> shakenHeap(int sortInterval)
{
    EngineSettings<D> s;
    s.stiffnessScale = 1e-3;
    s.sortInterval = sortInterval;
    s.gravity *= 100.0;
    const int nx = 12, ny = 5, nz = D == 3 ? 4 : 1;
    const double spacing = 1.02 * diameter;
    Simulation<D> sim(box<D>(nx * spacing, 4 * ny * spacing, nz * spacing), ContactParameters{}, s);
    std::mt19937_64 random(7);
    for (int k = nz - 1; k >= 0; --k)
    {
        for (int j = ny - 1; j >= 0; --j)
        {
            for (int i = nx - 1; i >= 0; --i)
            {
                const double r = radius * (0.95 + 0.05 * uniform01(random));
                const std::size_t g = sim.addGrain(
                    vec<D>((i + 0.5) * spacing, (j + 0.6) * spacing, (k + 0.5) * spacing), r,
                    density);
                for (int a = 0; a < D; ++a)
                {
                    sim.particles().velocity[g][a] = 0.1 * (2.0 * uniform01(random) - 1.0);
                }
            }
        }
    }
    sim.setTimeStep(0.2 * sim.criticalTimeStep());
    return sim;
}

} // namespace

TYPED_TEST(SpatialSort, SavedStateContinuesWithTheSortsOfTheUninterruptedRun)
{
    constexpr int D = TypeParam::value;
    Simulation<D> sim = shakenHeap<D>(3);
    sim.run(3000);
    // Saved where the grains have left the curve's order since the last sort (so that a sort on
    // reading would renumber them), two rebuilds before the next sort (so that a count started
    // afresh on reading would sort at other rebuilds).
    auto unsorted = [&]
    {
        const auto& p = sim.particles();
        const auto curve = spatialOrder::mortonOrder<D>(p.position, p.size(), diameter);
        std::size_t n = 0;
        for (std::size_t k = 0; k < curve.size(); ++k)
        {
            n += curve[k] != k;
        }
        return n;
    };
    for (long n = 0; n < 20000 && !(sim.rebuildsSinceSort() == 2 && unsorted() > 0); ++n)
    {
        sim.step();
    }
    ASSERT_EQ(sim.rebuildsSinceSort(), 2);
    ASSERT_GT(unsorted(), 0u);
    // A state saved as entrainFoam saves it: after refreshNeighbours, which keeps the order.
    const std::vector<std::int64_t> order = sim.particles().id;
    const long sorts = sim.renumberings();
    sim.refreshNeighbours();
    EXPECT_EQ(sim.particles().id, order);
    EXPECT_EQ(sim.renumberings(), sorts);
    EXPECT_EQ(sim.rebuildsSinceSort(), 2); // (not counted)
    const std::string path = ::testing::TempDir() + "sortedRunState.dat";
    writeBed(path, sim, BedFileInfo{D, diameter, density, 1, 0, 0, ""});
    EngineSettings<D> settings; // (the bed file holds the grains, not the settings)
    settings.stiffnessScale = 1e-3;
    settings.gravity *= 100.0;
    settings.sortInterval = 3;
    Simulation<D> copy = readBed<D>(path, ContactParameters{}, settings);
    EXPECT_EQ(copy.particles().id, order); // restoreState kept the order
    EXPECT_EQ(copy.renumberings(), 0);
    copy.restoreRebuildsSinceSort(sim.rebuildsSinceSort());
    copy.setTimeStep(sim.timeStep());
    sim.run(6000);
    copy.run(6000);
    EXPECT_GT(sim.renumberings(), sorts + 2);
    EXPECT_EQ(copy.renumberings(), sim.renumberings() - sorts);
    EXPECT_EQ(copy.particles().id, sim.particles().id);
    std::size_t contacts = 0;
    for (int c : sim.contactsPerGrain())
    {
        contacts += c > 1;
    }
    EXPECT_GT(contacts, sim.particles().size() / 4); // sums of several contacts
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
    {
        ASSERT_EQ(copy.particles().position[i], sim.particles().position[i]) << "grain " << i;
        ASSERT_EQ(copy.particles().velocity[i], sim.particles().velocity[i]) << "grain " << i;
    }
}
