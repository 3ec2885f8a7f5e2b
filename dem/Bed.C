// Bed creation (random placement, settle, cut, repeat), bed figures and crust installation.
#include "Bed.H"

#include "Error.H"
#include "Exposure.H"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <unordered_map>

namespace dem
{

void GrainParameters::validate(const std::string& prefix) const
{
    requirePositive(prefix + "/diameter", diameter);
    requireInRange(prefix + "/diameterSpread", diameterSpread, 0.0, 1.0);
    requirePositive(prefix + "/density", density);
}

void BedParameters::validate(const std::string& prefix) const
{
    requirePositive(prefix + "/grains", static_cast<double>(grains));
    requirePositive(prefix + "/length", length);
    requirePositive(prefix + "/height", height);
    requirePositive(prefix + "/width", width);
    requireInRange(prefix + "/cutHeight", cutHeight, 1.0, height);
    requireInRange(prefix + "/cycles", cycles, 1, 100);
    requirePositive(prefix + "/calmSpeed", calmSpeed);
    requirePositive(prefix + "/settleStiffnessScale", settleStiffnessScale);
    if (!(timeStepFactor > 0.0 && timeStepFactor <= 1.0))
    {
        std::ostringstream msg;
        msg << "must lie in (0, 1] (a fraction of the stable time step limit), got "
            << timeStepFactor;
        throw InputError(prefix + "/timeStepFactor", msg.str());
    }
    requirePositive(prefix + "/maxSettleTime", maxSettleTime);
    requirePositive(prefix + "/checkTime", checkTime);
    if (!(fixedBottom >= 0.0 && fixedBottom < cutHeight))
    {
        std::ostringstream msg;
        msg << "must lie in [0, " << cutHeight << ") [d]: the held base must lie inside the bed "
            << "(bed height " << prefix << "/cutHeight = " << cutHeight << " d), got "
            << fixedBottom;
        throw InputError(prefix + "/fixedBottom", msg.str());
    }
}

void CrustParameters::validate(const std::string& prefix) const
{
    requireInRange(prefix + "/thickness", thickness, 0.0, HUGE_VAL);
    requireInRange(prefix + "/strength", strength, 0.0, HUGE_VAL);
    requireInRange(prefix + "/bondGap", bondGap, 0.0, 1.0);
    requireInRange(prefix + "/plateLength", plateLength, 0.0, HUGE_VAL);
    if (plateLength > 0.0 && !(crackWidth >= 1.0 && crackWidth < plateLength))
    {
        std::ostringstream msg;
        msg << "must lie in [1, " << prefix << "/plateLength = " << plateLength
            << ") [d]: an open crack at least a grain wide, narrower than a plate, got "
            << crackWidth;
        throw InputError(prefix + "/crackWidth", msg.str());
    }
    requireInRange(prefix + "/baseStrength", baseStrength, 0.0, HUGE_VAL);
    bond.validate(prefix + "/" + bond.name() + "Coeffs");
}

template <int D>
BedBuilder<D>::BedBuilder(const GrainParameters& grains, const BedParameters& bed,
                          const ContactModel& contact, double stiffnessScale)
    : grains_(grains), bed_(bed), contact_(contact), stiffnessScale_(stiffnessScale)
{
    grains_.validate();
    bed_.validate();
    contact_.validate("contact");
    requirePositive("numerics/stiffnessScale", stiffnessScale_);
}

template <int D> Box<D> BedBuilder<D>::box() const
{
    Box<D> b;
    b.length[0] = bed_.length * grains_.diameter;
    b.length[verticalAxis] = bed_.height * grains_.diameter;
    if constexpr (D == 3)
    {
        b.length[spanwiseAxis] = bed_.width * grains_.diameter;
    }
    return b;
}

template <int D> std::string BedBuilder<D>::recipe() const
{
    std::ostringstream os;
    auto line = [&os](const std::string& key, const auto& value)
    {
        os << key << ' ';
        if constexpr (std::is_floating_point_v<std::decay_t<decltype(value)>>)
        {
            char text[32];
            const auto end = std::to_chars(text, text + sizeof(text), value).ptr;
            os.write(text, end - text);
        }
        else
        {
            os << value;
        }
        os << '\n';
    };
    line("dimension", D);
    line("particles/diameter", grains_.diameter);
    line("particles/diameterSpread", grains_.diameterSpread);
    line("particles/density", grains_.density);
    line("bed/grains", bed_.grains);
    line("bed/length", bed_.length);
    line("bed/height", bed_.height);
    if (D == 3)
    {
        line("bed/width", bed_.width);
    }
    line("bed/cutHeight", bed_.cutHeight);
    line("bed/cycles", bed_.cycles);
    line("bed/calmSpeed", bed_.calmSpeed);
    line("bed/settleStiffnessScale", bed_.settleStiffnessScale);
    line("bed/timeStepFactor", bed_.timeStepFactor);
    line("bed/checkTime", bed_.checkTime);
    line("bed/quench", bed_.quench ? "true" : "false");
    line("bed/seed", bed_.seed);
    // The contact law and its coefficients, by the names the coefficients have in either layout
    // of the dictionary (contact/<coefficient> or contact/<model>Coeffs/<coefficient>).
    line("contact/model", contact_.name());
    for (const auto& [key, value] : contact_.coefficientList())
    {
        line("contact/" + key, value);
    }
    line("numerics/stiffnessScale", stiffnessScale_);
    return os.str();
}

namespace
{
// "key value" lines -> (key, value) in their order.
std::vector<std::pair<std::string, std::string>> recipeLines(const std::string& recipe)
{
    std::vector<std::pair<std::string, std::string>> out;
    std::istringstream in(recipe);
    std::string text;
    while (std::getline(in, text))
    {
        const auto gap = text.find(' ');
        if (gap != std::string::npos)
        {
            out.emplace_back(text.substr(0, gap), text.substr(gap + 1));
        }
    }
    return out;
}
} // namespace

RecipeDifference firstDifference(const std::string& made, const std::string& now)
{
    const auto a = recipeLines(made), b = recipeLines(now);
    auto value = [](const auto& lines, const std::string& key) -> std::string
    {
        for (const auto& [k, v] : lines)
        {
            if (k == key)
            {
                return v;
            }
        }
        return "(none)";
    };
    auto keys = b; // the case's keys in their order, then those only the bed has
    keys.insert(keys.end(), a.begin(), a.end());
    for (const auto& entry : keys)
    {
        const std::string was = value(a, entry.first), is = value(b, entry.first);
        if (was != is)
        {
            return {entry.first, was, is};
        }
    }
    return {};
}

template <int D> void BedBuilder<D>::place(Simulation<D>& sim, std::mt19937_64& rng) const
{
    const Box<D> b = box();
    const double dMax = grains_.diameter * (1.0 + 0.5 * grains_.diameterSpread);
    // A hash grid of cells one largest diameter wide for the overlap checks.
    int cells[3] = {1, 1, 1};
    for (int a = 0; a < D; ++a)
    {
        cells[a] = std::max(1, static_cast<int>(b.length[a] / dMax));
    }
    std::unordered_multimap<long, std::size_t> grid;
    auto cellOf = [&](const Vec<D>& x, int a)
    { return std::clamp(static_cast<int>(x[a] / b.length[a] * cells[a]), 0, cells[a] - 1); };
    auto key = [&](int cx, int cy, int cz)
    { return (static_cast<long>(cz) * cells[1] + cy) * cells[0] + cx; };

    const long maxTries = 1000;
    for (long n = 0; n < bed_.grains; ++n)
    {
        const double r =
            0.5 * grains_.diameter * (1.0 + grains_.diameterSpread * (uniform01(rng) - 0.5));
        bool placed = false;
        for (long attempt = 0; attempt < maxTries && !placed; ++attempt)
        {
            Vec<D> x;
            for (int a = 0; a < D; ++a)
            {
                x[a] = uniform01(rng) * b.length[a];
            }
            x[verticalAxis] = r + uniform01(rng) * (b.length[verticalAxis] - 2.0 * r);
            bool free = true;
            const int c[3] = {cellOf(x, 0), cellOf(x, 1), D == 3 ? cellOf(x, 2) : 0};
            for (int dz = (D == 3 ? -1 : 0); dz <= (D == 3 ? 1 : 0) && free; ++dz)
            {
                for (int dy = -1; dy <= 1 && free; ++dy)
                {
                    for (int dx = -1; dx <= 1 && free; ++dx)
                    {
                        const int cy = c[1] + dy;
                        if (cy < 0 || cy >= cells[1])
                        {
                            continue;
                        }
                        const int cx = (c[0] + dx + cells[0]) % cells[0];
                        const int cz = D == 3 ? (c[2] + dz + cells[2]) % cells[2] : 0;
                        auto range = grid.equal_range(key(cx, cy, cz));
                        for (auto it = range.first; it != range.second; ++it)
                        {
                            const std::size_t j = it->second;
                            const double reach = r + sim.particles().radius[j];
                            if (b.minimumImage(x, sim.particles().position[j]).squaredNorm() <
                                reach * reach)
                            {
                                free = false;
                                break;
                            }
                        }
                    }
                }
            }
            if (free)
            {
                const std::size_t i = sim.addGrain(x, r, grains_.density);
                grid.emplace(key(c[0], c[1], c[2]), i);
                placed = true;
            }
        }
        if (!placed)
        {
            std::ostringstream msg;
            msg << "could not place grain " << n + 1 << " of " << bed_.grains
                << " without overlap in " << bed_.length << " d x " << bed_.height
                << " d; use fewer grains or a larger box";
            throw InputError("bed/grains", msg.str());
        }
    }
}

template <int D>
double BedBuilder<D>::settle(Simulation<D>& sim, int cycle, double fallTime,
                             const ProgressFn& progress) const
{
    // Free settling for the fall time, then chunks of checkTime: a chunk that ends with every
    // grain slower than calmSpeed ends the settle. A grain that touches nothing but the floor
    // rolls on it without losses (the contact law has no rolling resistance) and would keep a
    // bed from ever being calm: after a check that is not calm such grains are stopped
    // (quenched, docs/bed.md).
    const double start = sim.time();
    auto lastReport = std::chrono::steady_clock::now();
    auto report = [&](bool force)
    {
        const auto now = std::chrono::steady_clock::now();
        if (progress && (force || now - lastReport > std::chrono::seconds(5)))
        {
            progress({cycle, sim.time(), sim.energy().kinetic(), sim.maxSpeed(),
                      static_cast<long>(sim.particles().size())});
            lastReport = now;
        }
    };
    const long fallChunk = 2000;
    while (sim.time() - start < fallTime)
    {
        sim.run(fallChunk);
        report(false);
    }
    const long checkSteps = std::max(2000L, static_cast<long>(bed_.checkTime / sim.timeStep()));
    while (true)
    {
        sim.run(checkSteps);
        const double vmax = sim.maxSpeed();
        if (vmax <= bed_.calmSpeed)
        {
            report(true);
            return sim.time() - start;
        }
        report(false);
        if (sim.time() - start > bed_.maxSettleTime)
        {
            std::ostringstream msg;
            msg << "the bed is not calm after " << sim.time() - start
                << " s of settling (max speed " << vmax << " m/s > calmSpeed " << bed_.calmSpeed
                << " m/s)";
            throw NumericalError(msg.str());
        }
        if (bed_.quench)
        {
            auto& p = sim.particles();
            const auto contacts = sim.contactsPerGrain();
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                const double y = p.position[i][verticalAxis];
                if (contacts[i] == 0 && y < p.radius[i])
                {
                    p.velocity[i].setZero();
                    p.angularVelocity[i] = Space<D>::zeroSpin();
                }
            }
        }
    }
}

