#pragma once
// Drum-scale measures of a flow given on the bins — the same code for the DEM and for the
// continuum sampled onto the DEM's bins, so that their differences are the flows', not the methods'.
#include <cmath>
#include <vector>

#include "BinSampling.hpp"

namespace rheodrum {

// A bin is bed where its occupancy (the continuum's α, the DEM's φ/φ_bed) is at least this; the
// free surface is where the occupancy crosses it.
constexpr double kBedOccupancy = 0.5;

struct BinnedFlow {
  const BinGrid* grid;
  std::vector<double> occupancy;  // 1 in the bed, 0 in the air (φ/φ_bed for the DEM, α for the continuum)
  std::vector<double> v;          // 3 per bin, lab frame; NaN where there is no material
  double omega, drum_radius;      // the drum turns anticlockwise for omega > 0
  std::vector<double> v_err = {};  // 3 per bin: the statistical error of v (the DEM's); empty: none
};

struct ProfilePoint {
  double s;            // position on the centre line along n̂ from the drum axis [m]
  double depth;        // below the free surface on that line [m]
  double occupancy;
  double u_down;       // lab velocity along the surface, down-slope positive [m/s]
  double u_down_drum;  // the same in the drum frame
  double u_down_err;   // the statistical error of u_down (the bins' v_err interpolated); NaN: none
};

struct DrumMetrics {
  double angle_deg = NAN;          // dynamic angle of repose of the free-surface line
  double slope = NAN, intercept = NAN;
  std::vector<double> surface_x, surface_y;  // the column surface heights the line was fitted to
  double surface_s = NAN;          // free surface on the centre line (distance from the axis along n̂)
  double surface_velocity = NAN;   // down-slope lab velocity at the free surface on the centre line
  double layer_thickness = NAN;    // depth where the lab velocity along the surface changes sign
  double equilibrium_depth = NAN;  // depth below which the drum-frame speed stays under rigid_tol·ΩR
  std::vector<ProfilePoint> profile;
  // Unit vectors: t_down along the surface, down-slope; n out of the bed.
  double t_down[2] = {NAN, NAN}, n[2] = {NAN, NAN};
};

// span: the surface line is fitted over |x| < span·R; rigid_tol as in equilibrium_depth.
DrumMetrics drum_metrics(const BinnedFlow& f, double span = 0.6, double rigid_tol = 0.1);

// Regions of a flow's bins (SPEC §7, docs/compare.md): with s = |v − Ω e_z × r| / ΩR,
// rising bed: s < rigid_tol (moves with the drum); flowing layer: s ≥ rigid_tol and moving
// down-slope (along m's t_down); creeping zone: the rest (slipping against the drum, at the
// bottom and under the layer). Bins outside `in_bed` are kOutside.
enum Region : int { kOutside = -1, kFlowing = 0, kRising = 1, kCreeping = 2 };
const char* region_name(int r);
extern const char* const kRegionCodes;  // the codes and their names, as compare's HDF5 files label them
std::vector<int> classify_regions(const BinnedFlow& f, const DrumMetrics& m, const std::vector<char>& in_bed,
                                  double rigid_tol);

}  // namespace rheodrum
