// Run-time selection of a model by name, OpenFOAM style, with no virtual call in the hot loops:
// the models of one kind (contact laws, bond laws, drag laws, ...) are listed once, in a
// ModelTable, and the selected one is held as a std::variant. A force loop is a template on the
// model type; the engine dispatches once per loop with visit(), so the compiler inlines the law
// into the loop.
//
// A model class provides
//   static constexpr const char* typeName;            its dictionary name
//   static Model read(const Coefficients& coeffs);     built from its <typeName>Coeffs
//   static std::vector<std::string> keys();            the keys it reads there
// and whatever its loop needs. Adding a model = its file pair plus one entry in the table.
#pragma once

#include "Coefficients.H"
#include "Error.H"

#include <string>
#include <variant>
#include <vector>

namespace dem
{

template <class... Models> class ModelTable
{
public:
    using Variant = std::variant<Models...>;

    // The names a dictionary may give, in the table's order.
    static std::vector<std::string> names() { return {Models::typeName...}; }

    static bool has(const std::string& name)
    {
        for (const std::string& n : names())
        {
            if (n == name)
            {
                return true;
            }
        }
        return false;
    }

    // The model called name, read from its coefficients. key names the selecting entry in
    // messages ("contact/model"): an unknown name throws InputError listing the valid names.
    static Variant read(const std::string& key, const std::string& name, const Coefficients& coeffs)
    {
        Variant model;
        const bool found = ((name == Models::typeName
                                 ? (model.template emplace<Models>(Models::read(coeffs)), true)
                                 : false) ||
                            ...);
        if (!found)
        {
            throw InputError(key, "unknown model '" + name + "'; valid models: " + list());
        }
        return model;
    }

    // The keys of the model called name's coefficients (empty for an unknown name).
    static std::vector<std::string> keysOf(const std::string& name)
    {
        std::vector<std::string> keys;
        ((name == Models::typeName ? (void)(keys = Models::keys()) : (void)0), ...);
        return keys;
    }

    // "a b c": the valid names for a message.
    static std::string list()
    {
        std::string s;
        for (const std::string& n : names())
        {
            s += (s.empty() ? "" : " ") + n;
        }
        return s;
    }
};

// The name of the model a variant holds.
template <class Variant> const char* modelName(const Variant& model)
{
    return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::typeName; }, model);
}

// The engine's handle on the selected model of a table: what every model offers, reached with
// one visit. The handles of each kind (ContactModel, BondModel) add what their loops need.
template <class Table> class SelectedModel
{
public:
    SelectedModel(typename Table::Variant model) : model_(std::move(model)) {} // NOLINT

    const char* name() const { return modelName(model_); }
    const typename Table::Variant& variant() const { return model_; }
    // f(const auto& model): called once with the selected model's concrete type.
    template <class F> decltype(auto) visit(F&& f) const { return std::visit(f, model_); }
    std::vector<std::pair<std::string, double>> coefficientList() const
    {
        return visit([](const auto& m) { return m.coefficientList(); });
    }
    // Throws InputError naming prefix/<coefficient> if a coefficient is out of range.
    void validate(const std::string& prefix) const
    {
        visit([&](const auto& m) { m.coeffs().validate(prefix); });
    }
    // The model if it is of type M, else nullptr.
    template <class M> const M* as() const { return std::get_if<M>(&model_); }

protected:
    typename Table::Variant model_;
};

} // namespace dem
