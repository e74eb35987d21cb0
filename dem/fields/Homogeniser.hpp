#pragma once
// DEM snapshots → continuum fields on bins (SPEC §3): a run's snapshot files through
// BinnedFields.hpp's BinAccumulator (per-bin sums, memory independent of their number; primaries()
// turns them into density, velocity, kinetic and contact stress and the regression velocity
// gradient; derive() gives everything else), with FieldErrors.hpp's errors and WallContacts.hpp's wall. See docs/homogenisation.md.
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "BinnedFields.hpp"
#include "FieldErrors.hpp"
#include "WallContacts.hpp"

namespace rheodrum {

struct HomogenisedRun {
  DrumGeometry geometry;
  double rpm = 0, omega = 0;
  std::string case_text, source;
  std::int64_t snapshots = 0, groups = 0, contacts = 0;
  std::int64_t steady_snapshots = -1;  // snapshots the run judged steady (-1: not judged)
  FieldErrorSummary errors;            // how the *_err fields were estimated (FieldErrors.hpp)
  double first_snapshot_time = NAN;    // [s] of the run's clock (the spin-up ended one interval before)
  FieldSet fields;
  WallProfile wall;                    // the bead–wall contacts per sector (none in situ)
};


// Homogenise the given snapshot files of one run with the chosen protocol.
HomogenisedRun homogenise(const std::vector<std::string>& snapshot_files, const HomogeniserOptions& o,
                          const std::string& source);

}  // namespace rheodrum
