// The coefficients of one model as the model reads them: a small interface over a dictionary,
// so that each model parses its own `<model>Coeffs` without libdem knowing OpenFOAM.
// foamCoupling implements it over constant/demProperties (DemDictionary.C); MapCoefficients
// below holds numbers in memory, for tests and for code that builds models directly.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace dem
{

class Coefficients
{
public:
    virtual ~Coefficients() = default;

    // Whether the key is present.
    virtual bool found(const std::string& key) const = 0;
    // A finite number; a missing or malformed key is an error naming path(key).
    virtual double number(const std::string& key) const = 0;
    // A range (min max) or a single number meaning min = max.
    virtual std::pair<double, double> range(const std::string& key) const = 0;
    // How messages name the key: "contact/linearSpringDashpotCoeffs/friction".
    virtual std::string path(const std::string& key) const = 0;
    // The dictionary the keys live in ("contact/linearSpringDashpotCoeffs"): the prefix of the
    // keys of a model's InputError.
    virtual std::string prefix() const = 0;

    // One of names (a word); returns its index. A missing key or another word is an error
    // naming path(key) and the valid names.
    virtual std::size_t choice(const std::string& key,
                               const std::vector<std::string>& names) const = 0;

    double numberOr(const std::string& key, double fallback) const
    {
        return found(key) ? number(key) : fallback;
    }
    std::size_t choiceOr(const std::string& key, const std::vector<std::string>& names,
                         std::size_t fallback) const
    {
        return found(key) ? choice(key, names) : fallback;
    }
};

// Coefficients held in memory. A missing key throws InputError; ranges are stored as
// key -> (min, max), numbers as key -> (value, value), words (choices) as key -> word.
class MapCoefficients : public Coefficients
{
public:
    explicit MapCoefficients(std::string prefix = "",
                             std::map<std::string, std::pair<double, double>> values = {})
        : prefix_(std::move(prefix)), values_(std::move(values))
    {
    }
    MapCoefficients& set(const std::string& key, double value)
    {
        values_[key] = {value, value};
        return *this;
    }
    MapCoefficients& set(const std::string& key, double lower, double upper)
    {
        values_[key] = {lower, upper};
        return *this;
    }
    MapCoefficients& setWord(const std::string& key, const std::string& word)
    {
        words_[key] = word;
        return *this;
    }

    bool found(const std::string& key) const override
    {
        return values_.count(key) > 0 || words_.count(key) > 0;
    }
    double number(const std::string& key) const override;
    std::pair<double, double> range(const std::string& key) const override;
    std::size_t choice(const std::string& key,
                       const std::vector<std::string>& names) const override;
    std::string path(const std::string& key) const override
    {
        return prefix_.empty() ? key : prefix_ + "/" + key;
    }
    std::string prefix() const override { return prefix_; }

private:
    std::string prefix_;
    std::map<std::string, std::pair<double, double>> values_;
    std::map<std::string, std::string> words_;
};

} // namespace dem
