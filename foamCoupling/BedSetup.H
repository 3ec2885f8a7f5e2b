// From a case's settings to its bed: create the sand bed (paper §2.6) and save it, or load the one
// a case already has, then install the case's crust on it and sum the bed up. createBed and
// entrainFoam go through the same functions, so the bed a run starts from is the one createBed
// described in constant/bedSummary.json. Plain libdem, no OpenFOAM: the applications report the
// exceptions (dem::InputError, dem::NumericalError, dem::BedFileError) in OpenFOAM's way.
//
// constant/bed.dat holds the *sand* bed only; the crust (crust/thickness, crust/strength, ...) is
// installed each time a bed is loaded, so one bed serves every crust of a study.
#pragma once

#include "BedFile.H"
#include "CaseSettings.H"

#include <string>

namespace entrain
{

// The engine settings of a case: gravity, numerics/stiffnessScale, and the Verlet skin
// numerics/skin times the smallest diameter.
template <int D> dem::EngineSettings<D> engineSettings(const CaseSettings& s);

// The facts a bed file made for this case records (dimension, nominal diameter, density, seed,
// and the recipe: every setting the bed builder's grains depend on, dem::BedBuilder::recipe).
dem::BedFileInfo bedFileInfo(const CaseSettings& s);

// Why a bed file's header does not fit the case, naming the demProperties key and both values
// ("" if it fits). A version-1 file records no recipe: for it only the dimension, diameter,
// density, seed and (loadSandBed) box are checked.
std::string bedMismatch(const dem::BedFileInfo& file, const CaseSettings& s);

// Creates the case's sand bed (random placement, settle, cut, repeat; dem::BedBuilder).
template <int D>
dem::Simulation<D> createSandBed(const CaseSettings& s, const dem::ProgressFn& progress = {});

// Writes a sand bed to path (a temporary name, then renamed), with the neighbour list refreshed so
// that a run loaded from the file repeats one continued from sim.
template <int D>
void saveSandBed(const std::string& path, dem::Simulation<D>& sim, const CaseSettings& s);

// Reads the sand bed of a case. Throws dem::BedFileError if the file is unreadable or was made for
// another case (header or box size differ; the message says to run createBed -rebuild).
template <int D> dem::Simulation<D> loadSandBed(const std::string& path, const CaseSettings& s);

// Sums up the sand bed (surface, zero plane from wind/zeroPlaneDepth, porosity, ...), then
// installs the case's crust on it (dem::installCrust with that surface height and crust/seed),
// holds its base (dem::holdBottom, bed/fixedBottom) and returns the figures of the crusted bed.
template <int D> dem::BedSummary installCaseCrust(dem::Simulation<D>& sim, const CaseSettings& s);

// Writes constant/bedSummary.json (DESIGN §9): the summary's figures plus the case's dimension,
// diameter, crust thickness and strength; SI units, lengths in m. A creationTime that is not
// finite (a re-used bed of unknown age) is written as null. Temporary name, then renamed.
template <int D>
void writeBedSummary(const std::string& path, const dem::BedSummary& summary, const CaseSettings& s,
                     const dem::Simulation<D>& sim);

// Writes constant/bedGeometry, the bed's extent as an OpenFOAM dictionary that a coupled case's
// system/blockMeshDict includes to make the wind's channel: length (x), width (z: the 3D bed's
// spanwise length, or one diameter, the monolayer's depth, in 2D), zeroPlane (y0, the bed wall),
// top (the box's height), diameter and z0 (the roughness length) in m, and kappa: what the case's
// blockMeshDict and its bed wall's nutkAtmRoughWallFunction (0/nut) read; in the coupled modes
// also channelTop, coupling/channelHeight diameters above the zero plane: the wind's top.
template <int D>
void writeBedGeometry(const std::string& path, const dem::BedSummary& summary,
                      const CaseSettings& s, const dem::Simulation<D>& sim);

// The creationTime of an earlier bedSummary.json written by writeBedSummary; NaN if there is none.
double previousCreationTime(const std::string& path);

} // namespace entrain
