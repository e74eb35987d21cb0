#pragma once
// The drum wall as the beads meet it (SPEC §5c): per angular sector of the wall, from the
// bead–wall contacts of each snapshot, the wall's normal and shear stress, the mobilised wall
// friction, the fraction of contacts sliding, and the slip of the contact points and of the bead
// centres against the wall; pooled over a run's snapshots, with batch-means errors on the fields'
// blocks (FieldErrors.hpp). See docs/homogenisation.md ("Layout of dem.h5": `/rpmNN/wall`).
//
// Conventions: ψ is the angle of the contact point from the bottom of the drum, counted in the
// wall's direction of motion (counter-clockwise seen from +z: the point (R sin ψ, −R cos ψ));
// sector k covers [k, k + 1) · 2π/n. t = e_z × r̂ is the wall's direction of motion. Shear stress
// and slip are along t: τ_w > 0 where the wall drags the beads forward, slip > 0 where the beads
// move faster than the wall.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "BinnedFields.hpp"
#include "SnapshotReader.hpp"

namespace rheodrum {

struct WallOptions {
  std::size_t sectors = 12;
  double friction = NAN;  // the bead–wall Coulomb coefficient μ_c (the case's materials.drum.friction)
};

// The bead–wall friction coefficient of a case file's text; NaN if it names none.
double wall_friction_of(const std::string& case_text);

// The sector holding the wall point (x, y), and a sector's centre ψ [deg].
std::size_t wall_sector(double x, double y, std::size_t sectors);
double wall_sector_centre_deg(std::size_t k, std::size_t sectors);

// One snapshot's bead–wall contacts summed per sector.
struct WallSectorSums {
  double contacts = 0, sliding = 0;          // contacts, and those at the Coulomb limit
  double normal_force = 0, shear_force = 0;  // Σ f_n, Σ f · t on the beads [N]
  double contact_slip = 0, centre_slip = 0;  // Σ of each contact's slip [m/s]
};
// Needs the snapshot's contacts and angular velocities.
std::vector<WallSectorSums> wall_sector_sums(const SnapshotData& s, const WallOptions& o);

// A run's wall, per sector: each measure (Field, one value per sector) and NAME_err beside it.
struct WallProfile {
  std::size_t sectors = 0;  // 0: not measured
  double friction = NAN;
  std::int64_t error_blocks = 0;
  FieldSet measures;
};

// A measure of the wall per sector (each written as NAME and NAME_err), in the order of
// docs/homogenisation.md's table.
struct WallMeasure {
  std::string name, unit, description;
};
const std::vector<WallMeasure>& wall_measures();

class WallAccumulator {
 public:
  WallAccumulator(const DrumGeometry& g, const WallOptions& o) : g_(g), o_(o) {}
  void add(const SnapshotData& s) { snapshots_.push_back(wall_sector_sums(s, o_)); }  // in time order
  // Pooled over all snapshots; errors from blocks of `block_length` snapshots (NaN with fewer than
  // 4 blocks, or with block_length 0).
  WallProfile finish(std::int64_t block_length) const;

 private:
  DrumGeometry g_;
  WallOptions o_;
  std::vector<std::vector<WallSectorSums>> snapshots_;
};

}  // namespace rheodrum
