// The `compare` command: fits of the friction laws to the DEM fields (and, later, DEM against
// the continuum).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "FrictionFits.hpp"
#include "Hdf5File.hpp"
#include "SnapshotWriter.hpp"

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
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rheodrum compare: friction-law fits of the DEM fields"};
  app.require_subcommand(1);
  std::string dem_h5, out = ".";
  SampleFilter filter;
  std::string weight = "none";
  CLI::App* fitc = app.add_subcommand("fit", "Fit the Jop, da Cruz and log-linear laws and phi(I) to the valid bins");
  fitc->add_option("dem_h5", dem_h5, "Homogenised fields (dem homogenise)")->required()->check(CLI::ExistingFile);
  fitc->add_option("-o,--out", out, "Directory for fits.json and muIFits")->capture_default_str();
  fitc->add_option("--I-min", filter.I_min, "Use bins with I >= this")->check(CLI::NonNegativeNumber);
  fitc->add_option("--I-max", filter.I_max, "Use bins with I <= this")->check(CLI::PositiveNumber);
  fitc->add_option("--runs", filter.runs, "Use only these runs (group names, e.g. rpm14)")->delimiter(',');
  fitc->add_option("--weight", weight, "none (the reference study) or count (beads per bin)")
      ->check(CLI::IsMember({"none", "count"}))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    if (!(filter.I_min < filter.I_max)) throw FitError("--I-min must be below --I-max");
    const bool weighted = weight == "count";
    const FitReport r = fit_dem_fields(dem_h5, filter, weighted);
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
