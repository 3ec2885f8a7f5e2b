// Drag model gidaspow: Ergun's packed-bed drag below a fluid fraction of 0.8 and Wen & Yu's above
// (Gidaspow 1994, "Multiphase Flow and Fluidization", Academic Press, ch. 5), for the porous bed.
// The momentum exchange coefficient beta [kg/(m^3 s)], drag per unit volume beta (u_f - u_p):
//   eps < 0.8:  beta = 150 (1 - eps)^2 mu / (eps d^2) + 1.75 (1 - eps) rho_f |u_f - u_p| / d
//   eps >= 0.8: beta = 3/4 C_d eps (1 - eps) rho_f |u_f - u_p| eps^-2.65 / d,
//               C_d = 24 / Re_p (1 + 0.15 Re_p^0.687) (Re_p < 1000, 0.44 above), Re_p = eps Re
// beta is model A's (Anderson & Jackson); the porous bed solves model B, in which the grain's total
// fluid force is beta V_p / ((1 - eps) eps) (u_f - u_p) (Zhou et al. 2010, J. Fluid Mech. 661).
// Over Stokes drag 3 pi mu d (u_f - u_p), with Re = d |u_f - u_p| / nu the slip Reynolds number:
//   eps < 0.8:  f = 150 (1 - eps) / (18 eps^2) + 1.75 Re / (18 eps)
//   eps >= 0.8: f = C_d Re_p / 24 eps^-3.65       (Schiller–Naumann at eps = 1)
// In a uniform bed the summed force per volume is then Ergun's pressure gradient at the superficial
// velocity eps (u_f - u_p), exactly: the law the Ergun test (tests/foam/porousBed) checks our
// equations with. Gidaspow's law jumps at eps = 0.8 (a known property of it).
// No coefficients.
#pragma once

#include "models/Coefficients.H"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace dem
{

class Gidaspow
{
public:
    static constexpr const char* typeName = "gidaspow";

    static Gidaspow read(const Coefficients&) { return {}; }
    static std::vector<std::string> keys() { return {}; }
    std::vector<std::pair<std::string, double>> coefficientList() const { return {}; }

    // [-] the total fluid force over Stokes drag at slip Reynolds number re and fluid fraction eps
    double correction(double re, double eps = 1.0) const
    {
        if (eps < 0.8)
        {
            return 150.0 * (1.0 - eps) / (18.0 * eps * eps) + 1.75 * re / (18.0 * eps);
        }
        const double rep = eps * re;
        const double cdRe = rep < 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(rep, 0.687)) : 0.44 * rep;
        return cdRe / 24.0 * std::pow(eps, -3.65);
    }
};

} // namespace dem
