#pragma once
// One run (speed) of dem.h5 with what the comparison needs, and the check that a continuum case
// is the same drum.
#include <string>
#include <vector>

#include "BinSampling.hpp"
#include "ContinuumCells.hpp"
#include "DrumMetrics.hpp"

namespace rheodrum {

struct DemRun {
  std::string name;  // group name, e.g. rpm14
  BinGrid grid;
  double drum_radius = 0, bead_diameter = 0, bead_density = 0, length_z = 0;
  double rpm = 0, omega = 0, fill = 0, bed_packing_fraction = 0;
  std::vector<double> v;  // 3 per bin
  std::vector<double> v_err;  // its statistical error, 3 per bin (NaN where dem.h5 has none)
  std::vector<double> phi, p, I, mu, gamma_dot;
  std::vector<std::int64_t> valid;
  double wall_speed() const { return omega * drum_radius; }
};

// run empty: the only run, or the one at the continuum's speed (rpm_hint > 0) among several.
DemRun read_dem_run(const std::string& dem_h5, const std::string& run, double rpm_hint);

// The run as a flow for drum_metrics: occupancy φ/φ_bed.
BinnedFlow dem_flow(const DemRun& d);

// Throws naming the quantity and both values if the continuum case is not the DEM's drum.
void check_same_drum(const DemRun& dem, const ContinuumCells& c);

}  // namespace rheodrum
