// entrainFoam: wind entrainment from a sand bed or a soil crust (DESIGN §1). Loads the case's sand
// bed (constant/bed.dat, made by createBed), installs the crust of constant/demProperties, starts
// the wind at full u* at t = 0 and records every grain that takes off within the observation
// window (system/controlDict endTime), writing postProcessing/entrainment/takeoff.csv and
// summary.json (DESIGN §9).
//
// usage: entrainFoam [-case DIR] [-stopAfter N] [-noVTK] [-restart] [-fluidOnly] [-parallel]
//   -stopAfter N   stop at the N-th take-off (the threshold search needs only the first)
//   -noVTK         no VTK/ output (otherwise grains and bonds every writeInterval of
//                  system/controlDict, in seconds of simulated time, for ParaView) and no
//                  restart state
//   -restart       continue from restart/ (state, events so far), written with the VTK files;
//                  the continued run repeats the uninterrupted one exactly
//
//   -fluidOnly     coupled modes: the solved wind alone, startTime to endTime (no grains)
//   -spinUpOnly    coupled modes: the spin-up alone, kept in spinUp/ for initialFlow spinUp
//   -parallel      under mpirun -np N: the DEM in slabs over the N ranks, the coupled modes on
//                  the mesh decomposed into the same slabs; one set of outputs (docs/parallel.md)
//
// coupling/mode prescribed is the paper's log-law wind; oneWay and twoWay solve the wind above the
// bed with OpenFOAM (CoupledRun.H, docs/coupling.md).

#include "BedSetup.H"
#include "DemDictionary.H"
#include "Entrainment.H"
#include "CoupledRun.H"
#include "EntrainmentOutput.H"
#include "RunOutput.H"
#include "TextOutput.H"
#include "VtkWriter.H"

#include "IOdictionary.H"
#include "OSspecific.H"
#include "Time.H"
#include "argList.H"
#include "sigFpe.H"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

