// Writers of one run's results (DESIGN §9): postProcessing/entrainment/takeoff.csv, one row per
// entrained grain, and summary.json. Both are written to a temporary name and renamed.
#pragma once

#include "Entrainment.H"

#include <array>
#include <string>

namespace entrain
{

struct RunFigures
{
    double uStar = 0.0;         // [m/s]
    double simulatedTime = 0.0; // [s] of the run (from the wind's start)
    double wallTime = 0.0;      // [s]
    double cpuTime = 0.0;       // [s] this process's CPU time over the same span (the rank's
                                // largest): what the machine's load does not change
    std::size_t bondsBroken = 0;
    std::array<std::size_t, 5> bondsBrokenBy{}; // by dem::BondFailure (none, tension, ...)
    // The bed's downwind motion (dem::BedMotion): mean travel [m] over the run and mean velocity
    // [m/s] at its end of the crust's grains and of the sand's grains not held; NaN without any.
    double crustTravel = 0.0, sandTravel = 0.0, crustSpeed = 0.0, sandSpeed = 0.0;
    long grains = 0;
    long crustGrains = 0;
    long bonds = 0;
    double timeStep = 0.0;       // [s] DEM
    double stiffnessScale = 1.0; // [-]
    double surfaceHeight = 0.0;  // [m]
    double zeroPlane = 0.0;      // [m]
    int dimension = 2;
    bool stoppedEarly = false; // -stopAfter reached before endTime
    // The prescribed wind (written when windProfile is not empty): wind/profile, and with
    // dragPartition the factor s of the exposed bed grains' wind at the first and the last
    // exposure update and the log law's own drag on them over rho u*^2 A at the first.
    std::string windProfile;
    std::string liftModel;  // wind/liftModel, written when it is not none
    std::string turbulence; // wind/turbulence, written with gustSeed when it is not none
    double gustSeed = 0.0;
    double wallTimeGusts = 0.0; // [s] spent sampling the gusts (the slowest rank's)
    bool partitioned = false;
    double grainShare = 1.0;           // [-]
    double partitionFactorStart = 1.0; // [-]
    double partitionFactorEnd = 1.0;   // [-]
    double logLawDragRatioStart = 0.0; // [-]
    // The coupled modes (written when coupling is not "prescribed"):
    std::string coupling = "prescribed";
    int couplingInterval = 0;       // DEM steps per fluid step
    double fluidTimeStep = 0.0;     // [s]
    double spinUpTime = 0.0;        // [s] of flow alone before the release
    double bedShearRatio = 0.0;     // bed shear stress / (rho u*^2) at the release
    double momentumImbalance = 0.0; // largest |J_grains + J_fluid| / sum |J_i| of a step
    double wallTimeDem = 0.0;       // [s]
    double wallTimeFluid = 0.0;     // [s]
    double wallTimeExchange = 0.0;  // [s]
    // The porous bed (written when porousBed is true):
    bool porousBed = false;
    double grainShearRatio = 0.0;      // summed streamwise drag / (rho u*^2 A) at the release
    double largestSolidFraction = 0.0; // of a cell, at the release
    double roughnessLength = 0.0;      // [m] z0 of the log law fitted over the bed at the release
    double displacementHeight = 0.0;   // [m] its zero plane y0
};

template <int D>
void writeTakeoffCsv(const std::string& path, const std::vector<dem::TakeoffEvent<D>>& events);

// Reads back a file written by writeTakeoffCsv (a restart's events so far); throws
// std::runtime_error for a malformed file.
template <int D> std::vector<dem::TakeoffEvent<D>> readTakeoffCsv(const std::string& path);

// postProcessing/bonds/broken.csv: one row per broken bond, in the order they broke:
// time,i,j,mode,x,y,z,depth,crackDistance with depth the midpoint's depth below the surface [d]
// and crackDistance its distance along x to the nearest crack of crust/plateLength [d] (empty
// for an endless crust).
template <int D>
void writeBondBreaksCsv(const std::string& path, const std::vector<dem::BondBreak<D>>& breaks,
                        double surfaceHeight, double diameter, double plateLength);
// Reads back a file written by writeBondBreaksCsv (a restart's breaks so far).
template <int D> std::vector<dem::BondBreak<D>> readBondBreaksCsv(const std::string& path);

template <int D>
void writeRunSummary(const std::string& path, const std::vector<dem::TakeoffEvent<D>>& events,
                     const RunFigures& f);

} // namespace entrain
