#include "FrictionFits.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "MuILaws.hpp"
#include "Hdf5File.hpp"
#include "JsonText.hpp"

namespace rheodrum {

namespace {
// A law of MuILaws.hpp as a fit model: its name, its coefficients' names, started from `start`.
template <class Law>
FitModel law_model(std::vector<double> start) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < Law::coefficients; ++k) names.push_back(Law::coefficient(k));
  return {Law::name(), names, std::move(start), [](double I, const double* p) { return Law::from(p).mu(I); },
          [](double I, const double* p, double* g) { Law::from(p).gradient(I, g); },
          [](double f, double* p) { Law::scale_stress(f, p); }};
}
}  // namespace

FitModel jop_model() {
  const muI::JopLaw lit = muI::JopLaw::literature();
  return law_model<muI::JopLaw>({lit.mu1, lit.mu2, lit.I0});
}

FitModel da_cruz_model() {
  const muI::DaCruzLaw lit = muI::DaCruzLaw::literature();
  return law_model<muI::DaCruzLaw>({lit.mu_min, lit.b});
}

FitModel log_linear_model() { return law_model<muI::LogLinearLaw>({0.5, 0.02, 0.0}); }

FitModel phi_model() {
  return {"phi", {"phi0", "a"}, {0.6, 0.1}, [](double I, const double* p) { return p[0] - p[1] * I; },
          [](double I, const double*, double* g) {
            g[0] = 1.0;
            g[1] = -I;
          }};
}

namespace {
std::vector<std::string> run_groups(const std::string& path) {
  const Hdf5File f = Hdf5File::open_read(path);
  std::vector<std::string> out;
  for (const std::string& g : f.group_names("/"))
    if (g != "grid") out.push_back(g);
  return out;
}
std::vector<double> read(const Hdf5File& f, const std::string& name) {
  std::size_t r = 0, c = 0;
  return f.read_doubles(name, r, c);
}
}  // namespace

BinSample read_valid_bins(const std::string& path, const SampleFilter& filter) {
  BinSample s;
  const Hdf5File f = Hdf5File::open_read(path);
  std::vector<std::string> runs = run_groups(path);
  if (!filter.runs.empty()) {
    for (const auto& r : filter.runs)
      if (std::find(runs.begin(), runs.end(), r) == runs.end()) throw FitError(path + ": has no run '" + r + "'");
    runs = filter.runs;
  }
  if (runs.empty()) throw FitError(path + ": holds no runs");
  for (const auto& run : runs) {
    const auto valid = read(f, "/" + run + "/valid"), I = read(f, "/" + run + "/I"), mu = read(f, "/" + run + "/mu"),
               phi = read(f, "/" + run + "/phi"), count = read(f, "/" + run + "/count");
    const bool has_err = f.exists("/" + run + "/mu_err") && f.exists("/" + run + "/phi_err");
    const auto mu_err = has_err ? read(f, "/" + run + "/mu_err") : std::vector<double>(valid.size(), NAN);
    const auto phi_err = has_err ? read(f, "/" + run + "/phi_err") : std::vector<double>(valid.size(), NAN);
    for (std::size_t b = 0; b < valid.size(); ++b) {
      if (valid[b] != 1.0) continue;
      if (!std::isfinite(I[b]) || !std::isfinite(mu[b]) || !std::isfinite(phi[b]))
        throw FitError(path + ": /" + run + ": bin " + std::to_string(b) + " is valid but I, mu or phi is NaN");
      if (I[b] < filter.I_min || I[b] > filter.I_max) continue;
      s.I.push_back(I[b]);
      s.mu.push_back(mu[b]);
      s.phi.push_back(phi[b]);
      s.count.push_back(count[b]);
      s.mu_err.push_back(mu_err[b]);
      s.phi_err.push_back(phi_err[b]);
    }
    s.runs.push_back(run);
  }
  return s;
}

bool FitReport::any() const {
  for (const auto& l : laws)
    if (l.ok()) return true;
  return false;
}

