// entrainFoam's coupled modes (DESIGN §5, docs/coupling.md): the wind is a solved flow above the
// bed (WindFlow) that gives its velocity to the grains (oneWay) and, in twoWay, takes back the
// reaction of their drag (GrainFlowExchange).
//
// One run has two phases on the flow's clock (OpenFOAM's runTime):
//   spin-up  coupling/spinUpTime of flow alone with the grains held where they are (in twoWay
//            the held grains' drag already acts on the flow), from the log law or from the
//            start time's fields (coupling/initialFlow);
//   release  the grains move; each fluid step of deltaT advances the DEM by coupling/interval
//            sub-steps (or deltaT / DEM step, rounded up, when 0) with the flow's velocity at the
//            grains held for the step, then the flow takes its step with the drag's reaction.
// The observation window (endTime) starts at the release: take-off times are counted from it,
// like the prescribed wind's from its start. The flow's fields are written at the controlDict's
// writeInterval of the flow's clock; the grains' VTK series keeps the flow's clock too.
#pragma once

#include "BedSetup.H"
#include "DemDictionary.H"
#include "Entrainment.H"
#include "EntrainmentOutput.H"
#include "GrainFlowExchange.H"
#include "RunOutput.H"
#include "TextOutput.H"
#include "WindFlow.H"

