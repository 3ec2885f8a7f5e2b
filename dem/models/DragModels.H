// The drag laws a case may select with wind/dragModel. To add a law: its file pair in
// models/drag/ (a correction f(Re, eps) to Stokes drag, eps the fluid fraction at the grain) and
// its name in the table. schillerNaumann is the isolated grain's law (the paper's); diFelice and
// gidaspow are laws of grains among others, for the porous bed (coupling/bed porous), where eps
// < 1.
#pragma once

#include "models/ModelTable.H"
#include "models/drag/DiFelice.H"
#include "models/drag/Gidaspow.H"
#include "models/drag/SchillerNaumann.H"

namespace dem
{

using DragModels = ModelTable<SchillerNaumann, DiFelice, Gidaspow>;
using DragModel = DragModels::Variant;

} // namespace dem
