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

std::size_t MapCoefficients::choice(const std::string& key,
                                    const std::vector<std::string>& names) const
{
    std::string valid;
    for (const std::string& n : names)
    {
        valid += (valid.empty() ? "" : ", ") + n;
    }
    const auto it = words_.find(key);
    if (it == words_.end())
    {
        throw InputError(path(key), "missing (expected one of: " + valid + ")");
    }
    for (std::size_t k = 0; k < names.size(); ++k)
    {
        if (names[k] == it->second)
        {
            return k;
        }
    }
    throw InputError(path(key), "unknown '" + it->second + "' (valid: " + valid + ")");
}

} // namespace dem
