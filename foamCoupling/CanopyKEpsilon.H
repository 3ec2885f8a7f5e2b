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
// (in the epsilon source, k no less than betaP |U_r|^2 / betaD, the k of the canopy sources'
// balance: the step solves epsilon before k, and where k lags below that balance the explicit
// source, Ceps4 = Ceps5, would outgrow the implicit sink without bound; measured: the porous bed
// diverged within 3 ms at u* = 1.5 m/s without it), in
// the form of Green (1992), Liu et al. (1996) and Sanz (2003): the mean flow's work against the
// drag is turned into wake turbulence (betaP), and the drag short-circuits the cascade, removing
// k at the scale of the elements (betaD). The sinks are implicit (K dt is large inside a packed
// bed); the sources explicit.
//
// The length scale above the bed (limitLengthScale on): a wall function tells k-epsilon that its
// eddies cannot be larger than kappa times the distance to the wall; the porous bed has no wall
// at its surface, and without one the model's length scale k^(3/2)/epsilon stays tens of d at
// the surface (k diffuses down from the log layer, nothing raises epsilon there; measured:
// docs/coupling.md); inside the bed the sources hold k at betaP |U_r|^2 / betaD while epsilon
// decays, so that k^2/epsilon grows without bound (measured: the flow diverged within 3 ms at
// u* = 1.5 m/s). After each update, epsilon is raised where needed to
//     epsilon >= Cmu^(3/4) k^(3/2) / (kappa (max(y - y_s, 0) + l_p))
// above the surface the log layer's own relation (the one the wall functions impose in their
// cells), with y_s the bed's surface as the grains make it: the height where the plan-averaged
// solid fraction falls to half the bed's (its largest over the heights); Prandtl's bound of the
// mixing length by kappa times the distance to the surface, as the aeolian grain-fluid models
// bound theirs (Carneiro, Pahtz & Herrmann 2011; Duran, Andreotti & Claudin 2012). Inside the bed
// the eddies are bounded by the pores: l_p = sqrt(nu / K_b), Brinkman's screening length of the
// bed's interior (K_b the largest plan-averaged drag coefficient of a level; 0.1 d for 200 um
// sand), the depth over which a porous medium stops a viscous flow (Brinkman 1947).
//
// Usage (canopyKEpsilonCoeffs, besides kEpsilon's Cmu, C1, C2, sigmak, sigmaEps):
//     property  meaning                                   unit  default
//     betaP     fraction of the drag's work turned into k  -    1.0   (Sanz 2003)
//     betaD     short-circuit of the cascade               -    5.1   (Sanz 2003)
//     Ceps4     epsilon's source coefficient               -    0.9   (Sanz 2003)
//     Ceps5     epsilon's sink coefficient                 -    0.9   (Sanz 2003)
//     limitLengthScale  epsilon raised to the log layer's    -    on
//                       bound above the bed's surface
//     kappa     von Karman's constant of the bound          -    0.41
// Sanz (2003), Boundary-Layer Meteorol. 108, 191-197, derived the four from the standard model's
// constants and the canopy's measured k and mixing length; they are used as Katul et al. (2004),
// Boundary-Layer Meteorol. 113, 81-109, list them, and as Viana Parente Lopes, Palma & Silva
// Lopes (2021), J. Fluid Mech. 910, A1, Table 1, tabulate them beside Green's (1992) 1, 4, 1.5,
// 1.5. They were made for leaves and stems; for a packed bed of grains they are a
// stated choice, not a measurement (docs/coupling.md).
#pragma once

#include "PhaseIncompressibleTurbulenceModel.H"
#include "Switch.H"
#include "kEpsilon.H"
#include "singlePhaseTransportModel.H"

#include <vector>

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
    void correct() override;

    // [m] the bed's surface y_s of the last correct() (the plan-averaged solid fraction's
    // half-way height; the mesh's bottom when there are no grains) and the pores' length l_p.
    double surfaceHeight() const { return surfaceHeight_; }
    double poreScale() const { return poreScale_; }

    // The grains' drag coefficient K [1/s] and slip speed squared |U - u_p|^2 [m^2/s^2] per cell,
    // as the sources use them (public for the tests).
    const Foam::volScalarField::Internal& dragCoefficient() const;
    Foam::tmp<Foam::volScalarField::Internal> slipSquared() const;

protected:
    Foam::tmp<Foam::fvScalarMatrix> kSource() const override;
    Foam::tmp<Foam::fvScalarMatrix> epsilonSource() const override;

private:
    Foam::dimensionedScalar betaP_, betaD_, Ceps4_, Ceps5_, kappa_;
    Foam::Switch limitLengthScale_;
    double surfaceHeight_ = 0.0;
    double poreScale_ = 0.0; // [m] sqrt(nu / K) of the bed's interior
    // the cells' heights (the levels of the channel's layers) and each cell's level
    std::vector<double> levels_;
    std::vector<int> level_;

    void findBed();
};

// The flow of the porous bed uses it with this transport and phase model (WindFlow).
using PhaseCanopyKEpsilon =
    CanopyKEpsilon<Foam::PhaseIncompressibleTurbulenceModel<Foam::singlePhaseTransportModel>>;

} // namespace entrain
