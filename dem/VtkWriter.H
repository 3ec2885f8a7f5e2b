// ParaView output of the grains and the bonds: VTK XML PolyData files (.vtp, ASCII) and a .pvd
// series that lists them by time, so that ParaView opens the whole run as one time series.
//   grains: points at the centres, with radius, velocity, angularVelocity, group (0 sand,
//           1 crust), exposed (visible share), entrained (0 in the bed, 1 airborne, 2 landed:
//           dem::Flight), id, rank (the MPI rank that owns the grain)
//   bonds:  one line per intact bond, with force (on the first grain) [N], sigmaRatio =
//   sigma/sigma_c,
//           tauRatio = tau/tau_c; broken bonds leave the series at the step they break
#pragma once

#include "Simulation.H"

#include <string>
#include <utility>
#include <vector>

namespace dem
{

// rank: the owner of each grain (empty: rank 0 for all).
template <int D>
void writeGrainsVtp(const std::string& path, const Simulation<D>& sim,
                    const std::vector<int>& rank = {});

template <int D> void writeBondsVtp(const std::string& path, const Simulation<D>& sim);

// A .pvd collection: each add() appends (time, file) and rewrites the .pvd (temporary name, then
// renamed), so that the series on disk is always complete.
class PvdSeries
{
public:
    explicit PvdSeries(std::string path) : path_(std::move(path)) {}
    // file: relative to the .pvd's folder
    void add(double time, const std::string& file);
    const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }

private:
    std::string path_;
    std::vector<std::pair<double, std::string>> entries_;
};

} // namespace dem