#include "IFstream.H"
#include "OFstream.H"
#include "Time.H"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace entrain
{

// Wall-clock time spent in a part of the run.
class Stopwatch
{
public:
    template <class F> auto time(F&& f)
    {
        const Clock::time_point start = Clock::now();
        struct Add
        {
            Stopwatch& w;
            Clock::time_point start;
            ~Add() { w.seconds_ += secondsSince(start); }
        } add{*this, start};
        return f();
    }
    double seconds() const { return seconds_; }

private:
    double seconds_ = 0.0;
};

// [m/s^2] the streamwise body force that holds the channel at friction velocity u*: in
// equilibrium the bed carries the weight of the whole column, rho f h = rho u*^2.
inline double drivingForce(double uStar, double channelHeight)
{
    return uStar * uStar / channelHeight;
}

// entrainFoam drives the channel itself; a driving source in fvOptions as well (as the stock
// solvers need) would double the force. Says so when the case has an fvOptions file.
inline void warnOfFvOptions(const Foam::Time& runTime)
{
    for (const char* folder : {"/system/fvOptions", "/constant/fvOptions"})
    {
        const std::string path = std::string(runTime.path()) + folder;
        if (Foam::isFile(path))
        {
            Foam::Info << "Warning: " << path.c_str() << " is applied on top of the body force "
                       << "u*^2/h that entrainFoam adds itself: a driving source there doubles "
                          "it (docs/coupling.md)"
                       << Foam::endl;
        }
    }
}

// Stops with a message when the case has no mesh for the wind.
inline void requireMesh(const Foam::Time& runTime)
{
    const std::string mesh = std::string(runTime.path()) + "/constant/polyMesh";
    if (Foam::Pstream::parRun() && !Foam::isDir(runTime.path()))
    {
        throw dem::BedFileError(runTime.path(), "does not exist: a coupled run on " +
                                                    std::to_string(Foam::Pstream::nProcs()) +
                                                    " ranks needs the mesh decomposed for them "
                                                    "(decomposePar; the case's Allrun does "
                                                    "with NPROCS set)");
    }
    if (!Foam::isFile(mesh + "/points") && !Foam::isFile(mesh + "/points.gz"))
    {
        throw dem::BedFileError(mesh, "has no mesh: the coupled modes solve the wind on the case's "
                                      "mesh; make it with blockMesh after createBed (the case's "
                                      "Allrun does; system/blockMeshDict reads "
                                      "constant/bedGeometry, which createBed writes)");
    }
}

// -fluidOnly: the flow alone over runTime's start to end time (no bed, no grains), for the
// comparison with OpenFOAM's own solvers and the clear-channel validation.
inline void runFluidOnly(const CaseSettings& s, Foam::Time& runTime)
{
    using Foam::endl;
    using Foam::Info;
    requireMesh(runTime);
    warnOfFvOptions(runTime);
    WindFlow flow(runTime);
    flow.setBodyForce(drivingForce(s.wind.uStar, flow.height()));
    if (s.coupling.initialFlow == CouplingSettings::InitialFlow::logLaw)
    {
        flow.setLogLaw(s.wind.uStar, s.wind.kappa, s.roughnessLength());
    }
    else if (s.coupling.initialFlow == CouplingSettings::InitialFlow::spinUp)
    {
        throw dem::InputError("coupling/initialFlow",
                              "must be logLaw or fields with -fluidOnly (spinUp starts a run with "
                              "grains from a spun-up flow), got spinUp");
    }
    Info << "Flow alone: channel " << format(flow.bottom()).c_str() << " to "
         << format(flow.top()).c_str() << " m, body force "
         << format(flow.bodyForce()).c_str() << " m/s^2 (u* = " << s.wind.uStar << " m/s)"
         << endl;
    // With adjustTimeStep the step follows maxCo (and maxDeltaT) of the controlDict as in
    // OpenFOAM's transient solvers: cut to the Courant limit at once, grown by at most 20 %.
    const Foam::dictionary& control = runTime.controlDict();
    const bool adjust = control.getOrDefault<bool>("adjustTimeStep", false);
    const double maxCo = control.getOrDefault<double>("maxCo", 1.0);
    const double maxStep = control.getOrDefault<double>("maxDeltaT", Foam::GREAT);
    if (adjust && flow.courantNumber() > Foam::SMALL)
    {
        runTime.setDeltaT(std::min(maxCo * runTime.deltaTValue() / flow.courantNumber(),
                                   std::min(runTime.deltaTValue(), maxStep)));
    }
    const Clock::time_point start = Clock::now();
    while (runTime.run())
    {
        if (adjust)
        {
            const double room = maxCo / (flow.courantNumber() + Foam::SMALL);
            const double factor = std::min(std::min(room, 1.0 + 0.1 * room), 1.2);
            runTime.setDeltaT(std::min(factor * runTime.deltaTValue(), maxStep));
        }
        ++runTime;
        flow.solve();
        runTime.write();
    }
    Info << "Flow alone: t = " << runTime.timeName() << " s, bed shear stress / u*^2 = "
         << format(flow.bedShearStress() / (s.wind.uStar * s.wind.uStar)).c_str()
         << ", wall time " << format(secondsSince(start), 3).c_str() << " s" << endl;
}

// A parallel coupled run exchanges each grain with the cells of its own rank: the mesh must be
// decomposed in the DEM's parts (dem::Decomposition: N / slabsAlongZ slabs along x, slabsAlongZ
// along z, rank r at (r % slabs along x, r / slabs along x)), which decomposePar gives with method
// simple and n (N / slabsAlongZ 1 slabsAlongZ) on a mesh whose cells divide by those numbers.
template <int D>
void requireMatchingSlabs(const WindFlow& flow, const dem::Box<D>& box, int slabsAlongZ)
{
    if (!Foam::Pstream::parRun())
    {
        return;
    }
    const int rank = Foam::Pstream::myProcNo(), ranks = Foam::Pstream::nProcs();
    const int alongX = std::max(1, ranks / std::max(1, slabsAlongZ));
    const Foam::boundBox local(flow.mesh().points(), false);
    const Foam::point origin = flow.mesh().bounds().min();
    // [m] the part's x and z ranges, the mesh's, and whether they agree
    const double sx = box.length[0] / alongX;
    const double x[2] = {(rank % alongX) * sx, (rank % alongX + 1) * sx};
    const double mx[2] = {local.min().x() - origin.x(), local.max().x() - origin.x()};
    bool matches = flow.mesh().nCells() > 0 && std::abs(mx[0] - x[0]) < 1e-6 * sx &&
                   std::abs(mx[1] - x[1]) < 1e-6 * sx;
    std::ostringstream where;
    where << "on rank " << rank << " the mesh spans x = " << mx[0] << " .. " << mx[1]
          << " m and the slab " << x[0] << " .. " << x[1] << " m";
    if (D == 3 && slabsAlongZ > 1)
    {
        const double sz = box.length[dem::spanwiseAxis] / slabsAlongZ;
        const double z[2] = {(rank / alongX) * sz, (rank / alongX + 1) * sz};
        const double mz[2] = {local.min().z() - origin.z(), local.max().z() - origin.z()};
        matches = matches && std::abs(mz[0] - z[0]) < 1e-6 * sz && std::abs(mz[1] - z[1]) < 1e-6 * sz;
        where << ", z = " << mz[0] << " .. " << mz[1] << " m and " << z[0] << " .. " << z[1] << " m";
    }
    if (!Foam::returnReduce(matches, Foam::andOp<bool>()))
    {
        std::ostringstream msg;
        msg << "does not split the mesh into the DEM's slabs: " << where.str()
            << " (on every rank that differs). Use method simple with n (" << alongX << " 1 "
            << std::max(1, slabsAlongZ) << ") on a mesh whose cells divide by those numbers, then "
            << "decomposePar -force";
        throw dem::BedFileError(std::string(flow.mesh().time().globalPath()) +
                                    "/system/decomposeParDict",
                                msg.str());
    }
}

template <int D> class CoupledRun
{
public:
    // restart: continue from restart/ (the grains, events and exposure as for the prescribed
    // wind, and restart/flow.dat naming the flow's time folder written with them).
    CoupledRun(const CaseSettings& s, const std::string& caseDir, Foam::Time& runTime,
               double window, long stopAfter, double vtkInterval, bool restart = false)
        : s_(s), caseDir_(caseDir), runTime_(runTime), window_(window), stopAfter_(stopAfter),
          restart_(restart), output_(caseDir, vtkInterval, s)
    {
    }

    void run();

private:
    const CaseSettings& s_;
    const std::string caseDir_;
    Foam::Time& runTime_;
    double window_;
    long stopAfter_;
    bool restart_;
    Output<D> output_;
    Stopwatch demClock_, fluidClock_, exchangeClock_;
    double worstImbalance_ = 0.0;

    bool spinUpOnly_ = false;

    void writeFoamFile() const;
    // VTK files and restart state when due (or forced), with the flow's fields of that time
    // and restart/flow.dat naming them.
    void writeState(dem::Simulation<D>& sim, Ranks<D>& ranks, const dem::WindDrag<D>& drag,
                    const dem::EntrainmentMonitor<D>& monitor, double zeroPlane,
                    double releaseTime, bool force)
    {
        if (output_.maybeWrite(sim, ranks, drag, monitor, zeroPlane, force))
        {
            runTime_.writeNow();
            if (!ranks.master())
            {
                return;
            }
            std::ostringstream os;
            os << std::setprecision(17) << "entrainFoamFlow1 " << runTime_.value() << ' '
               << runTime_.timeIndex() << ' ' << releaseTime << ' ' << runTime_.timeName()
               << '\n';
            replaceFile(output_.restartFolder() + "/flow.dat", os.str());
        }
        else if (force)
        {
            runTime_.writeNow();
        }
    }
    // Sets the flow's clock to the restart state's; returns the release time.
    double restoreFlowTime()
    {
        const std::string path = output_.restartFolder() + "/flow.dat";
        std::ifstream in(path);
        std::string tag, name;
        double value = 0.0, release = 0.0;
        long index = 0;
        in >> tag >> value >> index >> release >> name;
        if (!in || tag != "entrainFoamFlow1")
        {
            throw dem::BedFileError(path, "is missing or not a coupled run's restart file "
                                          "(a coupled run writes it with its VTK files)");
        }
        const std::string folder = std::string(runTime_.path()) + "/" + name; // (processor*/)
        if (!Foam::isDir(folder))
        {
            throw dem::BedFileError(folder,
                                    "does not exist: the flow of the restart state is gone");
        }
        runTime_.setTime(value, index);
        return release;
    }
    // The rows of a CSV file (after its header) whose first column is at most time.
    static std::string keptRows(const std::string& path, double time)
    {
        std::ifstream in(path);
        std::string line, kept;
        std::getline(in, line);
        while (std::getline(in, line))
        {
            if (std::stod(line.substr(0, line.find(','))) <= time * (1 + 1e-12))
            {
                kept += line + '\n';
            }
        }
        return kept;
    }
    void saveSpinUp(const WindFlow& flow, double shearRatio) const;
    void checkExplicitReaction(dem::Simulation<D>& sim, const Ranks<D>& ranks,
                               dem::WindDrag<D>& drag, GrainFlowExchange<D>& exchange,
                               double fluidStep) const;
    void loadSpinUp(WindFlow& flow) const;

public:
    // Stop after the spin-up, which is kept in <case>/constant/spinUp/ (-spinUpOnly).
    void stopAfterSpinUp() { spinUpOnly_ = true; }
};

// The spun-up flow of a run started from the log law or its fields, kept in <case>/constant/spinUp/
// with its spinUpProperties (u*, mode, cells); initialFlow spinUp starts from it, scaled to the
// run's u* (U by u*/u*_0, k by its square, ...), and spins up for its own spinUpTime, usually
// shorter: a threshold search's trials then share one long spin-up.
template <int D> void CoupledRun<D>::saveSpinUp(const WindFlow& flow, double shearRatio) const
{
    flow.save("spinUp"); // (in a parallel run into each processor*/constant/spinUp/)
    const Foam::label cells = Foam::returnReduce(flow.mesh().nCells(), Foam::sumOp<Foam::label>());
    if (!Foam::Pstream::master())
    {
        return;
    }
    Foam::mkDir(caseDir_ + "/constant/spinUp");
    std::ostringstream os;
    os << std::setprecision(17)
       << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
       << "    object spinUpProperties;\n}\n"
       << "// The flow of spinUp/, written by entrainFoam at the release of a run.\n"
       << "uStar          " << s_.wind.uStar << ";\n"
       << "mode           " << name(s_.coupling.mode) << ";\n"
       << "cells          " << cells << ";\n"
       << "spinUpTime     " << s_.coupling.spinUpTime << ";\n"
       << "bedShearRatio  " << shearRatio << ";\n";
    replaceFile(caseDir_ + "/constant/spinUp/spinUpProperties", os.str());
}

template <int D> void CoupledRun<D>::loadSpinUp(WindFlow& flow) const
{
    const std::string path = caseDir_ + "/constant/spinUp/spinUpProperties";
    if (!Foam::isFile(path))
    {
        throw dem::BedFileError(path, "does not exist: coupling/initialFlow spinUp starts from a "
                                      "flow an earlier run spun up; run once with initialFlow "
                                      "logLaw (entrainFoam -spinUpOnly does only that)");
    }
    Foam::IFstream in(path);
    const Foam::dictionary kept(in);
    const double uStar0 = kept.get<Foam::scalar>("uStar");
    const Foam::word mode = kept.get<Foam::word>("mode");
    const Foam::label cells = kept.get<Foam::label>("cells");
    const Foam::label allCells = Foam::returnReduce(flow.mesh().nCells(), Foam::sumOp<Foam::label>());
    if (mode != name(s_.coupling.mode) || cells != allCells || !(uStar0 > 0))
    {
        std::ostringstream msg;
        msg << "was spun up in mode " << mode << " on " << cells << " cells at u* = " << uStar0
            << " m/s; this run is " << name(s_.coupling.mode) << " on " << allCells
            << " cells: spin up again with initialFlow logLaw";
        throw dem::BedFileError(path, msg.str());
    }
    const double r = s_.wind.uStar / uStar0;
    flow.load("spinUp", r);
    Foam::Info << "Flow from the spin-up at u* = " << uStar0 << " m/s, scaled by " << r
               << Foam::endl;
}

template <int D> void CoupledRun<D>::writeFoamFile() const
{
    // ParaView's OpenFOAM reader opens a case through an (empty) <case>.foam file.
    const std::string name =
        caseDir_ + "/" + std::string(runTime_.globalCaseName().name()) + ".foam";
    if (Foam::Pstream::master() && !Foam::isFile(name))
    {
        replaceFile(name, "");
    }
}

// The explicit reaction's stability (docs/coupling.md): the drag coefficient of every grain that
// feels the wind, at the slip of the held bed, summed per cell; warns above 1, stops above 2.
template <int D>
void CoupledRun<D>::checkExplicitReaction(dem::Simulation<D>& sim, const Ranks<D>& ranks,
                                          dem::WindDrag<D>& drag, GrainFlowExchange<D>& exchange,
                                          double fluidStep) const
{
    using Foam::endl;
    using Foam::Info;
    const dem::FluidProperties& fluid = drag.fluid();
    exchange.interpolate(sim.particles(), sim.ownedGrains());
    auto& force = sim.particles().force;
    const std::vector<dem::Vec<D>> kept(force.begin(), force.end());
    drag.apply(sim); // exposure and relaxation times
    std::copy(kept.begin(), kept.end(), force.begin());
    const auto& p = sim.particles();
    const double stiffness = ranks.max(exchange.sourceStiffness(
        [&](std::size_t i)
        {
            if (!drag.feelsWind(p, i))
            {
                return 0.0;
            }
            const double slip = (p.fluidVelocity[i] - p.velocity[i]).norm();
            const double re = 2.0 * p.radius[i] * slip / fluid.kinematicViscosity;
            return p.mass[i] * dem::drag::schillerNaumann(re) / drag.relaxationTime(p, i);
        },
        fluid.density, fluidStep));
    Info << "Two-way source stiffness: the grains' drag relaxes the flow of their cells by "
         << format(stiffness, 3).c_str() << " per fluid step (explicit: monotone below 1, "
         << "unstable above 2)" << endl;
    if (stiffness > 2.0)
    {
        std::ostringstream msg;
        msg << "the grains' drag would relax the flow of their cells by " << stiffness
            << " per fluid step, beyond the explicit reaction's limit of 2: shorten deltaT "
               "in system/controlDict (to below "
            << fluidStep * 1.0 / stiffness << " s) or coarsen the cells at the bed";
        throw dem::NumericalError(msg.str());
    }
    if (stiffness > 1.0)
    {
        Info << "Warning: above 1 the flow of the bed cells overshoots each step; a deltaT "
             << "below " << format(fluidStep / stiffness, 3).c_str() << " s avoids it" << endl;
    }
}

template <int D> void CoupledRun<D>::run()
{
    using Foam::endl;
    using Foam::Info;
    const bool twoWay = s_.coupling.twoWay();
    const std::string bedPath = caseDir_ + "/constant/bed.dat";
    if (!Foam::isFile(bedPath))
    {
        throw dem::BedFileError(bedPath, "does not exist: run createBed first (the case's "
                                         "Allrun does)");
    }
    // On a restart: the flow's time of the last write, before the flow reads its fields.
    double releaseTime = 0.0;
    if (restart_)
    {
        releaseTime = restoreFlowTime();
    }
    if (restart_ && !Foam::isFile(output_.statePath()))
    {
        throw dem::BedFileError(output_.statePath(), "does not exist: nothing to restart from "
                                                     "(a run writes it every writeInterval)");
    }
    dem::Simulation<D> sim =
        restart_ ? dem::readBed<D>(output_.statePath(), s_.contact, engineSettings<D>(s_))
                 : loadSandBed<D>(bedPath, s_);
    dem::BedSummary bed = restart_ ? dem::summarise(sim, s_.particles.diameter,
                                                    s_.wind.zeroPlaneDepth)
                                   : installCaseCrust(sim, s_);
    Info << "Bed: " << bed.grains << " grains, surface " << format(bed.surfaceHeight).c_str()
         << " m, zero plane " << format(bed.zeroPlane).c_str() << " m, " << bed.bonds
         << " bonds" << endl;

    requireMesh(runTime_);
    warnOfFvOptions(runTime_);
    WindFlow flow(runTime_);
    requireMatchingSlabs<D>(flow, sim.box(), s_.numerics.slabsAlongZ);
    const double d = s_.particles.diameter;
    // (A restart's bed has moved since; its zero plane is the start's, restored below.)
    if (!restart_ && std::abs(flow.bottom() - bed.zeroPlane) > 1e-3 * d)
    {
        std::ostringstream msg;
        msg << "the mesh's bed wall is at y = " << flow.bottom() << " m but the bed's zero plane "
            << "is at y0 = " << bed.zeroPlane << " m (constant/bedSummary.json): make the mesh "
            << "again with blockMesh after createBed (system/blockMeshDict reads "
               "constant/bedGeometry)";
        throw dem::BedFileError(caseDir_ + "/constant/polyMesh", msg.str());
    }
    const double uStar = s_.wind.uStar;
    const double z0 = s_.roughnessLength();
    flow.setBodyForce(drivingForce(uStar, flow.height()));
    // The flow's start (a restart's flow is the one written with its state).
    const bool reuse = s_.coupling.initialFlow == CouplingSettings::InitialFlow::spinUp;
    if (!restart_ && s_.coupling.initialFlow == CouplingSettings::InitialFlow::logLaw)
    {
        flow.setLogLaw(uStar, s_.wind.kappa, z0);
    }
    else if (!restart_ && reuse)
    {
        loadSpinUp(flow);
    }
    GrainFlowExchange<D> exchange(flow, sim.box(), z0);
    writeFoamFile();

    dem::WindDrag<D> drag = caseWindDrag(s_, bed.zeroPlane, sim.box());
    const dem::FluidProperties& fluid = drag.fluid();
    dem::EntrainmentMonitor<D> monitor(bed.surfaceHeight, s_.crust.freeGrainsOnly);
    if (restart_)
    {
        // The surface and zero plane of the run's start, not of the bed as it is now.
        bed.zeroPlane = output_.restore(sim, drag, monitor, bed.surfaceHeight);
        Info << "Restarting at t = " << format(sim.time()).c_str() << " s after the release "
             << "(flow time " << runTime_.timeName() << " s) with " << monitor.events().size()
             << " grains entrained so far" << endl;
    }
    drag.useFluidVelocity(true);
    sim.addForceHook([&](dem::Simulation<D>& sm) { drag.apply(sm); });

    // The two time steps: N DEM sub-steps per fluid step.
    const double limit = sim.criticalTimeStep();
    double demStep = s_.numerics.timeStepFactor * limit;
    int interval = s_.coupling.interval;
    if (interval > 0)
    {
        runTime_.setDeltaT(interval * demStep, false);
    }
    else
    {
        interval = static_cast<int>(std::ceil(runTime_.deltaTValue() / demStep - 1e-9));
        interval = std::max(interval, 1);
        demStep = runTime_.deltaTValue() / interval;
    }
    sim.setTimeStep(demStep);
    const double fluidStep = runTime_.deltaTValue();
    const double courant = flow.courantNumber(); // (collective)
    if (courant > s_.coupling.maxCourant)
    {
        // Refused before the first step: the flow would diverge some steps later.
        std::ostringstream msg;
        msg << "the fluid step of " << fluidStep << " s gives the flow a Courant number of "
            << courant << " at the start, above coupling/maxCourant " << s_.coupling.maxCourant
            << " (constant/demProperties), above which the flow risks diverging: shorten "
               "deltaT (to "
            << "below " << fluidStep * s_.coupling.maxCourant / courant << " s)";
        if (s_.coupling.interval > 0)
        {
            msg << "; it is coupling/interval DEM steps, so lower that instead";
        }
        throw dem::BedFileError(caseDir_ + "/system/controlDict", msg.str());
    }
    Ranks<D> ranks(sim, s_.numerics.slabsAlongZ);
    ranks.requireOwnBonds(s_.crust.freeGrainsOnly);
    if (ranks.parallel())
    {
        sim.refreshNeighbours(); // the ghosts, before the first exposure
        if (!ranks.master())
        {
            monitor.events().clear(); // a restart's past events are the master's to keep
        }
    }
    Info << "Wind: " << name(s_.coupling.mode) << " coupling with the flow of "
         << flow.mesh().nCells() << " cells, channel " << format(flow.height() / d, 4).c_str()
         << " d high, body force " << format(flow.bodyForce()).c_str() << " m/s^2 (u* = " << uStar
         << " m/s); fluid step " << format(fluidStep).c_str() << " s (Courant number "
         << format(courant, 3).c_str() << ") = " << interval
         << " DEM steps of " << format(demStep).c_str() << " s (" << format(demStep / limit, 3).c_str()
         << " of the stable limit, stiffness scale " << s_.numerics.stiffnessScale << ")" << endl;

    const std::string momentumPath = caseDir_ + "/postProcessing/entrainment/momentum.csv";
    const std::string momentumKept = restart_ ? keptRows(momentumPath, runTime_.value()) : "";
    std::ofstream momentumLog; // (the master's)
    if (ranks.master())
    {
        Foam::mkDir(caseDir_ + "/postProcessing/entrainment");
        momentumLog.open(momentumPath);
        momentumLog << "flowTime,phase,grainImpulse,fluidMomentum,relativeError,bedShearRatio\n"
                    << momentumKept << std::setprecision(6);
    }
    auto exchangeMomentum = [&](const char* phase, double dt)
    {
        if (!twoWay)
        {
            return;
        }
        MomentumBalance b = exchangeClock_.time(
            [&] { return exchange.deposit(sim.particles(), sim.ownedGrains(), fluid.density, dt); });
        b.grains = ranks.sum(b.grains);
        b.fluid = ranks.sum(b.fluid);
        b.magnitude = ranks.sum(b.magnitude);
        worstImbalance_ = std::max(worstImbalance_, b.relativeError());
        const double shear = flow.bedShearStress(); // (collective)
        if (ranks.master())
        {
            momentumLog << runTime_.value() << ',' << phase << ',' << b.grains << ',' << b.fluid
                        << ',' << b.relativeError() << ',' << shear / (uStar * uStar) << std::endl;
        }
    };

    // Spin-up: the grains are held; in twoWay their drag acts on the flow already.
    const long spinUpSteps = restart_ ? 0 : std::lround(s_.coupling.spinUpTime / fluidStep);
    const Clock::time_point start = Clock::now();
    const double cpuStart = cpuSeconds();
    Clock::time_point lastReport = start;
    for (long k = 0; k < spinUpSteps; ++k)
    {
        ++runTime_;
        if (twoWay) // (in oneWay the held grains need no wind)
        {
            exchangeClock_.time([&] { exchange.interpolate(sim.particles(), sim.ownedGrains()); });
            // The held grains' drag, without disturbing the forces the next DEM step starts from.
            auto& force = sim.particles().force;
            const std::vector<dem::Vec<D>> kept(force.begin(), force.end());
            drag.clearImpulses(sim.particles());
            drag.apply(sim);
            std::copy(kept.begin(), kept.end(), force.begin());
            exchangeMomentum("spinUp", demStep); // impulses of one DEM step: the force itself
        }
        fluidClock_.time([&] { flow.solve(); });
        runTime_.write();
        if (ranks.any(Clock::now() - lastReport > std::chrono::seconds(10)) || k + 1 == spinUpSteps)
        {
            lastReport = Clock::now();
            Info << "Spin-up: t = " << runTime_.timeName() << " s of "
                 << s_.coupling.spinUpTime << " s, bed shear stress / u*^2 = "
                 << format(flow.bedShearStress() / (uStar * uStar), 4).c_str() << endl;
        }
    }
    if (!restart_)
    {
        releaseTime = runTime_.value();
    }
    const double shearAtRelease = flow.bedShearStress() / (uStar * uStar);
    if (!reuse && spinUpSteps > 0)
    {
        saveSpinUp(flow, shearAtRelease);
    }
    if (spinUpOnly_)
    {
        Info << "Spin-up only: the flow is in " << caseDir_.c_str() << "/constant/spinUp/" << endl;
        return;
    }
    output_.setTimeOffset(releaseTime);
    if (!restart_)
    {
        sim.setTime(0.0, 0);
        Info << "Release at t = " << runTime_.timeName() << " s (bed shear stress / u*^2 = "
             << format(shearAtRelease, 4).c_str() << "); observation window " << window_
             << " s" << endl;
    }

    if (twoWay && !restart_) // (at the release; a restart must not disturb the exposure)
    {
        checkExplicitReaction(sim, ranks, drag, exchange, fluidStep);
    }
    const long fluidSteps = static_cast<long>(std::ceil(window_ / fluidStep - 1e-9));
    const long firstStep = std::lround(sim.time() / fluidStep);
    bool stoppedEarly = false;
    if (!restart_)
    {
        writeState(sim, ranks, drag, monitor, bed.zeroPlane, releaseTime, true);
    }
    for (long k = firstStep; k < fluidSteps && !stoppedEarly; ++k)
    {
        ++runTime_;
        exchangeClock_.time([&] { exchange.interpolate(sim.particles(), sim.ownedGrains()); });
        drag.clearImpulses(sim.particles());
        demClock_.time(
            [&]
            {
                for (int sub = 0; sub < interval; ++sub)
                {
                    sim.step();
                    const bool found = monitor.check(sim) > 0;
                    if (stopAfter_ > 0 && ranks.any(found) &&
                        static_cast<long>(ranks.sum(monitor.events().size())) >= stopAfter_)
                    {
                        stoppedEarly = k + 1 < fluidSteps || sub + 1 < interval;
                        break;
                    }
                }
            });
        exchangeMomentum("release", fluidStep);
        fluidClock_.time([&] { flow.solve(); });
        runTime_.write();
        // At the end of a fluid step the grains and the flow belong to one instant: the state
        // to restart from.
        writeState(sim, ranks, drag, monitor, bed.zeroPlane, releaseTime, false);
        if (ranks.any(Clock::now() - lastReport > std::chrono::seconds(10)))
        {
            lastReport = Clock::now();
            const double done = sim.time() / window_;
            const double wall = secondsSince(start);
            const double shear = flow.bedShearStress();
            const std::size_t entrained = ranks.sum(monitor.events().size());
            const std::size_t broken = ranks.bondsBroken();
            Info << "t = " << format(sim.time()).c_str() << " s after release ("
                 << format(100 * done, 3).c_str() << " %), bed shear stress / u*^2 = "
                 << format(shear / (uStar * uStar), 4).c_str() << ", entrained " << entrained
                 << ", bonds broken " << broken << "; wall " << format(wall, 3).c_str() << " s"
                 << endl;
        }
    }
    writeState(sim, ranks, drag, monitor, bed.zeroPlane, releaseTime, true);

    RunFigures f = runFigures(sim, bed, s_, uStar, secondsSince(start), stoppedEarly);
    f.coupling = name(s_.coupling.mode);
    f.couplingInterval = interval;
    f.fluidTimeStep = fluidStep;
    f.spinUpTime = releaseTime - runTime_.startTime().value();
    f.bedShearRatio = shearAtRelease;
    f.momentumImbalance = worstImbalance_;
    f.wallTimeDem = demClock_.seconds();
    f.wallTimeFluid = fluidClock_.seconds();
    f.wallTimeExchange = exchangeClock_.seconds();
    f.bondsBroken = ranks.bondsBroken();
    f.wallTime = ranks.max(f.wallTime);
    f.cpuTime = ranks.max(cpuSeconds() - cpuStart);
    f.wallTimeDem = ranks.max(f.wallTimeDem);
    f.wallTimeFluid = ranks.max(f.wallTimeFluid);
    f.wallTimeExchange = ranks.max(f.wallTimeExchange);
    const std::vector<dem::TakeoffEvent<D>> events = ranks.allEvents(monitor.events());
    const std::string out = caseDir_ + "/postProcessing/entrainment";
    if (ranks.master())
    {
        writeTakeoffCsv<D>(out + "/takeoff.csv", events);
        writeRunSummary<D>(out + "/summary.json", events, f);
    }
    const std::string load = ranks.loadReport(f.wallTime);
    if (!load.empty())
    {
        Info << "Load per rank:" << Foam::nl << load.c_str();
    }
    Info << "Entrained " << events.size() << " grains in " << format(sim.time()).c_str()
         << " s after release";
    if (!events.empty())
    {
        Info << ", response time " << format(events.front().time).c_str() << " s";
    }
    Info << ", bonds broken " << f.bondsBroken << endl
         << "Wall time " << format(f.wallTime, 3).c_str() << " s: DEM "
         << format(f.wallTimeDem, 3).c_str() << " s, fluid " << format(f.wallTimeFluid, 3).c_str()
         << " s, exchange " << format(f.wallTimeExchange, 3).c_str() << " s";
    if (twoWay)
    {
        Info << "; momentum exchanged to a relative " << worstImbalance_ << " at worst";
    }
    Info << endl << "Wrote " << out.c_str() << "/takeoff.csv, summary.json and momentum.csv" << endl;
}

} // namespace entrain
