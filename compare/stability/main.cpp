// `stability`: numerical growth rates of the linearised μ(I) equations with PETSc/SLEPc (SPEC §6).
//   stability state --law JopMuI --coefficients FILE --I 0.01 [--p 1000] [--levels 8,16,32] [--nonlocal-A 0.48]
//   stability map dem.h5 --law JopMuI --coefficients FILE [-o stability.h5] [--levels 8,16]
//   stability dispersion --coefficients FILE --I 0.001 [--p 1000] [--A 0.48] [-o table.tsv]
//   stability shear --law JopMuI --coefficients FILE --I 0.005 [--p 1000] [--box 32] [--levels 16,32,64]
//       [--modes 8:1,1:10] [--dt 1e-5,1e-4] [--outer 1,8] [-o shear.json]
//   stability cells TABLE --law JopMuI --coefficients FILE [--stencil face] [--box-cells 32] [--dt DT] -o OUT.tsv
// For a frozen uniform state (a law at I and p, with a regularisation) on a periodic box of side
// --box bead diameters, the largest growth rate at each grid level: bounded where the state is
// well-posed (C < 0), growing as the square of the largest resolved wavenumber where it is not.
// `dispersion`: the short-wave growth rate against k of the Jop law and of the non-local
// fluidity built on it (μs = μ₁, μ₂, I₀ of the file's JopMuICoeffs, and A) on the same state,
// from the frozen-coefficient formulas of MuILaws.hpp (no eigen solve).
// `shear`: the state as uniform simple shear u = γ̇ y e_x in a periodic box of N × N cells (the
// verification case continuum/verification/shear-growth): for each lattice wave (m, n), k = 2π (m, n)/L,
// the semi-discrete rate of OpenFOAM's collocated grid with the viscosity at cells or at faces
// beside the continuous one (muI::collocated_growth_rate), the fastest wave of each, and with --dt
// (and --outer) the rate through granularInterFoam's time step (muI::collocated_step_rate).
#include <CLI/CLI.hpp>
#include <slepcsys.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "DemRun.hpp"
#include "Hdf5File.hpp"
#include "LawCoefficients.hpp"
#include "LinearisedMuI.hpp"
#include "FileCommit.hpp"

using namespace rheodrum;

