// Friction-law fits: known parameters recovered from synthetic data with noise, standard errors
// that agree with a bootstrap, clear errors for degenerate input, and the figure step.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "FrictionFits.hpp"
#include "Hdf5File.hpp"
#include "LawCoefficients.hpp"
#include "MuILaws.hpp"

using namespace rheodrum;
namespace fs = std::filesystem;

namespace {
struct Synthetic {
  std::vector<double> I, mu;
};
// I log-uniform in [1e-3, 1], Gaussian noise σ on μ.
Synthetic draw(const FitModel& m, const std::vector<double>& truth, double sigma, unsigned seed, std::size_t n = 300) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(std::log(1e-3), 0.0);
  std::normal_distribution<double> noise(0.0, sigma);
  Synthetic s;
  for (std::size_t i = 0; i < n; ++i) {
    const double I = std::exp(u(rng));
    s.I.push_back(I);
    s.mu.push_back(m.value(I, truth.data()) + noise(rng));
  }
  return s;
}

void check_recovery(const FitModel& m, const std::vector<double>& truth) {
  const Synthetic s = draw(m, truth, 0.02, 42);
  const FitResult f = fit(m, s.I, s.mu);
  ASSERT_EQ(f.value.size(), truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k)
    EXPECT_NEAR(f.value[k], truth[k], 2 * f.std_error[k]) << m.name << " " << m.parameters[k];
  EXPECT_NEAR(f.rmse, 0.02, 0.003);

  // Bootstrap: refit resampled data; the spread of each parameter against its standard error.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, s.I.size() - 1);
  const int B = 200;
  std::vector<double> sum(truth.size()), sum2(truth.size());
  for (int b = 0; b < B; ++b) {
    Synthetic r;
    for (std::size_t i = 0; i < s.I.size(); ++i) {
      const std::size_t j = pick(rng);
      r.I.push_back(s.I[j]);
      r.mu.push_back(s.mu[j]);
    }
    const FitResult fb = fit(m, r.I, r.mu);
    for (std::size_t k = 0; k < truth.size(); ++k) {
      sum[k] += fb.value[k];
      sum2[k] += fb.value[k] * fb.value[k];
    }
  }
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double mean = sum[k] / B, sd = std::sqrt(sum2[k] / B - mean * mean);
    EXPECT_NEAR(f.std_error[k], sd, 0.3 * sd) << m.name << " " << m.parameters[k];
  }
}
}  // namespace

TEST(Fits, JopRecoversKnownParameters) { check_recovery(jop_model(), {0.38, 0.64, 0.28}); }
TEST(Fits, DaCruzRecoversKnownParameters) { check_recovery(da_cruz_model(), {0.3, 0.9}); }
TEST(Fits, LogLinearRecoversKnownParameters) { check_recovery(log_linear_model(), {0.55, 0.03, 0.2}); }

TEST(Fits, DegenerateInputIsAnErrorNotAFit) {
  EXPECT_THROW(fit(jop_model(), {0.1, 0.2, 0.3}, {0.4, 0.5, 0.55}), FitError);  // 3 points, 3 parameters
  try {
    fit(da_cruz_model(), std::vector<double>(20, 0.1), std::vector<double>(20, 0.4));
    ADD_FAILURE() << "all I equal must not fit";
  } catch (const FitError& e) {
    EXPECT_NE(std::string(e.what()).find("not determined"), std::string::npos) << e.what();
  }
  std::vector<double> I{0.01, 0.02, 0.05, 0.1, 0.2}, mu{0.4, 0.42, NAN, 0.5, 0.55};
  try {
    fit(da_cruz_model(), I, mu);
    ADD_FAILURE() << "NaN must not fit";
  } catch (const FitError& e) {
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
  }
}