LawFit fit_law(const FitModel& m, const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<double>& w, int max_evaluations) {
  LawFit l{m, {}, {}};
  try {
    l.result = fit(m, x, y, w, max_evaluations);
  } catch (const FitNotConverged& e) {
    l.error = e.what(), l.converged = false;
  } catch (const FitError& e) {
    l.error = e.what();
  }
  return l;
}

const char* fit_weight_name(FitWeight w) {
  return w == FitWeight::None ? "none" : w == FitWeight::Count ? "count" : "error";
}

namespace {
std::vector<double> inverse_variance(const std::vector<double>& err, const std::string& what, const std::string& path) {
  std::vector<double> w;
  for (double e : err) {
    if (!(e > 0) || !std::isfinite(e))
      throw FitError(path + ": --weight error needs a positive statistical error of " + what + " in every bin fitted, and " +
                     what + "_err is missing or not positive there (homogenised in situ, or too few blocks for errors)");
    w.push_back(1.0 / (e * e));
  }
  return w;
}
}  // namespace

const char* stress_norm_name(StressNorm n) { return n == StressNorm::Jop ? "jop" : "standard"; }
const char* stress_norm_definition(StressNorm n) {
  return n == StressNorm::Jop ? "|tau|_J = sqrt(tau:tau/2), SPEC's" : "|tau| = sqrt(tau:tau) = sqrt(2) |tau|_J";
}

FitReport fit_dem_fields(const std::string& path, const SampleFilter& filter, FitWeight weight, StressNorm norm) {
  FitReport r;
  r.source = path;
  r.norm = norm;
  r.sample = read_valid_bins(path, filter);
  std::vector<double> w_mu, w_phi;
  if (weight == FitWeight::Count) w_mu = w_phi = r.sample.count;
  if (weight == FitWeight::Error)
    w_mu = inverse_variance(r.sample.mu_err, "mu", path), w_phi = inverse_variance(r.sample.phi_err, "phi", path);
  // μ and its error in the standard norm; the weights 1/err² scale alike, so the fit is the same
  // problem scaled (its coefficients of μ × √2, I₀ unchanged), solved as such from SPEC's optimum
  // scaled; a law SPEC's norm cannot determine the other cannot either.
  const double f = stress_norm_factor(StressNorm::Standard);
  std::vector<double> mu_standard, w_standard = w_mu;
  for (double m : r.sample.mu) mu_standard.push_back(f * m);
  if (weight == FitWeight::Error)
    for (double& w : w_standard) w /= f * f;
  for (const FitModel& m : {jop_model(), da_cruz_model(), log_linear_model()}) {
    r.laws.push_back(fit_law(m, r.sample.I, r.sample.mu, w_mu));
    if (!r.laws.back().ok()) {
      r.laws_standard.push_back(r.laws.back());
      continue;
    }
    FitModel scaled = m;
    scaled.start = r.laws.back().result.value;
    m.scale_stress(f, scaled.start.data());
    r.laws_standard.push_back(fit_law(scaled, r.sample.I, mu_standard, w_standard));
  }
  r.phi = fit_law(phi_model(), r.sample.I, r.sample.phi, w_phi);
  return r;
}

namespace {
std::string num(double v) { return json_number(v); }
// The fitted law sampled at 200 log-spaced I over the bins' range, for figures (which then need
// no formula of their own).
void json_curve(std::ostringstream& o, const LawFit& l, const BinSample& s) {
  double lo = INFINITY, hi = 0;
  for (double I : s.I) lo = std::min(lo, I), hi = std::max(hi, I);
  lo = std::max(lo, 1e-6);
  o << ", \"curve\": {\"I\": [";
  std::ostringstream mu;
  for (int k = 0; k < 200 && hi > lo; ++k) {
    const double I = lo * std::pow(hi / lo, k / 199.0);
    o << (k ? ", " : "") << num(I);
    mu << (k ? ", " : "") << num(l.model.value(I, l.result.value.data()));
  }
  o << "], \"value\": [" << mu.str() << "]}";
}

void json_fit(std::ostringstream& o, const LawFit& l, const BinSample& s) {
  if (!l.ok()) {
    o << "{\"error\": " << json_string(l.error) << ", \"converged\": " << (l.converged ? "null" : "false") << "}";
    return;
  }
  const FitModel& m = l.model;
  const FitResult& f = l.result;
  o << "{\"parameters\": {";
  for (std::size_t k = 0; k < m.parameters.size(); ++k)
    o << (k ? ", " : "") << "\"" << m.parameters[k] << "\": {\"value\": " << num(f.value[k])
      << ", \"std_error\": " << num(f.std_error[k]) << "}";
  const std::string why = continuum_unusable(l);
  o << "}, \"rmse\": " << num(f.rmse) << ", \"bins\": " << f.points << ", \"converged\": true, \"stopped_by\": "
    << json_string(f.stopped_by) << ", \"iterations\": " << f.iterations
    << ", \"continuum\": " << (why.empty() ? std::string("\"usable\"") : json_string(why));
  json_curve(o, l, s);
  o << "}";
}
}  // namespace