namespace
{

using entrain::Clock;
using entrain::Ranks;
using entrain::format;
using entrain::secondsSince;

template <int D>
void run(const entrain::CaseSettings& s, const std::string& caseDir, double endTime, long stopAfter,
         double vtkInterval, bool restart)
{
    using Foam::endl;
    using Foam::Info;
    using Foam::nl;
    const std::string bedPath = caseDir + "/constant/bed.dat";
    if (!Foam::isFile(bedPath))
    {
        throw dem::BedFileError(bedPath, "does not exist: run createBed first (the case's "
                                         "Allrun does)");
    }
    entrain::Output<D> output(caseDir, vtkInterval, s);
    if (restart && !Foam::isFile(output.statePath()))
    {
        throw dem::BedFileError(output.statePath(), "does not exist: nothing to restart from "
                                                    "(a run writes it every writeInterval)");
    }
    dem::Simulation<D> sim =
        restart ? dem::readBed<D>(output.statePath(), s.contact, entrain::engineSettings<D>(s))
                : entrain::loadSandBed<D>(bedPath, s);
    dem::BedSummary bed = restart ? dem::summarise(sim, s.particles.diameter, s.wind.zeroPlaneDepth)
                                  : entrain::installCaseCrust(sim, s);
    Info << "Bed: " << bed.grains << " grains, surface " << format(bed.surfaceHeight).c_str()
         << " m, zero plane " << format(bed.zeroPlane).c_str() << " m";
    if (bed.bonds > 0)
    {
        Info << "; crust CT = " << s.crust.thickness << " D, CS = " << s.crust.strength
             << " G: " << bed.crustGrains << " grains, " << bed.bonds
             << " bonds, r_b = " << format(bed.bondRadius).c_str() << " m";
    }
    Info << endl;

    dem::WindDrag<D> drag = entrain::caseWindDrag(s, bed.zeroPlane, sim.box());
    dem::LogLawWind wind = drag.wind();
    dem::EntrainmentMonitor<D> monitor(bed.surfaceHeight, s.crust.freeGrainsOnly);
    if (restart)
    {
        // The surface and zero plane of the run's start, not of the bed as it is now.
        bed.zeroPlane = output.restore(sim, drag, monitor, bed.surfaceHeight);
        wind.zeroPlane = bed.zeroPlane;
        drag.setWind(wind);
        Info << "Restarting at t = " << format(sim.time()).c_str() << " s (step " << sim.steps()
             << ") with " << monitor.events().size() << " grains entrained so far" << endl;
    }
    sim.addForceHook([&](dem::Simulation<D>& sm) { drag.apply(sm); });

    const double limit = sim.criticalTimeStep(); // of all grains, before they are decomposed
    sim.setTimeStep(s.numerics.timeStepFactor * limit);
    if (!restart)
    {
        sim.setTime(0.0, 0); // the wind starts at t = 0
    }
    Info << "Wind: log law, u* = " << wind.uStar << " m/s, z0 = " << format(wind.roughness).c_str()
         << " m; DEM step " << format(sim.timeStep()).c_str() << " s (" << s.numerics.timeStepFactor
         << " of the stable limit " << format(limit).c_str() << " s, stiffness scale "
         << s.numerics.stiffnessScale << "); window " << endTime << " s" << endl;
    Ranks<D> ranks(sim, s.numerics.slabsAlongZ, s.numerics.balanceSlabs);
    ranks.requireOwnBonds(s.crust.freeGrainsOnly);
    if (ranks.parallel())
    {
        const int alongX = ranks.count() / s.numerics.slabsAlongZ;
        Info << "Parallel: " << ranks.count() << " ranks, " << alongX << " slabs of "
             << format(sim.box().length[0] / alongX / s.particles.diameter, 4).c_str()
             << " d along x";
        if (s.numerics.slabsAlongZ > 1)
        {
            Info << " by " << s.numerics.slabsAlongZ << " of "
                 << format(sim.box().length[dem::spanwiseAxis] / s.numerics.slabsAlongZ /
                               s.particles.diameter,
                           4)
                        .c_str()
                 << " d along z";
        }
        Info << endl;
        if (!ranks.master())
        {
            monitor.events().clear(); // a restart's past events are the master's to keep
        }
    }

    const Clock::time_point start = Clock::now();
    const double cpuStart = entrain::cpuSeconds();
    Clock::time_point lastReport = start;
    const long totalSteps = static_cast<long>(std::ceil(endTime / sim.timeStep() - 1e-9));
    bool stoppedEarly = false;
    const long firstStep = sim.steps();
    for (long step = firstStep; step < totalSteps; ++step)
    {
        if (step == 0)
        {
            output.maybeWrite(sim, ranks, drag, monitor, bed.zeroPlane, true); // as the wind starts
        }
        sim.step();
        output.maybeWrite(sim, ranks, drag, monitor, bed.zeroPlane);
        const bool found = monitor.check(sim) > 0;
        if (stopAfter > 0 && ranks.any(found) &&
            static_cast<long>(ranks.sum(monitor.events().size())) >= stopAfter)
        {
            stoppedEarly = step + 1 < totalSteps;
            break;
        }
        if ((step & 1023) == 0 &&
            ranks.any(Clock::now() - lastReport > std::chrono::seconds(10)))
        {
            lastReport = Clock::now();
            const double wall = secondsSince(start);
            const double done = sim.time() / endTime;
            const std::size_t airborne = ranks.sum(monitor.airborne(sim));
            const std::size_t entrained = ranks.sum(monitor.events().size());
            const std::size_t broken = ranks.bondsBroken();
            Info << "t = " << format(sim.time()).c_str() << " s (" << format(100 * done, 3).c_str()
                 << " %), ETA " << format(wall / done * (1 - done), 3).c_str() << " s, airborne "
                 << airborne << ", entrained " << entrained << ", bonds broken " << broken;
            if (sim.sleeping().enabled)
            {
                Info << ", asleep " << sim.sleepingGrains();
            }
            Info << ", " << format((sim.steps() - firstStep) / wall, 3).c_str() << " steps/s"
                 << endl;
        }
    }

    output.maybeWrite(sim, ranks, drag, monitor, bed.zeroPlane, true);
    entrain::RunFigures f = entrain::runFigures(sim, bed, s, wind.uStar, secondsSince(start),
                                                stoppedEarly);
    f.bondsBroken = ranks.bondsBroken();
    f.wallTime = ranks.max(f.wallTime);
    f.cpuTime = ranks.max(entrain::cpuSeconds() - cpuStart);
    const std::vector<dem::TakeoffEvent<D>> events = ranks.allEvents(monitor.events());
    const std::string out = caseDir + "/postProcessing/entrainment";
    if (ranks.master())
    {
        Foam::mkDir(out);
        entrain::writeTakeoffCsv<D>(out + "/takeoff.csv", events);
        entrain::writeRunSummary<D>(out + "/summary.json", events, f);
    }
    const std::string load = ranks.loadReport(secondsSince(start));
    if (!load.empty())
    {
        Info << "Load per rank:" << nl << load.c_str();
    }
    Info << "Entrained " << events.size() << " grains in " << format(sim.time()).c_str() << " s";
    if (!events.empty())
    {
        Info << ", response time " << format(events.front().time).c_str() << " s";
    }
    Info << ", bonds broken " << f.bondsBroken << "; wall time "
         << format(f.wallTime, 3).c_str() << " s ("
         << format((sim.steps() - firstStep) / f.wallTime, 3).c_str() << " steps/s, "
         << format((sim.steps() - firstStep) * double(bed.grains) / f.wallTime, 3).c_str()
         << " particle-steps/s)" << endl;
    if (sim.sleeping().enabled)
    {
        Info << "Sleeping grains: " << sim.sleepingGrains() << " of " << sim.ownedGrains()
             << " asleep at the end; " << sim.fallsAsleep() << " fell asleep, " << sim.wakeUps()
             << " woke up" << endl;
    }
    Info << "Wrote " << out.c_str() << "/takeoff.csv and summary.json" << endl;
}

} // namespace

