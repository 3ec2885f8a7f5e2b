// Turbulence model none: the grains feel the mean wind only (the log law, or the solved flow's
// mean velocity). The slot for the velocity fluctuations of gusts (DESIGN §5c): a model adds
// fluctuation(...) to the wind at a grain; `active` false lets the drag loop skip the call.
#pragma once

#include "Space.H"
#include "models/Coefficients.H"

#include <string>
#include <utility>
#include <vector>

namespace dem
{

class NoTurbulence
{
public:
    static constexpr const char* typeName = "none";
    static constexpr bool active = false;

    static NoTurbulence read(const Coefficients&) { return {}; }
    static std::vector<std::string> keys() { return {}; }
    std::vector<std::pair<std::string, double>> coefficientList() const { return {}; }

    // [m/s] the fluctuating velocity at grain i of the given position at time t: none.
    template <int D> Vec<D> fluctuation(std::size_t, const Vec<D>&, double) const
    {
        return Vec<D>::Zero();
    }
};

} // namespace dem
