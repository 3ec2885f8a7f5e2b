// Bond parameters: checks and the bond radius from the crust strength.
#include "ParallelBond.H"

#include "Error.H"

namespace dem
{

void BondParameters::validate(const std::string& prefix) const
{
    requirePositive(prefix + "/youngsModulus", youngsModulus);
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

} // namespace dem