template <int D> Simulation<D> BedBuilder<D>::create(const ProgressFn& progress)
{
    EngineSettings<D> settings;
    settings.stiffnessScale = bed_.settleStiffnessScale;
    settings.skin = 0.1 * grains_.diameter * (1.0 - 0.5 * grains_.diameterSpread);
    Simulation<D> sim(box(), contact_, settings);
    std::mt19937_64 rng(bed_.seed);
    place(sim, rng);
    const double cut = bed_.cutHeight * grains_.diameter;
    // The first settle waits until the highest grain could have fallen to the floor.
    const double fallTime = std::sqrt(2.0 * box().length[verticalAxis] / 9.81);
    for (int cycle = 1; cycle <= bed_.cycles; ++cycle)
    {
        sim.setTimeStep(bed_.timeStepFactor * sim.criticalTimeStep());
        settle(sim, cycle, cycle == 1 ? fallTime : 0.0, progress);
        std::vector<bool> above(sim.particles().size());
        for (std::size_t i = 0; i < above.size(); ++i)
        {
            above[i] = sim.particles().position[i][verticalAxis] > cut;
        }
        sim.removeGrains(above);
    }
    // Relax at the case's stiffness, stiffening by at most 10x at a time: each stage starts from
    // rest and releases only the elastic energy of a tenfold stiffer spring at the old overlaps.
    int stage = bed_.cycles;
    while (sim.stiffnessScale() != stiffnessScale_)
    {
        const double ratio = stiffnessScale_ / sim.stiffnessScale();
        const double next = ratio > 10.0  ? sim.stiffnessScale() * 10.0
                            : ratio < 0.1 ? sim.stiffnessScale() * 0.1
                                          : stiffnessScale_;
        sim.setStiffnessScale(next);
        sim.setTimeStep(bed_.timeStepFactor * sim.criticalTimeStep());
        for (auto& v : sim.particles().velocity)
        {
            v.setZero();
        }
        for (auto& w : sim.particles().angularVelocity)
        {
            w = Space<D>::zeroSpin();
        }
        settle(sim, ++stage, 0.0, progress);
    }
    sim.refreshNeighbours();
    return sim;
}

