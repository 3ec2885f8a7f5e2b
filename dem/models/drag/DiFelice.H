// Drag model diFelice: the drag of a grain among others (Di Felice 1994, Int. J. Multiphase Flow
// 20, 153-159), for the porous bed, where each grain feels the local filtered flow:
//   F_A = 1/2 C_d rho_f (pi d^2 / 4) eps^2 |u_f - u_p| (u_f - u_p) eps^-chi
//   C_d = (0.63 + 4.8 / sqrt(Re_p))^2,  Re_p = eps d |u_f - u_p| / nu
//   chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_p)^2 / 2)
// with eps the fluid fraction at the grain. F_A is the drag of Anderson & Jackson's model A (the
// grain feels the fluid's pressure gradient besides it); the porous bed solves model B (the fluid
// keeps the whole pressure gradient, docs/coupling.md), in which the grain's total fluid force is
// F_A / eps (Zhou, Kuang, Chu & Yu 2010, J. Fluid Mech. 661, 482-510). Over Stokes drag
// 3 pi mu d (u_f - u_p), with Re = d |u_f - u_p| / nu the slip Reynolds number:
//   f = F_A / (eps 3 pi mu d |u_f - u_p|) = C_d Re eps^(1 - chi) / 24,
//   C_d Re = (0.63 sqrt(Re) + 4.8 / sqrt(eps))^2  (finite at Re = 0).
// At eps = 1 it is a single-sphere law close to Schiller–Naumann (0.96 of Stokes at Re -> 0).
// Measured against Ergun's packed bed (docs/coupling.md): 20 % below it at eps = 0.45, Re < 1.
// No coefficients.
#pragma once

#include "models/Coefficients.H"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace dem
{

class DiFelice
{
public:
    static constexpr const char* typeName = "diFelice";

    static DiFelice read(const Coefficients&) { return {}; }
    static std::vector<std::string> keys() { return {}; }
    std::vector<std::pair<std::string, double>> coefficientList() const { return {}; }

    // [-] the total fluid force over Stokes drag at slip Reynolds number re and fluid fraction eps
    double correction(double re, double eps = 1.0) const
    {
        const double rep = std::max(eps * re, 1e-300);
        const double l = 1.5 - std::log10(rep);
        const double chi = 3.7 - 0.65 * std::exp(-0.5 * l * l);
        const double root = 0.63 * std::sqrt(re) + 4.8 / std::sqrt(eps);
        return root * root * std::pow(eps, 1.0 - chi) / 24.0;
    }
};

} // namespace dem
