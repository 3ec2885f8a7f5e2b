// Creation of a sediment bed as the paper does it (§2.6): grains placed at random without overlap
// in Lx x Ly (x Lz), settled under gravity until calm, grains above the cut height removed,
// settle-and-cut repeated; then the bed's figures (porosity, coordination, surface, zero plane)
// and the crust: the top CT diameters of the bed, with parallel bonds between touching grains.
//
// Usage (constant/demProperties, sub-dictionary "bed"; lengths in grain diameters d):
//   property              meaning                                               unit  default
//   grains                grains placed at random                               -     8000
//   length                Lx, periodic streamwise length                        d     320
//   height                Ly, height of the placement box (top wall)            d     480
//   width                 Lz, periodic spanwise width (3D only)                 d     8
//   cutHeight             H0, grains whose centres lie above are removed        d     12
//   cycles                settle-and-cut repetitions                            -     3
//   calmSpeed             settled when every grain is slower than this          m/s   1e-4
//   checkTime             simulated time between calm checks                    s     2e-4
//   quench                stop grains rolling alone on the floor when not calm  -     true
//   settleStiffnessScale  stiffness scale while settling (a shortcut; the bed is
//                         relaxed at the case's stiffness afterwards, docs/bed.md) -  1e-3
//   seed                  random seed of placement and diameters                -     1
#pragma once

#include "Simulation.H"

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>

