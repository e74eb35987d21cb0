#include "FieldErrors.hpp"

#include <algorithm>
#include <stdexcept>


namespace rheodrum {

double integrated_autocorrelation_time(const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n < 4) return 0.5;
  double mean = 0;
  for (double v : x) mean += v / static_cast<double>(n);
  double c0 = 0;
  for (double v : x) c0 += (v - mean) * (v - mean) / static_cast<double>(n);
  if (!(c0 > 1e-24 * (mean * mean + 1e-300))) return 0.5;  // constant up to round-off
  double tau = 0.5;
  for (std::size_t k = 1; k < n / 2; ++k) {
    double c = 0;
    for (std::size_t i = 0; i + k < n; ++i) c += (x[i] - mean) * (x[i + k] - mean);
    tau += c / static_cast<double>(n - k) / c0;
    if (static_cast<double>(k) >= 5 * tau) break;
  }
  return std::max(tau, 0.5);
}

namespace {
constexpr std::size_t max_elementary_blocks = 64, min_blocks = batch_means_min_blocks;

// The q-quantile (nearest rank) of v.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  const auto k = static_cast<std::ptrdiff_t>(std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}
}  // namespace

double batch_means_error(const std::vector<double>& block_values) {
  const std::size_t n = block_values.size();
  if (n < min_blocks) return NAN;
  double m = 0;
  for (double v : block_values) {
    if (!std::isfinite(v)) return NAN;
    m += v;
  }
  m /= static_cast<double>(n);
  double var = 0;
  for (double v : block_values) var += (v - m) * (v - m);
  return std::sqrt(var / static_cast<double>(n - 1) / static_cast<double>(n));
}

struct FieldErrorEstimator::State {
  DrumGeometry g;
  HomogeniserOptions o;
  Bins bins;
  std::int64_t per_block = 1;
  std::vector<BinAccumulator> blocks;             // elementary blocks, in time order
  std::vector<std::vector<double>> series;        // per field: snapshots × bins of the per-snapshot values
  std::vector<double> velocity;                   // snapshots × bins × 2: the in-plane bin velocity
  std::vector<double> noise_sq, noise_snapshots;  // per bin: Σ over snapshots of the bead noise's square, and how many
};

FieldErrorEstimator::FieldErrorEstimator(const DrumGeometry& g, const HomogeniserOptions& o, std::int64_t snapshots)
    : s_(std::make_unique<State>(State{g, o, Bins(o.bin_size * g.bead_diameter, g.drum_radius, g.length_z), 1, {}, {}, {}, {}, {}})) {
  s_->per_block = std::max<std::int64_t>(1, (snapshots + static_cast<std::int64_t>(max_elementary_blocks) - 1) /
                                                static_cast<std::int64_t>(max_elementary_blocks));
  s_->series.resize(fields_with_errors().size());
  s_->noise_sq.assign(s_->bins.size(), 0.0);
  s_->noise_snapshots.assign(s_->bins.size(), 0.0);
}

FieldErrorEstimator::~FieldErrorEstimator() = default;

void FieldErrorEstimator::add(const SnapshotData& snap) {
  BinAccumulator one(s_->g, s_->o);
  one.add(snap);
  const FieldSet f = derive(one.primaries(), s_->bins, s_->g, s_->o);
  for (std::size_t q = 0; q < fields_with_errors().size(); ++q) {
    const auto& d = f.at(fields_with_errors()[q]).data;
    s_->series[q].insert(s_->series[q].end(), d.begin(), d.end());
  }
  const auto& v = f.at("v").data;
  const auto &sk = f.at("sigma_k").data, &rho = f.at("rho").data, &n = f.at("count").data;
  for (std::size_t b = 0; b < s_->bins.size(); ++b) {
    s_->velocity.insert(s_->velocity.end(), {v[3 * b], v[3 * b + 1]});
    // The snapshot's bead variance about its own bin mean (σ_k tension positive), over n − 1 beads:
    // the variance of the bin mean of n independent beads.
    if (n[b] > 1 && rho[b] > 0) {
      s_->noise_sq[b] += -(sk[9 * b] + sk[9 * b + 4]) / rho[b] / (n[b] - 1);
      s_->noise_snapshots[b] += 1;
    }
  }
  if (s_->blocks.empty() || s_->blocks.back().snapshots() == s_->per_block) s_->blocks.emplace_back(s_->g, s_->o);
  s_->blocks.back().merge(one);
}

