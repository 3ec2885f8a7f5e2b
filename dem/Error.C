// Checks of user parameters shared by every libdem model.
#include "Error.H"

#include <cmath>
#include <sstream>

namespace dem
{

void requirePositive(const std::string& key, double value)
{
    if (!std::isfinite(value) || !(value > 0.0))
    {
        std::ostringstream msg;
        msg << "must be a finite number > 0, got " << value;
        throw InputError(key, msg.str());
    }
}

void requireInRange(const std::string& key, double value, double lower, double upper)
{
    if (!std::isfinite(value) || value < lower || !(value < upper))
    {
        std::ostringstream msg;
        msg << "must lie in [" << lower << ", " << upper << "), got " << value;
        throw InputError(key, msg.str());
    }
}

} // namespace dem
