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
// coupling/mode prescribed is the paper's log-law wind (wind/profile logLaw, or dragPartition: the
// exposed bed grains share the stress of the air); oneWay and twoWay solve the wind above the
// bed with OpenFOAM (SolvedWind.H, docs/coupling.md). Every mode runs through the one time loop
// below, with the wind behind WindSource (WindSource.H).

#include "BedMotion.H"
#include "BedSetup.H"
#include "BombardmentOutput.H"
#include "DemDictionary.H"
#include "Entrainment.H"
#include "EntrainmentOutput.H"
#include "Impacts.H"
#include "RunOutput.H"
#include "SandSupply.H"
#include "SolvedWind.H"
#include "TextOutput.H"
#include "VtkWriter.H"
#include "WindSource.H"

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
using entrain::format;
using entrain::Ranks;
using entrain::secondsSince;

// What the command line and system/controlDict say about the run.
struct RunOptions
{
    std::string caseDir;      // the case, also in a parallel run
    double endTime = 0.0;     // [s] the observation window
    long stopAfter = 0;       // stop at this take-off (0: run to endTime)
    double vtkInterval = 0.0; // [s] of simulated time between VTK files (0: none)
    bool restart = false;
    bool spinUpOnly = false;
};

// The case's bed with its crust, or a restart's state; prints its figures.
template <int D>
dem::Simulation<D> loadBed(const entrain::CaseSettings& s, const RunOptions& o,
                           const entrain::Output<D>& output, dem::BedSummary& bed)
{
    const std::string bedPath = o.caseDir + "/constant/bed.dat";
    if (!Foam::isFile(bedPath))
    {
        throw dem::BedFileError(bedPath, "does not exist: run createBed first (the case's "
                                         "Allrun does)");
    }
    if (o.restart && !Foam::isFile(output.statePath()))
    {
        throw dem::BedFileError(output.statePath(), "does not exist: nothing to restart from "
                                                    "(a run writes it every writeInterval)");
    }
    dem::Simulation<D> sim =
        o.restart ? dem::readBed<D>(output.statePath(), s.contact, entrain::engineSettings<D>(s))
                  : entrain::loadSandBed<D>(bedPath, s);
    bed = o.restart ? dem::summarise(sim, s.particles.diameter, s.wind.zeroPlaneDepth)
                    : entrain::installCaseCrust(sim, s);
    Foam::Info << "Bed: " << bed.grains << " grains, surface " << format(bed.surfaceHeight).c_str()
               << " m, zero plane " << format(bed.zeroPlane).c_str() << " m";
    if (bed.bonds > 0)
    {
        Foam::Info << "; crust CT = " << s.crust.thickness << " D, CS = " << s.crust.strength
                   << " G: " << bed.crustGrains << " grains, " << bed.bonds
                   << " bonds, r_b = " << format(bed.bondRadius).c_str() << " m";
    }
    if (bed.fixedGrains > 0)
    {
        Foam::Info << "; " << bed.fixedGrains << " grains held in place (bed/fixedBottom)";
    }
    Foam::Info << Foam::endl;
    return sim;
}

template <int D>
void printRanks(const Ranks<D>& ranks, const dem::Simulation<D>& sim,
                const entrain::CaseSettings& s)
{
    if (!ranks.parallel())
    {
        return;
    }
    const int alongX = ranks.count() / s.numerics.slabsAlongZ;
    const double d = s.particles.diameter;
    Foam::Info << "Parallel: " << ranks.count() << " ranks, " << alongX << " slabs of "
               << format(sim.box().length[0] / alongX / d, 4).c_str() << " d along x";
    if (s.numerics.slabsAlongZ > 1)
    {
        Foam::Info
            << " by " << s.numerics.slabsAlongZ << " of "
            << format(sim.box().length[dem::spanwiseAxis] / s.numerics.slabsAlongZ / d, 4).c_str()
            << " d along z";
    }
    Foam::Info << Foam::endl;
}

