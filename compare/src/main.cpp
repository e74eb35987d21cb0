// The `compare` command: the DEM drum against continuum drums on the DEM's bins
// (`compare dem.h5 foam/...`), and fits of the friction laws to the DEM fields (`compare fit`).
#include <CLI/CLI.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "Bins.hpp"
#include "CompareOutput.hpp"
#include "JsonText.hpp"
#include "FrictionFits.hpp"
#include "Hdf5File.hpp"
#include "FileCommit.hpp"
#include "WallFilm.hpp"

using namespace rheodrum;

namespace {
void write_text(const std::string& path, const std::string& text) {
  {
    std::ofstream f(path + ".tmp");
    f << text;
    if (!f.flush()) throw std::runtime_error(path + ".tmp: cannot write");
  }
  commit_file(path + ".tmp", path);
}

// Runs a program with arguments (no shell); throws if it fails.
void run_program(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + argv[0]);
  if (pid == 0) {
    execv(args[0], args.data());
    std::fprintf(stderr, "compare: error: cannot run %s\n", argv[0].c_str());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(std::filesystem::path(argv[0]).filename().string() + " " + argv[1] + " failed (its message is above)");
}

struct CompareArgs {
  std::vector<std::string> inputs;  // dem.h5, then continuum case directories
  std::string run, out = "report";
  int times = 4;
  bool figures = true;
  CompareOptions options;
};

// A continuum case exported by python/rheodrum/foam_cells.py (VTK's OpenFOAM reader) and read back.
ContinuumCells export_case(const std::string& dir, const std::string& cells_h5, int times) {
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error(dir + ": not a directory (an OpenFOAM case)");
  run_program({std::string(RHEODRUM_PYTHON_PACKAGE_DIR) + "/foam_cells.py", dir, "-o", cells_h5, "--times",
               std::to_string(times)});
  return read_continuum_cells(cells_h5);
}

// `compare drum CASE`: the drum-scale measures of one continuum case on its own, on bins of the
// homogeniser's rule — the same code that measures the DEM in a comparison.
int continuum_drum(const std::string& dir, int times, double bin_d, const std::string& fields_h5, const std::string& json,
                   const CompareOptions& o) {
  const std::string tmp = (std::filesystem::temp_directory_path() / ("rheodrum-cells-" + std::to_string(getpid()) + ".h5")).string();
  ContinuumCells c;
  try {
    c = export_case(dir, tmp, times);
  } catch (...) {
    std::filesystem::remove(tmp);
    throw;
  }
  std::filesystem::remove(tmp);
  const Bins bins(bin_d * c.particle_diameter, c.drum_radius, c.thickness);
  BinGrid g;
  for (std::size_t k = 0; k <= bins.nx(); ++k) g.x_edges.push_back(bins.origin() + static_cast<double>(k) * bins.width());
  g.y_edges = g.x_edges;
  const SampledContinuum s = sample_onto_bins(c, g);
  const BinnedFlow flow{&g, s.alpha, s.U, c.omega, c.drum_radius};
  const DrumMetrics m = drum_metrics(flow, o.span, o.rigid_tol);
  double fastest = 0;
  for (std::size_t k = 0; k < c.n; ++k)
    if (c.alpha[k] >= kBedOccupancy) fastest = std::max(fastest, std::hypot(c.alpha_U[3 * k], c.alpha_U[3 * k + 1]) / c.alpha[k]);
  const double vw = c.omega * c.drum_radius;
  const WallFilm film = wall_film(c, m, kWallFilmDepth * c.particle_diameter);
  if (!fields_h5.empty()) {
    std::vector<char> bed(s.alpha.size());
    for (std::size_t b = 0; b < bed.size(); ++b) bed[b] = s.alpha[b] >= kBedOccupancy;
    write_drum_fields_h5(g, s, m, film, classify_regions(flow, m, bed, o.rigid_tol), c, fields_h5);
  }
  std::printf("%s (t = %g s): angle of repose %.1f deg, surface velocity %.4f m/s down-slope (%.2f x the wall speed), "
              "flowing layer %.1f mm, equilibrium surface %.1f mm deep; fastest granular cell %.2f x the wall speed; "
              "wall cells under the bed: granular fraction %.2f, speed %.2f x the wall's\n",
              dir.c_str(), c.times.back(), m.angle_deg, m.surface_velocity, m.surface_velocity / vw,
              1e3 * m.layer_thickness, 1e3 * m.equilibrium_depth, fastest / vw, film.granular_fraction,
              film.speed_over_wall);
  if (!json.empty())
    write_text(json, "{\"case\": " + json_string(dir) + ", \"time_first\": " + json_number(c.times.front()) +
                         ", \"time_last\": " + json_number(c.times.back()) + ", \"cells\": " + std::to_string(c.n) +
                         ", \"wall_speed_m_s\": " + json_number(vw) + ", \"angle_of_repose_deg\": " +
                         json_number(m.angle_deg) + ", \"surface_velocity_m_s\": " + json_number(m.surface_velocity) +
                         ", \"flowing_layer_thickness_m\": " + json_number(m.layer_thickness) +
                         ", \"equilibrium_depth_m\": " + json_number(m.equilibrium_depth) +
                         ", \"fastest_granular_over_wall\": " + json_number(fastest / vw) +
                         ", \"wall_cells\": " + std::to_string(film.cells) + ", \"wall_granular_fraction\": " +
                         json_number(film.granular_fraction) + ", \"wall_speed_over_wall\": " +
                         json_number(film.speed_over_wall) + "}\n");
  return 0;
}

// `compare drum dem.h5`: the same measures of a DEM run (one group of dem.h5), as a line and,
// with --json, a file.
int dem_drum(const std::string& dem_h5, const std::string& run, const CompareOptions& o, const std::string& json) {
  const DemRun d = read_dem_run(dem_h5, run, 0);
  const DrumMetrics m = drum_metrics(dem_flow(d), o.span, o.rigid_tol);
  const double vw = d.wall_speed();
  std::printf("%s %s: angle of repose %.2f deg, surface velocity %.4f m/s down-slope (%.3f x the wall speed), "
              "flowing layer %.2f mm\n", dem_h5.c_str(), d.name.c_str(), m.angle_deg, m.surface_velocity,
              m.surface_velocity / vw, 1e3 * m.layer_thickness);
  if (!json.empty())
    write_text(json, "{\"run\": " + json_string(d.name) + ", \"wall_speed_m_s\": " + json_number(vw) +
                         ", \"angle_of_repose_deg\": " + json_number(m.angle_deg) + ", \"surface_velocity_m_s\": " +
                         json_number(m.surface_velocity) + ", \"flowing_layer_thickness_m\": " +
                         json_number(m.layer_thickness) + "}\n");
  return 0;
}

int compare_dem_continuum(const CompareArgs& a) {
  const std::string dem_h5 = a.inputs.at(0);
  if (!std::filesystem::is_regular_file(dem_h5)) throw std::runtime_error(dem_h5 + ": no such file (the DEM fields, dem.h5)");
  if (a.inputs.size() < 2) throw std::runtime_error("give at least one continuum case directory after " + dem_h5);
  std::filesystem::create_directories(a.out + "/cells");
  std::vector<ContinuumCells> cases;
  std::set<std::string> names;
  for (std::size_t k = 1; k < a.inputs.size(); ++k) {
    const std::string dir = a.inputs[k];
    std::string name = std::filesystem::absolute(dir).lexically_normal().filename().string();
    if (name.empty()) name = std::filesystem::absolute(dir).lexically_normal().parent_path().filename().string();
    while (names.count(name)) name += "+";
    names.insert(name);
    cases.push_back(export_case(dir, a.out + "/cells/" + name + ".h5", a.times));
    cases.back().name = name;
  }
  const Comparison c = compare_runs(read_dem_run(dem_h5, a.run, cases.front().rpm), cases, a.options);
  write_compare_h5(c, a.out + "/compare.h5");
  write_text(a.out + "/metrics.json", metrics_json(c, dem_h5));
  std::printf("%s", compare_summary(c).c_str());
  std::printf("written: %s/metrics.json, %s/compare.h5\n", a.out.c_str(), a.out.c_str());
  if (a.figures) run_program({std::string(RHEODRUM_PYTHON_PACKAGE_DIR) + "/compare_report.py", a.out});
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rheodrum compare: the DEM drum against continuum drums, and friction-law fits\n"
               "  compare dem.h5 CASE_DIR... [-o report]   DEM against one or more OpenFOAM drum cases\n"
               "  compare fit dem.h5 [-o DIR]              fits of the friction laws"};
  app.require_subcommand(0, 1);
  CompareArgs ca;
  app.add_option("inputs", ca.inputs, "dem.h5, then one or more continuum drum case directories (serial or decomposed)");
  app.add_option("--run", ca.run, "The DEM run (group of dem.h5, e.g. rpm14); default: the one at the cases' speed");
  app.add_option("-o,--out", ca.out, "Report directory (compare.html, metrics.json, compare.h5)")->capture_default_str();
  app.add_option("--times", ca.times, "Average the continuum over its last N write times")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--rigid-tol", ca.options.rigid_tol, "Drum-frame speed / wall speed below which the bed moves with the drum")
      ->check(CLI::Range(1e-6, 1.0))->capture_default_str();
  app.add_option("--span", ca.options.span, "Fit the free surface over |x| < span R")
      ->check(CLI::Range(0.1, 0.95))->capture_default_str();
  app.add_flag("!--no-figures", ca.figures, "Write the numbers only (no compare.html)");
  std::string dem_h5, out = ".";
  SampleFilter filter;
  std::string weight = "none";
  CLI::App* fitc = app.add_subcommand("fit", "Fit the Jop, da Cruz and log-linear laws and phi(I) to the valid bins");
  fitc->add_option("dem_h5", dem_h5, "Homogenised fields (dem homogenise)")->required()->check(CLI::ExistingFile);
  fitc->add_option("-o,--out", out, "Directory for fits.json and muIFits")->capture_default_str();
  fitc->add_option("--I-min", filter.I_min, "Use bins with I >= this")->check(CLI::NonNegativeNumber);
  fitc->add_option("--I-max", filter.I_max, "Use bins with I <= this")->check(CLI::PositiveNumber);
  fitc->add_option("--runs", filter.runs, "Use only these runs (group names, e.g. rpm14)")->delimiter(',');
  fitc->add_option("--weight", weight,
                   "none (the reference study), count (beads per bin) or error (1/err^2 of mu and phi, from dem.h5's *_err)")
      ->check(CLI::IsMember({"none", "count", "error"}))->capture_default_str();
  std::string stress_norm = "jop";
  fitc->add_option("--stress-norm", stress_norm,
                   "jop: mu = |tau|_J/p, |tau|_J = sqrt(tau:tau/2) (SPEC's, the continuum's); standard: sqrt(tau:tau), "
                   "sqrt(2) larger. The other norm's fits are written beside.")
      ->check(CLI::IsMember({"jop", "standard"}))->capture_default_str();
  std::string drum_case;
  int drum_times = 1;
  double drum_bin = 2.5;
  std::string drum_fields;
  std::string drum_run, drum_json;
  CLI::App* drumc = app.add_subcommand("drum", "Drum-scale measures of one continuum case or DEM run (angle, surface velocity, layer)");
  drumc->add_option("case", drum_case, "OpenFOAM drum case directory, or dem.h5")->required();
  drumc->add_option("--run", drum_run, "dem.h5: the run (group, e.g. rpm22); default: the only one");
  drumc->add_option("--json", drum_json, "Also write the measures to this file");
  drumc->add_option("--span", ca.options.span, "Fit the free surface over |x| < span R")
      ->check(CLI::Range(0.1, 0.95))->capture_default_str();
  drumc->add_option("--times", drum_times, "Average over the last N write times")->check(CLI::PositiveNumber)->capture_default_str();
  drumc->add_option("--bin", drum_bin, "Bin size in bead diameters")->check(CLI::Range(0.5, 20.0))->capture_default_str();
  drumc->add_option("--rigid-tol", ca.options.rigid_tol, "Drum-frame speed / wall speed below which the bed moves with the drum")
      ->check(CLI::Range(1e-6, 1.0))->capture_default_str();
  drumc->add_option("--fields", drum_fields,
                    "Also write the fields on the bins (alpha, U, p, I, regularised, C, posedness, region) to this HDF5 file");
  // Only the first argument names a subcommand: a case directory called fit or drum is a case.
  const std::string first = argc > 1 ? argv[1] : "";
  if (first != "fit" && first != "drum") {
    app.remove_subcommand(fitc);
    app.remove_subcommand(drumc);
    fitc = drumc = nullptr;
  }
  CLI11_PARSE(app, argc, argv);
  if (drumc && drumc->parsed()) {
    try {
      if (std::filesystem::is_regular_file(drum_case)) return dem_drum(drum_case, drum_run, ca.options, drum_json);
      return continuum_drum(drum_case, drum_times, drum_bin, drum_fields, drum_json, ca.options);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "compare: error: %s\n", e.what());
      return 1;
    }
  }
  if (!fitc || !fitc->parsed()) {
    if (ca.inputs.empty()) {
      std::printf("%s", app.help().c_str());
      return 2;
    }
    try {
      return compare_dem_continuum(ca);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "compare: error: %s\n", e.what());
      return 1;
    }
  }
  try {
    if (!(filter.I_min < filter.I_max)) throw FitError("--I-min must be below --I-max");
    const FitWeight weighted = weight == "count" ? FitWeight::Count : weight == "error" ? FitWeight::Error : FitWeight::None;
    const FitReport r = fit_dem_fields(dem_h5, filter, weighted, stress_norm == "standard" ? StressNorm::Standard : StressNorm::Jop);
    std::filesystem::create_directories(out);
    write_text(out + "/fits.json", fits_json(r, filter, weighted));
    write_text(out + "/muIFits", openfoam_fragment(r));
    std::printf("%s", fits_table(r).c_str());
    std::printf("written: %s/fits.json, %s/muIFits\n", out.c_str(), out.c_str());
    if (!r.any()) throw FitError(dem_h5 + ": the valid bins determine none of the friction laws");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
