// The contact models a case may select with contact/model, and the engine's handle on the selected
// one. To add a model: its file pair in models/contact/ and its name in the table below
// (docs/architecture.md, "How to add a model").
#pragma once

#include "models/ModelTable.H"
#include "models/contact/LinearSpringDashpot.H"

namespace dem
{

using ContactModels = ModelTable<LinearSpringDashpot>;

// The selected contact law. Built from a model, or from linearSpringDashpot's coefficients
// (the default law), so that code setting up an engine by hand stays short.
class ContactModel : public SelectedModel<ContactModels>
{
public:
    ContactModel(const ContactParameters& c = {})
        : SelectedModel(LinearSpringDashpot(c)) {}                              // NOLINT
    ContactModel(ContactModels::Variant law) : SelectedModel(std::move(law)) {} // NOLINT

    void setStiffnessScale(double scale)
    {
        std::visit([scale](auto& law) { law.setStiffnessScale(scale); }, model_);
    }
    // [N/m] the scaled stiffnesses and the damping ratios of the stable time step
    double normalStiffness() const
    {
        return visit([](const auto& l) { return l.normalStiffness(); });
    }
    double tangentialStiffness() const
    {
        return visit([](const auto& l) { return l.tangentialStiffness(); });
    }
    double normalDampingRatio() const
    {
        return visit([](const auto& l) { return l.normalDampingRatio(); });
    }
    double tangentialDampingRatio() const
    {
        return visit([](const auto& l) { return l.tangentialDampingRatio(); });
    }
};

} // namespace dem