// The parts of a run that the time loop and the closing outputs share.
template <int D> struct Run
{
    const entrain::CaseSettings& s;
    const RunOptions& o;
    dem::Simulation<D>& sim;
    entrain::WindSource<D>& wind;
    dem::WindDrag<D>& drag;
    dem::EntrainmentMonitor<D>& monitor;
    dem::BedMotion<D>& motion;
    entrain::Output<D>& output;
    Ranks<D>& ranks;
    const dem::BedSummary& bed;
    // bombardment (null without): the sand supply and what its grains do
    dem::SandSupply<D>* supply = nullptr;
    dem::ImpactMonitor<D>* impacts = nullptr;
};

// The sand supply of a bombardment run (dem/SandSupply.H) and its impact record, checked against
// the bed; none without a bombardment sub-dictionary.
template <int D> struct Bombardment
{
    std::unique_ptr<dem::SandSupply<D>> supply;
    std::unique_ptr<dem::ImpactMonitor<D>> impacts;
};

template <int D>
Bombardment<D> makeBombardment(const entrain::CaseSettings& s, const RunOptions& o,
                               const dem::Simulation<D>& sim, const dem::BedSummary& bed)
{
    Bombardment<D> b;
    if (!s.bombarded)
    {
        return b;
    }
    if (o.restart)
    {
        throw dem::InputError("bombardment",
                              "a bombardment run does not continue from restart/ (the supply's "
                              "grains in flight and the open impacts are not in the restart "
                              "state): run it from the start without -restart");
    }
    const dem::SupplyPlan plan = dem::planSupply<D>(s.supply, sim.box(), bed.surfaceHeight,
                                                    s.particles.diameter, s.particles.density);
    b.supply = std::make_unique<dem::SandSupply<D>>(s.supply, plan);
    b.impacts = std::make_unique<dem::ImpactMonitor<D>>(sim, s.supply, s.particles.diameter);
    Foam::Info << "Bombardment: " << format(s.supply.massFlux, 4).c_str() << " kg/(m s) ("
               << format(plan.rate, 4).c_str() << " grains/s, the line holds up to "
               << format(plan.maxMassFlux, 3).c_str() << " kg/(m s)) entering at "
               << format(s.supply.height, 3).c_str();
    if (s.supply.heightRange > 0.0)
    {
        Foam::Info << "-" << format(s.supply.height + s.supply.heightRange, 3).c_str();
    }
    Foam::Info << " d above the surface at " << format(s.supply.speed, 4).c_str() << " m/s, "
               << format(s.supply.angleDeg, 3).c_str() << " deg down" << Foam::endl;
    return b;
}

// The observation window in wind steps of stepsPerWindStep() DEM steps each; returns whether
// -stopAfter ended it early.
template <int D> bool timeLoop(Run<D>& r, Clock::time_point start)
{
    const int n = r.wind.stepsPerWindStep();
    const double windStep = n * r.sim.timeStep();
    const long windSteps = static_cast<long>(std::ceil(r.o.endTime / windStep - 1e-9));
    const long firstStep = n == 1 ? r.sim.steps() : std::lround(r.sim.time() / windStep);
    const long firstDemStep = r.sim.steps();
    Clock::time_point lastReport = start;
    bool stoppedEarly = false;
    for (long k = firstStep; k < windSteps && !stoppedEarly; ++k)
    {
        r.wind.beforeSteps(r.sim, r.drag);
        for (int sub = 0; sub < n; ++sub)
        {
            r.sim.step();
            r.motion.add(r.sim, r.sim.timeStep());
            const bool found = r.monitor.check(r.sim) > 0;
            if (r.supply)
            {
                r.impacts->check(r.sim, r.monitor.events(), *r.supply);
                r.impacts->sample(r.sim.time(), r.s.supply.sampleInterval, *r.supply);
            }
            if (r.o.stopAfter > 0 && r.ranks.any(found) &&
                static_cast<long>(r.ranks.sum(r.monitor.events().size())) >= r.o.stopAfter)
            {
                stoppedEarly = k + 1 < windSteps || sub + 1 < n;
                break;
            }
        }
        r.wind.afterSteps(r.sim, r.ranks);
        if (r.supply)
        {
            // between the solved flow's exchanges: each grain's drag goes back to the flow before
            // a grain leaves, and a new one gets the flow's velocity at the next step's start
            r.supply->update(r.sim);
        }
        r.wind.write(r.output, r.sim, r.ranks, r.drag, r.monitor, r.bed.zeroPlane, false);
        // (a clock check every step would be a collective call per DEM step)
        const bool check = n > 1 || (k & 1023) == 0;
        if (check && r.ranks.any(Clock::now() - lastReport > std::chrono::seconds(10)))
        {
            lastReport = Clock::now();
            const double wall = secondsSince(start);
            const double done = r.sim.time() / r.o.endTime;
            const std::size_t airborne = r.ranks.sum(r.monitor.airborne(r.sim));
            const std::size_t entrained = r.ranks.sum(r.monitor.events().size());
            const std::size_t broken = r.ranks.bondsBroken();
            const std::string wind = r.wind.progress();
            Foam::Info << "t = " << format(r.sim.time()).c_str() << " s ("
                       << format(100 * done, 3).c_str() << " %), ETA "
                       << format(wall / done * (1 - done), 3).c_str() << " s, airborne " << airborne
                       << ", entrained " << entrained << ", bonds broken " << broken;
            if (!wind.empty())
            {
                Foam::Info << ", " << wind.c_str();
            }
            if (r.sim.sleeping().enabled)
            {
                Foam::Info << ", asleep " << r.sim.sleepingGrains();
            }
            if (r.supply)
            {
                Foam::Info << ", injected " << r.supply->injected() << ", impacts "
                           << r.impacts->impacts().size();
            }
            Foam::Info << ", " << format((r.sim.steps() - firstDemStep) / wall, 3).c_str()
                       << " steps/s" << Foam::endl;
        }
    }
    return stoppedEarly;
}