// v_fluct: the rms over snapshots of the in-plane bin velocity's departure from its mean (the
// bin-scale motion a growing continuum mode would be), its error from the autocorrelation of the
// squared departure, and v_fluct_noise, what beads moving independently would give: each
// snapshot's in-plane bead variance about its bin mean over its beads less one, averaged.
void FieldErrorEstimator::add_velocity_fluctuation(FieldSet& fields, std::size_t snapshots) const {
  const std::size_t nb = s_->bins.size();
  const auto& valid = fields.at("valid").data;
  const auto make = [&](const char* name, const std::string& description) -> Field& {
    Field& f = fields[name];
    f.data.assign(nb, NAN), f.components = 1, f.unit = "m/s", f.description = description;
    return f;
  };
  Field& fl = make("v_fluct", "rms over snapshots of the in-plane bin velocity about its mean");
  Field& fe = make("v_fluct_err", "statistical error of v_fluct (autocorrelation of the squared departure)");
  Field& ve = fields["v_err"];
  ve.data.assign(3 * nb, NAN), ve.components = 3, ve.unit = "m/s";
  ve.description = "statistical error of v's in-plane components: their rms over snapshots times sqrt(2 tau / snapshots), "
                   "tau their integrated autocorrelation time (axial: NaN)";
  Field& fn = make("v_fluct_noise", "v_fluct of beads moving independently: each snapshot's in-plane bead variance over (beads - 1), averaged, square root");
  for (std::size_t b = 0; b < nb && snapshots >= 2; ++b) {
    if (valid[b] != 1) continue;
    double m[2] = {0, 0};
    bool finite = true;
    for (std::size_t t = 0; t < snapshots && finite; ++t)
      for (int c = 0; c < 2; ++c) {
        const double x = s_->velocity[(t * nb + b) * 2 + static_cast<std::size_t>(c)];
        finite = finite && std::isfinite(x), m[c] += x / static_cast<double>(snapshots);
      }
    if (!finite) continue;
    for (int c = 0; c < 2; ++c) {  // the error of the mean velocity, per component
      std::vector<double> x(snapshots);
      double var = 0;
      for (std::size_t t = 0; t < snapshots; ++t) {
        x[t] = s_->velocity[(t * nb + b) * 2 + static_cast<std::size_t>(c)];
        var += (x[t] - m[c]) * (x[t] - m[c]) / static_cast<double>(snapshots - 1);
      }
      ve.data[3 * b + static_cast<std::size_t>(c)] =
          std::sqrt(var * 2 * integrated_autocorrelation_time(x) / static_cast<double>(snapshots));
    }
    std::vector<double> sq(snapshots);
    double mean_sq = 0;
    for (std::size_t t = 0; t < snapshots; ++t) {
      const double* x = &s_->velocity[(t * nb + b) * 2];
      sq[t] = (x[0] - m[0]) * (x[0] - m[0]) + (x[1] - m[1]) * (x[1] - m[1]);
      mean_sq += sq[t] / static_cast<double>(snapshots);
    }
    double var = 0;
    for (double x : sq) var += (x - mean_sq) * (x - mean_sq) / static_cast<double>(snapshots - 1);
    const double err_sq = std::sqrt(var * 2 * integrated_autocorrelation_time(sq) / static_cast<double>(snapshots));
    fl.data[b] = std::sqrt(mean_sq);
    fe.data[b] = mean_sq > 0 ? err_sq / (2 * fl.data[b]) : 0.0;
    if (s_->noise_snapshots[b] > 0) fn.data[b] = std::sqrt(std::max(0.0, s_->noise_sq[b] / s_->noise_snapshots[b]));
  }
}

