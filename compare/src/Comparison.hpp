#pragma once
// The DEM drum against continuum drums on the DEM's bins (SPEC §7): per-bin errors, regions,
// well-posedness of each law on both flows, drum-scale measures, and where the error rises with I.
#include <map>
#include <string>
#include <cmath>
#include <vector>

#include "BinSampling.hpp"
#include "ChangePoint.hpp"
#include "ContinuumCells.hpp"
#include "DemRun.hpp"
#include "DrumMetrics.hpp"
#include "LawCoefficients.hpp"
#include "MeshUncertainty.hpp"

namespace rheodrum {

// The regions of the comparison are the DEM's (classify_regions on its valid bins).
struct CompareOptions {
  double rigid_tol = 0.1;  // drum-frame speed / ΩR below which the bed moves with the drum
  double span = 0.6;       // free-surface line fitted over |x| < span·R
};

struct ErrorStats {
  std::size_t n = 0;
  double mean = NAN, median = NAN, rms = NAN, p90 = NAN;
};
ErrorStats error_stats(const std::vector<double>& e);

// What the μ(I) equations are in a bin, on a given I: well-posed (C(I) ≤ 0), ill-posed and
// unregularised (C(I) > 0, no regularised material in the bin), or regularised (some of the bin's
// continuum material has the cap or the minimum strain rate active: Newtonian there, so neither
// of the others). The regularisation is the continuum's, so the class on the DEM's I is too.
enum Posedness : int { kUnclassified = -1, kWellposed = 0, kIllposedUnregularised = 1, kRegularised = 2 };
const char* posedness_name(int p);
extern const char* const kPosednessCodes;  // the codes and their names, as compare's HDF5 files label them
bool bin_regularised(double regularised_fraction);  // any regularised material in the bin
int posedness(double C, double regularised_fraction);
int posedness(const RuntimeLaw& law, double C, double regularised_fraction);  // with the law's bounded_short_waves

struct PosednessSplit {
  ErrorStats wellposed, illposed_unregularised, regularised;
  const ErrorStats& operator[](int p) const;
};

struct LawIllposedness {
  std::string law;
  double dem_fraction = NAN;        // of the DEM bed (valid bins) with C(I_DEM) > 0
  double continuum_fraction = NAN;  // of the continuum bed with C(I) > 0 and no regularisation active
};

struct CaseComparison {
  std::string name, case_dir, law, regularisation;
  std::vector<double> times;
  SampledContinuum bins;
  double granular_volume_cells = 0, granular_volume_bins = 0;
  // Per bin (NaN where not compared): both in the DEM bed and in the continuum bed.
  std::vector<int> compared;
  std::vector<double> du, dv, error, speed_error;  // (U − v)/ΩR components, |U − v|/ΩR, (|U| − |v|)/ΩR
  std::vector<double> C_dem, C_continuum;          // the case's law on the DEM's and the continuum's I
  std::vector<int> posedness_dem, posedness_continuum;  // Posedness on each I (bed bins of each side)
  std::size_t dem_bed_without_continuum = 0;       // DEM bed bins where the continuum has no bed
  std::map<std::string, ErrorStats> by_region;     // bed, flowing, rising, creeping
  // |U − Ω e_z × r| / |v − Ω e_z × r| where the DEM moves against the drum (> 0.01 ΩR): does the
  // continuum creep (and flow) as fast as the DEM, relative to the drum? Per region.
  std::vector<double> drum_frame_ratio;
  std::map<std::string, ErrorStats> drum_frame_ratio_by_region;
  PosednessSplit on_dem_I, on_continuum_I;         // the error split by Posedness on each I
  ChangePoint change_point;                        // error against the DEM's I, unregularised bins
  std::vector<BinnedMedian> medians;               // the same bins
  DrumMetrics metrics;
  std::vector<LawIllposedness> laws;
};

// One drum on two or three meshes (cases alike but for cellsPerBead, refined by one ratio): the
// mesh uncertainty of its finest mesh (MeshUncertainty.hpp) per bin and per drum measure, and
// where its difference from the DEM is significant: beyond both the mesh band and the DEM's
// statistical error (SPEC §7).
// The drum measures a mesh series gives an uncertainty, by name.
inline const std::vector<std::pair<std::string, double DrumMetrics::*>>& drum_measures() {
  static const std::vector<std::pair<std::string, double DrumMetrics::*>> m = {
      {"angle_deg", &DrumMetrics::angle_deg}, {"surface_velocity", &DrumMetrics::surface_velocity},
      {"layer_thickness", &DrumMetrics::layer_thickness}, {"equilibrium_depth", &DrumMetrics::equilibrium_depth}};
  return m;
}

struct MeshSeries {
  std::vector<std::size_t> cases;  // into Comparison::cases, finest first
  std::vector<double> cells_per_bead;
  double ratio = NAN;              // refinement ratio between neighbours
  // Per bin, normalised by ΩR, NaN where not compared on every level: the GCI of the velocity
  // (|(GCI of U_x, GCI of U_y)|) and the DEM's statistical error |v_err|.
  std::vector<double> gci_velocity, dem_error;
  std::vector<int> significant;    // 1: |U − v| exceeds both; 0: not; -1: not compared on every level
  std::vector<MeshUncertainty> bin_x, bin_y;  // per bin, the velocity components' (for the bands)
  // Per point of the finest case's centre-line profile, the GCI of u_down / ΩR over the levels'
  // profiles at the same depth below each one's free surface; NaN where a level has no flow there.
  std::vector<double> centre_line_gci;
  std::map<std::string, MeshUncertainty> measures;  // by drum_measures()' names
  // Significant bins per class (posedness on the DEM's I, of the finest case) and per region:
  // {significant, compared}.
  std::map<std::string, std::pair<std::size_t, std::size_t>> significant_by_class, significant_by_region;
};

struct Comparison {
  DemRun dem;
  CompareOptions options;
  DrumMetrics dem_metrics;
  std::vector<int> region;                      // per bin
  std::vector<CaseComparison> cases;
  std::vector<MeshSeries> mesh_series;          // drums given on several meshes
  std::vector<std::string> mesh_notes;          // cases alike on meshes that make no series, and why
};

// The series among the cases: same law, coefficients, regularisation and speed, different
// cellsPerBead, two or three of them with one ratio.
void find_mesh_series(Comparison& c, const std::vector<ContinuumCells>& cases, const GciOptions& o = {});

Comparison compare_runs(DemRun dem, const std::vector<ContinuumCells>& cases, const CompareOptions& o = {});

}  // namespace rheodrum
