// Everything a case's constant/demProperties says, as plain structs: libdem's parameter structs for
// the grains, contacts, crust and bed, and the settings of the coupling layer (fluid, wind,
// coupling mode, numerics). Free of OpenFOAM types, so that application code and libdem-only
// helpers (BedSetup.H) can use it; DemDictionary.H fills it from the dictionary.
//
// Usage (constant/demProperties; the reference case cases/sandBed lists every key, and
// docs/caseDictionary.md says which are optional; lengths in grain diameters d where marked [d]):
//   key                      meaning                                            unit
//   dimension                2 (monolayer of spheres in x-y) or 3               -
//   particles { ... }        dem::GrainParameters (Bed.H)
//   contact { model linearSpringDashpot; linearSpringDashpotCoeffs { ... } }
//                            the contact law (dem/models/ContactModels.H)
//   crust { ...; seed; bondModel parallelBond; parallelBondCoeffs { ... } }
//                            dem::CrustParameters (Bed.H) and the bond law (models/BondModels.H);
//                            normalStrength and shearStrength are (min max) or one number
//   bed { ... }              dem::BedParameters (Bed.H)
//   fluid { density; kinematicViscosity; }                                      kg/m^3, m^2/s
//   wind { uStar; kappa; roughness; zeroPlaneDepth; dragModel schillerNaumann;
//          turbulence none; profile logLaw|dragPartition; exposureInterval;
//          liftModel none|saffmanMei (optional, none); }
//                                                  m/s, -, [d], [d], -, -, -, DEM steps
// A model's coefficients sit in <model>Coeffs; in the flat layout of earlier versions they sit
// in the model's dictionary itself (contact/friction), which still reads (OpenFOAM's
// optionalSubDict convention); giving a coefficient in both places is an error.
//   coupling { mode prescribed|oneWay|twoWay; }   the other keys only with oneWay/twoWay:
//            { interval; spinUpTime; initialFlow logLaw|fields|spinUp; channelHeight;
//              maxCourant (optional); bed wall|porous (optional, wall); bedDepth; kernelWidth;
//              kernelHeight (optional, 0.5); }
//                                      bedDepth, kernelWidth, kernelHeight [d] only with porous
//                                                        DEM steps, s, -, [d] above the zero plane
//   numerics { stiffnessScale; timeStepFactor; skin; sleeping;                 -, -, [d], on/off
//              sleepingCoeffs { speed; forceTolerance; checkInterval; quietChecks; }
//              sortInterval (optional, 0: off); }                  [list rebuilds]
//              (sleepingCoeffs required when sleeping is on)     [m/s], [m g], [steps], -
//   bombardment { massFlux; height; speed; angle; heightRange; startTime; splashTime;
//                 splashRadius; sampleInterval; seed; }   optional: the sand supply (SandSupply.H)
#pragma once

#include "Bed.H"
#include "SandSupply.H"
#include "models/ContactModels.H"
#include "models/DragModels.H"
#include "models/LiftModels.H"
#include "models/TurbulenceModels.H"
#include "models/WindProfiles.H"

#include <cstdint>

