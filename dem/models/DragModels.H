// The drag laws a case may select with wind/dragModel. To add a law: its file pair in
// models/drag/ (a correction f(Re) to Stokes drag, or a whole force) and its name in the table.
#pragma once

#include "models/ModelTable.H"
#include "models/drag/SchillerNaumann.H"

namespace dem
{

using DragModels = ModelTable<SchillerNaumann>;
using DragModel = DragModels::Variant;

} // namespace dem