namespace dem
{

struct GrainParameters
{
    double diameter = 200e-6;    // [m] d_p, Table 1
    double diameterSpread = 0.1; // [-] diameters uniform in d (1 +- spread/2); monodisperse 2D
                                 // packings crystallise (DESIGN §4)
    double density = 2650.0;     // [kg/m^3] rho_p, Table 1
    void validate(const std::string& prefix = "particles") const;
};

struct BedParameters
{
    long grains = 8000;
    double length = 320.0;   // [d]
    double height = 480.0;   // [d]
    double width = 8.0;      // [d] 3D only
    double cutHeight = 12.0; // [d] H0
    int cycles = 3;
    double calmSpeed = 1e-4;            // [m/s]
    double settleStiffnessScale = 1e-3; // [-]
    double timeStepFactor = 0.2;        // [-] of the stable limit while settling
    double maxSettleTime = 2.0;         // [s] simulated; a cycle that is not calm by then fails
    double checkTime = 2e-4;            // [s] simulated time between calm checks
    bool quench = true;                 // stop grains that roll alone on the floor
    std::uint64_t seed = 1;
    // [d] the grains whose bottom lies this far above the floor or less are held in place
    // (holdBottom) when a run loads the bed: a rough, fixed base that the bed above cannot slide
    // on as a whole. 0: none (the bed rests on the flat floor). Not part of the recipe: the bed
    // is made as before, and held as it is loaded.
    double fixedBottom = 0.0;
    void validate(const std::string& prefix = "bed") const;
};

struct CrustParameters
{
    double thickness = 0.0; // [D] CT = H / D (eq. 6)
    double strength = 0.0;  // [G] CS = F_phi / G (eq. 5)
    double bondGap = 0.01;  // [d] grains closer than this (surface to surface) are bonded
    // Also bond the crust's lowest grains to the sand grains they touch below the crust's base:
    // the crust is anchored to the soil. Without it, bonds join crust grains only and the crust
    // can slide over the sand as one sheet (docs/results.md).
    bool bondToSand = false;
    // Entrainment of a crust grain needs all its bonds broken (EntrainmentMonitor); without it a
    // grain counts as soon as its bottom rises above the surface, bonded or not.
    bool freeGrainsOnly = false;
    // Finite plates: the crust is cut by open cracks at x = k plateLength [d] (k = 0, 1, ...; the
    // periodic seam is one), crackWidth [d] wide, with its grains removed down to the crust's
    // base, so that each plate's edges face the wind. plateLength 0: one endless sheet (the
    // paper's). A bed length that is not a multiple of plateLength leaves a shorter last plate.
    double plateLength = 0.0;
    double crackWidth = 1.0;
    // [G] the strength of the crust-sand bonds of bondToSand (their radius from it as the crust's
    // from strength); 0: the crust's own strength.
    double baseStrength = 0.0;
    BondModel bond; // crust/bondModel and its coefficients
    void validate(const std::string& prefix = "crust") const;
    // The plate of a crust grain at x [d from the box's origin], given plateLength > 0.
    long plateOf(double x) const { return static_cast<long>(std::floor(x / plateLength)); }
};

// Figures of a settled bed (DESIGN §9, constant/bedSummary.json).
struct BedSummary
{
    long grains = 0;
    double porosity = 0.0;      // [-] 3D sense in 2D: 1 - sum(pi d^3/6) / (Lx H d)
    double coordination = 0.0;  // [-] mean contacts per grain (grain-grain)
    double surfaceHeight = 0.0; // [m] mean top (y + r) of the surface grains
    double zeroPlane = 0.0;     // [m] y0 = surfaceHeight - zeroPlaneDepth d
    long surfaceGrains = 0;
    long crustGrains = 0;
    long bonds = 0;
    long fixedGrains = 0;      // held in place (bed/fixedBottom)
    long plates = 0;           // crust plates (crust/plateLength; 1: an endless sheet)
    long crackGrains = 0;      // grains removed from the cracks between them
    double bondRadius = 0.0;   // [m]
    double maxSpeed = 0.0;     // [m/s]
    double creationTime = 0.0; // [s] wall time
};

// Progress of a long bed creation: cycle, simulated time, kinetic energy, max speed, grains.
struct SettleProgress
{
    int cycle;
    double time, kineticEnergy, maxSpeed;
    long grains;
};
using ProgressFn = std::function<void(const SettleProgress&)>;

template <int D> class BedBuilder
{
public:
    BedBuilder(const GrainParameters& grains, const BedParameters& bed, const ContactModel& contact,
               double stiffnessScale);

    // Runs the paper's procedure; the returned simulation holds the bed at the case's stiffness.
    Simulation<D> create(const ProgressFn& progress = {});

    // Box of the bed (x periodic, y walls at 0 and the placement height, z periodic in 3D).
    Box<D> box() const;

    // The settings that decide the grains create() returns, one "key value" line each in the
    // dictionary's spelling ("bed/cutHeight 12"; doubles in their shortest exact form). The bed
    // file records it, so that a bed made with other settings is recognised (BedFileInfo).
    // bed/maxSettleTime is not in it: it bounds a settle without changing a calm one.
    std::string recipe() const;

private:
    GrainParameters grains_;
    BedParameters bed_;
    ContactModel contact_;
    double stiffnessScale_;

    void place(Simulation<D>& sim, std::mt19937_64& rng) const;
    // Settles until calm; returns the simulated time it took.
    double settle(Simulation<D>& sim, int cycle, double fallTime, const ProgressFn& progress) const;
};

// The first key of two recipes (BedBuilder::recipe) whose values differ, with its value in each
// ("(none)" where a recipe lacks it); key is empty if they agree.
struct RecipeDifference
{
    std::string key, made, now;
};
RecipeDifference firstDifference(const std::string& made, const std::string& now);

// Figures of a bed; zeroPlaneDepth is p of H_bed = H0 - p d in the paper's notation, measured
// here from the mean top of the surface grains (docs/bed.md).
template <int D>
BedSummary summarise(const Simulation<D>& sim, double nominalDiameter, double zeroPlaneDepth);

// Marks the grains whose centres lie in the top CT d of the bed as crust and glues every pair of
// crust grains (with bondToSand, also every crust-sand pair, of radius from baseStrength) closer
// than bondGap d with a bond of radius r_b (from CS), strengths drawn uniformly per bond from the
// ranges, seeded. With plateLength, first removes the crust grains of the cracks (CrustParameters)
// and bonds no pair of two plates. Returns r_b; crackGrains (if given) gets the grains removed.
template <int D>
double installCrust(Simulation<D>& sim, const CrustParameters& crust, const GrainParameters& g,
                    double surfaceHeight, std::uint64_t seed, double gravity = 9.81,
                    long* crackGrains = nullptr);

// Holds in place (Simulation::fixGrain) every grain whose bottom (y - r) lies at most `depth` [m]
// above the floor: a rough base of grains that neither move nor let the bed above slide over a
// flat floor. Returns how many it holds (0 for depth 0).
template <int D> long holdBottom(Simulation<D>& sim, double depth);

// Uniform draw in [0, 1) from a 64-bit generator, the same on every platform.
inline double uniform01(std::mt19937_64& rng)
{
    return (rng() >> 11) * 0x1.0p-53;
}

} // namespace dem
