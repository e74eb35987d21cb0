#pragma once
// dem.h5: the homogenised fields of one or more runs (one group per speed) on one grid, with an
// XDMF sidecar so ParaView shows them as images. Layout in docs/homogenisation.md.
#include <string>
#include <vector>

#include "Homogeniser.hpp"

namespace rheodrum {

// The name of a run at this speed: its directory in a sweep, its group in dem.h5 ("rpm07", "rpm22.1").
std::string run_group_name(double rpm);

void write_fields(const std::string& path, const std::vector<HomogenisedRun>& runs, const HomogeniserOptions& o);

}  // namespace rheodrum