std::string fits_json(const FitReport& r, const SampleFilter& f, FitWeight weight) {
  std::ostringstream o;
  o << "{\n  \"source\": \"" << r.source << "\",\n  \"runs\": [";
  for (std::size_t k = 0; k < r.sample.runs.size(); ++k) o << (k ? ", " : "") << "\"" << r.sample.runs[k] << "\"";
  o << "],\n  \"bins\": " << r.sample.I.size() << ",\n  \"I_range\": [" << num(f.I_min) << ", "
    << (std::isinf(f.I_max) ? std::string("null") : num(f.I_max)) << "],\n  \"weighted\": " << (weight != FitWeight::None ? "true" : "false") << ", \"weight\": \""
    << fit_weight_name(weight) << "\"";
  const StressNorm other = other_stress_norm(r.norm);
  const auto laws = [&](const std::vector<LawFit>& fits, const char* indent) {
    o << "{\n";
    for (std::size_t k = 0; k < fits.size(); ++k) {
      o << indent << "  \"" << fits[k].model.name << "\": ";
      json_fit(o, fits[k], r.sample);
      o << (k + 1 < fits.size() ? ",\n" : "\n");
    }
    o << indent << "}";
  };
  o << ",\n  \"stress_norm\": \"" << stress_norm_name(r.norm) << "\", \"stress_norm_definition\": "
    << json_string(stress_norm_definition(r.norm)) << ", \"laws\": ";
  laws(r.laws_in(r.norm), "  ");
  o << ",\n  \"other_norm\": {\"stress_norm\": \"" << stress_norm_name(other) << "\", \"stress_norm_definition\": "
    << json_string(stress_norm_definition(other)) << ", \"laws\": ";
  laws(r.laws_in(other), "  ");
  o << "},\n  \"phi\": ";
  json_fit(o, r.phi, r.sample);
  o << "\n}\n";
  return o.str();
}

std::string fits_table(const FitReport& r) {
  std::ostringstream o;
  o << "Fits over " << r.sample.I.size() << " valid bins of " << r.sample.runs.size() << " run(s) in " << r.source << "\n";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%-10s %-7s %14s %14s %10s\n", "law", "param", "value", "std. error", "RMSE");
  const std::string header = buf;
  const auto rows = [&](const LawFit& l) {
    const FitModel& m = l.model;
    const FitResult& f = l.result;
    if (!l.ok()) {
      o << m.name << ": not fitted: " << l.error << "\n";
      return;
    }
    for (std::size_t k = 0; k < m.parameters.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%-10s %-7s %14.6g %14.3g %10s\n", k ? "" : m.name.c_str(), m.parameters[k].c_str(),
                    f.value[k], f.std_error[k], k ? "" : num(f.rmse).substr(0, 8).c_str());
      o << buf;
    }
  };
  const StressNorm other = other_stress_norm(r.norm);
  o << "mu = |tau|/p with the " << stress_norm_name(r.norm) << " stress norm (" << stress_norm_definition(r.norm)
    << "):\n" << header;
  for (const auto& l : r.laws_in(r.norm)) rows(l);
  rows(r.phi);
  o << "the same in the " << stress_norm_name(other) << " stress norm (" << stress_norm_definition(other) << "):\n"
    << header;
  for (const auto& l : r.laws_in(other)) rows(l);
  return o.str();
}

