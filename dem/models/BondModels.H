// The bond laws a case may select with crust/bondModel, and the engine's handle on the selected
// one. To add a law: its file pair in models/bond/ and its name in the table below.
#pragma once

#include "models/ModelTable.H"
#include "models/bond/ParallelBond.H"

namespace dem
{

using BondModels = ModelTable<ParallelBond>;

// The selected bond law; built from a law or from parallelBond's coefficients (the default).
class BondModel : public SelectedModel<BondModels>
{
public:
    BondModel(const BondParameters& b = {}) : SelectedModel(ParallelBond(b)) {} // NOLINT
    BondModel(BondModels::Variant law) : SelectedModel(std::move(law)) {}       // NOLINT

    // Follows the contact law's (scaled) normal stiffness kn [N/m], for laws whose stiffness does.
    void matchContacts(double contactStiffness)
    {
        std::visit([contactStiffness](auto& law) { law.matchContacts(contactStiffness); }, model_);
    }
    // [Pa/m] the stiffnesses per area of a bond between grains of radii ri and rj
    double normalStiffness(double ri, double rj) const
    {
        return visit([&](const auto& law) { return law.normalStiffness(ri, rj); });
    }
    double shearStiffness(double ri, double rj) const
    {
        return visit([&](const auto& law) { return law.shearStiffness(ri, rj); });
    }
    // [Pa] the strength ranges bonds draw from, and the mean tensile strength (bond radius)
    std::pair<double, double> normalStrengthRange() const
    {
        return visit([](const auto& law) { return law.normalStrengthRange(); });
    }
    std::pair<double, double> shearStrengthRange() const
    {
        return visit([](const auto& law) { return law.shearStrengthRange(); });
    }
    double meanNormalStrength() const
    {
        return visit([](const auto& law) { return law.meanNormalStrength(); });
    }
};

} // namespace dem
