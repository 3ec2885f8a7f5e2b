// The PIMPLE loop of the wind: momentum predictor, pressure correctors with Rhie–Chow fluxes,
// turbulence update, all from OpenFOAM's finite-volume building blocks.
#include "WindFlow.H"

#include "CanopyKEpsilon.H"

#include "adjustPhi.H"
#include "constrainHbyA.H"
#include "constrainPressure.H"
#include "findRefCell.H"
#include "fvc.H"
#include "fvm.H"
#include "wallPolyPatch.H"
#include "zeroGradientFvPatchFields.H"

#include <cmath>
#include <stdexcept>

namespace entrain
{

namespace
{

Foam::IOobject fieldIo(const Foam::fvMesh& mesh, const Foam::word& name)
{
    return Foam::IOobject(name, mesh.time().timeName(), mesh, Foam::IOobject::MUST_READ,
                          Foam::IOobject::AUTO_WRITE);
}

// The one wall patch of the channel: the bed.
Foam::label findBedPatch(const Foam::fvMesh& mesh)
{
    Foam::label bed = -1;
    for (const Foam::polyPatch& patch : mesh.boundaryMesh())
    {
        if (Foam::isA<Foam::wallPolyPatch>(patch))
        {
            if (bed >= 0)
            {
                FatalErrorInFunction << "The mesh " << mesh.polyMesh::instance()
                                     << "/polyMesh has more than one wall patch ("
                                     << mesh.boundaryMesh()[bed].name() << ", " << patch.name()
                                     << "): the wind's channel has one wall, the bed at the "
                                        "zero plane"
                                     << Foam::exit(Foam::FatalError);
            }
            bed = patch.index();
        }
    }
    if (bed < 0)
    {
        FatalErrorInFunction << "The mesh has no wall patch: the wind's channel needs the bed "
                                "as a wall at the zero plane (type wall in polyMesh/boundary)"
                             << Foam::exit(Foam::FatalError);
    }
    return bed;
}

// The canopy sources need the grains' drag in the cells, which only the porous bed has.
void rejectCanopyModel(const Foam::fvMesh& mesh)
{
    const Foam::IOdictionary properties(
        Foam::IOobject(Foam::turbulenceModel::propertiesName, mesh.time().constant(), mesh,
                       Foam::IOobject::MUST_READ, Foam::IOobject::NO_WRITE, false));
    const Foam::dictionary* ras = properties.findDict("RAS");
    if (ras && ras->lookupOrDefault<Foam::word>("RASModel", "") == PhaseCanopyKEpsilon::typeName)
    {
        FatalIOErrorInFunction(properties)
            << "RAS/RASModel " << PhaseCanopyKEpsilon::typeName
            << ": the canopy sources need the grains inside the flow (coupling/bed porous in "
               "constant/demProperties); the wall bed uses kEpsilon or another RAS model"
            << Foam::exit(Foam::FatalIOError);
    }
}

} // namespace

WindFlow::WindFlow(Foam::Time& runTime, bool porous)
    : mesh_(Foam::IOobject(Foam::fvMesh::defaultRegion, runTime.timeName(), runTime,
                           Foam::IOobject::MUST_READ)),
      pimple_(mesh_), p_(fieldIo(mesh_, "p"), mesh_), U_(fieldIo(mesh_, "U"), mesh_),
      phi_(Foam::IOobject("phi", runTime.timeName(), mesh_, Foam::IOobject::READ_IF_PRESENT,
                          Foam::IOobject::AUTO_WRITE),
           Foam::fvc::flux(U_)),
      source_(Foam::IOobject("dragSource", runTime.timeName(), mesh_, Foam::IOobject::NO_READ,
                             Foam::IOobject::NO_WRITE),
              mesh_, Foam::dimensionedVector(Foam::dimAcceleration, Foam::Zero)),
      fvOptions_(Foam::fv::options::New(mesh_))
{
    Foam::setRefCell(p_, pimple_.dict(), pRefCell_, pRefValue_);
    mesh_.setFluxRequired(p_.name());
    laminarTransport_.reset(new Foam::singlePhaseTransportModel(U_, phi_));
    if (!porous)
    {
        rejectCanopyModel(mesh_);
        turbulence_ = Foam::incompressible::turbulenceModel::New(U_, phi_, *laminarTransport_);
    }
    else
    {
        using namespace Foam;
        // A restart reads the fraction its state was written with (the next step's d(alpha)/dt
        // needs it as it was); a new run starts from 1, which the grains replace.
        IOobject alphaIo("alpha", runTime.timeName(), mesh_, IOobject::MUST_READ,
                         IOobject::AUTO_WRITE);
        if (alphaIo.typeHeaderOk<volScalarField>(true))
        {
            alpha_.reset(new volScalarField(alphaIo, mesh_));
        }
        else
        {
            alpha_.reset(new volScalarField(IOobject("alpha", runTime.timeName(), mesh_,
                                                     IOobject::NO_READ, IOobject::AUTO_WRITE),
                                            mesh_, dimensionedScalar("one", dimless, 1.0),
                                            zeroGradientFvPatchScalarField::typeName));
        }
        alpha_->oldTime(); // (its old value is kept from now on: d(alpha)/dt)
        alphaPhi_.reset(new surfaceScalarField(
            IOobject("alphaPhi", runTime.timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE),
            fvc::interpolate(*alpha_) * phi_));
        dragCoefficient_.reset(
            new volScalarField(IOobject("dragCoefficient", runTime.timeName(), mesh_,
                                        IOobject::NO_READ, IOobject::NO_WRITE),
                               mesh_, dimensionedScalar("zero", dimless / dimTime, 0.0),
                               zeroGradientFvPatchScalarField::typeName));
        grainDrag_.reset(new volVectorField(
            IOobject("grainDrag", runTime.timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE),
            mesh_, dimensionedVector("zero", dimAcceleration, Zero),
            zeroGradientFvPatchVectorField::typeName));
        phaseTurbulence_ = PhaseTurbulence::New(*alpha_, U_, *alphaPhi_, phi_, *laminarTransport_);
        Info << "WindFlow: turbulence inside the bed: "
             << (canopySources() ? "k-epsilon with the grains' canopy sources (canopyKEpsilon)"
                                 : "the plain model (no canopy sources)")
             << endl;
    }
    validateTurbulence();
    bedPatch_ = findBedPatch(mesh_);
    const Foam::boundBox& box = mesh_.bounds();
    bottom_ = box.min().y();
    top_ = box.max().y();
}

WindFlow::~WindFlow() = default;

bool WindFlow::canopySources() const
{
    return phaseTurbulence_.valid() && phaseTurbulence_->type() == PhaseCanopyKEpsilon::typeName;
}

void WindFlow::setBodyForce(double f)
{
    bodyForce_ = f;
}

void WindFlow::setLogLaw(double uStar, double kappa, double z0, double zeroPlane)
{
    const double cMu = 0.09;
    const Foam::volVectorField& centres = mesh_.C();
    // Cell values only: the wall functions of epsilon and omega set their wall cells during the
    // turbulence model's next correction, and nut follows from k and epsilon (validate).
    auto setProfile = [&](auto&& valueAt, Foam::volScalarField& field)
    {
        Foam::scalarField& values = field.primitiveFieldRef();
        forAll(values, cell)
        {
            values[cell] = valueAt(std::max(centres[cell].y() - zeroPlane, 0.0));
        }
    };
    Foam::vectorField& u = U_.primitiveFieldRef();
    forAll(u, cell)
    {
        const double z = centres[cell].y() - zeroPlane;
        u[cell] = Foam::vector(z > z0 ? uStar / kappa * std::log(z / z0) : 0.0, 0, 0);
    }
    U_.correctBoundaryConditions();
    phi_ = Foam::fvc::flux(U_);
    const double k = uStar * uStar / std::sqrt(cMu);
    Foam::objectRegistry& registry = mesh_;
    if (registry.foundObject<Foam::volScalarField>("k"))
    {
        setProfile([&](double) { return k; }, registry.lookupObjectRef<Foam::volScalarField>("k"));
    }
    auto epsilon = [&](double z) { return uStar * uStar * uStar / (kappa * (z + z0)); };
    if (registry.foundObject<Foam::volScalarField>("epsilon"))
    {
        setProfile(epsilon, registry.lookupObjectRef<Foam::volScalarField>("epsilon"));
    }
    if (registry.foundObject<Foam::volScalarField>("omega"))
    {
        setProfile([&](double z) { return epsilon(z) / (cMu * k); },
                   registry.lookupObjectRef<Foam::volScalarField>("omega"));
    }
    validateTurbulence();
}

void WindFlow::validateTurbulence()
{
    if (phaseTurbulence_.valid())
    {
        phaseTurbulence_->validate();
    }
    else
    {
        turbulence_->validate();
    }
}

Foam::tmp<Foam::volScalarField> WindFlow::nuEff() const
{
    return phaseTurbulence_.valid() ? phaseTurbulence_->nuEff() : turbulence_->nuEff();
}

double WindFlow::fluidVolume() const
{
    return Foam::gSum(alpha_->primitiveField() * mesh_.V().field());
}

void WindFlow::solve()
{
    if (porous())
    {
        solvePorous();
        return;
    }
    using namespace Foam;
    const dimensionedVector bodyForce("bodyForce", dimAcceleration, vector(bodyForce_, 0, 0));
    pimpleLoop(
        [&]
        {
            return fvm::ddt(U_) + fvm::div(phi_, U_) + turbulence_->divDevReff(U_) ==
                   fvOptions_(U_) + bodyForce + source_;
        },
        [&](fvVectorMatrix& UEqn) { correctPressure(UEqn); }, *turbulence_);
}

// The PIMPLE iterations of one step: the momentum equation that makeEquation returns, relaxed,
// constrained by fvOptions and solved with the pressure gradient when momentumPredictor is on; the
// pressure correctors; the turbulence update.
template <class MakeEquation, class CorrectPressure, class Turbulence>
void WindFlow::pimpleLoop(MakeEquation&& makeEquation, CorrectPressure&& correctPressure,
                          Turbulence& turbulence)
{
    using namespace Foam;
    while (pimple_.loop())
    {
        tmp<fvVectorMatrix> tUEqn(makeEquation());
        fvVectorMatrix& UEqn = tUEqn.ref();
        UEqn.relax();
        fvOptions_.constrain(UEqn);
        if (pimple_.momentumPredictor())
        {
            Foam::solve(UEqn == -fvc::grad(p_));
            fvOptions_.correct(U_);
        }
        while (pimple_.correct())
        {
            correctPressure(UEqn);
        }
        if (pimple_.turbCorr())
        {
            laminarTransport_->correct();
            turbulence.correct();
        }
    }
}

// One pressure correction: the flux of the momentum equation's H/A with the time-derivative
// correction, made divergence free by the pressure Poisson equation, then U from the new p.
void WindFlow::correctPressure(Foam::fvVectorMatrix& UEqn)
{
    using namespace Foam;
    const volScalarField rAU(1.0 / UEqn.A());
    volVectorField HbyA(constrainHbyA(rAU * UEqn.H(), U_, p_));
    surfaceScalarField phiHbyA("phiHbyA",
                               fvc::flux(HbyA) + fvc::interpolate(rAU) * fvc::ddtCorr(U_, phi_));
    if (p_.needReference())
    {
        adjustPhi(phiHbyA, U_, p_);
    }
    tmp<volScalarField> rAtU(rAU);
    if (pimple_.consistent())
    {
        rAtU = 1.0 / max(1.0 / rAU - UEqn.H1(), 0.1 / rAU);
        phiHbyA += fvc::interpolate(rAtU() - rAU) * fvc::snGrad(p_) * mesh_.magSf();
        HbyA -= (rAU - rAtU()) * fvc::grad(p_);
    }
    constrainPressure(p_, U_, phiHbyA, rAtU());
    while (pimple_.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn(fvm::laplacian(rAtU(), p_) == fvc::div(phiHbyA));
        pEqn.setReference(pRefCell_, pRefValue_);
        pEqn.solve(mesh_.solver(p_.select(pimple_.finalInnerIter())));
        if (pimple_.finalNonOrthogonalIter())
        {
            phi_ = phiHbyA - pEqn.flux();
        }
    }
    p_.relax();
    U_ = HbyA - rAtU * fvc::grad(p_);
    U_.correctBoundaryConditions();
    fvOptions_.correct(U_);
}

// The porous bed's step (WindFlow.H): the fluid fraction weights the time derivative, the
// convection, the stresses and the body force; the drag's reaction -K (U - u_p) is implicit in U.
void WindFlow::solvePorous()
{
    using namespace Foam;
    const volScalarField& alpha = *alpha_;
    const volScalarField& K = *dragCoefficient_;
    volVectorField& taken = *grainDrag_;
    const dimensionedVector bodyForce("bodyForce", dimAcceleration, vector(bodyForce_, 0, 0));
    *alphaPhi_ = fvc::interpolate(alpha) * phi_;
    const surfaceScalarField& alphaPhi = *alphaPhi_;
    pimpleLoop(
        [&]
        {
            return fvm::ddt(alpha, U_) + fvm::div(alphaPhi, U_) -
                       fvm::Sp(fvc::ddt(alpha) + fvc::div(alphaPhi), U_) +
                       phaseTurbulence_->divDevRhoReff(U_) + fvm::Sp(K, U_) ==
                   fvOptions_(U_) + alpha * bodyForce + source_;
        },
        [&](fvVectorMatrix& UEqn) { correctPorousPressure(UEqn); }, *phaseTurbulence_);
    taken = K * U_ - source_; // the drag the flow felt in this step, K (U - u_p)
}

// The porous bed's pressure correction: continuity of the fluid, d(alpha)/dt + div(alpha phi) = 0,
// with the face flux phi of H/A corrected by the pressure gradient.
void WindFlow::correctPorousPressure(Foam::fvVectorMatrix& UEqn)
{
    using namespace Foam;
    const volScalarField& alpha = *alpha_;
    const surfaceScalarField alphaf(fvc::interpolate(alpha));
    const volScalarField rAU(1.0 / UEqn.A());
    const surfaceScalarField rAUf(fvc::interpolate(rAU));
    volVectorField HbyA(constrainHbyA(rAU * UEqn.H(), U_, p_));
    surfaceScalarField phiHbyA("phiHbyA", fvc::flux(HbyA) + alphaf * rAUf * fvc::ddtCorr(U_, phi_));
    if (p_.needReference())
    {
        adjustPhi(phiHbyA, U_, p_);
    }
    constrainPressure(p_, U_, phiHbyA, rAUf);
    while (pimple_.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn(fvm::laplacian(alphaf * rAUf, p_) ==
                            fvc::ddt(alpha) + fvc::div(alphaf * phiHbyA));
        pEqn.setReference(pRefCell_, pRefValue_);
        pEqn.solve(mesh_.solver(p_.select(pimple_.finalInnerIter())));
        if (pimple_.finalNonOrthogonalIter())
        {
            phi_ = phiHbyA - pEqn.flux() / alphaf;
        }
    }
    *alphaPhi_ = alphaf * phi_;
    p_.relax();
    U_ = HbyA - rAU * fvc::grad(p_);
    U_.correctBoundaryConditions();
    fvOptions_.correct(U_);
}

double WindFlow::courantNumber() const
{
    // Half the sum of |face flux| over a cell, per cell volume, times the step.
    const Foam::scalarField outflow(Foam::fvc::surfaceSum(Foam::mag(phi_))().primitiveField());
    const double rate = 0.5 * Foam::gMax(outflow / mesh_.V().field());
    return rate * mesh_.time().deltaTValue();
}

double WindFlow::bedShearStress() const
{
    using namespace Foam;
    const fvPatch& patch = bed();
    const tmp<volScalarField> tnuEff = nuEff();
    const scalarField& nuEff = tnuEff().boundaryField()[bedPatch_];
    const vectorField snGradU(U_.boundaryField()[bedPatch_].snGrad());
    const scalarField& area = patch.magSf();
    double force = 0.0, total = 0.0;
    forAll(area, face)
    {
        // snGrad on a wall is (U_wall - U_cell) / distance: the flow pulls the wall along x with
        // minus nuEff times it.
        force -= nuEff[face] * snGradU[face].x() * area[face];
        total += area[face];
    }
    reduce(force, sumOp<scalar>()); // over the ranks of a parallel run
    reduce(total, sumOp<scalar>());
    return total > 0 ? force / total : 0.0;
}

namespace
{
// The fields of the flow that save and load keep, with the power of u* each scales with.
struct KeptField
{
    const char* name;
    int power;
};
constexpr KeptField keptScalars[] = {{"p", 2}, {"k", 2}, {"epsilon", 3}, {"omega", 1}, {"nut", 1}};

template <class Field> void saveCopy(const Field& field, const Foam::word& folder)
{
    // Under constant/: an object in any other folder but system/ is written to the current time.
    const Foam::Time& time = field.db().time();
    Field copy(Foam::IOobject(field.name(), time.constant(), folder, field.db(),
                              Foam::IOobject::NO_READ, Foam::IOobject::NO_WRITE, false),
               field);
    copy.write();
}

template <class Field> void loadInto(Field& field, const Foam::word& folder, double factor)
{
    const Foam::Time& time = field.db().time();
    const Field stored(Foam::IOobject(field.name(), time.constant(), folder, field.db(),
                                      Foam::IOobject::MUST_READ, Foam::IOobject::NO_WRITE, false),
                       field.mesh());
    field == stored* factor;
}
} // namespace

void WindFlow::save(const Foam::word& folder) const
{
    saveCopy(U_, folder);
    saveCopy(phi_, folder);
    const Foam::objectRegistry& registry = mesh_;
    for (const KeptField& f : keptScalars)
    {
        if (registry.foundObject<Foam::volScalarField>(f.name))
        {
            saveCopy(registry.lookupObject<Foam::volScalarField>(f.name), folder);
        }
    }
}

void WindFlow::load(const Foam::word& folder, double r)
{
    loadInto(U_, folder, r);
    loadInto(phi_, folder, r);
    const Foam::objectRegistry& registry = mesh_;
    for (const KeptField& f : keptScalars)
    {
        if (registry.foundObject<Foam::volScalarField>(f.name))
        {
            loadInto(registry.lookupObjectRef<Foam::volScalarField>(f.name), folder,
                     std::pow(r, f.power));
        }
    }
}

void WindFlow::scale(double r)
{
    using namespace Foam;
    U_ *= r;
    phi_ *= r;
    p_ *= r * r;
    const objectRegistry& registry = mesh_;
    auto scaleField = [&](const char* name, double factor)
    {
        if (registry.foundObject<volScalarField>(name))
        {
            registry.lookupObjectRef<volScalarField>(name) *= factor;
        }
    };
    scaleField("k", r * r);
    scaleField("epsilon", r * r * r);
    scaleField("omega", r);
    scaleField("nut", r);
}

} // namespace entrain
