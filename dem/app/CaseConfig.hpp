#pragma once
// A DEM case file (TOML): every SPEC §2 parameter is a key. See docs/dem-case-file.md.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "Homogeniser.hpp"
#include "Steadiness.hpp"
#include "System.hpp"

namespace rheodrum {

// Bad input: the message names the file or key and the allowed range.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CaseConfig {
  // [drum]
  double drum_diameter = 0;
  double length = 0;          // periodic axial length [m]
  double rpm = 0;
  double fill = 0;            // fraction of the drum volume occupied by the bed
  double bed_packing = 0;     // φ_bed used to count the beads
  // [beads]
  double bead_diameter = 0;
  double bead_density = 0;
  std::int64_t bead_count = 0;  // 0: from fill and bed_packing
  // [gravity]
  double g = 0;
  // [materials.beads], [materials.drum]
  Material bead_material, wall_material;
  // [contact]
  TangentialModel tangential_model = TangentialModel::Paper;
  bool clip_normal = true;
  double overlap_limit = 0.05;  // fraction of d
  // [integration]
  double dt = 0;
  // [neighbour]
  double skin = 0;  // fraction of d
  // [initial]
  std::uint64_t seed = 0;
  double initial_speed = 0;     // amplitude of random initial velocities [m/s]
  double settle_time = 0;       // [s], drum at rest
  // [run]
  double spinup_time = 0;       // [s] at the case's speed before sampling (at least)
  bool spinup_until_steady = false;  // extend the spin-up until steady (Steadiness.hpp) ...
  double spinup_max_time = 0;        // ... but no longer than this [s]
  SteadinessTolerances steady_tolerance;
  std::int64_t sample_interval = 0;  // steps between snapshots
  std::int64_t snapshots = 0;
  std::int64_t checkpoint_interval = 0;  // steps
  // [output]
  bool write_contacts = true;
  bool write_snapshots = true;  // false: only in-situ fields and the final state
  // [homogenise]: in-situ homogenisation by `dem run` into DIR/dem.h5 (stream protocol)
  bool homogenise_in_situ = false;
  double homogenise_bin = 2.5;  // bead diameters
  std::string homogenise_kernel = "box", homogenise_regression = "per-component", homogenise_axial_gradient = "zero";
  double homogenise_min_beads = 10;
  // [sweep]
  std::vector<double> sweep_rpm;

  std::string source;  // the resolved case as TOML text (after --set overrides)

  double omega() const;  // rad/s
  std::int64_t resolved_bead_count() const;
  SystemParameters system_parameters() const;
};

// Options of the homogeniser (in situ and `dem homogenise` defaults) from a case's [homogenise].
struct CaseConfig;
HomogeniserOptions homogeniser_options(const CaseConfig& c);

// Parse and validate. `overrides` are "section.key=value" with a TOML value.
CaseConfig load_case(const std::string& path, const std::vector<std::string>& overrides = {});
CaseConfig parse_case(const std::string& toml_text, const std::string& origin,
                      const std::vector<std::string>& overrides = {});

}  // namespace rheodrum
