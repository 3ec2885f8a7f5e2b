// The coupled modes' wind source: the flow's set-up, spin-up and exchange with the grains
// (SolvedWind.H).
#include "SolvedWind.H"

#include "BedSetup.H"
#include "ReplaceFile.H"
#include "TextOutput.H"

#include "IFstream.H"
#include "OFstream.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

namespace entrain
{

namespace
{

// The rows of a CSV file (after its header) whose first column is at most time.
std::string keptRows(const std::string& path, double time)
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

} // namespace

// [m/s^2] the streamwise body force that holds the channel at friction velocity u*: in
// equilibrium the bed carries the weight of the whole column, rho f h = rho u*^2.
double drivingForce(double uStar, double channelHeight)
{
    return uStar * uStar / channelHeight;
}

// entrainFoam drives the channel itself; a driving source in fvOptions as well (as the stock
// solvers need) would double the force. Says so when the case has an fvOptions file.
void warnOfFvOptions(const Foam::Time& runTime)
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
void requireMesh(const Foam::Time& runTime)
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
void runFluidOnly(const CaseSettings& s, Foam::Time& runTime)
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
         << format(flow.top()).c_str() << " m, body force " << format(flow.bodyForce()).c_str()
         << " m/s^2 (u* = " << s.wind.uStar << " m/s)" << endl;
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
         << format(flow.bedShearStress() / (s.wind.uStar * s.wind.uStar)).c_str() << ", wall time "
         << format(secondsSince(start), 3).c_str() << " s" << endl;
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
        matches =
            matches && std::abs(mz[0] - z[0]) < 1e-6 * sz && std::abs(mz[1] - z[1]) < 1e-6 * sz;
        where << ", z = " << mz[0] << " .. " << mz[1] << " m and " << z[0] << " .. " << z[1]
              << " m";
    }
    if (!Foam::returnReduce(matches, Foam::andOp<bool>()))
    {
        std::ostringstream msg;
        msg << "does not split the mesh into the DEM's slabs: " << where.str()
            << " (on every rank that differs). Use method simple with n (" << alongX << " 1 "
            << std::max(1, slabsAlongZ) << ") on a mesh whose cells divide by those numbers, then "
            << "decomposePar -force";
        throw dem::BedFileError(
            std::string(flow.mesh().time().globalPath()) + "/system/decomposeParDict", msg.str());
    }
}

