// The wind above the bed as a solved flow (DESIGN §5): an incompressible PIMPLE solver written
// with OpenFOAM's library. The case supplies the mesh (constant/polyMesh, a channel from the zero
// plane to the top), the fields of the start time (0/U, 0/p and those of the turbulence model),
// constant/transportProperties, constant/turbulenceProperties, system/fvSchemes, system/fvSolution
// (a PIMPLE dictionary) and optionally fvOptions, all as users know them from OpenFOAM's solvers.
//
// Each step solves
//     dU/dt + div(phi U) - div(nuEff dev2(grad U)) = -grad p + f + s + fvOptions
// with f = u*^2/h x the streamwise body force that drives the channel (the bed shear stress is
// then rho u*^2 in equilibrium) and s [m/s^2] the explicit momentum source the caller sets (the
// reaction of the grains' drag in two-way coupling).
//
// The porous bed (porous = true; docs/coupling.md, "The porous bed") solves the volume-averaged
// equations of a fluid of fraction alpha (alpha, set by the caller from the grains) in the
// form of Anderson & Jackson's model B, in which the fluid keeps the whole pressure gradient and
// the grains receive the whole fluid force (their drag law gives it):
//     d(alpha)/dt + div(alpha U) = 0
//     d(alpha U)/dt + div(alpha phi U) - div(alpha nuEff dev2(grad U)) = -grad p + alpha f
//                                                                       - K (U - u_p)
// with k-epsilon weighted by alpha (OpenFOAM's PhaseIncompressibleTurbulenceModel, as Debian builds
// it for DPMFoam), plain or with the grains' canopy sources (canopyKEpsilon, CanopyKEpsilon.H). K
// [1/s] is the grains' drag coefficient per unit volume and fluid density and K u_p their
// drag-weighted velocity (dragCoefficient() and source(), both set by the caller from the grains,
// spread by the kernel): the drag is implicit in the cell's own velocity, as in the CFD-DEM codes
// of sediment (CFDEMcoupling's Ksl, SediFoam), so that it damps every mode of the flow at any K dt
// and cell size. What the flow felt in a step, K (U - u_p) with the step's new U (grainDrag(),
// after each step), differs from the impulses the grains received with the velocity of the step's
// start at their centres: the balance is measured, not exact (docs/coupling.md, "The porous bed").
#pragma once

#include "PhaseIncompressibleTurbulenceModel.H"
#include "autoPtr.H"
#include "fvMesh.H"
#include "fvOptions.H"
#include "pimpleControl.H"
#include "singlePhaseTransportModel.H"
#include "surfaceFields.H"
#include "turbulentTransportModel.H"
#include "volFields.H"

namespace entrain
{

class WindFlow
{
public:
    // Reads the mesh and fields of runTime's current time. porous: the volume-averaged equations
    // of the porous bed (above).
    explicit WindFlow(Foam::Time& runTime, bool porous = false);
    ~WindFlow();
    WindFlow(const WindFlow&) = delete;
    WindFlow& operator=(const WindFlow&) = delete;

    Foam::fvMesh& mesh() { return mesh_; }
    const Foam::fvMesh& mesh() const { return mesh_; }
    const Foam::volVectorField& U() const { return U_; }
    // [m/s^2] the explicit source s, zero until set; the caller fills its internal field (the
    // porous bed: K u_p).
    Foam::volVectorField& source() { return source_; }

    // The porous bed (porous() only): the fluid fraction alpha and the drag coefficient K [1/s]
    // that the caller sets before each step; after it, the drag the flow felt, K (U - u_p)
    // [m/s^2] per cell (per unit volume and density).
    bool porous() const { return alpha_.valid(); }
    Foam::volScalarField& fluidFraction() { return *alpha_; }
    const Foam::volScalarField& fluidFraction() const { return *alpha_; }
    Foam::volScalarField& dragCoefficient() { return *dragCoefficient_; }
    const Foam::volVectorField& grainDrag() const { return *grainDrag_; }
    // Whether the porous bed's k-epsilon has the grains' canopy sources (canopyKEpsilon in
    // constant/turbulenceProperties; CanopyKEpsilon.H).
    bool canopySources() const;
    // [m^3] the fluid's volume, sum of alpha V over the cells (all ranks)
    double fluidVolume() const;