// Levenberg–Marquardt out of evaluations: reported as not converged (in the law's result, fits.json
// and the OpenFOAM fragment), never as fitted; with its budget the same data fit.
TEST(Fits, AFitThatDoesNotConvergeIsReportedAsNotConverged) {
  FitModel m = jop_model();
  m.start = {0.2, 1.5, 0.01};  // far from the truth: Levenberg–Marquardt needs many steps
  const Synthetic s = draw(m, {0.38, 0.64, 0.28}, 0.02, 11);
  EXPECT_THROW(fit(m, s.I, s.mu, {}, 3), FitNotConverged);
  FitReport r;
  r.source = "synthetic";
  r.laws = {fit_law(m, s.I, s.mu, {}, 3), fit_law(da_cruz_model(), s.I, s.mu, {}), fit_law(log_linear_model(), s.I, s.mu, {})};
  r.phi = fit_law(phi_model(), s.I, s.mu, {});
  const LawFit& stopped = r.laws[0];
  EXPECT_FALSE(stopped.ok());
  EXPECT_FALSE(stopped.converged);
  EXPECT_NE(stopped.error.find("not converged"), std::string::npos) << stopped.error;
  const std::string json = fits_json(r, {}, FitWeight::None);
  EXPECT_NE(json.find("\"JopMuI\": {\"error\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"converged\": false"), std::string::npos) << json;
  EXPECT_EQ(openfoam_fragment(r).find("JopMuICoeffs\n{"), std::string::npos) << openfoam_fragment(r);
  EXPECT_NE(openfoam_fragment(r).find("logLinearMuICoeffs\n{"), std::string::npos) << openfoam_fragment(r);
  const LawFit full = fit_law(m, s.I, s.mu, {});
  ASSERT_TRUE(full.ok()) << full.error;
  EXPECT_TRUE(full.converged);
  EXPECT_FALSE(full.result.stopped_by.empty());
}

TEST(Fits, LawsAndDerivatives) {
  const muI::JopLaw j = muI::JopLaw::literature();
  EXPECT_NEAR(j.mu1, std::tan(20.9 * std::numbers::pi / 180), 1e-15);
  EXPECT_NEAR(j.mu(j.I0), 0.5 * (j.mu1 + j.mu2), 1e-15);
  const double h = 1e-6, I = 0.1;
  EXPECT_NEAR(j.dmu_dI(I), (j.mu(I + h) - j.mu(I - h)) / (2 * h), 1e-8);
  const muI::LogLinearLaw l{0.5, 0.03, 0.2};
  EXPECT_NEAR(l.dmu_dI(I), (l.mu(I + h) - l.mu(I - h)) / (2 * h), 1e-7);
  EXPECT_NEAR(muI::nu(muI::DaCruzLaw{0.25, 1.1}, 0.5), 0.5 * 1.1 / 0.8, 1e-15);
}

// A dem.h5 of one run (rpm10) whose valid bins are the synthetic sample's.
static void write_dem_fields(const fs::path& path, const Synthetic& s) {
  Hdf5File f = Hdf5File::create(path.string());
  f.create_group("/rpm10");
  const std::size_t n = s.I.size();
  f.write("/rpm10/valid", std::vector<double>(n, 1.0), n, 1);
  f.write("/rpm10/I", s.I, n, 1);
  f.write("/rpm10/mu", s.mu, n, 1);
  f.write("/rpm10/phi", std::vector<double>(n, 0.6), n, 1);
  f.write("/rpm10/count", std::vector<double>(n, 50.0), n, 1);
  f.close();
}

