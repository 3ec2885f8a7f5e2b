// linearSpringDashpot: reading and checking its coefficients.
#include "models/contact/LinearSpringDashpot.H"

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

LinearSpringDashpot LinearSpringDashpot::read(const Coefficients& coeffs)
{
    ContactParameters c;
    c.normalStiffness = coeffs.number("normalStiffness");
    c.tangentialStiffness = coeffs.number("tangentialStiffness");
    c.normalDampingRatio = coeffs.number("normalDampingRatio");
    c.tangentialDampingRatio = coeffs.number("tangentialDampingRatio");
    c.friction = coeffs.number("friction");
    c.validate(coeffs.prefix());
    return LinearSpringDashpot(c);
}

std::vector<std::pair<std::string, double>> LinearSpringDashpot::coefficientList() const
{
    return {{"normalStiffness", coeffs_.normalStiffness},
            {"tangentialStiffness", coeffs_.tangentialStiffness},
            {"normalDampingRatio", coeffs_.normalDampingRatio},
            {"tangentialDampingRatio", coeffs_.tangentialDampingRatio},
            {"friction", coeffs_.friction}};
}

} // namespace dem