namespace entrain
{

struct FluidSettings
{
    double density = 1.225;             // [kg/m^3] rho_f, Table 1 of the paper
    double kinematicViscosity = 1.5e-5; // [m^2/s] nu, Table 1 (its unit there is a typo)
};

struct WindSettings
{
    double uStar = 0.1;              // [m/s] friction velocity u*
    double kappa = 0.4;              // [-] von Karman constant
    double roughness = 1.0 / 30.0;   // [d] z0 = d/30
    double zeroPlaneDepth = 0.5;     // [d] p: y0 = surface height - p d (dem::summarise)
    dem::DragModel dragModel;        // wind/dragModel (schillerNaumann: paper eq. 3-4)
    dem::TurbulenceModel turbulence; // wind/turbulence (none: the mean wind)
    dem::WindProfile profile;        // wind/profile (logLaw: the paper's; prescribed wind only)
    dem::LiftModel lift;             // wind/liftModel (none: the drag alone)
    int exposureInterval = 10;       // [DEM steps] between recomputations of the exposed grains
};

// How the wind reaches the grains (DESIGN §5).
enum class CouplingMode
{
    prescribed, // analytic log-law, no fluid
    oneWay,     // OpenFOAM flow drives the grains, no feedback
    twoWay      // and the grains' drag returns to the fluid
};

// The coupled modes' settings (DESIGN §5; docs/coupling.md).
struct CouplingSettings
{
    CouplingMode mode = CouplingMode::prescribed;
    int interval = 0;        // [DEM steps] per fluid step; 0: from the two time steps
    double spinUpTime = 0.0; // [s] the flow alone, grains held, before they are released
    // initialFlow: the flow's start. logLaw: the log law of a rough wall; fields: the start
    // time's fields; spinUp: the flow an earlier run spun up (constant/spinUp/), scaled to u*.
    enum class InitialFlow
    {
        logLaw,
        fields,
        spinUp
    } initialFlow = InitialFlow::logLaw;
    double channelHeight = 120; // [d] the wind's channel above the zero plane (bedGeometry)
    // The largest Courant number of the flow a run may start with: the channel's flow ran at
    // 3.1 and diverged at 6 (docs/coupling.md, "The fluid step").
    double maxCourant = 4.0;
    // bed: wall, the bed as the flow's rough bottom wall at the zero plane (the first generation);
    // porous, the bed inside the flow (docs/coupling.md, "The porous bed"): the mesh starts at a
    // smooth wall bedDepth d below the bed's surface, the grains' volume fraction and drag are
    // spread over the cells: across the bed over the cells a sphere of radius r + kernelHeight d
    // about the grain spans, then along it by a kernel of width kernelWidth d.
    enum class Bed
    {
        wall,
        porous
    } bed = Bed::wall;
    double bedDepth = 4.0;    // [d] porous: the mesh's bottom below the bed's surface
    double kernelWidth = 1.0; // [d] porous: the kernel's width b along the bed (its std deviation)
    // [d] porous: across the bed, each grain's volume and drag are spread over the cells as the
    // volume of a sphere of radius r + kernelHeight d about its centre (compact). d/2 keeps a row
    // of grains in cells of d/2 below the densest packing (docs/coupling.md).
    double kernelHeight = 0.5;
    bool porous() const { return bed == Bed::porous; }
    bool coupled() const { return mode != CouplingMode::prescribed; }
    bool twoWay() const { return mode == CouplingMode::twoWay; }
};

struct NumericsSettings
{
    double stiffnessScale = 1.0; // [-] kn and ks multiplied by this (a speed knob)
    double timeStepFactor = 0.2; // [-] DEM time step as a fraction of the stable limit
    double skin = 0.1;           // [d] Verlet skin, in smallest grain diameters
    int slabsAlongZ = 1;         // parallel runs, 3D: the ranks' grid has this many rows along z
    bool balanceSlabs = false;   // parallel runs: slab borders along x at equal grain counts
    int sortInterval = 0;        // [list rebuilds] the grains' spatial sort (0: off; serial only)
    dem::SleepSettings sleeping; // numerics/sleeping and numerics/sleepingCoeffs (off by default)
};

struct CaseSettings
{
    int dimension = 2; // 2 or 3
    dem::GrainParameters particles;
    dem::ContactModel contact; // contact/model and its coefficients
    dem::CrustParameters crust;
    std::uint64_t crustSeed = 1; // crust/seed: draws of the bond strengths
    dem::BedParameters bed;
    FluidSettings fluid;
    WindSettings wind;
    CouplingSettings coupling;
    NumericsSettings numerics;
    // bombardment (optional): the upwind sand supply of dem/SandSupply.H, on when present
    bool bombarded = false;
    dem::SupplySettings supply;

    // [m] the smallest diameter of the spread, d (1 - spread/2)
    double smallestDiameter() const
    {
        return particles.diameter * (1.0 - 0.5 * particles.diameterSpread);
    }
    // [m] the Verlet skin of the engine: numerics/skin times the smallest diameter
    double skinLength() const { return numerics.skin * smallestDiameter(); }
    // [m] z0 of the log-law
    double roughnessLength() const { return wind.roughness * particles.diameter; }
    // true when the case has a crust (CT > 0 and CS > 0, paper eq. 5-6)
    bool hasCrust() const { return crust.thickness > 0.0 && crust.strength > 0.0; }
};

// Every value of the enums, and their dictionary spelling (as written in demProperties).
constexpr CouplingMode couplingModes[] = {CouplingMode::prescribed, CouplingMode::oneWay,
                                          CouplingMode::twoWay};
const char* name(CouplingMode mode);

} // namespace entrain