std::string continuum_unusable(const LawFit& l) {
  if (!l.ok()) return l.error;
  for (int k = 0; k <= 90; ++k) {  // 1e-6 ≤ I ≤ 1e3: the air and the creeping bed reach both ends
    const double I = std::pow(10.0, -6.0 + k / 10.0), mu = l.model.value(I, l.result.value.data());
    if (!(mu > 0)) return "mu(I) = " + num(mu) + " <= 0 at I = " + num(I) + ": no continuum can run with it";
  }
  return "";
}

std::string openfoam_fragment(const FitReport& r) {
  std::ostringstream o;
  o << "// mu(I) coefficients fitted to the DEM by `compare fit " << r.source << "` (" << r.sample.I.size()
    << " valid bins), mu = |tau|_J/p in SPEC's stress norm (the continuum's). #include this file in "
       "constant/transportProperties.\n";
  for (std::size_t k = 0; k < r.laws.size(); ++k) {
    const std::string dict = r.laws[k].model.name + "Coeffs";
    if (!r.laws[k].ok()) {
      o << "// " << dict << ": not fitted (" << r.laws[k].error << ")\n";
      continue;
    }
    if (const std::string why = continuum_unusable(r.laws[k]); !why.empty()) {
      o << "// " << dict << ": fitted (fits.json) but not written: " << why << "\n";
      continue;
    }
    o << dict << "\n{\n";
    const FitModel& m = r.laws[k].model;
    const FitResult& f = r.laws[k].result;
    for (std::size_t q = 0; q < m.parameters.size(); ++q)
      o << "    " << m.parameters[q] << "    " << num(f.value[q]) << ";  // +- " << num(f.std_error[q]) << "\n";
    o << "}\n";
  }
  // Two laws built on the Jop fit: the non-local fluidity (muS, mu2, I0 as Henann & Kamrin
  // calibrate it) with the literature's A, since the DEM's bins do not give A (its study sweeps it);
  // and Barker & Gray's partial regularisation with their usual muInf and alpha.
  for (const auto& law : r.laws) {
    if (law.model.name != muI::JopLaw::name() || !law.ok() || !continuum_unusable(law).empty()) continue;
    const muI::NonlocalFluidityLaw ngf = muI::NonlocalFluidityLaw::literature();
    const double* v = law.result.value.data();
    o << muI::NonlocalFluidityLaw::name() << "Coeffs { " << muI::NonlocalFluidityLaw::coefficient(0) << " " << num(v[0])
      << "; " << muI::NonlocalFluidityLaw::coefficient(1) << " " << num(v[1]) << "; "
      << muI::NonlocalFluidityLaw::coefficient(2) << " " << num(v[2]) << "; " << muI::NonlocalFluidityLaw::coefficient(3)
      << " " << num(ngf.A) << "; }  // muS, mu2, I0 of the Jop fit; A of Henann & Kamrin (2013)\n";
    const muI::BarkerGrayLaw bg = muI::BarkerGrayLaw::make(v[0], v[1], v[2]);
    const double c[muI::BarkerGrayLaw::coefficients] = {v[0], v[1], v[2], bg.upper.mu_inf, bg.alpha};
    if (!(bg.I1N > 0) || !std::isfinite(bg.ln_A_minus)) {
      o << "// " << muI::BarkerGrayLaw::name() << "Coeffs: not written: the Jop fit with muInf " << num(c[3])
        << " has no well-posed window to regularise below\n";
      continue;
    }
    o << muI::BarkerGrayLaw::name() << "Coeffs {";
    for (std::size_t q = 0; q < muI::BarkerGrayLaw::coefficients; ++q)
      o << " " << muI::BarkerGrayLaw::coefficient(q) << " " << num(c[q]) << ";";
    o << " }  // the Jop fit, partially regularised below I = " << num(bg.I1N) << " (Barker & Gray 2017's muInf, alpha)\n";
  }
  return o.str();
}

}  // namespace rheodrum