namespace {

struct GranularMaterial {
  RuntimeLaw law;
  std::string regularisation = "none";  // none | viscosityCap | minStrainRate
  double nu_max = 0.1, gamma_dot_min = 1e-3;
  double rho = 1500, rho_p = 2500, d = 0.003;
  bool nonlocal = false;  // law nonlocalFluidity: a wave's state depends on its wavenumber
  muI::NonlocalFluidityLaw fluidity = {};
};

// A run-time law as MuILaws.hpp's templates take one (μ and μ'; ν = I μ'/μ).
struct RuntimeLawView {
  const RuntimeLaw& law;
  double mu(double I) const { return law.mu(I); }
  double dmu_dI(double I) const { return law.nu(I) * law.mu(I) / I; }
};

// The non-local fluidity on a file's JopMuICoeffs (μs = μ₁, μ₂, I₀) with amplitude A.
muI::NonlocalFluidityLaw nonlocal_on_jop(const Coefficients& jop, double A) {
  return muI::NonlocalFluidityLaw::on(muI::JopLaw::from(coefficient_values(muI::JopLaw::name(), jop).data()), A);
}

// The frozen state of the material at (I, p) with its regularisation (MuILaws.hpp's); for the
// non-local fluidity, its local limit (the waves' states: WaveStates).
muI::FrozenState capped(const GranularMaterial& m, const muI::FrozenState& s) {
  return m.regularisation == "viscosityCap" ? muI::capped_frozen_state(s, m.nu_max) : s;
}

muI::FrozenState frozen(const GranularMaterial& m, double I, double p) {
  if (m.nonlocal) return capped(m, muI::nonlocal_frozen_state(m.fluidity, I, p, m.rho, m.rho_p, m.d, 0.0));
  if (m.regularisation == "minStrainRate")
    return muI::min_strain_rate_frozen_state(RuntimeLawView{m.law}, I, p, m.rho, m.rho_p, m.d, m.gamma_dot_min);
  return capped(m, muI::frozen_state(RuntimeLawView{m.law}, I, p, m.rho, m.rho_p, m.d));
}

GranularMaterial material(const std::string& law, const std::string& file, const std::string& reg, double nu_max,
                  double gmin) {
  const auto laws = read_coefficient_file(file);
  const auto it = laws.find(law);
  if (it == laws.end()) throw std::runtime_error(file + ": no " + law + "Coeffs");
  GranularMaterial m{make_law(law, it->second)};
  m.regularisation = reg, m.nu_max = nu_max, m.gamma_dot_min = gmin;
  if (law == muI::NonlocalFluidityLaw::name()) {
    if (reg == "minStrainRate") throw std::runtime_error("--regularisation minStrainRate: not a regularisation of " + law);
    m.nonlocal = true;
    m.fluidity = muI::NonlocalFluidityLaw::from(coefficient_values(law, it->second).data());
  }
  return m;
}

// The wavenumber the fluidity's Laplacian gives a wave: |k̃| on the grid (OpenFOAM's compact
// Laplacian, whichever stencil the stress has), |k| for the continuous equations.
double fluidity_wavenumber(double kx, double ky, double h, muI::ViscosityStencil stencil) {
  if (stencil == muI::ViscosityStencil::continuous) return std::hypot(kx, ky);
  return std::hypot(2.0 / h * std::sin(0.5 * kx * h), 2.0 / h * std::sin(0.5 * ky * h));
}

// The frozen states the waves of one state (I, p) of a material see, worked out once: a local
// law's one state; the non-local fluidity's linearisation, δg eliminated per wave at the symbol
// of the fluidity's Laplacian. A wave's rates in simple shear: semi-discrete, and through a step.
class WaveStates {
 public:
  WaveStates(const GranularMaterial& m, double I, double p) : m_(m), local_(frozen(m, I, p)) {
    if (m.nonlocal) linearised_ = muI::nonlocal_linearisation(m.fluidity, I, p, m.rho, m.rho_p, m.d);
  }
  const muI::FrozenState& local() const { return local_; }  // a non-local law's: its local limit
  muI::FrozenState at(double kx, double ky, double h, muI::ViscosityStencil stencil) const {
    if (!m_.nonlocal) return local_;
    return capped(m_, muI::eliminate_fluidity(linearised_, fluidity_wavenumber(kx, ky, h, stencil)));
  }
  double rate(double kx, double ky, double h, muI::ViscosityStencil stencil) const {
    return muI::collocated_growth_rate(at(kx, ky, h, stencil), 0.0, 1.0, kx, ky, h, stencil);
  }
  double step_rate(double kx, double ky, double h, muI::ViscosityStencil stencil, const muI::TimeStepping& ts) const {
    return muI::collocated_step_rate(at(kx, ky, h, stencil), 0.0, 1.0, kx, ky, h, stencil, ts);
  }