template <int D>
BedSummary summarise(const Simulation<D>& sim, double nominalDiameter, double zeroPlaneDepth)
{
    const auto& p = sim.particles();
    BedSummary s;
    s.grains = static_cast<long>(p.size());
    ExposureMap<D> map(sim.box(), 0.1 * nominalDiameter);
    std::vector<double> fraction;
    map.compute(p, fraction);
    for (double f : fraction)
    {
        s.surfaceGrains += f > 0.0;
    }
    // The surface height is the plan average of the top of the grain seen from above: each
    // column of the height map contributes the top (y + r) of the grain that owns it. A grain
    // of a lower layer glimpsed through a gap owns few columns and weighs little; in 3D, where
    // such glimpses are common, an unweighted mean over the surface grains sits 0.8 d low.
    double top = 0.0;
    long owned = 0;
    for (int owner : map.owners())
    {
        if (owner >= 0)
        {
            top += p.position[owner][verticalAxis] + p.radius[owner];
            ++owned;
        }
    }
    s.surfaceHeight = owned > 0 ? top / owned : 0.0;
    s.zeroPlane = s.surfaceHeight - zeroPlaneDepth * nominalDiameter;
    double solid = 0.0;
    for (double r : p.radius)
    {
        solid += 4.0 / 3.0 * M_PI * r * r * r;
    }
    const auto& b = sim.box();
    const double depth = D == 3 ? b.length[spanwiseAxis] : nominalDiameter;
    s.porosity = 1.0 - solid / (b.length[0] * s.surfaceHeight * depth);
    s.coordination = p.size() > 0 ? 2.0 * sim.contacts() / p.size() : 0.0;
    s.maxSpeed = sim.maxSpeed();
    long crust = 0;
    for (auto g : p.group)
    {
        crust += g == Group::crust;
    }
    s.crustGrains = crust;
    for (double m : p.inverseMass)
    {
        s.fixedGrains += m == 0.0;
    }
    s.bonds = static_cast<long>(sim.intactBonds());
    s.bondRadius = sim.bonds().empty() ? 0.0 : sim.bonds().front().radius;
    return s;
}

