// MapCoefficients: coefficients held in memory.
#include "models/Coefficients.H"

#include "Error.H"

namespace dem
{

double MapCoefficients::number(const std::string& key) const
{
    const auto it = values_.find(key);
    if (it == values_.end())
    {
        throw InputError(path(key), "missing (expected a number)");
    }
    if (it->second.first != it->second.second)
    {
        throw InputError(path(key), "must be a single number, got a range");
    }
    return it->second.first;
}

std::pair<double, double> MapCoefficients::range(const std::string& key) const
{
    const auto it = values_.find(key);
    if (it == values_.end())
    {
        throw InputError(path(key), "missing (expected a range (min max) or a number)");
    }
    return it->second;
}

} // namespace dem