 private:
  const GranularMaterial& m_;
  muI::FrozenState local_;
  muI::NonlocalFrozenState linearised_ = {};
};

// A text file written whole, then renamed into place.
void write_text_file(const std::string& out, const std::string& text) {
  std::ofstream f(out + ".tmp");
  f << text;
  if (!f.flush()) throw std::runtime_error(out + ": cannot write");
  f.close();
  commit_file(out + ".tmp", out);
}

// The largest growth rate over orientations at each k d in [1e-2, 1e2] of the Jop law (frozen at
// I, p) and of NGF on its coefficients; a table on stdout, and in `out` if given.
int dispersion(const std::string& file, double I, double p, double A, const std::string& out) {
  try {
    const auto laws = read_coefficient_file(file);
    const auto it = laws.find("JopMuI");
    if (it == laws.end()) throw std::runtime_error(file + ": no JopMuICoeffs (the non-local law is built on them)");
    GranularMaterial jop{make_law("JopMuI", it->second)};
    const muI::NonlocalFluidityLaw ngf = nonlocal_on_jop(it->second, A);
    const muI::FrozenState local = frozen(jop, I, p);
    std::string table = "k_d\tk_per_m\tgrowth_JopMuI\tgrowth_nonlocalFluidity\n";
    for (int e = 0; e <= 80; ++e) {
      const double kd = std::pow(10.0, -2.0 + 0.05 * e), k = kd / jop.d;
      const muI::FrozenState nl = muI::nonlocal_frozen_state(ngf, I, p, jop.rho, jop.rho_p, jop.d, k);
      char line[160];
      std::snprintf(line, sizeof line, "%.6g\t%.6g\t%.6g\t%.6g\n", kd, k, muI::max_growth_rate(local, k, 721),
                    muI::max_growth_rate(nl, k, 721));
      table += line;
    }
    std::printf("# growth rate [1/s] against k at I = %g, p = %g Pa: JopMuI (C = %.3g, %s) and nonlocalFluidity "
                "(A = %g, xi = %.3g d)\n%s", I, p, jop.law.wellposedness(I),
                jop.law.wellposedness(I) > 0 ? "ill-posed" : "well-posed", A,
                ngf.cooperativity_length(ngf.mu(I), 1.0), table.c_str());
    if (!out.empty()) write_text_file(out, table);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stability: error: %s\n", e.what());
    return 1;
  }
}

// One wave of the sheared box: its rates for each stencil, and per time step what Euler makes of them.
struct ShearWave {
  int m, n;
};

// The fastest wave of a periodic N × N box of side L in simple shear (k and −k are one wave: m ≥ 0),
// for one stencil; its semi-discrete rate in *rate.
ShearWave fastest_lattice_wave(const WaveStates& w, int N, double L, muI::ViscosityStencil stencil, double* rate) {
  const double two_pi = 2.0 * 3.14159265358979323846, h = L / N;
  double best = -1e300;
  ShearWave arg = {0, 1};
  for (int mx = 0; mx <= N / 2; ++mx)
    for (int my = -N / 2 + 1; my <= N / 2; ++my) {
      if (mx == 0 && my <= 0) continue;
      const double r = w.rate(two_pi * mx / L, two_pi * my / L, h, stencil);
      if (r > best) best = r, arg = ShearWave{mx, my};
    }
  *rate = best;
  return arg;
}

// `stability cells`: for each row (I, p [Pa], h [m]) of a table, the fastest wave of a periodic
// box of N cells of size h in simple shear, semi-discrete and through a time step dt (the
// predicted cell-scale growth of a continuum drum's cells; continuum/studies/growth-study).
int cells(const GranularMaterial& m, const std::string& in, int N, muI::ViscosityStencil stencil, double dt, int outer,
          const std::string& out) {
  std::ifstream f(in);
  if (!f) throw std::runtime_error(in + ": cannot read");
  std::string table = "I\tp\th\tC\tsemi_discrete\tstep\tm\tn\n", line;
  std::size_t row = 0;
  while (std::getline(f, line)) {
    ++row;
    if (line.empty() || line[0] == '#') continue;
    double I = 0, p = 0, h = 0;
    if (std::sscanf(line.c_str(), "%lf %lf %lf", &I, &p, &h) != 3 || !(I > 0 && p > 0 && h > 0))
      throw std::runtime_error(in + ":" + std::to_string(row) + ": expected three positive numbers I p h, got '" + line + "'");
    double semi = 0;
    const WaveStates states(m, I, p);
    const ShearWave w = fastest_lattice_wave(states, N, N * h, stencil, &semi);
    const double two_pi = 2.0 * 3.14159265358979323846, L = N * h;
    const muI::TimeStepping ts = {dt, outer};
    const double step = dt > 0 ? states.step_rate(two_pi * w.m / L, two_pi * w.n / L, h, stencil, ts) : semi;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.9g\t%.9g\t%.9g\t%.6g\t%.9g\t%.9g\t%d\t%d\n", I, p, h, m.law.wellposedness(I), semi,
                  step, w.m, w.n);
    table += buf;
  }
  write_text_file(out, table);
  return 0;
}

