// Errors that libdem reports to its callers. InputError is a user's mistake (a bad parameter):
// the caller (entrainFoam's dictionary layer) adds the file and key. NumericalError is a run that
// went wrong (a NaN or an exploding grain). Internal invariants are asserts, not exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace dem
{

class InputError : public std::runtime_error
{
public:
    // key: the parameter's name as the user writes it (e.g. "contact/normalStiffness")
    InputError(std::string key, const std::string& message)
        : std::runtime_error(key + ": " + message), key_(std::move(key))
    {
    }
    const std::string& key() const { return key_; }

private:
    std::string key_;
};

class NumericalError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

// Throws InputError unless lower < value (strict) and value is finite.
void requirePositive(const std::string& key, double value);
// Throws InputError unless lower <= value < upper and value is finite.
void requireInRange(const std::string& key, double value, double lower, double upper);

} // namespace dem
