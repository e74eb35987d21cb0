#pragma once
// Statistical errors of the homogenised fields by batch means (SPEC §3). The run's snapshots, in
// order, are pooled into 64 elementary blocks at most; the integrated autocorrelation time τ of
// the per-snapshot fields (I, μ, φ, θ, p; 90th percentile over the valid bins, the longest of the five)
// sets the block length, ≥ 2τ snapshots, as a whole number of elementary blocks; each block is
// homogenised on its own, and a field's error is the standard deviation of its block values over
// √(number of blocks). Fewer than 4 blocks: no error is given (NaN), and the summary says so.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "BinnedFields.hpp"

namespace rheodrum {

struct FieldErrorSummary {
  double autocorrelation_snapshots = NAN;  // τ in snapshots (90th percentile over valid bins)
  std::int64_t block_length = 0;           // snapshots per block
  std::int64_t blocks = 0;                 // blocks behind the errors (0: none given)
  double smallest_resolved_I = NAN;        // the smallest I of a valid bin with I > 2 I_err
};

// The fields that get an error, written as NAME_err.
inline const std::vector<std::string>& fields_with_errors() {
  static const std::vector<std::string> names{"I", "mu", "phi", "theta", "p"};
  return names;
}

// The batch-means error of a quantity from its values in successive blocks: their standard
// deviation over √blocks; NaN with fewer than batch_means_min_blocks blocks or a block without a value.
constexpr std::size_t batch_means_min_blocks = 4;
double batch_means_error(const std::vector<double>& block_values);

// Integrated autocorrelation time of a series, in samples: 1/2 + Σ ρ(k) summed up to the first
// window M ≥ 5 τ (Sokal's rule); 1/2 for uncorrelated data or a constant series.
double integrated_autocorrelation_time(const std::vector<double>& x);

class FieldErrorEstimator {
 public:
  FieldErrorEstimator(const DrumGeometry& g, const HomogeniserOptions& o, std::int64_t snapshots);
  ~FieldErrorEstimator();
  void add(const SnapshotData& s);  // every snapshot, in time order
  // Adds NAME_err to `fields` (the run's pooled fields, whose `valid` and `I` it reads).
  // Also adds v_fluct, v_fluct_err and v_fluct_noise (FieldErrors.cpp).
  FieldErrorSummary finish(std::map<std::string, Field>& fields) const;

 private:
  void add_velocity_fluctuation(std::map<std::string, Field>& fields, std::size_t snapshots) const;
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace rheodrum