FieldErrorSummary FieldErrorEstimator::finish(FieldSet& fields) const {
  const std::size_t nb = s_->bins.size();
  const std::vector<std::string>& names = fields_with_errors();
  const std::size_t snapshots = s_->series[0].size() / nb;
  const auto& valid = fields.at("valid").data;
  FieldErrorSummary sum;
  // τ: per field, the 90th percentile over the valid bins whose value is finite in every snapshot
  // (the slow bins, which the study is about, are among the longest correlated).
  double tau = 0.5;
  for (std::size_t q = 0; q < names.size(); ++q) {
    std::vector<double> taus;
    for (std::size_t b = 0; b < nb; ++b) {
      if (valid[b] != 1) continue;
      std::vector<double> x(snapshots);
      bool finite = true;
      for (std::size_t t = 0; t < snapshots && finite; ++t) finite = std::isfinite(x[t] = s_->series[q][t * nb + b]);
      if (finite) taus.push_back(integrated_autocorrelation_time(x));
    }
    if (!taus.empty()) tau = std::max(tau, quantile(taus, 0.9));
  }
  sum.autocorrelation_snapshots = tau;
  const auto per = static_cast<std::size_t>(s_->per_block);
  const std::size_t wanted = static_cast<std::size_t>(std::ceil(2 * tau));
  const std::size_t group = std::max<std::size_t>(1, (wanted + per - 1) / per);  // elementary blocks per block
  // Only whole elementary blocks of `per` snapshots; a short last one is left out.
  std::size_t full = s_->blocks.size();
  if (full > 0 && s_->blocks.back().snapshots() != s_->per_block) --full;
  const std::size_t n = full / group;
  sum.block_length = static_cast<std::int64_t>(group * per);
  std::vector<std::vector<double>> err(names.size(), std::vector<double>(nb, NAN));
  if (n >= min_blocks) {
    sum.blocks = static_cast<std::int64_t>(n);
    std::vector<std::vector<double>> values(names.size(), std::vector<double>(n * nb));  // block-major
    for (std::size_t k = 0; k < n; ++k) {
      BinAccumulator block(s_->g, s_->o);
      for (std::size_t e = k * group; e < (k + 1) * group; ++e) block.merge(s_->blocks[e]);
      const FieldSet f = derive(block.primaries(), s_->bins, s_->g, s_->o);
      for (std::size_t q = 0; q < names.size(); ++q) std::copy_n(f.at(names[q]).data.begin(), nb, values[q].begin() + k * nb);
    }
    // Only bins with a value in every block: a bin empty in some blocks has no batch-means error.
    std::vector<double> blocks(n);
    for (std::size_t q = 0; q < names.size(); ++q)
      for (std::size_t b = 0; b < nb; ++b) {
        for (std::size_t k = 0; k < n; ++k) blocks[k] = values[q][k * nb + b];
        err[q][b] = batch_means_error(blocks);
      }
  }
  for (std::size_t q = 0; q < names.size(); ++q) {
    const Field& of = fields.at(names[q]);
    Field& e = fields[names[q] + "_err"];
    e.data = err[q];
    e.components = 1;
    e.unit = of.unit;
    e.description = "statistical error of " + names[q] + " (batch means: standard deviation of the values of " +
                    std::to_string(n) + " blocks of " + std::to_string(group * per) + " snapshots over sqrt(blocks))";
  }
  add_velocity_fluctuation(fields, snapshots);
  const auto& I = fields.at("I").data;
  const auto& I_err = fields.at("I_err").data;
  for (std::size_t b = 0; b < nb; ++b)
    if (valid[b] == 1 && I[b] > 2 * I_err[b] && !(I[b] >= sum.smallest_resolved_I)) sum.smallest_resolved_I = I[b];
  return sum;
}

}  // namespace rheodrum
