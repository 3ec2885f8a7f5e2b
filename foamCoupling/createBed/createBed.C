// createBed: makes a case's sand bed (constant/bed.dat) from constant/demProperties, or re-uses the
// one the case already has, then installs the case's crust on it and writes
// constant/bedSummary.json (DESIGN §9). The work is in BedSetup.H, which entrainFoam shares.
//
// usage: createBed [-case DIR] [-rebuild]
//   -rebuild   make the bed again even if constant/bed.dat fits the case
//
// A bed file fits the case when it was made from the case's settings: its dimension, nominal
// diameter, density, bed/seed, box size and recipe (every key of particles { } and bed { } that
// changes the grains, contact { } and numerics/stiffnessScale; dem::BedBuilder::recipe) are those
// of demProperties. One that does not is an error naming the key (never silently replaced). A
// bed file of format version 1 records no recipe: only its first five facts are checked.

#include "BedSetup.H"
#include "DemDictionary.H"
#include "TextOutput.H"

#include "IOdictionary.H"
#include "OSspecific.H"
#include "Time.H"
#include "argList.H"
#include "sigFpe.H"

#include <chrono>
#include <sstream>
#include <string>

namespace
{

using entrain::Clock;
using entrain::format;
using entrain::secondsSince;

// Where an error happened, to say what the user can do about it.
enum class Stage
{
    creating,
    reusing,
    summarising
};

// Creates the sand bed, writes it to bedPath and returns the wall time it took [s].
template <int D> double createBed(const std::string& bedPath, const entrain::CaseSettings& s)
{
    using Foam::endl;
    using Foam::Info;
    Info << (Foam::isFile(bedPath) ? "Rebuilding" : "Creating") << " the sand bed: " << s.bed.grains
         << " grains of " << s.particles.diameter << " m in " << s.bed.length << " d x "
         << s.bed.height << " d" << (D == 3 ? " x " + format(s.bed.width) + " d" : "").c_str()
         << ", " << s.bed.cycles << " settle-and-cut cycles to " << s.bed.cutHeight << " d" << endl;
    const Clock::time_point start = Clock::now();
    const auto progress = [&](const dem::SettleProgress& p)
    {
        // BedBuilder numbers the relaxation stages at the case's stiffness after the cycles.
        const std::string what = p.cycle <= s.bed.cycles
                                     ? "cycle " + std::to_string(p.cycle)
                                     : "relax " + std::to_string(p.cycle - s.bed.cycles);
        Info << what.c_str() << "  t = " << format(p.time).c_str()
             << " s  kinetic energy = " << format(p.kineticEnergy).c_str()
             << " J  max speed = " << format(p.maxSpeed).c_str() << " m/s  grains = " << p.grains
             << "  wall time = " << format(secondsSince(start), 3).c_str() << " s" << endl;
    };
    dem::Simulation<D> sim = entrain::createSandBed<D>(s, progress);
    entrain::saveSandBed(bedPath, sim, s);
    const double wallTime = secondsSince(start);
    Info << "Wrote " << bedPath.c_str() << ": " << sim.particles().size() << " grains, created in "
         << format(wallTime, 3).c_str() << " s of wall time" << endl;
    return wallTime;
}

template <int D>
void makeBed(const std::string& constant, const entrain::CaseSettings& s, bool rebuild,
             Stage& stage)
{
    using Foam::endl;
    using Foam::Info;
    const std::string bedPath = constant + "/bed.dat";
    const std::string summaryPath = constant + "/bedSummary.json";

    const bool reuse = Foam::isFile(bedPath) && !rebuild;
    stage = reuse ? Stage::reusing : Stage::creating;
    const double creationTime =
        reuse ? entrain::previousCreationTime(summaryPath) : createBed<D>(bedPath, s);
    // The crust is installed on the bed as it is read back from the file, as entrainFoam does;
    // loading checks that the file fits the case.
    dem::Simulation<D> sim = entrain::loadSandBed<D>(bedPath, s);
    if (reuse && !dem::readBedInfo(bedPath).recipe.empty())
    {
        Info << "Re-using the sand bed " << bedPath.c_str() << " (" << sim.particles().size()
             << " grains, made from the case's particles, bed, contact and "
                "numerics/stiffnessScale)."
             << endl;
    }
    else if (reuse)
    {
        Info << "Re-using the sand bed " << bedPath.c_str() << " (" << sim.particles().size()
             << " grains; its dimension, diameter, density, bed/seed and box are the case's)."
             << endl
             << "    It is a version-1 bed file, which does not record the other keys it was made "
                "with: run createBed -rebuild after changing them."
             << endl;
    }

    stage = Stage::summarising;
    dem::BedSummary summary = entrain::installCaseCrust(sim, s);
    summary.creationTime = creationTime;

    Info << "Bed: " << summary.grains << " grains, porosity " << format(summary.porosity).c_str()
         << ", coordination " << format(summary.coordination).c_str() << ", surface height "
         << format(summary.surfaceHeight).c_str() << " m (" << summary.surfaceGrains
         << " surface grains), zero plane " << format(summary.zeroPlane).c_str() << " m" << endl;
    if (summary.bonds > 0)
    {
        const double r = 0.5 * s.particles.diameter;
        Info << "Crust: CT = " << s.crust.thickness << " D, CS = " << s.crust.strength
             << " G: " << summary.crustGrains << " crust grains, " << summary.bonds
             << " bonds, bond radius r_b = " << format(summary.bondRadius).c_str()
             << " m = " << format(summary.bondRadius / r, 3).c_str() << " r" << endl;
        if (s.crust.plateLength > 0.0)
        {
            Info << "    in " << summary.plates << " plates of " << s.crust.plateLength
                 << " d, open cracks " << s.crust.crackWidth << " d wide (" << summary.crackGrains
                 << " grains removed from them)" << endl;
        }
    }
    else
    {
        Info << "Crust: none (a pure sand bed: crust/thickness " << s.crust.thickness
             << ", crust/strength " << s.crust.strength << ")" << endl;
    }
    entrain::writeBedSummary(summaryPath, summary, s, sim);
    const std::string geometryPath = constant + "/bedGeometry";
    entrain::writeBedGeometry(geometryPath, summary, s, sim);
    Info << "Wrote " << summaryPath.c_str() << " and " << geometryPath.c_str() << endl;
}

} // namespace

