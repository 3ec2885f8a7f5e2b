// Dictionary spelling of the coupling layer's enums.
#include "CaseSettings.H"

namespace entrain
{

const char* name(CouplingMode mode)
{
    switch (mode)
    {
    case CouplingMode::prescribed:
        return "prescribed";
    case CouplingMode::oneWay:
        return "oneWay";
    case CouplingMode::twoWay:
        return "twoWay";
    }
    return "unknown";
}

} // namespace entrain
