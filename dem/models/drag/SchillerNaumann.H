// Drag model schillerNaumann: Stokes drag with the Schiller–Naumann correction (paper eq. 3–4),
//   F = m (u_f - u_p) / T_p f(Re),  f = 1 for Re < 1, 1 + 0.15 Re^0.687 otherwise,
//   Re = d |u_f - u_p| / nu,  T_p = rho_p d^2 / (18 rho_f nu).
// No coefficients (schillerNaumannCoeffs may be absent or empty).
#pragma once

#include "Wind.H"
#include "models/Coefficients.H"

#include <string>
#include <utility>
#include <vector>

namespace dem
{

class SchillerNaumann
{
public:
    static constexpr const char* typeName = "schillerNaumann";

    static SchillerNaumann read(const Coefficients&) { return {}; }
    static std::vector<std::string> keys() { return {}; }
    std::vector<std::pair<std::string, double>> coefficientList() const { return {}; }

    // [-] the drag over Stokes drag at grain Reynolds number re (of the slip, d |u_f - u_p| / nu);
    // an isolated grain's law: the fluid fraction around the grain does not enter.
    double correction(double re, double fluidFraction = 1.0) const
    {
        (void)fluidFraction;
        return drag::schillerNaumann(re);
    }
};

} // namespace dem
