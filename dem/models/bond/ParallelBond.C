// parallelBond: reading and checking its coefficients, and the bond radius from the crust strength.
#include "models/bond/ParallelBond.H"

#include "Error.H"

#include <sstream>
#include <tuple>

namespace dem
{

void BondParameters::validate(const std::string& prefix) const
{
    if (stiffness == BondStiffness::youngsModulus)
    {
        requirePositive(prefix + "/youngsModulus", youngsModulus);
    }
    requirePositive(prefix + "/stiffnessRatio", stiffnessRatio);
    requirePositive(prefix + "/normalStrength", normalStrengthMin);
    requirePositive(prefix + "/shearStrength", shearStrengthMin);
    requireInRange(prefix + "/normalStrength", normalStrengthMax, normalStrengthMin, HUGE_VAL);
    requireInRange(prefix + "/shearStrength", shearStrengthMax, shearStrengthMin, HUGE_VAL);
}

double bondRadiusFromStrength(double crustStrength, double grainWeight, double meanNormalStrength)
{
    requireInRange("crust/strength", crustStrength, 0.0, HUGE_VAL);
    return std::sqrt(crustStrength * grainWeight / (M_PI * meanNormalStrength));
}

ParallelBond ParallelBond::read(const Coefficients& coeffs)
{
    BondParameters b;
    b.stiffness = static_cast<BondStiffness>(coeffs.choiceOr("stiffness", stiffnessNames(), 0));
    if (b.stiffness == BondStiffness::youngsModulus)
    {
        b.youngsModulus = coeffs.number("youngsModulus");
    }
    else if (coeffs.found("youngsModulus"))
    {
        throw InputError(coeffs.path("youngsModulus"),
                         "is not used with stiffness contact (the bond then has the contacts' "
                         "modulus): remove it, or choose stiffness youngsModulus");
    }
    else
    {
        b.youngsModulus = 0.0; // not used
    }
    b.stiffnessRatio = coeffs.number("stiffnessRatio");
    std::tie(b.normalStrengthMin, b.normalStrengthMax) = coeffs.range("normalStrength");
    std::tie(b.shearStrengthMin, b.shearStrengthMax) = coeffs.range("shearStrength");
    for (const auto& [key, lower, upper] :
         {std::tuple("normalStrength", b.normalStrengthMin, b.normalStrengthMax),
          std::tuple("shearStrength", b.shearStrengthMin, b.shearStrengthMax)})
    {
        if (lower > upper)
        {
            std::ostringstream msg;
            msg << "must be a range (min max) with min <= max, got (" << lower << " " << upper
                << ")";
            throw InputError(coeffs.path(key), msg.str());
        }
    }
    b.validate(coeffs.prefix());
    return ParallelBond(b);
}

std::vector<std::pair<std::string, double>> ParallelBond::coefficientList() const
{
    if (coeffs_.stiffness == BondStiffness::contact)
    {
        return {{"stiffnessFromContacts", 1.0},
                {"contactStiffness", contactStiffness_},
                {"stiffnessRatio", coeffs_.stiffnessRatio},
                {"normalStrengthMin", coeffs_.normalStrengthMin},
                {"normalStrengthMax", coeffs_.normalStrengthMax},
                {"shearStrengthMin", coeffs_.shearStrengthMin},
                {"shearStrengthMax", coeffs_.shearStrengthMax}};
    }
    return {{"youngsModulus", coeffs_.youngsModulus},
            {"stiffnessRatio", coeffs_.stiffnessRatio},
            {"normalStrengthMin", coeffs_.normalStrengthMin},
            {"normalStrengthMax", coeffs_.normalStrengthMax},
            {"shearStrengthMin", coeffs_.shearStrengthMin},
            {"shearStrengthMax", coeffs_.shearStrengthMax}};
}

} // namespace dem