std::string shear_json_wave(const WaveStates& states, const ShearWave& w, double L, int N,
                            const std::vector<double>& dts, const std::vector<int>& outers) {
  const double two_pi = 2.0 * 3.14159265358979323846, h = L / N, kx = two_pi * w.m / L, ky = two_pi * w.n / L;
  const struct { const char* name; muI::ViscosityStencil st; } stencils[] = {
      {"continuous", muI::ViscosityStencil::continuous}, {"cell", muI::ViscosityStencil::cell},
      {"face", muI::ViscosityStencil::face}};
  char buf[256];
  std::snprintf(buf, sizeof buf, "{\"m\": %d, \"n\": %d, \"kx\": %.9g, \"ky\": %.9g", w.m, w.n, kx, ky);
  std::string out = buf;
  for (const auto& st : stencils) {
    std::snprintf(buf, sizeof buf, ", \"%s\": %.9g", st.name, states.rate(kx, ky, h, st.st));
    out += buf;
    if (st.st == muI::ViscosityStencil::continuous) continue;
    std::string steps;
    for (double dt : dts)
      for (int outer : outers) {
        const muI::TimeStepping ts = {dt, outer};
        std::snprintf(buf, sizeof buf, "%s{\"dt\": %.9g, \"outer\": %d, \"rate\": %.9g}", steps.empty() ? "" : ", ", dt,
                      outer, states.step_rate(kx, ky, h, st.st, ts));
        steps += buf;
      }
    out += std::string(", \"") + st.name + "_steps\": [" + steps + "]";
  }
  return out + "}";
}

