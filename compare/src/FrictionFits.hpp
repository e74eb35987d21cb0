#pragma once
// The fits of SPEC §4 on the valid bins of dem.h5: the three friction laws μ(I) and φ(I).
#include <string>
#include <vector>

#include "LeastSquaresFit.hpp"

namespace rheodrum {

FitModel jop_model();         // μ₁, μ₂, I₀; started from the literature values
FitModel da_cruz_model();     // μ_min, b
FitModel log_linear_model();  // c, d, e
FitModel phi_model();         // φ = φ₀ − a I

// The valid bins of the runs of a dem.h5 file, optionally restricted.
struct BinSample {
  std::vector<double> I, mu, phi, count;
  std::vector<double> mu_err, phi_err;  // statistical errors (NaN where dem.h5 has none)
  std::vector<std::string> runs;  // group names used
};
struct SampleFilter {
  double I_min = 0, I_max = INFINITY;
  std::vector<std::string> runs;  // empty: all
};
BinSample read_valid_bins(const std::string& dem_h5, const SampleFilter& f);

struct LawFit {
  FitModel model;
  FitResult result;
  std::string error;  // why the data did not determine this law (then no result)
  bool converged = true;  // false: Levenberg–Marquardt ran out of evaluations (error says so)
  bool ok() const { return error.empty(); }
};

struct FitReport {
  std::string source;
  BinSample sample;
  std::vector<LawFit> laws;  // Jop, da Cruz, log-linear
  LawFit phi;
  bool any() const;          // at least one law fitted
};

// One law on its own: one the data cannot determine, or whose fit does not converge, is reported
// with the reason, not fitted.
LawFit fit_law(const FitModel& m, const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<double>& w, int max_evaluations = 2000);
// Each law is fitted on its own: one the data cannot determine is reported, not fitted.
// Weights of the bins: none (the reference study's), the bead count, or 1/err² of the fitted
// quantity (weighted least squares on the homogeniser's statistical errors).
enum class FitWeight { None, Count, Error };
const char* fit_weight_name(FitWeight w);
FitReport fit_dem_fields(const std::string& dem_h5, const SampleFilter& f, FitWeight weight);

std::string fits_json(const FitReport& r, const SampleFilter& f, FitWeight weight);
std::string fits_table(const FitReport& r);
// The fitted coefficients as OpenFOAM dictionary entries (JopMuICoeffs, daCruzMuICoeffs,
// logLinearMuICoeffs), ready to #include in a continuum case's transportProperties.
// Laws a continuum cannot use (μ ≤ 0 somewhere in 1e-6 ≤ I ≤ 1e3) are left out, with the reason.
std::string openfoam_fragment(const FitReport& r);
std::string continuum_unusable(const LawFit& l);  // why not, or empty

}  // namespace rheodrum
