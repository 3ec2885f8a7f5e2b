// Wind profile logLaw: every grain that feels the wind feels the paper's log law (eq. 11) at its
// centre, u(y) = u*/kappa ln((y - y0)/z0). The default of wind/profile and the paper's model: the
// exposed grains of a bed then take far more momentum than the air carries (docs/entrainment.md,
// "The drag-partition wind"). No coefficients.
#pragma once

#include "models/Coefficients.H"

#include <string>
#include <utility>
#include <vector>

namespace dem
{

class LogLaw
{
public:
    static constexpr const char* typeName = "logLaw";
    // The bed grains' wind is the log law itself: no factor to solve for.
    static constexpr bool partitioned = false;

    static LogLaw read(const Coefficients&) { return {}; }
    static std::vector<std::string> keys() { return {}; }
    std::vector<std::pair<std::string, double>> coefficientList() const { return {}; }
};

} // namespace dem