template <int D> long holdBottom(Simulation<D>& sim, double depth)
{
    const auto& p = sim.particles();
    long held = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (depth > 0.0 && p.position[i][verticalAxis] - p.radius[i] <= depth)
        {
            sim.fixGrain(i);
            ++held;
        }
    }
    return held;
}

template <int D>
double installCrust(Simulation<D>& sim, const CrustParameters& crust, const GrainParameters& g,
                    double surfaceHeight, std::uint64_t seed, double gravity, long* crackGrains)
{
    crust.validate();
    sim.setBondModel(crust.bond);
    auto& p = sim.particles();
    const double d = g.diameter;
    const double weight = Particles<D>::sphereMass(0.5 * d, g.density) * gravity; // G [N]
    const double bondRadius =
        bondRadiusFromStrength(crust.strength, weight, crust.bond.meanNormalStrength());
    const double baseRadius =
        crust.baseStrength > 0.0
            ? bondRadiusFromStrength(crust.baseStrength, weight, crust.bond.meanNormalStrength())
            : bondRadius;
    if (crackGrains != nullptr)
    {
        *crackGrains = 0;
    }
    if (crust.thickness <= 0.0 || crust.strength <= 0.0)
    {
        return 0.0; // a pure sand bed
    }
    const double base = surfaceHeight - crust.thickness * d;
    const bool plates = crust.plateLength > 0.0;
    const double length = sim.box().length[0] / d; // [d]
    if (plates && crust.plateLength > length)
    {
        std::ostringstream msg;
        msg << "must be at most the bed's length (" << length << " d), got " << crust.plateLength;
        throw InputError("crust/plateLength", msg.str());
    }
    // The cracks: the crust grains whose centre lies within half a crack of a cut (the seam at
    // x = 0 and x = length included) leave the bed.
    auto inCrack = [&](double x) // [d]
    {
        const double cut = crust.plateLength * std::round(x / crust.plateLength);
        return std::abs(x - cut) < 0.5 * crust.crackWidth ||
               std::abs(x - length) < 0.5 * crust.crackWidth;
    };
    if (plates)
    {
        std::vector<bool> remove(p.size(), false);
        long removed = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            remove[i] = p.position[i][verticalAxis] > base && inCrack(p.position[i][0] / d);
            removed += remove[i];
        }
        sim.removeGrains(remove);
        if (crackGrains != nullptr)
        {
            *crackGrains = removed;
        }
    }
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.group[i] = p.position[i][verticalAxis] > base ? Group::crust : Group::sand;
    }
    sim.refreshNeighbours();
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
    const auto& list = sim.neighbours();
    const auto [normalMin, normalMax] = crust.bond.normalStrengthRange();
    const auto [shearMin, shearMax] = crust.bond.shearStrengthRange();
    for (std::size_t i = 0; i + 1 < list.offset.size(); ++i)
    {
        for (int k = list.offset[i]; k < list.offset[i + 1]; ++k)
        {
            const int j = list.partner[k];
            const int crustEnds = (p.group[i] == Group::crust) + (p.group[j] == Group::crust);
            if (crustEnds < (crust.bondToSand ? 1 : 2))
            {
                continue;
            }
            if (plates && crustEnds == 2 &&
                crust.plateOf(p.position[i][0] / d) != crust.plateOf(p.position[j][0] / d))
            {
                continue; // two plates (across the periodic seam, or a crack narrower than
                          // the bond gap would allow)
            }
            const Vec<D> dx = p.position[i] - p.position[j] - list.shift[list.image[k]];
            const double gap = dx.norm() - p.radius[i] - p.radius[j];
            if (gap < crust.bondGap * d)
            {
                const double sigma = normalMin + uniform01(rng) * (normalMax - normalMin);
                const double tau = shearMin + uniform01(rng) * (shearMax - shearMin);
                sim.addBond(i, j, crustEnds == 2 ? bondRadius : baseRadius, sigma, tau);
            }
        }
    }
    return bondRadius;
}

template class BedBuilder<2>;
template class BedBuilder<3>;
template BedSummary summarise(const Simulation<2>&, double, double);
template BedSummary summarise(const Simulation<3>&, double, double);
template double installCrust(Simulation<2>&, const CrustParameters&, const GrainParameters&, double,
                             std::uint64_t, double, long*);
template double installCrust(Simulation<3>&, const CrustParameters&, const GrainParameters&, double,
                             std::uint64_t, double, long*);
template long holdBottom(Simulation<2>&, double);
template long holdBottom(Simulation<3>&, double);

} // namespace dem
