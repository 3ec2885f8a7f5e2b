// The canopy sources of k-epsilon (CanopyKEpsilon.H) and the model's registration under the name
// canopyKEpsilon for the phase-weighted flow of the porous bed.
#include "CanopyKEpsilon.H"

#include "addToRunTimeSelectionTable.H"
#include "fvm.H"

namespace entrain
{

namespace
{

Foam::dimensionedScalar coefficient(const char* name, Foam::dictionary& coeffs, double value)
{
    Foam::dimensionedScalar c =
        Foam::dimensioned<Foam::scalar>::lookupOrAddToDict(name, coeffs, value);
    if (!(c.value() >= 0))
    {
        FatalIOErrorInFunction(coeffs) << "canopyKEpsilonCoeffs/" << name << " = " << c.value()
                                       << ": must be >= 0" << Foam::exit(Foam::FatalIOError);
    }
    return c;
}

} // namespace

template <class Basic>
CanopyKEpsilon<Basic>::CanopyKEpsilon(const alphaField& alpha, const rhoField& rho,
                                      const Foam::volVectorField& U,
                                      const Foam::surfaceScalarField& alphaRhoPhi,
                                      const Foam::surfaceScalarField& phi,
                                      const transportModel& transport,
                                      const Foam::word& propertiesName, const Foam::word& type)
    : Foam::RASModels::kEpsilon<Basic>(alpha, rho, U, alphaRhoPhi, phi, transport, propertiesName,
                                       type),
      betaP_(coefficient("betaP", this->coeffDict_, 1.0)),
      betaD_(coefficient("betaD", this->coeffDict_, 5.03)),
      Ceps4_(coefficient("Ceps4", this->coeffDict_, 0.78)),
      Ceps5_(coefficient("Ceps5", this->coeffDict_, 0.78))
{
    if (type == typeName)
    {
        this->printCoeffs(type);
    }
}

template <class Basic> bool CanopyKEpsilon<Basic>::read()
{
    if (!Foam::RASModels::kEpsilon<Basic>::read())
    {
        return false;
    }
    betaP_.readIfPresent(this->coeffDict());
    betaD_.readIfPresent(this->coeffDict());
    Ceps4_.readIfPresent(this->coeffDict());
    Ceps5_.readIfPresent(this->coeffDict());
    return true;
}

template <class Basic>
const Foam::volScalarField::Internal& CanopyKEpsilon<Basic>::dragCoefficient() const
{
    const Foam::objectRegistry& registry = this->mesh_;
    if (!registry.foundObject<Foam::volScalarField>("dragCoefficient"))
    {
        FatalErrorInFunction
            << "the turbulence model canopyKEpsilon (constant/turbulenceProperties)"
               " needs the grains' drag of the porous bed (coupling/bed porous)"
            << Foam::exit(Foam::FatalError);
    }
    return registry.lookupObject<Foam::volScalarField>("dragCoefficient")();
}

template <class Basic>
Foam::tmp<Foam::volScalarField::Internal> CanopyKEpsilon<Basic>::slipSquared() const
{
    const Foam::volScalarField::Internal& K = dragCoefficient();
    const Foam::vectorField& drive =
        this->mesh_.template lookupObject<Foam::volVectorField>("dragSource").primitiveField();
    const Foam::vectorField& U = this->U_.primitiveField();
    auto slip = Foam::tmp<Foam::volScalarField::Internal>::New(
        Foam::IOobject("canopySlipSquared", this->mesh_.time().timeName(), this->mesh_),
        this->mesh_, Foam::dimensionedScalar("zero", Foam::dimVelocity * Foam::dimVelocity, 0.0));
    Foam::scalarField& values = slip.ref().field();
    forAll(values, cell)
    {
        // u_p = (K u_p) / K; the slip of a cell without grains does not matter (K = 0)
        if (K[cell] > 0)
        {
            values[cell] = Foam::magSqr(U[cell] - drive[cell] / K[cell]);
        }
    }
    return slip;
}

template <class Basic> Foam::tmp<Foam::fvScalarMatrix> CanopyKEpsilon<Basic>::kSource() const
{
    const Foam::volScalarField::Internal& K = dragCoefficient();
    return Foam::fvm::Su(betaP_ * K * slipSquared(), this->k_) -
           Foam::fvm::Sp(betaD_ * K, this->k_);
}

template <class Basic> Foam::tmp<Foam::fvScalarMatrix> CanopyKEpsilon<Basic>::epsilonSource() const
{
    const Foam::volScalarField::Internal& K = dragCoefficient();
    const Foam::volScalarField::Internal& k = this->k_();
    const Foam::volScalarField::Internal& epsilon = this->epsilon_();
    return Foam::fvm::Su(Ceps4_ * betaP_ * K * slipSquared() * epsilon / k, this->epsilon_) -
           Foam::fvm::Sp(Ceps5_ * betaD_ * K, this->epsilon_);
}

using PhaseModel = Foam::PhaseIncompressibleTurbulenceModel<Foam::singlePhaseTransportModel>;
using PhaseRASModel = Foam::RASModel<PhaseModel>;

} // namespace entrain

// (OpenFOAM's macros specialise its templates, so they stand outside our namespace)
defineNamedTemplateTypeNameAndDebug(entrain::PhaseCanopyKEpsilon, 0);
template class entrain::CanopyKEpsilon<entrain::PhaseModel>;

namespace entrain
{
addToRunTimeSelectionTable(PhaseRASModel, PhaseCanopyKEpsilon, dictionary);
} // namespace entrain