// The standard stress norm |τ| = √(τ:τ) is √2 SPEC's |τ|_J for every tensor: fitted to μ in it,
// every law's μ-coefficients, their standard errors and the RMSE are √2 SPEC's, I₀ the same;
// fits.json labels both sets and muIFits (the continuum's) is SPEC's whichever is reported first.
TEST(Fits, TheStandardStressNormIsSqrtTwoTimesSpecs) {
  const fs::path path = fs::temp_directory_path() / "rheodrum-test-stress-norm.h5";
  const Synthetic s = draw(jop_model(), {0.38, 0.64, 0.28}, 0.02, 5);
  write_dem_fields(path, s);
  const FitReport spec = fit_dem_fields(path.string(), {}, FitWeight::None);
  const FitReport standard = fit_dem_fields(path.string(), {}, FitWeight::None, StressNorm::Standard);
  ASSERT_EQ(spec.laws.size(), 3u);
  ASSERT_EQ(spec.laws_standard.size(), 3u);
  for (std::size_t l = 0; l < spec.laws.size(); ++l) {
    const LawFit &j = spec.laws[l], &st = spec.laws_standard[l];
    ASSERT_TRUE(j.ok() && st.ok()) << j.model.name << ": " << j.error << st.error;
    for (std::size_t k = 0; k < j.model.parameters.size(); ++k) {
      const double factor = j.model.parameters[k] == "I0" ? 1.0 : std::sqrt(2.0);
      EXPECT_NEAR(st.result.value[k] / j.result.value[k], factor, 1e-3) << j.model.name << " " << j.model.parameters[k];
      EXPECT_NEAR(st.result.std_error[k] / j.result.std_error[k], factor, 1e-2) << j.model.name << " " << j.model.parameters[k];
    }
    EXPECT_NEAR(st.result.rmse / j.result.rmse, std::sqrt(2.0), 1e-6) << j.model.name;
  }
  const std::string json = fits_json(standard, {}, FitWeight::None);
  EXPECT_NE(json.find("\"stress_norm\": \"standard\", \"stress_norm_definition\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"other_norm\": {\"stress_norm\": \"jop\""), std::string::npos) << json;
  EXPECT_EQ(openfoam_fragment(standard), openfoam_fragment(spec));
  EXPECT_NE(fits_table(standard).find("standard stress norm"), std::string::npos);
  fs::remove(path);
}

// muIFits carries the two laws a continuum runs on the Jop fit: the non-local fluidity (μs, μ₂, I₀
// of the fit, the literature's A) and Barker & Gray's partial regularisation (the fit's μ₁, μ₂, I₀
// with their μ∞ and α), each read back as the viscosity models read it.
TEST(Fits, TheJopFitsNonlocalAndBarkerGrayFormsAreWrittenForTheContinuum) {
  const fs::path path = fs::temp_directory_path() / "rheodrum-test-derived-laws.h5";
  const Synthetic s = draw(jop_model(), {0.38, 0.64, 0.28}, 0.02, 5);
  write_dem_fields(path, s);
  const FitReport r = fit_dem_fields(path.string(), {}, FitWeight::None);
  fs::remove(path);
  const LawFit& jop = r.laws[0];
  ASSERT_EQ(jop.model.name, "JopMuI");
  ASSERT_TRUE(jop.ok()) << jop.error;
  const fs::path file = fs::temp_directory_path() / "rheodrum-test-muIFits";
  std::FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_NE(f, nullptr);
  const std::string fragment = openfoam_fragment(r);
  std::fputs(fragment.c_str(), f);
  std::fclose(f);
  const auto coefficients = read_coefficient_file(file.string());
  fs::remove(file);
  const double* v = jop.result.value.data();
  ASSERT_TRUE(coefficients.count("BarkerGrayMuI")) << fragment;
  const auto bg = coefficient_values("BarkerGrayMuI", coefficients.at("BarkerGrayMuI"));
  const muI::BarkerGrayLaw usual = muI::BarkerGrayLaw::make(v[0], v[1], v[2]);
  const std::vector<double> want = {v[0], v[1], v[2], usual.upper.mu_inf, usual.alpha};
  ASSERT_EQ(bg.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(bg[k], want[k], 1e-6 * std::abs(want[k])) << k;
  // Continuous at its switch and equal to the fit's Jop law above it (to μ∞'s term).
  const muI::BarkerGrayLaw law = muI::BarkerGrayLaw::from(bg.data());
  EXPECT_NEAR(law.mu(law.I1N * (1 - 1e-9)), law.mu(law.I1N * (1 + 1e-9)), 1e-6);
  ASSERT_TRUE(coefficients.count("nonlocalFluidity")) << fragment;
  const auto ngf = coefficient_values("nonlocalFluidity", coefficients.at("nonlocalFluidity"));
  EXPECT_NEAR(ngf[0], v[0], 1e-6 * v[0]);
  EXPECT_NEAR(ngf[3], muI::NonlocalFluidityLaw::literature().A, 1e-12);
}
