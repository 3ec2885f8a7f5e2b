// k-epsilon with the canopy sources of the grains' drag (the porous bed, docs/coupling.md,
// "Turbulence inside the bed"): OpenFOAM's kEpsilon, as Debian builds it for the phase-weighted
// flow, with the drag of a plant canopy's elements replaced by the grains' drag. Selected in
// constant/turbulenceProperties:
//     RAS { RASModel canopyKEpsilon; turbulence on; canopyKEpsilonCoeffs { ... } }
//
// A canopy model's drag force per unit volume and density is Cd a |U| U; the grains' is
// K (U - u_p), with K [1/s] and K u_p the fields the grains put into the cells
// (WindFlow::dragCoefficient() and source()). With U_r = U - u_p the slip, the sources are
//     k:        K (betaP |U_r|^2 - betaD k)
//     epsilon:  K (Ceps4 betaP |U_r|^2 epsilon/k - Ceps5 betaD epsilon)
// the form of Green (1992), Liu et al. (1996) and Sanz (2003): the mean flow's work against the
// drag is turned into wake turbulence (betaP), and the drag short-circuits the cascade, removing
// k at the scale of the elements (betaD). The sinks are implicit (K dt is large inside a packed
// bed); the sources explicit.
//
// Usage (canopyKEpsilonCoeffs, besides kEpsilon's Cmu, C1, C2, sigmak, sigmaEps):
//     property  meaning                                   unit  default
//     betaP     fraction of the drag's work turned into k  -    1.0   (Sanz 2003)
//     betaD     short-circuit of the cascade               -    5.03  (Sanz 2003)
//     Ceps4     epsilon's source coefficient               -    0.78  (Sanz 2003)
//     Ceps5     epsilon's sink coefficient                 -    0.78  (Sanz 2003)
// Sanz (2003), Boundary-Layer Meteorol. 108, 191-197, derived the four from the standard model's
// constants and the canopy's measured k and mixing length; Katul et al. (2004), Boundary-Layer
// Meteorol. 113, 81-109, Table 1, list them beside Green's (1, 4, 1.5, 1.5) and Liu's
// (1, 4, 1.5, 0.6). They were made for leaves and stems; for a packed bed of grains they are a
// stated choice, not a measurement (docs/coupling.md).
#pragma once

#include "PhaseIncompressibleTurbulenceModel.H"
#include "kEpsilon.H"
#include "singlePhaseTransportModel.H"

namespace entrain
{

template <class BasicTurbulenceModel>
class CanopyKEpsilon : public Foam::RASModels::kEpsilon<BasicTurbulenceModel>
{
public:
    using alphaField = typename BasicTurbulenceModel::alphaField;
    using rhoField = typename BasicTurbulenceModel::rhoField;
    using transportModel = typename BasicTurbulenceModel::transportModel;

    using word = Foam::word; // (for TypeName)
    TypeName("canopyKEpsilon");

    CanopyKEpsilon(const alphaField& alpha, const rhoField& rho, const Foam::volVectorField& U,
                   const Foam::surfaceScalarField& alphaRhoPhi, const Foam::surfaceScalarField& phi,
                   const transportModel& transport,
                   const Foam::word& propertiesName = Foam::turbulenceModel::propertiesName,
                   const Foam::word& type = typeName);

    bool read() override;

    // The grains' drag coefficient K [1/s] and slip speed squared |U - u_p|^2 [m^2/s^2] per cell,
    // as the sources use them (public for the tests).
    const Foam::volScalarField::Internal& dragCoefficient() const;
    Foam::tmp<Foam::volScalarField::Internal> slipSquared() const;

protected:
    Foam::tmp<Foam::fvScalarMatrix> kSource() const override;
    Foam::tmp<Foam::fvScalarMatrix> epsilonSource() const override;

private:
    Foam::dimensionedScalar betaP_, betaD_, Ceps4_, Ceps5_;
};

// The flow of the porous bed uses it with this transport and phase model (WindFlow).
using PhaseCanopyKEpsilon =
    CanopyKEpsilon<Foam::PhaseIncompressibleTurbulenceModel<Foam::singlePhaseTransportModel>>;

} // namespace entrain