    // The bottom wall (the bed, at the zero plane) and the channel's extent.
    const Foam::fvPatch& bed() const { return mesh_.boundary()[bedPatch_]; }
    double bottom() const { return bottom_; } // [m] y of the bed wall (the zero plane)
    double top() const { return top_; }       // [m] y of the channel's top
    double height() const { return top_ - bottom_; }

    // [m/s^2] the streamwise body force f.
    void setBodyForce(double f);
    double bodyForce() const { return bodyForce_; }

    // Sets U and the turbulence fields to the log law over the bed, u*/kappa ln((y-y0)/z0) with
    // k = u*^2/sqrt(Cmu), epsilon = u*^3/(kappa (y-y0+z0)), omega = epsilon/(Cmu k), nut from
    // them: the equilibrium of a rough wall, which makes the spin-up short.
    // zeroPlane [m]: y0 of the law, the bottom wall unless given (the porous bed's is inside it;
    // the air below it starts still).
    void setLogLaw(double uStar, double kappa, double z0, double zeroPlane);
    void setLogLaw(double uStar, double kappa, double z0) { setLogLaw(uStar, kappa, z0, bottom_); }

    // Advances one time step (the caller has advanced runTime) with nOuterCorrectors PIMPLE
    // iterations of momentum predictor, pressure correctors and turbulence update.
    void solve();

    // The largest Courant number of the cells at the current time step.
    double courantNumber() const;

    // [m^2/s^2] the plan average of the kinematic shear stress on the bed wall (nuEff dU/dn).
    double bedShearStress() const;
    // The flow's fields (U, p, phi and the turbulence model's) into <case>/constant/folder, and
    // back from it multiplied as scale() does by r: a spun-up flow kept for later runs.
    void save(const Foam::word& folder) const;
    void load(const Foam::word& folder, double r);

    // Scales the flow as a rough-wall flow scales with u*: U, phi by r, p and k by r^2, epsilon
    // by r^3, omega and nut by r (a flow spun up at one u* starts the next trial near steady).
    void scale(double r);

private:
    Foam::fvMesh mesh_;
    Foam::pimpleControl pimple_;
    Foam::volScalarField p_;
    Foam::volVectorField U_;
    Foam::surfaceScalarField phi_;
    Foam::volVectorField source_;
    Foam::label pRefCell_ = 0;
    Foam::scalar pRefValue_ = 0;
    Foam::autoPtr<Foam::singlePhaseTransportModel> laminarTransport_;
    Foam::autoPtr<Foam::incompressible::turbulenceModel> turbulence_;
    // The porous bed's fields and turbulence model (null for the wall bed).
    Foam::autoPtr<Foam::volScalarField> alpha_;
    Foam::autoPtr<Foam::surfaceScalarField> alphaPhi_;
    Foam::autoPtr<Foam::volScalarField> dragCoefficient_;
    Foam::autoPtr<Foam::volVectorField> grainDrag_;
    using PhaseTurbulence =
        Foam::PhaseIncompressibleTurbulenceModel<Foam::singlePhaseTransportModel>;
    Foam::autoPtr<PhaseTurbulence> phaseTurbulence_;
    Foam::fv::options& fvOptions_;
    Foam::label bedPatch_ = -1;
    double bottom_ = 0, top_ = 0;
    double bodyForce_ = 0;

    void correctPressure(Foam::fvVectorMatrix& UEqn);
    template <class MakeEquation, class CorrectPressure, class Turbulence>
    void pimpleLoop(MakeEquation&& makeEquation, CorrectPressure&& correctPressure,
                    Turbulence& turbulence);
    void solvePorous();
    void correctPorousPressure(Foam::fvVectorMatrix& UEqn);
    Foam::tmp<Foam::volScalarField> nuEff() const;
    void validateTurbulence();
};

} // namespace entrain
