// The canopy sources of k-epsilon (CanopyKEpsilon.H) and the model's registration under the name
// canopyKEpsilon for the phase-weighted flow of the porous bed.
#include "CanopyKEpsilon.H"

#include "addToRunTimeSelectionTable.H"
#include "fvm.H"

#include <algorithm>
#include <cmath>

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
      betaD_(coefficient("betaD", this->coeffDict_, 5.1)),
      Ceps4_(coefficient("Ceps4", this->coeffDict_, 0.9)),
      Ceps5_(coefficient("Ceps5", this->coeffDict_, 0.9)),
      kappa_(coefficient("kappa", this->coeffDict_, 0.41)),
      limitLengthScale_(this->coeffDict_.lookupOrAddDefault("limitLengthScale", Foam::Switch(true)))
{
    const Foam::scalarField y(this->mesh_.C().primitiveField().component(Foam::vector::Y));
    const double tolerance = 1e-9 * (Foam::gMax(y) - Foam::gMin(y));
    for (const double h : y)
    {
        levels_.push_back(h);
    }
    std::sort(levels_.begin(), levels_.end());
    std::vector<double> distinct;
    for (const double h : levels_)
    {
        if (distinct.empty() || h - distinct.back() > tolerance)
        {
            distinct.push_back(h);
        }
    }
    // (the same levels on every rank: the ranks are slabs along the bed, each with every layer)
    levels_ = distinct;
    level_.resize(y.size());
    forAll(y, cell)
    {
        level_[cell] =
            static_cast<int>(std::lower_bound(levels_.begin(), levels_.end(), y[cell] - tolerance) -
                             levels_.begin());
    }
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
    kappa_.readIfPresent(this->coeffDict());
    limitLengthScale_ = this->coeffDict().lookupOrDefault("limitLengthScale", limitLengthScale_);
    return true;
}

// The height where the plan-averaged solid fraction falls to half its largest value, searched
// from the top (linear between the two levels that bracket it).
template <class Basic> void CanopyKEpsilon<Basic>::findBed()
{
    const Foam::label n = static_cast<Foam::label>(levels_.size());
    Foam::scalarList solid(n, 0.0), drag(n, 0.0), volume(n, 0.0);
    const Foam::scalarField& alpha = this->alpha_.primitiveField();
    const Foam::scalarField& K = dragCoefficient().field();
    const Foam::scalarField& V = this->mesh_.V().field();
    forAll(alpha, cell)
    {
        solid[level_[cell]] += (1.0 - alpha[cell]) * V[cell];
        drag[level_[cell]] += K[cell] * V[cell];
        volume[level_[cell]] += V[cell];
    }
    for (Foam::scalarList* sums : {&solid, &drag, &volume})
    {
        Foam::Pstream::listCombineGather(*sums, Foam::plusEqOp<Foam::scalar>());
        Foam::Pstream::listCombineScatter(*sums);
    }
    double largest = 0.0, largestDrag = 0.0;
    for (Foam::label k = 0; k < n; ++k)
    {
        solid[k] /= volume[k];
        largest = std::max(largest, solid[k]);
        largestDrag = std::max(largestDrag, drag[k] / volume[k]);
    }
    // Brinkman's screening length sqrt(nu / K) of the bed's interior (0 without grains)
    const double nu = Foam::gAverage(this->nu()().primitiveField());
    poreScale_ = largestDrag > 0 ? std::sqrt(nu / largestDrag) : 0.0;
    surfaceHeight_ = Foam::gMin(this->mesh_.C().primitiveField().component(Foam::vector::Y)());
    const double half = 0.5 * largest;
    for (Foam::label k = n - 1; k >= 0 && largest > 0; --k)
    {
        if (solid[k] >= half)
        {
            const double t = k == n - 1 ? 0.0 : (solid[k] - half) / (solid[k] - solid[k + 1]);
            surfaceHeight_ = levels_[k] + t * (k == n - 1 ? 0.0 : levels_[k + 1] - levels_[k]);
            return;
        }
    }
}

template <class Basic> void CanopyKEpsilon<Basic>::correct()
{
    Foam::RASModels::kEpsilon<Basic>::correct();
    if (!this->turbulence_ || !limitLengthScale_)
    {
        return;
    }
    findBed();
    const Foam::scalarField& k = this->k_.primitiveField();
    Foam::scalarField& epsilon = this->epsilon_.primitiveFieldRef();
    const Foam::vectorField& centres = this->mesh_.C().primitiveField();
    const double cMu34 = std::pow(this->Cmu_.value(), 0.75), kappa = kappa_.value();
    forAll(epsilon, cell)
    {
        const double length =
            kappa * (std::max(centres[cell].y() - surfaceHeight_, 0.0) + poreScale_);
        if (length > 0)
        {
            epsilon[cell] = std::max(epsilon[cell], cMu34 * std::pow(k[cell], 1.5) / length);
        }
    }
    this->correctNut();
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
    const Foam::volScalarField::Internal& epsilon = this->epsilon_();
    const Foam::tmp<Foam::volScalarField::Internal> slip2 = slipSquared();
    // The source's k/epsilon no shorter than at the wake's own k, betaP |U_r|^2 / betaD (the k
    // that the canopy sources alone hold): where k lags below it (the step solves epsilon before
    // k), the explicit source would otherwise outgrow the sink, C4 = C5, without bound.
    Foam::volScalarField::Internal wake(this->k_());
    if (betaD_.value() > 0)
    {
        wake = Foam::max(this->k_(), betaP_ * slip2() / betaD_);
    }
    return Foam::fvm::Su(Ceps4_ * betaP_ * K * slip2 * epsilon / wake, this->epsilon_) -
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