int shear(const GranularMaterial& m, double I, double p, double box, const std::vector<int>& levels,
          const std::vector<std::string>& mode_args, const std::vector<double>& dts, const std::vector<int>& outers,
          const std::string& out) {
  std::vector<ShearWave> modes;
  for (const std::string& a : mode_args) {
    ShearWave w{};
    char tail = 0;
    if (std::sscanf(a.c_str(), "%d:%d%c", &w.m, &w.n, &tail) != 2 || (w.m == 0 && w.n == 0))
      throw std::runtime_error("--modes: '" + a + "' is not M:N with integers, not both 0 (e.g. 8:1)");
    modes.push_back(w);
  }
  const WaveStates states(m, I, p);
  const muI::FrozenState& s = states.local();
  const double L = box * m.d, gd = I * std::sqrt(p / m.rho_p) / m.d;
  std::printf("%s at I = %g, p = %g Pa as simple shear (gamma_dot = %.6g 1/s), box %g d: eta = %.5g Pa s, C(I) = %.4g%s\n",
              m.law.name.c_str(), I, p, gd, box, s.eta, m.law.wellposedness(I),
              m.nonlocal ? " (its local limit's; each wave's state has the fluidity eliminated at its wavenumber)" : "");
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"law\": \"%s\", \"I\": %.9g, \"p\": %.9g, \"gamma_dot\": %.9g, \"eta\": %.9g, \"rho\": %.9g, "
                "\"a\": %.9g, \"b\": %.9g, \"C\": %.9g, \"box\": %.9g, \"side\": %.9g, \"levels\": [",
                m.law.name.c_str(), I, p, gd, s.eta, s.rho, s.a, s.b, m.law.wellposedness(I), box, L);
  std::string json = buf;
  const double two_pi = 2.0 * 3.14159265358979323846;
  for (std::size_t li = 0; li < levels.size(); ++li) {
    const int N = levels[li];
    const double h = L / N;
    double best[3];
    ShearWave arg[3];
    const muI::ViscosityStencil sts[3] = {muI::ViscosityStencil::continuous, muI::ViscosityStencil::cell,
                                          muI::ViscosityStencil::face};
    for (int k = 0; k < 3; ++k) arg[k] = fastest_lattice_wave(states, N, L, sts[k], &best[k]);
    std::printf("N = %d: fastest wave, continuous %+.5g 1/s at (%d, %d); cell viscosity %+.5g at (%d, %d); face "
                "viscosity %+.5g at (%d, %d)\n", N, best[0], arg[0].m, arg[0].n, best[1], arg[1].m, arg[1].n, best[2],
                arg[2].m, arg[2].n);
    std::snprintf(buf, sizeof buf, "%s{\"N\": %d, \"h\": %.9g, \"fastest\": {\"continuous\": ", li ? ", " : "", N, h);
    json += buf + shear_json_wave(states, arg[0], L, N, dts, outers) + ", \"cell\": " +
            shear_json_wave(states, arg[1], L, N, dts, outers) + ", \"face\": " +
            shear_json_wave(states, arg[2], L, N, dts, outers) + "}, \"modes\": [";
    for (std::size_t k = 0; k < modes.size(); ++k) {
      const ShearWave& w = modes[k];
      const double kx = two_pi * w.m / L, ky = two_pi * w.n / L;
      std::printf("  wave (%d, %d), %.3g cells per wavelength: continuous %+.5g, cell %+.5g, face %+.5g 1/s\n", w.m,
                  w.n, N / std::hypot(double(w.m), double(w.n)),
                  states.rate(kx, ky, h, sts[0]), states.rate(kx, ky, h, sts[1]), states.rate(kx, ky, h, sts[2]));
      json += (k ? ", " : "") + shear_json_wave(states, w, L, N, dts, outers);
    }
    json += "]}";
  }
  json += "]}\n";
  if (!out.empty()) write_text_file(out, json);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rheodrum stability: numerical growth rates of the linearised mu(I) equations (PETSc/SLEPc)"};
  app.require_subcommand(1);
  std::string law = "JopMuI", coeffs, reg = "none", dem_h5, run, out = "stability.h5";
  double I = 0.01, p = 1000, nu_max = 0.1, gmin = 1e-3, box = 32;
  std::vector<int> levels = {8, 16, 32};
  // The granular material of a subcommand: its law, coefficients and regularisation.
  const auto add_material = [&](CLI::App* c) {
    c->add_option("--law", law, "JopMuI, daCruzMuI, logLinearMuI, BarkerGrayMuI or nonlocalFluidity (shear, cells)")
        ->capture_default_str();
    c->add_option("--coefficients", coeffs, "OpenFOAM coefficient file (muIFits, muILiterature)")->required()
        ->check(CLI::ExistingFile);
    c->add_option("--regularisation", reg, "none, viscosityCap (--nuMax) or minStrainRate (--gammaDotMin)")
        ->check(CLI::IsMember({"none", "viscosityCap", "minStrainRate"}))->capture_default_str();
    c->add_option("--nuMax", nu_max, "[m2/s]")->check(CLI::PositiveNumber)->capture_default_str();
    c->add_option("--gammaDotMin", gmin, "[1/s]")->check(CLI::PositiveNumber)->capture_default_str();
  };
  for (CLI::App* c : {app.add_subcommand("state", "One frozen state at increasing resolution"),
                      app.add_subcommand("map", "The growth exponent of every valid bin of a DEM run")}) {
    add_material(c);
    c->add_option("--box", box, "Periodic box side in bead diameters")->check(CLI::PositiveNumber)->capture_default_str();
    c->add_option("--levels", levels, "Grid sizes N (map: the last two)")->delimiter(',')->check(CLI::Range(4, 256));
  }
  double A = 0.48;
  CLI::App* disp = app.add_subcommand("dispersion", "Growth rate against k: the Jop law and the non-local fluidity on it");
  disp->add_option("--coefficients", coeffs, "OpenFOAM coefficient file with JopMuICoeffs")->required()
      ->check(CLI::ExistingFile);
  disp->add_option("--I", I, "Inertial number")->check(CLI::PositiveNumber)->capture_default_str();
  disp->add_option("--p", p, "Pressure [Pa]")->check(CLI::PositiveNumber)->capture_default_str();
  disp->add_option("--A", A, "The non-local amplitude A")->check(CLI::NonNegativeNumber)->capture_default_str();
  disp->add_option("-o,--out", out, "Table (TSV)");
  std::vector<std::string> modes;
  std::vector<double> dts;
  CLI::App* sh = app.add_subcommand("shear", "The state as uniform simple shear on OpenFOAM's collocated grid: "
                                             "rates per wave and stencil (continuum/verification/shear-growth)");
  add_material(sh);
  sh->add_option("--I", I, "Inertial number")->check(CLI::PositiveNumber)->capture_default_str();
  sh->add_option("--p", p, "Pressure [Pa]")->check(CLI::PositiveNumber)->capture_default_str();
  sh->add_option("--box", box, "Periodic box side in bead diameters")->check(CLI::PositiveNumber)->capture_default_str();
  sh->add_option("--levels", levels, "Grid sizes N")->delimiter(',')->check(CLI::Range(4, 1024));
  sh->add_option("--modes", modes, "Waves M:N, k = 2 pi (M, N)/L")->delimiter(',');
  std::vector<int> outers = {1};
  sh->add_option("--dt", dts, "Time steps [s]: each wave's rate through granularInterFoam's step")->delimiter(',')
      ->check(CLI::PositiveNumber);
  sh->add_option("--outer", outers, "Outer correctors per step (with --dt)")->delimiter(',')->check(CLI::Range(1, 100));
  sh->add_option("-o,--out", out, "JSON");
  std::string cells_in, stencil_name = "face";
  int box_cells = 32, cells_outer = 1;
  double cells_dt = 0;
  CLI::App* ce = app.add_subcommand("cells", "Per row (I, p, h) of a table: the fastest cell-scale wave's rate on "
                                             "OpenFOAM's grid (semi-discrete and through a step)");
  ce->add_option("table", cells_in, "Rows 'I p h' (whitespace-separated; # comments)")->required()->check(CLI::ExistingFile);
  add_material(ce);
  ce->add_option("--stencil", stencil_name, "cell or face")->check(CLI::IsMember({"cell", "face"}))->capture_default_str();
  ce->add_option("--box-cells", box_cells, "Cells N of the periodic box of waves")->check(CLI::Range(4, 256))->capture_default_str();
  ce->add_option("--dt", cells_dt, "Time step [s] (0: semi-discrete only)")->check(CLI::NonNegativeNumber);
  ce->add_option("--outer", cells_outer, "Outer correctors per step")->check(CLI::Range(1, 100));
  ce->add_option("-o,--out", out, "Output table (TSV)")->required();
  CLI::App* st = app.get_subcommand("state");
  double nonlocal_A = -1;
  st->add_option("--nonlocal-A", nonlocal_A,
                 "The non-local fluidity with this A on the file's JopMuICoeffs instead of --law (its fluidity "
                 "an unknown of the eigenproblem)")->check(CLI::NonNegativeNumber);
  st->add_option("--I", I, "Inertial number")->check(CLI::PositiveNumber)->capture_default_str();
  st->add_option("--p", p, "Pressure [Pa]")->check(CLI::PositiveNumber)->capture_default_str();
  CLI::App* mp = app.get_subcommand("map");
  mp->add_option("dem_h5", dem_h5, "Homogenised DEM fields")->required()->check(CLI::ExistingFile);
  mp->add_option("--run", run, "Run (group) of dem.h5; default: the only one");
  mp->add_option("-o,--out", out, "Output HDF5")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (disp->parsed()) return dispersion(coeffs, I, p, A, disp->count("--out") ? out : "");
  if (ce->parsed()) {
    try {
      return cells(material(law, coeffs, reg, nu_max, gmin), cells_in, box_cells,
                   stencil_name == "face" ? muI::ViscosityStencil::face : muI::ViscosityStencil::cell, cells_dt, cells_outer,
                   out);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "stability: error: %s\n", e.what());
      return 1;
    }
  }
  if (sh->parsed()) {
    try {
      return shear(material(law, coeffs, reg, nu_max, gmin), I, p, box, levels, modes, dts, outers,
                   sh->count("--out") ? out : "");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "stability: error: %s\n", e.what());
      return 1;
    }
  }
  if (SlepcInitializeNoArguments()) return 1;
  int rc = 0;
  try {
    GranularMaterial m = material(law, coeffs, reg, nu_max, gmin);
    if (st->parsed() && nonlocal_A >= 0) {
      // The non-local fluidity on the law's Jop coefficients, δg an unknown of the eigenproblem.
      const auto laws = read_coefficient_file(coeffs);
      const auto& c = laws.at("JopMuI");
      const muI::NonlocalFluidityLaw ngf = nonlocal_on_jop(c, nonlocal_A);
      const muI::NonlocalFrozenState s = muI::nonlocal_linearisation(ngf, I, p, m.rho, m.rho_p, m.d);
      const double L = box * m.d;
      std::printf("nonlocalFluidity on JopMuI's coefficients, A = %g, at I = %g, p = %g Pa: xi = %.3g d\n", nonlocal_A, I,
                  p, ngf.cooperativity_length(ngf.mu(I), 1.0));
      std::printf("%6s %12s %16s %16s %8s\n", "N", "k_max [1/m]", "numerical [1/s]", "discrete theory", "ratio");
      double prev = NAN;
      for (int N : levels) {
        const double g = numerical_max_growth_rate(s.base, N, L, &s.fluidity);
        std::printf("%6d %12.4g %16.6g %16.6g %8.3f\n", N, M_PI * N / L, g,
                    discrete_max_growth_rate(s.base, N, L, &s.fluidity), g / prev);
        prev = g;
      }
    } else if (st->parsed()) {
      const double L = box * m.d;
      const muI::FrozenState s = frozen(m, I, p);
      std::printf("%s at I = %g, p = %g Pa (%s): eta = %.4g Pa s, a = %.4g, b = %.4g Pa s; C(I) = %.4g (%s)\n",
                  law.c_str(), I, p, reg.c_str(), s.eta, s.a, s.b, m.law.wellposedness(I),
                  m.law.wellposedness(I) > 0 ? "ill-posed" : "well-posed");
      std::printf("%6s %12s %16s %16s %16s %8s\n", "N", "k_max [1/m]", "numerical [1/s]", "discrete theory",
                  "short-wave(k_max)", "ratio");
      double prev = NAN;
      for (int N : levels) {
        const double g = numerical_max_growth_rate(s, N, L);
        const double kmax = M_PI * N / L;
        std::printf("%6d %12.4g %16.6g %16.6g %16.6g %8.3f\n", N, kmax, g, discrete_max_growth_rate(s, N, L),
                    muI::max_growth_rate(s, kmax), g / prev);
        prev = g;
      }
    } else {
      const DemRun d = read_dem_run(dem_h5, run, 0);
      m.rho = d.bed_packing_fraction * d.bead_density, m.rho_p = d.bead_density, m.d = d.bead_diameter;
      const double L = box * m.d;
      const int n1 = levels.size() > 1 ? levels[levels.size() - 2] : 8, n2 = levels.back();
      const std::size_t nb = d.grid.size();
      std::vector<double> C(nb, NAN), g1(nb, NAN), g2(nb, NAN), exponent(nb, NAN);
      std::size_t done = 0, valid = 0;
      for (std::size_t b = 0; b < nb; ++b) valid += d.valid[b] == 1 && d.I[b] > 0 && d.p[b] > 0;
      for (std::size_t b = 0; b < nb; ++b) {
        if (!(d.valid[b] == 1 && d.I[b] > 0 && d.p[b] > 0)) continue;
        const muI::FrozenState s = frozen(m, d.I[b], d.p[b]);
        C[b] = m.law.wellposedness(d.I[b]);
        g1[b] = numerical_max_growth_rate(s, n1, L);
        g2[b] = numerical_max_growth_rate(s, n2, L);
        // Growth ∝ k^e: e = log(g2/g1)/log(n2/n1) where the state grows at all; ≤ 0 means bounded.
        exponent[b] = g1[b] > 0 && g2[b] > 0 ? std::log(g2[b] / g1[b]) / std::log(double(n2) / n1) : 0.0;
        if (++done % 25 == 0) std::fprintf(stderr, "stability map: %zu/%zu bins\n", done, valid);
      }
      const std::size_t ny = d.grid.ny(), nx = d.grid.nx();
      {
        Hdf5File f = Hdf5File::create(out + ".tmp");
        f.attribute("/", "format", std::string("rheodrum-stability-map"));
        f.attribute("/", "law", law);
        f.attribute("/", "regularisation", reg);
        f.attribute("/", "dem_run", d.name);
        f.attribute("/", "levels", std::to_string(n1) + "," + std::to_string(n2));
        f.write("x_edges", d.grid.x_edges, d.grid.x_edges.size(), 1);
        f.write("y_edges", d.grid.y_edges, d.grid.y_edges.size(), 1);
        f.write("C", C, {ny, nx});
        f.write("growth_coarse", g1, {ny, nx});
        f.write("growth_fine", g2, {ny, nx});
        f.write("exponent", exponent, {ny, nx});
        f.attribute("exponent", "description",
                    std::string("growth rate ~ k_max^exponent between the two levels; 0 where no growth (bounded)"));
      }
      commit_file(out + ".tmp", out);
      std::size_t ill = 0, growing = 0, agree = 0;
      for (std::size_t b = 0; b < nb; ++b)
        if (std::isfinite(C[b])) {
          ill += C[b] > 0, growing += exponent[b] > 1.5;
          agree += (C[b] > 0) == (exponent[b] > 1.5);
        }
      std::printf("%s (%s) on %s: %zu bins; C > 0 in %zu; numerical growth ~k^2 (exponent > 1.5) in %zu; "
                  "the two agree in %zu. Written: %s\n",
                  law.c_str(), reg.c_str(), d.name.c_str(), done, ill, growing, agree, out.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stability: error: %s\n", e.what());
    rc = 1;
  }
  SlepcFinalize();
  return rc;
}
