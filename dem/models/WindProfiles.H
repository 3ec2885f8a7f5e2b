// The profiles of the prescribed wind a case may select with wind/profile: logLaw (the paper's,
// the default) and dragPartition (the exposed bed grains share the stress the air carries). To
// add a profile: its file pair in models/profile/ and its name in the table.
#pragma once

#include "models/ModelTable.H"
#include "models/profile/DragPartition.H"
#include "models/profile/LogLaw.H"

namespace dem
{

using WindProfiles = ModelTable<LogLaw, DragPartition>;
using WindProfile = WindProfiles::Variant;

} // namespace dem
