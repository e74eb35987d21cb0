#pragma once
// The homogeniser's binning (SPEC §3): its options, the drum a snapshot belongs to, the
// BinAccumulator that pools snapshots into per-bin sums, the primary fields from those sums and
// derive() for everything else. Implemented in Homogeniser.cpp; Homogeniser.hpp runs a whole
// run's snapshots through it, FieldErrors.hpp its blocks.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "Bins.hpp"
#include "SnapshotReader.hpp"

namespace rheodrum {

enum class Regression { PerComponent, LeastSquares };
// The axial row of L (∂v_z/∂x, ∂v_z/∂y): on a periodic axis the mean flow is plane, so regressed
// it is noise only, and that noise enters |D| and I.
enum class AxialGradient { Zero, Regressed };
enum class TimeProtocol { Stream, Groups };

struct HomogeniserOptions {
  double bin_size = 2.5;  // in bead diameters
  KernelShape kernel = KernelShape::Box;
  Regression regression = Regression::PerComponent;
  AxialGradient axial_gradient = AxialGradient::Zero;
  TimeProtocol protocol = TimeProtocol::Stream;
  std::int64_t group_size = 10;  // snapshots per group (groups protocol)
  double min_beads = 10;         // mean beads per snapshot below which a bin is flagged
  std::size_t wall_sectors = 12;  // angular sectors of the wall (WallContacts.hpp); 0: no wall measures
};

// What identifies the drum a snapshot belongs to; snapshots of different drums cannot mix.
struct DrumGeometry {
  double bead_diameter = 0, bead_density = 0, drum_radius = 0, length_z = 0;
  static DrumGeometry of(const SnapshotData& s) { return {s.bead_diameter, s.bead_density, s.drum_radius, s.length_z}; }
  bool operator==(const DrumGeometry&) const = default;
};

// Per-bin primary fields (3-vectors and row-major 3×3 tensors).
struct PrimaryFields {
  std::vector<double> count, rho, v, sigma_k, sigma_c, L;
  void resize(std::size_t bins);
  void add_scaled(const PrimaryFields& o, double w);  // this += w · o (the groups average)
};

class BinAccumulator {
 public:
  BinAccumulator(const DrumGeometry& g, const HomogeniserOptions& o);
  void add(const SnapshotData& s);
  void merge(const BinAccumulator& other);  // this pools other's snapshots too (same drum and options)
  std::int64_t snapshots() const { return snapshots_; }
  std::int64_t contacts_processed() const { return contacts_; }
  PrimaryFields primaries() const;
  const Bins& bins() const { return bins_; }
  // The sums as bytes, to be checkpointed with the run that accumulates them in situ.
  std::vector<char> serialise() const;
  void restore(const std::vector<char>& bytes);  // throws std::invalid_argument on a mismatch

 private:
  struct Sums {
    double m = 0, mv[3] = {}, mvv[9] = {}, sc[9] = {};  // kernel-weighted, per volume
    double n = 0, x[2] = {}, v[3] = {}, xx[4] = {}, vx[6] = {};  // beads in the bin, about its centre
  };
  DrumGeometry g_;
  HomogeniserOptions o_;
  Bins bins_;
  AveragingKernel kernel_;
  std::vector<Sums> sums_;
  std::int64_t snapshots_ = 0, contacts_ = 0;
};

// A named field: data with shape bins × components (1, 3 or 9), its unit and meaning.
struct Field {
  std::vector<double> data;
  int components = 1;
  std::string unit, description;
};
using FieldSet = std::map<std::string, Field>;

// Flags per bin (bitmask, stored as `flags`); `valid` = none of FewBeads, Edge, NoPressure.
enum BinFlag : int { FewBeads = 1, Edge = 2, NoPressure = 4, UndefinedDirections = 8 };

FieldSet derive(const PrimaryFields& p, const Bins& bins, const DrumGeometry& g, const HomogeniserOptions& o);

}  // namespace rheodrum
