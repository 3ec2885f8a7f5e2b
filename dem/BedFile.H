// The bed file (constant/bed.dat): a binary, versioned snapshot of a simulation's state — grains
// (position, velocity, spin, force, torque, radius, density, group, id), contact and wall spring
// history, bonds (their forces and drawn strengths), the box, the time — and how the bed was made
// (nominal diameter, density, seed, and from version 2 the builder's whole recipe), so that a bed
// made for another case is recognised. Written to a temporary name and renamed; checked on read
// (magic, version, dimension, sizes, checksum), with a clear error for a truncated, foreign or
// corrupted file.
#pragma once

#include "Simulation.H"

#include <cstdint>
#include <string>

namespace dem
{

struct BedFileInfo
{
    int dimension = 2;
    double nominalDiameter = 0.0; // [m]
    double density = 0.0;         // [kg/m^3]
    std::uint64_t seed = 0;
    long grains = 0;
    long bonds = 0;
    // BedBuilder::recipe of the settings the bed was made from; empty in a version-1 file, which
    // did not record it, and where the bed was not made by a BedBuilder.
    std::string recipe;
};

class BedFileError : public std::runtime_error
{
public:
    BedFileError(const std::string& path, const std::string& what)
        : std::runtime_error(path + ": " + what)
    {
    }
};

// Written: 3 (2: the header holds the recipe; 3: the bond law's stiffness choice). Read: 1 to 3.
constexpr std::uint32_t bedFileVersion = 3;

template <int D>
void writeBed(const std::string& path, const Simulation<D>& sim, const BedFileInfo& info);

// Reads the header only (to check a bed against a case before loading it).
BedFileInfo readBedInfo(const std::string& path);

// Reads a bed into a new simulation built with the given contact parameters and settings (the
// box comes from the file). Throws BedFileError.
template <int D>
Simulation<D> readBed(const std::string& path, const ContactModel& contact,
                      const EngineSettings<D>& settings, BedFileInfo* info = nullptr);

} // namespace dem
