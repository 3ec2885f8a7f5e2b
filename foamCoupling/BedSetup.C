// Settings -> bed: creation, the bed file's fit to the case, crust installation and the summary.
#include "BedSetup.H"

#include "TextOutput.H"

#include "Bed.H"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace entrain
{

namespace
{

bool same(double a, double b)
{
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

} // namespace

template <int D> dem::EngineSettings<D> engineSettings(const CaseSettings& s)
{
    dem::EngineSettings<D> e;
    e.stiffnessScale = s.numerics.stiffnessScale;
    e.skin = s.skinLength();
    e.sleeping = s.numerics.sleeping;
    e.sortInterval = s.numerics.sortInterval;
    return e;
}

template <int D> std::string bedRecipe(const CaseSettings& s)
{
    return dem::BedBuilder<D>(s.particles, s.bed, s.contact, s.numerics.stiffnessScale).recipe();
}

dem::BedFileInfo bedFileInfo(const CaseSettings& s)
{
    dem::BedFileInfo info;
    info.dimension = s.dimension;
    info.nominalDiameter = s.particles.diameter;
    info.density = s.particles.density;
    info.seed = s.bed.seed;
    info.recipe = s.dimension == 3 ? bedRecipe<3>(s) : bedRecipe<2>(s);
    return info;
}

std::string bedMismatch(const dem::BedFileInfo& file, const CaseSettings& s)
{
    std::ostringstream why;
    if (file.dimension != s.dimension)
    {
        why << "it holds a " << file.dimension << "D bed and the case has dimension "
            << s.dimension;
    }
    else if (!same(file.nominalDiameter, s.particles.diameter))
    {
        why << "it was made with particles/diameter " << file.nominalDiameter
            << " m and the case has " << s.particles.diameter << " m";
    }
    else if (!same(file.density, s.particles.density))
    {
        why << "it was made with particles/density " << file.density << " kg/m^3 and the case has "
            << s.particles.density << " kg/m^3";
    }
    else if (file.seed != s.bed.seed)
    {
        why << "it was made with bed/seed " << file.seed << " and the case has " << s.bed.seed;
    }
    else if (file.bonds != 0)
    {
        why << "it holds " << file.bonds
            << " bonds, but a case's bed file holds the sand bed only (the crust is installed "
               "when the bed is loaded)";
    }
    else if (!file.recipe.empty())
    {
        const auto d = dem::firstDifference(file.recipe, bedFileInfo(s).recipe);
        if (!d.key.empty())
        {
            why << "it was made with " << d.key << " " << d.made << " and the case has " << d.now;
        }
    }
    return why.str();
}

template <int D>
dem::Simulation<D> createSandBed(const CaseSettings& s, const dem::ProgressFn& progress)
{
    dem::BedBuilder<D> builder(s.particles, s.bed, s.contact, s.numerics.stiffnessScale);
    return builder.create(progress);
}

template <int D>
void saveSandBed(const std::string& path, dem::Simulation<D>& sim, const CaseSettings& s)
{
    sim.refreshNeighbours();
    dem::writeBed(path, sim, bedFileInfo(s));
}

template <int D> dem::Simulation<D> loadSandBed(const std::string& path, const CaseSettings& s)
{
    const std::string rebuild = "; run createBed -rebuild to make the bed of this case";
    const std::string why = bedMismatch(dem::readBedInfo(path), s);
    if (!why.empty())
    {
        throw dem::BedFileError(path, "was made for another case: " + why + rebuild);
    }
    dem::Simulation<D> sim = dem::readBed<D>(path, s.contact, engineSettings<D>(s));

    // The box is not in the header; it follows from bed/length, bed/height (and bed/width).
    const dem::Box<D> expected =
        dem::BedBuilder<D>(s.particles, s.bed, s.contact, s.numerics.stiffnessScale).box();
    const char* keys[3] = {"bed/length", "bed/height", "bed/width"};
    for (int a = 0; a < D; ++a)
    {
        if (!same(sim.box().length[a], expected.length[a]))
        {
            std::ostringstream why;
            why << "was made for another case: its box is "
                << sim.box().length[a] / s.particles.diameter << " d along "
                << "xyz"[a] << " and the case's " << keys[a] << " is "
                << expected.length[a] / s.particles.diameter << " d" << rebuild;
            throw dem::BedFileError(path, why.str());
        }
    }
    return sim;
}

template <int D> dem::BedSummary installCaseCrust(dem::Simulation<D>& sim, const CaseSettings& s)
{
    const double d = s.particles.diameter;
    const dem::BedSummary sand = dem::summarise(sim, d, s.wind.zeroPlaneDepth);
    const double g = -engineSettings<D>(s).gravity[dem::verticalAxis];
    long crackGrains = 0;
    const double bondRadius = dem::installCrust(sim, s.crust, s.particles, sand.surfaceHeight,
                                                s.crustSeed, g, &crackGrains);
    dem::holdBottom(sim, s.bed.fixedBottom * d);
    dem::BedSummary crusted = dem::summarise(sim, d, s.wind.zeroPlaneDepth);
    crusted.bondRadius = crusted.bonds > 0 ? bondRadius : 0.0;
    crusted.crackGrains = crackGrains;
    crusted.plates =
        crusted.bonds == 0 ? 0
        : s.crust.plateLength > 0.0
            ? static_cast<long>(std::ceil(sim.box().length[0] / d / s.crust.plateLength - 1e-9))
            : 1;
    return crusted;
}

template <int D>
void writeBedSummary(const std::string& path, const dem::BedSummary& summary, const CaseSettings& s,
                     const dem::Simulation<D>& sim)
{
    const double d = s.particles.diameter;
    const double width = D == 3 ? sim.box().length[dem::spanwiseAxis] : d;
    std::ostringstream os;
    // clang-format off
    os << "{\n"
       << "  \"dimension\": " << D << ",\n"
       << "  \"diameter\": " << jsonNumber(d) << ",\n"
       << "  \"density\": " << jsonNumber(s.particles.density) << ",\n"
       << "  \"grains\": " << summary.grains << ",\n"
       << "  \"porosity\": " << jsonNumber(summary.porosity) << ",\n"
       << "  \"coordination\": " << jsonNumber(summary.coordination) << ",\n"
       << "  \"surfaceGrains\": " << summary.surfaceGrains << ",\n"
       << "  \"surfaceHeight\": " << jsonNumber(summary.surfaceHeight) << ",\n"
       << "  \"zeroPlane\": " << jsonNumber(summary.zeroPlane) << ",\n"
       << "  \"length\": " << jsonNumber(sim.box().length[0]) << ",\n"
       << "  \"height\": " << jsonNumber(sim.box().length[dem::verticalAxis]) << ",\n"
       << "  \"width\": " << jsonNumber(width) << ",\n"
       << "  \"maxSpeed\": " << jsonNumber(summary.maxSpeed) << ",\n"
       << "  \"settleTime\": " << jsonNumber(sim.time()) << ",\n"
       << "  \"creationTime\": " << jsonNumber(summary.creationTime) << ",\n"
       << "  \"crustThickness\": " << jsonNumber(s.crust.thickness) << ",\n"
       << "  \"crustDepth\": " << jsonNumber(s.crust.thickness * d) << ",\n"
       << "  \"crustStrength\": " << jsonNumber(s.crust.strength) << ",\n"
       << "  \"crustGrains\": " << summary.crustGrains << ",\n"
       << "  \"fixedGrains\": " << summary.fixedGrains << ",\n"
       << "  \"plates\": " << summary.plates << ",\n"
       << "  \"crackGrains\": " << summary.crackGrains << ",\n"
       << "  \"bonds\": " << summary.bonds << ",\n"
       << "  \"bondRadius\": " << jsonNumber(summary.bondRadius) << ",\n"
       << "  \"bondRadiusRatio\": " << jsonNumber(summary.bondRadius / (0.5 * d)) << "\n"
       << "}\n";
    // clang-format on
    try
    {
        replaceFile(path, os.str());
    }
    catch (const std::runtime_error& e)
    {
        throw dem::BedFileError(path, e.what());
    }
}

double previousCreationTime(const std::string& path)
{
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try
    {
        const double value = jsonTopLevelNumber(text, "creationTime");
        if (std::isfinite(value) && value >= 0.0)
        {
            return value;
        }
    }
    catch (const std::runtime_error&)
    {
        // absent or unreadable: a re-used bed of unknown age
    }
    return std::numeric_limits<double>::quiet_NaN();
}

template dem::EngineSettings<2> engineSettings<2>(const CaseSettings&);
template dem::EngineSettings<3> engineSettings<3>(const CaseSettings&);
template dem::Simulation<2> createSandBed<2>(const CaseSettings&, const dem::ProgressFn&);
template dem::Simulation<3> createSandBed<3>(const CaseSettings&, const dem::ProgressFn&);
template void saveSandBed<2>(const std::string&, dem::Simulation<2>&, const CaseSettings&);
template void saveSandBed<3>(const std::string&, dem::Simulation<3>&, const CaseSettings&);
template dem::Simulation<2> loadSandBed<2>(const std::string&, const CaseSettings&);
template dem::Simulation<3> loadSandBed<3>(const std::string&, const CaseSettings&);
template dem::BedSummary installCaseCrust<2>(dem::Simulation<2>&, const CaseSettings&);
template dem::BedSummary installCaseCrust<3>(dem::Simulation<3>&, const CaseSettings&);
template <int D>
void writeBedGeometry(const std::string& path, const dem::BedSummary& summary,
                      const CaseSettings& s, const dem::Simulation<D>& sim)
{
    const double d = s.particles.diameter;
    std::ostringstream os;
    os << std::setprecision(12)
       << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
       << "    object bedGeometry;\n}\n"
       << "// The bed's extent [m], written by createBed for system/blockMeshDict.\n"
       << "length     " << sim.box().length[0] << ";\n"
       << "width      " << (D == 3 ? sim.box().length[dem::spanwiseAxis] : d) << ";\n"
       << "zeroPlane  " << summary.zeroPlane << ";\n"
       << "top        " << sim.box().length[dem::verticalAxis] << ";\n"
       << "diameter   " << d << ";\n"
       << "z0         " << s.roughnessLength() << ";\n"
       << "kappa      " << s.wind.kappa << ";\n";
    if (s.coupling.coupled())
    {
        os << "channelTop " << summary.zeroPlane + s.coupling.channelHeight * d
           << "; // coupling/channelHeight above the zero plane\n";
    }
    if (s.coupling.porous())
    {
        // The porous bed's mesh: from a smooth wall coupling/bedDepth d below the surface, with the
        // fine cells of the bed's block up to 2 d above it.
        os << "surface    " << summary.surfaceHeight << "; // the bed's surface\n"
           << "meshBottom " << summary.surfaceHeight - s.coupling.bedDepth * d
           << "; // coupling/bedDepth below the surface\n"
           << "bedTop     " << summary.surfaceHeight + 2 * d
           << "; // the top of the bed's block of fine cells\n";
    }
    try
    {
        replaceFile(path, os.str());
    }
    catch (const std::runtime_error& e)
    {
        throw dem::BedFileError(path, e.what());
    }
}

template void writeBedGeometry<2>(const std::string&, const dem::BedSummary&, const CaseSettings&,
                                  const dem::Simulation<2>&);
template void writeBedGeometry<3>(const std::string&, const dem::BedSummary&, const CaseSettings&,
                                  const dem::Simulation<3>&);
template void writeBedSummary<2>(const std::string&, const dem::BedSummary&, const CaseSettings&,
                                 const dem::Simulation<2>&);
template void writeBedSummary<3>(const std::string&, const dem::BedSummary&, const CaseSettings&,
                                 const dem::Simulation<3>&);

} // namespace entrain
