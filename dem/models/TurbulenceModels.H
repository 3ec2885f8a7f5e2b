// The turbulence models a case may select with wind/turbulence (today only none, the mean wind).
// To add a model: its file pair in models/turbulence/ and its name in the table.
#pragma once

#include "models/ModelTable.H"
#include "models/turbulence/NoTurbulence.H"

namespace dem
{

using TurbulenceModels = ModelTable<NoTurbulence>;
using TurbulenceModel = TurbulenceModels::Variant;

} // namespace dem