int main(int argc, char* argv[])
{
    using namespace Foam;

    argList::addNote("Create the sand bed of a case (constant/bed.dat) from constant/demProperties,"
                     " or re-use the one it has, install the case's crust and write"
                     " constant/bedSummary.json");
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addBoolOption("rebuild", "make the bed again even if constant/bed.dat fits the case");
    argList args(argc, argv);
    if (!args.checkRootCase())
    {
        FatalError.exit();
    }
    // OpenFOAM traps floating-point exceptions; then a number too large for a double in a
    // dictionary (1e999) kills the tokeniser with SIGFPE instead of a FatalIOError. libdem checks
    // its numbers itself (NumericalError), so trapping is off for the whole run.
    const sigFpe::ignore noTrapping;

    Time runTime(Time::controlDictName, args);
    const IOdictionary demProperties(IOobject("demProperties", runTime.constant(), runTime,
                                              IOobject::MUST_READ, IOobject::NO_WRITE, false));
    const entrain::CaseSettings settings = entrain::readCaseSettings(demProperties);
    const std::string constant = runTime.path() / runTime.constant();
    const std::string caseFile = static_cast<const dictionary&>(demProperties).name();

    Stage stage = Stage::creating;
    try
    {
        if (settings.dimension == 2)
        {
            makeBed<2>(constant, settings, args.found("rebuild"), stage);
        }
        else
        {
            makeBed<3>(constant, settings, args.found("rebuild"), stage);
        }
    }
    catch (const dem::InputError& error)
    {
        entrain::raiseInputError(demProperties, error);
    }
    catch (const dem::BedFileError& error)
    {
        const std::string what = error.what();
        FatalErrorInFunction << what.c_str() << nl << "    Case settings: " << caseFile.c_str();
        if (stage == Stage::reusing && what.find("-rebuild") == std::string::npos)
        {
            FatalError << nl << "    createBed -rebuild replaces the bed file with a new bed";
        }
        FatalError << exit(FatalError);
    }
    catch (const dem::NumericalError& error)
    {
        FatalIOErrorInFunction(demProperties.subDict("bed"))
            << "The bed could not be made: " << error.what() << nl << "    Settings: bed { } of "
            << caseFile.c_str()
            << " (bed/maxSettleTime, bed/calmSpeed, bed/settleStiffnessScale, bed/timeStepFactor)"
            << exit(FatalIOError);
    }
    catch (const std::exception& error)
    {
        FatalErrorInFunction << "createBed failed: " << error.what() << exit(FatalError);
    }

    Info << "End" << endl;
    return 0;
}