// takeoff.csv, summary.json and the closing lines.
template <int D>
void finish(Run<D>& r, Clock::time_point start, double cpuStart, long firstDemStep,
            bool stoppedEarly)
{
    using Foam::endl;
    using Foam::Info;
    r.wind.write(r.output, r.sim, r.ranks, r.drag, r.monitor, r.bed.zeroPlane, true);
    entrain::RunFigures f =
        entrain::runFigures(r.sim, r.bed, r.s, r.s.wind.uStar, secondsSince(start), stoppedEarly);
    f.bondsBroken = r.ranks.bondsBroken();
    f.wallTime = r.ranks.max(f.wallTime);
    f.cpuTime = r.ranks.max(entrain::cpuSeconds() - cpuStart);
    r.wind.addFigures(f, r.ranks);
    f.wallTimeGusts = r.ranks.max(r.drag.gustSeconds());
    const std::vector<dem::TakeoffEvent<D>> events = r.ranks.allEvents(r.monitor.events());
    const std::vector<dem::BondBreak<D>> breaks = r.ranks.allBondBreaks(r.sim.bondBreaks());
    for (const auto& b : breaks)
    {
        ++f.bondsBrokenBy[static_cast<int>(b.failure)];
    }
    const auto grains = r.motion.count(r.sim);
    for (auto kind : {dem::BedMotion<D>::crust, dem::BedMotion<D>::sand})
    {
        const double n = r.ranks.sum(grains[kind]);
        const double travel = n > 0 ? r.ranks.sum(r.motion.travelSum(kind)) / n : std::nan("");
        const double speed = n > 0 ? r.ranks.sum(r.motion.lastVelocitySum(kind)) / n : std::nan("");
        (kind == dem::BedMotion<D>::crust ? f.crustTravel : f.sandTravel) = travel;
        (kind == dem::BedMotion<D>::crust ? f.crustSpeed : f.sandSpeed) = speed;
    }
    const std::string out = r.o.caseDir + "/postProcessing/entrainment";
    if (r.ranks.master())
    {
        Foam::mkDir(out);
        entrain::writeTakeoffCsv<D>(out + "/takeoff.csv", events);
        entrain::writeRunSummary<D>(out + "/summary.json", events, f);
        if (r.bed.bonds > 0 || !breaks.empty())
        {
            const std::string bonds = r.o.caseDir + "/postProcessing/bonds";
            Foam::mkDir(bonds);
            entrain::writeBondBreaksCsv<D>(bonds + "/broken.csv", breaks, r.bed.surfaceHeight,
                                           r.s.particles.diameter, r.s.crust.plateLength);
        }
    }
    if (r.supply && r.ranks.master())
    {
        const std::string dir = r.o.caseDir + "/postProcessing/bombardment";
        Foam::mkDir(dir);
        r.impacts->sample(r.sim.time(), 0.0, *r.supply, true); // the last row, at the end
        double crustMass = 0.0;
        for (std::size_t i = 0; i < r.sim.particles().size(); ++i)
        {
            crustMass +=
                r.sim.particles().group[i] == dem::Group::crust ? r.sim.particles().mass[i] : 0.0;
        }
        entrain::writeImpactsCsv<D>(dir + "/impacts.csv", r.impacts->impacts());
        entrain::writeMassLossCsv(dir + "/massLoss.csv", r.impacts->series(),
                                  r.supply->plan().mass);
        entrain::writeBombardmentSummary<D>(dir + "/summary.json", *r.supply, *r.impacts,
                                            r.sim.time(), r.s.wind.uStar, r.bed.crustGrains,
                                            crustMass);
        Info << "Bombardment: " << r.supply->injected() << " grains injected, "
             << r.impacts->impacts().size() << " impacts, "
             << r.impacts->totals(*r.supply).crustLost << " crust grains lost; wrote "
             << dir.c_str() << "/{impacts.csv,massLoss.csv,"
             << "summary.json}" << endl;
    }
    const std::string load = r.ranks.loadReport(f.wallTime);
    if (!load.empty())
    {
        Info << "Load per rank:" << Foam::nl << load.c_str();
    }
    const long steps = r.sim.steps() - firstDemStep;
    Info << "Entrained " << events.size() << " grains in " << format(r.sim.time()).c_str() << " s";
    if (!events.empty())
    {
        Info << ", response time " << format(events.front().time).c_str() << " s";
    }
    Info << ", bonds broken " << f.bondsBroken << "; wall time " << format(f.wallTime, 3).c_str()
         << " s (" << format(steps / f.wallTime, 3).c_str() << " steps/s, "
         << format(steps * double(r.bed.grains) / f.wallTime, 3).c_str() << " particle-steps/s)"
         << endl;
    r.wind.report();
    if (r.drag.gusty())
    {
        const dem::GustScales scales = std::visit(
            [](const auto& m)
            {
                if constexpr (std::decay_t<decltype(m)>::active)
                {
                    return m.field().scales();
                }
                return dem::GustScales{};
            },
            r.drag.turbulenceModel());
        Info << "Gusts: " << r.drag.gustSamples() << " samples of the field, "
             << format(f.wallTimeGusts, 3).c_str() << " s of the wall time ("
             << format(100.0 * f.wallTimeGusts / f.wallTime, 2).c_str()
             << " %); its integral lengths (x, y, z) " << format(scales.length[0], 3).c_str()
             << ", " << format(scales.length[1], 3).c_str() << ", "
             << format(scales.length[2], 3).c_str() << " m, time " << format(scales.time, 3).c_str()
             << " s, carried at " << format(scales.advection, 3).c_str() << " m/s" << endl;
    }
    if (r.sim.sortInterval() > 0)
    {
        Info << "Grain order: sorted along the space-filling curve " << r.sim.renumberings()
             << " times (every " << r.sim.sortInterval() << " list rebuilds, numerics/sortInterval)"
             << endl;
    }
    if (r.sim.sleeping().enabled)
    {
        Info << "Sleeping grains: " << r.sim.sleepingGrains() << " of " << r.sim.ownedGrains()
             << " asleep at the end; " << r.sim.fallsAsleep() << " fell asleep, " << r.sim.wakeUps()
             << " woke up" << endl;
    }
    Info << "Wrote " << out.c_str() << "/" << r.wind.outputs().c_str() << endl;
}