// The spun-up flow of a run started from the log law or its fields, kept in <case>/constant/spinUp/
// with its spinUpProperties (u*, mode, cells); initialFlow spinUp starts from it, scaled to the
// run's u* (U by u*/u*_0, k by its square, ...), and spins up for its own spinUpTime, usually
// shorter: a threshold search's trials then share one long spin-up.
template <int D> void SolvedWind<D>::saveSpinUp(double shearRatio) const
{
    const WindFlow& flow = *flow_;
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

template <int D> void SolvedWind<D>::loadSpinUp()
{
    WindFlow& flow = *flow_;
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
    const Foam::label allCells =
        Foam::returnReduce(flow.mesh().nCells(), Foam::sumOp<Foam::label>());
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

template <int D> void SolvedWind<D>::writeFoamFile() const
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
void SolvedWind<D>::checkExplicitReaction(dem::Simulation<D>& sim, const Ranks<D>& ranks,
                                          dem::WindDrag<D>& drag) const
{
    GrainFlowExchange<D>& exchange = *exchange_;
    const double fluidStep = fluidStep_;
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
            return drag.dragRate(p, i, drag.fluidSlipSpeed(p, i));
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

// On a restart: the flow's time of the last write, before the flow reads its fields.
template <int D> void SolvedWind<D>::prepare(bool restart)
{
    restart_ = restart;
    if (!restart)
    {
        return;
    }
    const std::string path = restartFolder() + "/flow.dat";
    std::ifstream in(path);
    std::string tag, name;
    double value = 0.0;
    long index = 0;
    in >> tag >> value >> index >> releaseTime_ >> name;
    if (!in || tag != "entrainFoamFlow1")
    {
        throw dem::BedFileError(path, "is missing or not a coupled run's restart file "
                                      "(a coupled run writes it with its VTK files)");
    }
    // (the porous bed's: its body force, set at the release from the fluid volume of that time)
    if (porous() && !(in >> restartBodyForce_))
    {
        throw dem::BedFileError(path, "has no body force: it was written by a run without "
                                      "coupling/bed porous");
    }
    const std::string folder = std::string(runTime_.path()) + "/" + name; // (processor*/)
    if (!Foam::isDir(folder))
    {
        throw dem::BedFileError(folder, "does not exist: the flow of the restart state is gone");
    }
    runTime_.setTime(value, index);
}

template <int D>
void SolvedWind<D>::attach(dem::Simulation<D>& sim, const dem::BedSummary& bed,
                           dem::WindDrag<D>& drag, bool restart)
{
    restart_ = restart;
    requireMesh(runTime_);
    warnOfFvOptions(runTime_);
    flow_ = std::make_unique<WindFlow>(runTime_, porous());
    WindFlow& flow = *flow_;
    requireMatchingSlabs<D>(flow, sim.box(), s_.numerics.slabsAlongZ);
    const double d = s_.particles.diameter;
    const double porousBottom = bed.surfaceHeight - s_.coupling.bedDepth * d;
    if (porous() && !restart && std::abs(flow.bottom() - porousBottom) > 1e-3 * d)
    {
        std::ostringstream msg;
        msg << "the mesh's bottom is at y = " << flow.bottom() << " m but coupling/bed porous "
            << "needs it coupling/bedDepth = " << s_.coupling.bedDepth
            << " d below the bed's surface (" << bed.surfaceHeight
            << " m, constant/bedSummary.json), at y = " << porousBottom
            << " m: make the mesh again with blockMesh after createBed (system/blockMeshDict "
               "reads meshBottom from constant/bedGeometry)";
        throw dem::BedFileError(caseDir_ + "/constant/polyMesh", msg.str());
    }
    // (A restart's bed has moved since; its zero plane is the start's, restored from its state.)
    if (!porous() && !restart && std::abs(flow.bottom() - bed.zeroPlane) > 1e-3 * d)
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
    if (!restart && s_.coupling.initialFlow == CouplingSettings::InitialFlow::logLaw)
    {
        // (porous: over the bed's zero plane, still air below it)
        flow.setLogLaw(uStar, s_.wind.kappa, z0, porous() ? bed.zeroPlane : flow.bottom());
    }
    else if (!restart && s_.coupling.initialFlow == CouplingSettings::InitialFlow::spinUp)
    {
        loadSpinUp();
    }
    exchange_ = porous()
                    ? std::make_unique<GrainFlowExchange<D>>(
                          flow, sim.box(),
                          KernelWidths{s_.coupling.kernelWidth * d, s_.coupling.kernelHeight * d})
                    : std::make_unique<GrainFlowExchange<D>>(flow, sim.box(), z0);
    // (a lift model needs the flow's shear at the grains)
    exchange_->computeShear(!std::holds_alternative<dem::NoLift>(s_.wind.lift));
    // (the gusts of the solved flow need its k and epsilon there)
    exchange_->computeTurbulence(std::holds_alternative<dem::KEpsilonGusts>(s_.wind.turbulence));
    // (its cells per grain follow numerics/sortInterval's sort and the supply's removals)
    sim.addRenumberHook([this](const std::vector<std::size_t>& order)
                        { exchange_->renumber(order); });
    writeFoamFile();
    drag.useFluidVelocity(true);
    drag.useExposureRule(!porous());
    drag_ = &drag;
    surface_ = bed.surfaceHeight;
}

// The two time steps: N DEM sub-steps per fluid step.
template <int D> void SolvedWind<D>::setTimeStep(dem::Simulation<D>& sim, double limit)
{
    demStep_ = s_.numerics.timeStepFactor * limit;
    interval_ = s_.coupling.interval;
    if (interval_ > 0)
    {
        runTime_.setDeltaT(interval_ * demStep_, false);
    }
    else
    {
        interval_ = static_cast<int>(std::ceil(runTime_.deltaTValue() / demStep_ - 1e-9));
        interval_ = std::max(interval_, 1);
        demStep_ = runTime_.deltaTValue() / interval_;
    }
    sim.setTimeStep(demStep_);
    fluidStep_ = runTime_.deltaTValue();
    const double courant = flow_->courantNumber(); // (collective)
    if (courant > s_.coupling.maxCourant)
    {
        // Refused before the first step: the flow would diverge some steps later.
        std::ostringstream msg;
        msg << "the fluid step of " << fluidStep_ << " s gives the flow a Courant number of "
            << courant << " at the start, above coupling/maxCourant " << s_.coupling.maxCourant
            << " (constant/demProperties), above which the flow risks diverging: shorten "
               "deltaT (to "
            << "below " << fluidStep_ * s_.coupling.maxCourant / courant << " s)";
        if (s_.coupling.interval > 0)
        {
            msg << "; it is coupling/interval DEM steps, so lower that instead";
        }
        throw dem::BedFileError(caseDir_ + "/system/controlDict", msg.str());
    }
    const double d = s_.particles.diameter;
    Foam::Info << "Wind: " << name(s_.coupling.mode) << " coupling with the flow of "
               << flow_->mesh().nCells() << " cells, channel "
               << format(flow_->height() / d, 4).c_str() << " d high, body force "
               << format(flow_->bodyForce()).c_str() << " m/s^2 (u* = " << s_.wind.uStar
               << " m/s); fluid step " << format(fluidStep_).c_str() << " s (Courant number "
               << format(courant, 3).c_str() << ") = " << interval_ << " DEM steps of "
               << format(demStep_).c_str() << " s (" << format(demStep_ / limit, 3).c_str()
               << " of the stable limit, stiffness scale " << s_.numerics.stiffnessScale << ")"
               << Foam::endl;
    describeGusts(s_, demStep_);
}

template <int D>
void SolvedWind<D>::exchangeMomentum(dem::Simulation<D>& sim, const char* phase, double dt)
{
    if (!twoWay())
    {
        return;
    }
    Ranks<D>& ranks = *ranks_;
    MomentumBalance b = exchangeClock_.time(
        [&]
        {
            if (porous())
            {
                const auto& p = sim.particles();
                const dem::WindDrag<D>& drag = *drag_;
                return exchange_->depositPorous(
                    p, sim.ownedGrains(), s_.fluid.density, dt,
                    [&](std::size_t i)
                    {
                        return dem::WindDrag<D>::feelsWind(p, i)
                                   ? drag.dragRate(p, i, drag.fluidSlipSpeed(p, i))
                                   : 0.0;
                    });
            }
            return exchange_->deposit(sim.particles(), sim.ownedGrains(), s_.fluid.density, dt);
        });
    b.grains = ranks.sum(b.grains);
    b.fluid = ranks.sum(b.fluid);
    b.magnitude = ranks.sum(b.magnitude);
    if (porous())
    {
        pending_ = b; // (logged after the flow's step, with the drag it felt)
        return;
    }
    worstImbalance_ = std::max(worstImbalance_, b.relativeError());
    const double shear = flow_->bedShearStress(); // (collective)
    if (ranks.master())
    {
        const double uStar = s_.wind.uStar;
        momentumLog_ << runTime_.value() << ',' << phase << ',' << b.grains << ',' << b.fluid << ','
                     << b.relativeError() << ',' << shear / (uStar * uStar) << std::endl;
    }
}

// The porous bed's row of momentum.csv, after the flow's step: the impulses the grains received
// (with the flow's velocity at the step's start) and the momentum the flow lost to their drag
// (implicit, with its new velocity), taken [N s], and their difference relative to the impulses.
template <int D> void SolvedWind<D>::logMomentum(const char* phase, MomentumBalance b, double taken)
{
    b.fluid = -taken;
    // (the run's figure is the window's: the spin-up from the log law starts far from the held
    // bed's steady flow, where the filtered velocity changes fast)
    if (std::string(phase) == "release")
    {
        worstImbalance_ = std::max(worstImbalance_, b.relativeError());
    }
    const double shear = flow_->bedShearStress(); // (collective)
    if (ranks_->master())
    {
        const double uStar = s_.wind.uStar;
        momentumLog_ << runTime_.value() << ',' << phase << ',' << b.grains << ',' << b.fluid << ','
                     << b.relativeError() << ',' << shear / (uStar * uStar) << std::endl;
    }
}

template <int D> double SolvedWind<D>::dragTaken(double dt) const
{
    const Foam::vectorField& c = flow_->grainDrag().primitiveField();
    const Foam::scalarField& volume = flow_->mesh().V();
    double sum = 0.0;
    forAll(c, cell)
    {
        sum += c[cell].x() * volume[cell];
    }
    return Foam::returnReduce(sum, Foam::sumOp<Foam::scalar>()) * s_.fluid.density * dt;
}

// The plan-averaged streamwise velocity against height (fluid-weighted, sum alpha U V / sum alpha V
// over each level of cells; the shipped meshes are structured, so a level is one row of cell
// centres), with the fluid fraction, and the log law fitted to it over 5-50 d above the surface: z0
// and the zero plane y0 (least squares, with its R^2; below).
template <int D> void SolvedWind<D>::writeProfile()
{
    const WindFlow& flow = *flow_;
    const Foam::fvMesh& mesh = flow.mesh();
    const double d = s_.particles.diameter;
    // The levels: cell-centre heights rounded to 1e-3 d, the same on every rank (slabs along x).
    std::vector<double> levels;
    for (const Foam::point& c : mesh.C().primitiveField())
    {
        levels.push_back(std::round(c.y() / (1e-3 * d)) * 1e-3 * d);
    }
    std::sort(levels.begin(), levels.end());
    levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
    const Foam::label n = static_cast<Foam::label>(levels.size());
    Foam::scalarList u(n, 0.0), nut(n, 0.0), tke(n, 0.0), alphaV(n, 0.0), volume(n, 0.0);
    const Foam::scalarField alpha(flow.porous() ? flow.fluidFraction().primitiveField()
                                                : Foam::scalarField(mesh.nCells(), 1.0));
    // the turbulence model's eddy viscosity and k (zero for a model without them)
    auto turbulenceField = [&](const char* name)
    {
        const Foam::objectRegistry& registry = mesh;
        return registry.foundObject<Foam::volScalarField>(name)
                   ? registry.lookupObject<Foam::volScalarField>(name).primitiveField()
                   : Foam::scalarField(mesh.nCells(), 0.0);
    };
    const Foam::scalarField nutCells = turbulenceField("nut"), kCells = turbulenceField("k");
    forAll(mesh.C(), cell)
    {
        const double y = std::round(mesh.C()[cell].y() / (1e-3 * d)) * 1e-3 * d;
        const auto k = std::lower_bound(levels.begin(), levels.end(), y) - levels.begin();
        const double v = mesh.V()[cell];
        u[k] += alpha[cell] * flow.U()[cell].x() * v;
        nut[k] += alpha[cell] * nutCells[cell] * v;
        tke[k] += alpha[cell] * kCells[cell] * v;
        alphaV[k] += alpha[cell] * v;
        volume[k] += v;
    }
    for (Foam::scalarList* sums : {&u, &nut, &tke, &alphaV, &volume})
    {
        Foam::Pstream::listCombineGather(*sums, Foam::plusEqOp<Foam::scalar>());
        Foam::Pstream::listCombineScatter(*sums);
    }
    const double uStar = s_.wind.uStar, kappa = s_.wind.kappa;
    std::ostringstream csv;
    csv << std::setprecision(10)
        << "height,heightAboveSurface,velocity,fluidFraction,turbulentViscosity,"
           "turbulentKineticEnergy\n";
    std::vector<double> fitY, fitU;
    for (Foam::label k = 0; k < n; ++k)
    {
        auto mean = [&](const Foam::scalarList& sums)
        { return alphaV[k] > 0 ? sums[k] / alphaV[k] : 0.0; };
        const double above = (levels[k] - surface_) / d;
        csv << levels[k] << ',' << above << ',' << mean(u) << ',' << alphaV[k] / volume[k] << ','
            << mean(nut) << ',' << mean(tke) << '\n';
        if (above >= 5.0 && above <= 50.0)
        {
            fitY.push_back(levels[k]);
            fitU.push_back(mean(u));
        }
    }
    // The log law U = u*/kappa ln((y - y0)/z0) with the run's u* (the grains and the wall carry
    // exactly rho u*^2): for each trial zero plane y0 (s - 20 d .. s + 1 d below the lowest fitted
    // level, steps of d/100) the best offset -u*/kappa ln z0 is the mean residual; the y0 of the
    // smallest residual (largest R^2) wins. (Validated on the wall bed, whose wall function
    // imposes z0 = d/30: docs/coupling.md.)
    const int points = static_cast<int>(fitY.size());
    auto g = [](double y, double y0) { return std::log(y - y0); };
    double meanU = 0.0, total = 0.0;
    for (int k = 0; k < points; ++k)
    {
        meanU += fitU[k] / points;
    }
    for (int k = 0; k < points; ++k)
    {
        total += (fitU[k] - meanU) * (fitU[k] - meanU);
    }
    const int trials = 2100;
    int best = -1, lastTried = -1;
    double bestOffset = 0.0;
    fitQuality_ = 0.0;
    for (int t = 0; t <= trials && points >= 3; ++t)
    {
        const double y0 = surface_ - 20.0 * d + t * 0.01 * d;
        if (y0 >= fitY.front())
        {
            break;
        }
        lastTried = t;
        double offset = 0.0; // the mean of U - u*/kappa ln(y - y0), and the residual about it
        for (int k = 0; k < points; ++k)
        {
            offset += (fitU[k] - uStar / kappa * g(fitY[k], y0)) / points;
        }
        double residual = 0.0;
        for (int k = 0; k < points; ++k)
        {
            const double e = fitU[k] - uStar / kappa * g(fitY[k], y0) - offset;
            residual += e * e;
        }
        const double r2 = total > 0 ? 1.0 - residual / total : 0.0;
        if (r2 > fitQuality_)
        {
            fitQuality_ = r2, best = t, bestOffset = offset, fittedZeroPlane_ = y0;
        }
    }
    if (best >= 0)
    {
        fittedZ0_ = std::exp(-kappa * bestOffset / uStar);
    }
    if (Foam::Pstream::master())
    {
        Foam::mkDir(caseDir_ + "/postProcessing/profile");
        replaceFile(caseDir_ + "/postProcessing/profile/profile.csv", csv.str());
        std::ostringstream json;
        json << std::setprecision(10) << "{\n  \"uStar\": " << uStar << ",\n  \"kappa\": " << kappa
             << ",\n  \"canopySources\": " << (flow.canopySources() ? "true" : "false")
             << ",\n  \"surfaceHeight\": " << surface_ << ",\n  \"roughnessLength\": " << fittedZ0_
             << ",\n  \"displacementHeight\": " << fittedZeroPlane_
             << ",\n  \"zeroPlaneDepth\": " << (surface_ - fittedZeroPlane_) / d
             << ",\n  \"zeroPlaneOnRangeEdge\": "
             << (best == 0 || best == lastTried ? "true" : "false") << ",\n  \"diameter\": " << d
             << ",\n  \"bodyForce\": " << flow.bodyForce()
             << ",\n  \"fitRange\": [5, 50],\n  \"fitPoints\": " << points
             << ",\n  \"rSquared\": " << fitQuality_ << "\n}\n";
        replaceFile(caseDir_ + "/postProcessing/profile/profile.json", json.str());
    }
    Foam::Info << "Profile over the bed (postProcessing/profile/): log law over 5-50 d with "
               << points << " levels, z0 = " << format(fittedZ0_ / d, 4).c_str()
               << " d, zero plane " << format((surface_ - fittedZeroPlane_) / d, 4).c_str()
               << " d below the surface, R^2 = " << format(fitQuality_, 5).c_str() << Foam::endl;
}

// The porous bed: the solids mapped from the grains, and the body force that makes the wall and the
// grains carry rho u*^2 A, f = u*^2 A / (sum of alpha V).
template <int D> void SolvedWind<D>::drivePorousFlow(dem::Simulation<D>& sim, const Ranks<D>& ranks)
{
    (void)ranks;
    // (a restart's fluid fraction is the one written with its state, mapped at the start of the
    // last step: the next step's d(alpha)/dt needs it as it was)
    if (!restart_)
    {
        largestSolidFraction_ = exchange_->mapSolids(sim.particles(), sim.ownedGrains());
        // A kernel narrower than the grains puts more solid into a cell than the cell holds
        // (the fluid fraction and the voidage-corrected drag are then meaningless).
        if (largestSolidFraction_ >= 1)
        {
            std::ostringstream msg;
            msg << s_.coupling.kernelWidth << " d (and coupling/kernelHeight "
                << s_.coupling.kernelHeight << " d) gives a cell a solid fraction of "
                << format(largestSolidFraction_, 3)
                << " (more than the cell holds): widen the kernel (kernelWidth along the bed, "
                   "kernelHeight across it) or coarsen the mesh (system/blockMeshDict) so that "
                   "each grain is spread over more than its own volume";
            throw dem::InputError("coupling/kernelWidth", msg.str());
        }
        if (largestSolidFraction_ > densestPacking)
        {
            Foam::Warning << "coupling/kernelWidth " << s_.coupling.kernelWidth
                          << " d: a cell's solid fraction is " << format(largestSolidFraction_, 3)
                          << ", above the densest packing of spheres (0.74), to which the flow "
                             "and the drag laws bound it: the kernel is narrow against the cells "
                             "(the mapping sees the grains' lattice)"
                          << Foam::endl;
        }
    }
    WindFlow& flow = *flow_;
    const double area = Foam::gSum(flow.bed().magSf());
    const double uStar = s_.wind.uStar;
    // (a restart keeps the body force of the run it continues)
    flow.setBodyForce(restart_ ? restartBodyForce_ : uStar * uStar * area / flow.fluidVolume());
    Foam::Info << "Porous bed: the mesh from y = " << format(flow.bottom()).c_str()
               << " m (coupling/bedDepth " << s_.coupling.bedDepth << " d below the surface), "
               << "kernel " << s_.coupling.kernelWidth << " d along the bed, each grain as a "
               << "sphere of radius r + " << s_.coupling.kernelHeight
               << " d across it, largest solid fraction of a "
               << "cell " << format(largestSolidFraction_, 3).c_str() << ", fluid volume "
               << format(flow.fluidVolume() / (area * flow.height()), 4).c_str()
               << " of the mesh's, body force " << format(flow.bodyForce()).c_str() << " m/s^2"
               << Foam::endl;
}

// Spin-up: the grains are held; in twoWay their drag acts on the flow already.
template <int D>
bool SolvedWind<D>::spinUp(dem::Simulation<D>& sim, Ranks<D>& ranks, dem::WindDrag<D>& drag,
                           Output<D>& output, bool restart)
{
    using Foam::endl;
    using Foam::Info;
    ranks_ = &ranks;
    if (ranks.parallel())
    {
        sim.refreshNeighbours(); // the ghosts, before the first exposure
    }
    if (porous())
    {
        drivePorousFlow(sim, ranks); // (before any output: it may refuse the kernel)
    }
    const std::string momentumPath = caseDir_ + "/postProcessing/entrainment/momentum.csv";
    const std::string momentumKept = restart ? keptRows(momentumPath, runTime_.value()) : "";
    if (ranks.master())
    {
        Foam::mkDir(caseDir_ + "/postProcessing/entrainment");
        momentumLog_.open(momentumPath);
        momentumLog_ << "flowTime,phase,grainImpulse,fluidMomentum,relativeError,bedShearRatio\n"
                     << momentumKept << std::setprecision(6);
    }
    const double uStar = s_.wind.uStar;
    const long spinUpSteps = restart ? 0 : std::lround(s_.coupling.spinUpTime / fluidStep_);
    if (!restart)
    {
        drag.suspendGusts(sim.particles()); // (the held grains in the mean flow; resumed below)
    }
    Clock::time_point lastReport = Clock::now();
    for (long k = 0; k < spinUpSteps; ++k)
    {
        ++runTime_;
        if (twoWay()) // (in oneWay the held grains need no wind)
        {
            exchangeClock_.time([&]
                                { exchange_->interpolate(sim.particles(), sim.ownedGrains()); });
            // The held grains' drag, without disturbing the forces the next DEM step starts from.
            auto& force = sim.particles().force;
            const std::vector<dem::Vec<D>> kept(force.begin(), force.end());
            drag.clearImpulses(sim.particles());
            drag.apply(sim);
            std::copy(kept.begin(), kept.end(), force.begin());
            exchangeMomentum(sim, "spinUp", demStep_); // impulses of one DEM step: the force
        }
        fluidClock_.time([&] { flow_->solve(); });
        if (porous())
        {
            logMomentum("spinUp", pending_, dragTaken(demStep_));
        }
        runTime_.write();
        if (ranks.any(Clock::now() - lastReport > std::chrono::seconds(10)) || k + 1 == spinUpSteps)
        {
            lastReport = Clock::now();
            Info << "Spin-up: t = " << runTime_.timeName() << " s of " << s_.coupling.spinUpTime
                 << " s, bed shear stress / u*^2 = "
                 << format(flow_->bedShearStress() / (uStar * uStar), 4).c_str() << endl;
        }
    }
    if (!restart)
    {
        releaseTime_ = runTime_.value();
    }
    shearAtRelease_ = flow_->bedShearStress() / (uStar * uStar);
    if (porous() && spinUpSteps > 0)
    {
        // (the last spin-up step's impulses are one DEM step of the held grains' drag)
        const double area = Foam::gSum(flow_->bed().magSf());
        grainShear_ = pending_.grains / demStep_ / (s_.fluid.density * uStar * uStar * area);
    }
    writeProfile();
    const bool reuse = s_.coupling.initialFlow == CouplingSettings::InitialFlow::spinUp;
    if (!reuse && spinUpSteps > 0)
    {
        saveSpinUp(shearAtRelease_);
    }
    if (spinUpOnly_)
    {
        Info << "Spin-up only: the flow is in " << caseDir_.c_str() << "/constant/spinUp/" << endl;
        return false;
    }
    output.setTimeOffset(releaseTime_);
    if (!restart)
    {
        sim.setTime(0.0, 0);
        drag.resumeGusts();
        Info << "Release at t = " << runTime_.timeName()
             << " s (bed shear stress / u*^2 = " << format(shearAtRelease_, 4).c_str() << ")"
             << endl;
    }
    if (porous() && !restart)
    {
        Info << "Porous bed at the release: the wall carries " << format(shearAtRelease_, 4).c_str()
             << " and the grains " << format(grainShear_, 4).c_str() << " of rho u*^2 A" << endl;
    }
    // (at the release; a restart must not disturb the exposure; the porous bed's drag is
    // semi-implicit, stable at any stiffness)
    if (twoWay() && !porous() && !restart)
    {
        checkExplicitReaction(sim, ranks, drag);
    }
    return true;
}

template <int D> void SolvedWind<D>::beforeSteps(dem::Simulation<D>& sim, dem::WindDrag<D>& drag)
{
    ++runTime_;
    exchangeClock_.time(
        [&]
        {
            if (porous())
            {
                exchange_->mapSolids(sim.particles(), sim.ownedGrains());
            }
            exchange_->interpolate(sim.particles(), sim.ownedGrains());
        });
    drag.clearImpulses(sim.particles());
    demStart_ = Clock::now();
}

template <int D> void SolvedWind<D>::afterSteps(dem::Simulation<D>& sim, Ranks<D>&)
{
    demSeconds_ += secondsSince(demStart_);
    exchangeMomentum(sim, "release", fluidStep_);
    fluidClock_.time([&] { flow_->solve(); });
    if (porous())
    {
        logMomentum("release", pending_, dragTaken(fluidStep_));
    }
    runTime_.write();
}

// VTK files and restart state when due (or forced), with the flow's fields of that time and
// restart/flow.dat naming them. At the end of a fluid step the grains and the flow belong to one
// instant: the state to restart from.
template <int D>
void SolvedWind<D>::write(Output<D>& output, dem::Simulation<D>& sim, Ranks<D>& ranks,
                          const dem::WindDrag<D>& drag, const dem::EntrainmentMonitor<D>& monitor,
                          double zeroPlane, bool force)
{
    if (output.maybeWrite(sim, ranks, drag, monitor, zeroPlane, force))
    {
        runTime_.writeNow();
        if (!ranks.master())
        {
            return;
        }
        std::ostringstream os;
        os << std::setprecision(17) << "entrainFoamFlow1 " << runTime_.value() << ' '
           << runTime_.timeIndex() << ' ' << releaseTime_ << ' ' << runTime_.timeName();
        if (porous())
        {
            os << ' ' << flow_->bodyForce();
        }
        os << '\n';
        replaceFile(output.restartFolder() + "/flow.dat", os.str());
    }
    else if (force)
    {
        runTime_.writeNow();
    }
}

template <int D> std::string SolvedWind<D>::progress()
{
    const double uStar = s_.wind.uStar;
    return "bed shear stress / u*^2 = " +
           format(flow_->bedShearStress() / (uStar * uStar), 4); // (collective)
}

template <int D> void SolvedWind<D>::addFigures(RunFigures& f, const Ranks<D>& ranks)
{
    f.coupling = name(s_.coupling.mode);
    f.liftModel = dem::modelName(s_.wind.lift);
    f.couplingInterval = interval_;
    f.fluidTimeStep = fluidStep_;
    f.spinUpTime = releaseTime_ - runTime_.startTime().value();
    f.bedShearRatio = shearAtRelease_;
    f.momentumImbalance = worstImbalance_;
    f.wallTimeDem = ranks.max(demSeconds_);
    f.wallTimeFluid = ranks.max(fluidClock_.seconds());
    f.wallTimeExchange = ranks.max(exchangeClock_.seconds());
    f.porousBed = porous();
    f.grainShearRatio = grainShear_;
    f.largestSolidFraction = largestSolidFraction_;
    f.roughnessLength = fittedZ0_;
    f.displacementHeight = fittedZeroPlane_;
    figures_ = f;
}

template <int D> void SolvedWind<D>::report() const
{
    Foam::Info << "Wall time " << format(figures_.wallTime, 3).c_str() << " s: DEM "
               << format(figures_.wallTimeDem, 3).c_str() << " s, fluid "
               << format(figures_.wallTimeFluid, 3).c_str() << " s, exchange "
               << format(figures_.wallTimeExchange, 3).c_str() << " s";
    if (twoWay())
    {
        Foam::Info << "; momentum exchanged to a relative " << worstImbalance_ << " at worst";
    }
    Foam::Info << Foam::endl;
}

template class SolvedWind<2>;
template class SolvedWind<3>;
template void requireMatchingSlabs<2>(const WindFlow&, const dem::Box<2>&, int);
template void requireMatchingSlabs<3>(const WindFlow&, const dem::Box<3>&, int);

} // namespace entrain
