// Checks of the contact parameters.
#include "ContactLaw.H"

#include "Error.H"

namespace dem
{

void ContactParameters::validate(const std::string& prefix) const
{
    requirePositive(prefix + "/normalStiffness", normalStiffness);
    requireInRange(prefix + "/tangentialStiffness", tangentialStiffness, 0.0, HUGE_VAL);
    requireInRange(prefix + "/normalDampingRatio", normalDampingRatio, 0.0, 1.0);
    requireInRange(prefix + "/tangentialDampingRatio", tangentialDampingRatio, 0.0, 1.0);
    requireInRange(prefix + "/friction", friction, 0.0, HUGE_VAL);
}

} // namespace dem
