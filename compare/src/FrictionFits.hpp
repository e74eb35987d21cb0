#pragma once
// The fits of SPEC §4 on the valid bins of dem.h5: the three friction laws μ(I) and φ(I).
#include <cmath>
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

// The stress norm of μ = |τ|/p (SPEC §3, §7): SPEC's |τ|_J = sqrt(½ τ:τ) (τ_xy in simple shear),
// the continuum's; or the standard sqrt(τ:τ) = √2 |τ|_J, as papers also write it.
enum class StressNorm { Jop, Standard };
const char* stress_norm_name(StressNorm n);
const char* stress_norm_definition(StressNorm n);  // for tables and figures
inline StressNorm other_stress_norm(StressNorm n) { return n == StressNorm::Jop ? StressNorm::Standard : StressNorm::Jop; }
inline double stress_norm_factor(StressNorm n) { return n == StressNorm::Standard ? std::sqrt(2.0) : 1.0; }

struct FitReport {
  std::string source;
  BinSample sample;          // μ in SPEC's norm
  std::vector<LawFit> laws;  // Jop, da Cruz, log-linear, in SPEC's norm (what the continuum runs)
  std::vector<LawFit> laws_standard;  // the same fitted to μ in the standard norm
  LawFit phi;
  StressNorm norm = StressNorm::Jop;  // the norm the table and fits.json's "laws" give
  bool any() const;          // at least one law fitted
  const std::vector<LawFit>& laws_in(StressNorm n) const { return n == StressNorm::Jop ? laws : laws_standard; }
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
// The laws are fitted in both stress norms; `norm` is the one reported first.
FitReport fit_dem_fields(const std::string& dem_h5, const SampleFilter& f, FitWeight weight,
                         StressNorm norm = StressNorm::Jop);

// "laws": the fits in r.norm, "other_norm": {"stress_norm", "laws"} in the other; muIFits is
// always in SPEC's norm, the continuum's.
std::string fits_json(const FitReport& r, const SampleFilter& f, FitWeight weight);
std::string fits_table(const FitReport& r);
// The fitted coefficients as OpenFOAM dictionary entries (JopMuICoeffs, daCruzMuICoeffs,
// logLinearMuICoeffs), ready to #include in a continuum case's transportProperties.
// Laws a continuum cannot use (μ ≤ 0 somewhere in 1e-6 ≤ I ≤ 1e3) are left out, with the reason.
std::string openfoam_fragment(const FitReport& r);
std::string continuum_unusable(const LawFit& l);  // why not, or empty

}  // namespace rheodrum