int main(int argc, char* argv[])
{
    using namespace Foam;

    argList::addNote("Wind entrainment from a sand bed or soil crust (DEM; prescribed log-law "
                     "wind). Writes postProcessing/entrainment/{takeoff.csv,summary.json}");
    // -parallel: the DEM in slabs along x over the ranks (docs/parallel.md). The prescribed wind
    // needs no decomposed case; the coupled modes check for one (decomposePar).
    argList::noCheckProcessorDirectories();
    argList::noFunctionObjects();
    argList::addOption("stopAfter", "N", "stop at the N-th take-off (0: run to endTime)");
    argList::addBoolOption("noVTK", "write no VTK files for ParaView (and no restart state)");
    argList::addBoolOption("restart", "continue from restart/ (written every writeInterval)");
    argList::addBoolOption("spinUpOnly", "coupled modes: run the spin-up, keep it in spinUp/ "
                                         "and stop");
    argList::addBoolOption("fluidOnly", "coupled modes: the flow alone from startTime to endTime "
                                        "(no bed, no grains)");
    argList args(argc, argv);
    if (!args.checkRootCase())
    {
        FatalError.exit();
    }
    const sigFpe::ignore noTrapping; // libdem checks its numbers itself (NumericalError)

    Time runTime(Time::controlDictName, args);
    const IOdictionary demProperties(IOobject("demProperties", runTime.constant(), runTime,
                                              IOobject::MUST_READ, IOobject::NO_WRITE, false));
    const entrain::CaseSettings settings = entrain::readCaseSettings(demProperties);
    const long stopAfter = args.getOrDefault<label>("stopAfter", 0);
    if (stopAfter < 0)
    {
        FatalErrorInFunction << "-stopAfter must be >= 0, got " << stopAfter << exit(FatalError);
    }
    const bool fluidOnly = args.found("fluidOnly");
    if (fluidOnly && !settings.coupling.coupled())
    {
        FatalIOErrorInFunction(demProperties.subDict("coupling"))
            << "-fluidOnly runs the solved wind alone: coupling/mode must be oneWay or twoWay, "
               "got prescribed"
            << exit(FatalIOError);
    }
    if (args.found("spinUpOnly") && !settings.coupling.coupled())
    {
        FatalIOErrorInFunction(demProperties.subDict("coupling"))
            << "-spinUpOnly spins up the solved wind: coupling/mode must be oneWay or twoWay, "
               "got prescribed"
            << exit(FatalIOError);
    }
    const double endTime = runTime.endTime().value();
    if (!(endTime > 0.0))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "endTime in file " << runTime.controlDict().name().c_str()
            << " must be > 0 (the observation window in s), got " << endTime << exit(FatalIOError);
    }
    const std::string caseDir = runTime.globalPath(); // the case, also in a parallel run
    // Grains and bonds are written for ParaView every writeInterval of simulated time [s].
    const double vtkInterval =
        args.found("noVTK") ? 0.0 : runTime.controlDict().getOrDefault<scalar>("writeInterval", 0);
    try
    {
        if (fluidOnly)
        {
            entrain::runFluidOnly(settings, runTime);
        }
        else if (settings.coupling.coupled() && settings.dimension == 2)
        {
            entrain::CoupledRun<2> coupled(settings, caseDir, runTime, endTime, stopAfter,
                                           vtkInterval, args.found("restart"));
            if (args.found("spinUpOnly"))
            {
                coupled.stopAfterSpinUp();
            }
            coupled.run();
        }
        else if (settings.coupling.coupled())
        {
            entrain::CoupledRun<3> coupled(settings, caseDir, runTime, endTime, stopAfter,
                                           vtkInterval, args.found("restart"));
            if (args.found("spinUpOnly"))
            {
                coupled.stopAfterSpinUp();
            }
            coupled.run();
        }
        else if (settings.dimension == 2)
        {
            run<2>(settings, caseDir, endTime, stopAfter, vtkInterval, args.found("restart"));
        }
        else
        {
            run<3>(settings, caseDir, endTime, stopAfter, vtkInterval, args.found("restart"));
        }
    }
    catch (const dem::InputError& error)
    {
        entrain::raiseInputError(demProperties, error);
    }
    catch (const dem::BedFileError& error)
    {
        FatalErrorInFunction << error.what() << nl << "    Case settings: "
                             << static_cast<const dictionary&>(demProperties).name().c_str()
                             << exit(FatalError);
    }
    catch (const dem::NumericalError& error)
    {
        FatalErrorInFunction << "The run became unstable: " << error.what() << nl
                             << "    A smaller numerics/timeStepFactor in "
                             << static_cast<const dictionary&>(demProperties).name().c_str()
                             << " gives a stable run";
        const std::string lastGood = caseDir + "/restart/state.dat";
        if (isFile(lastGood))
        {
            FatalError << nl << "    The last good state (the last writeInterval) is "
                       << lastGood.c_str() << " (entrainFoam -restart continues from it)";
        }
        FatalError << exit(FatalError);
    }
    catch (const std::exception& error)
    {
        FatalErrorInFunction << "entrainFoam failed: " << error.what() << exit(FatalError);
    }
    Info << "End" << endl;
    return 0;
}