// One run, whatever the wind (coupling/mode): the bed, the wind source, the drag and the
// monitor of take-offs, the time loop, the outputs.
template <int D> void run(const entrain::CaseSettings& s, const RunOptions& o, Foam::Time& runTime)
{
    entrain::Output<D> output(o.caseDir, o.vtkInterval, s);
    const std::unique_ptr<entrain::WindSource<D>> wind =
        entrain::makeWindSource<D>(s, o.caseDir, runTime, o.spinUpOnly);
    wind->prepare(o.restart);
    dem::BedSummary bed;
    dem::Simulation<D> sim = loadBed<D>(s, o, output, bed);

    dem::WindDrag<D> drag = entrain::caseWindDrag(s, bed.zeroPlane, sim.box());
    dem::EntrainmentMonitor<D> monitor(bed.surfaceHeight, s.crust.freeGrainsOnly);
    Bombardment<D> bombardment = makeBombardment(s, o, sim, bed);
    if (o.restart)
    {
        // The surface and zero plane of the run's start, not of the bed as it is now.
        bed.zeroPlane = output.restore(sim, drag, monitor, bed.surfaceHeight);
        dem::LogLawWind logLaw = drag.wind();
        logLaw.zeroPlane = bed.zeroPlane;
        drag.setWind(logLaw);
        Foam::Info << "Restarting at t = " << format(sim.time()).c_str() << " s (step "
                   << sim.steps() << ") with " << monitor.events().size()
                   << " grains entrained so far" << Foam::endl;
    }
    wind->attach(sim, bed, drag, o.restart);
    sim.addForceHook([&](dem::Simulation<D>& sm) { drag.apply(sm); });
    wind->setTimeStep(sim, sim.criticalTimeStep()); // of all grains, before they are decomposed

    Ranks<D> ranks(sim, s.numerics.slabsAlongZ, s.numerics.balanceSlabs);
    ranks.requireOwnBonds(s.crust.freeGrainsOnly);
    printRanks(ranks, sim, s);
    if (bombardment.supply && ranks.parallel())
    {
        throw dem::InputError("bombardment", "runs serial only (the supply adds and removes grains "
                                             "on one rank): run entrainFoam without -parallel");
    }
    if (ranks.parallel() && !ranks.master())
    {
        monitor.events().clear(); // a restart's past events are the master's to keep
    }
    const Clock::time_point start = Clock::now();
    const double cpuStart = entrain::cpuSeconds();
    if (!wind->spinUp(sim, ranks, drag, output, o.restart))
    {
        return; // -spinUpOnly
    }
    Foam::Info << "Observation window " << o.endTime << " s" << Foam::endl;
    dem::BedMotion<D> motion;
    Run<D> r{s,
             o,
             sim,
             *wind,
             drag,
             monitor,
             motion,
             output,
             ranks,
             bed,
             bombardment.supply.get(),
             bombardment.impacts.get()};
    const long firstDemStep = sim.steps();
    if (!o.restart)
    {
        wind->write(output, sim, ranks, drag, monitor, bed.zeroPlane, true); // as the wind starts
    }
    const bool stoppedEarly = timeLoop(r, start);
    finish(r, start, cpuStart, firstDemStep, stoppedEarly);
}

// The run's options from the command line and system/controlDict, checked against the case.
RunOptions readOptions(const Foam::argList& args, const Foam::Time& runTime,
                       const entrain::CaseSettings& settings, const Foam::dictionary& demProperties)
{
    using namespace Foam;
    const long stopAfter = args.getOrDefault<label>("stopAfter", 0);
    if (stopAfter < 0)
    {
        FatalErrorInFunction << "-stopAfter must be >= 0, got " << stopAfter << exit(FatalError);
    }
    if (args.found("fluidOnly") && !settings.coupling.coupled())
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
    RunOptions options;
    options.caseDir = runTime.globalPath();
    options.endTime = endTime;
    options.stopAfter = stopAfter;
    // Grains and bonds are written for ParaView every writeInterval of simulated time [s].
    options.vtkInterval =
        args.found("noVTK") ? 0.0 : runTime.controlDict().getOrDefault<scalar>("writeInterval", 0);
    options.restart = args.found("restart");
    options.spinUpOnly = args.found("spinUpOnly");
    return options;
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
    const RunOptions options = readOptions(args, runTime, settings, demProperties);
    const bool fluidOnly = args.found("fluidOnly");
    const std::string& caseDir = options.caseDir;
    try
    {
        if (fluidOnly)
        {
            entrain::runFluidOnly(settings, runTime);
        }
        else if (settings.dimension == 2)
        {
            run<2>(settings, options, runTime);
        }
        else
        {
            run<3>(settings, options, runTime);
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
