#include "DemRun.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "Hdf5File.hpp"

namespace rheodrum {

namespace {
std::vector<double> read(const Hdf5File& f, const std::string& name) {
  std::size_t r = 0, c = 0;
  return f.read_doubles(name, r, c);
}
}  // namespace

DemRun read_dem_run(const std::string& path, const std::string& run, double rpm_hint) {
  const Hdf5File f = Hdf5File::open_read(path);
  std::vector<std::string> runs;
  for (const std::string& g : f.group_names("/"))
    if (g != "grid") runs.push_back(g);
  DemRun d;
  if (!run.empty()) {
    if (!f.exists("/" + run)) {
      std::string all;
      for (const auto& r : runs) all += (all.empty() ? "" : ", ") + r;
      throw std::runtime_error(path + ": no run '" + run + "' (has: " + all + ")");
    }
    d.name = run;
  } else if (runs.size() == 1) {
    d.name = runs[0];
  } else {
    for (const auto& r : runs)
      if (std::abs(f.read_double_attribute("/" + r, "rpm") - rpm_hint) < 1e-6 * rpm_hint) d.name = r;
    if (d.name.empty()) throw std::runtime_error(path + ": several runs and none at the continuum's speed; choose one with --run");
  }
  const std::string g = "/" + d.name;
  d.grid.x_edges = read(f, "/grid/x_edges");
  d.grid.y_edges = read(f, "/grid/y_edges");
  d.drum_radius = f.read_double_attribute("/grid", "drum_radius");
  d.bead_diameter = f.read_double_attribute("/grid", "bead_diameter");
  d.bead_density = f.read_double_attribute("/grid", "bead_density");
  d.length_z = f.read_double_attribute("/grid", "length_z");
  d.rpm = f.read_double_attribute(g, "rpm");
  d.omega = f.read_double_attribute(g, "omega");
  // The run's case file travels in dem.h5: fill and bed packing fraction come from it.
  const std::string case_text = f.read_string_attribute(g, "case");
  try {
    const toml::table t = toml::parse(case_text);
    d.fill = t["drum"]["fill"].value_or(0.0);
    d.bed_packing_fraction = t["drum"]["bed_packing_fraction"].value_or(0.6);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(path + g + ": the stored case file does not parse: " + std::string(e.description()));
  }
  d.v = read(f, g + "/v");
  d.v_err = f.exists(g + "/v_err") ? read(f, g + "/v_err") : std::vector<double>(d.v.size(), NAN);
  d.phi = read(f, g + "/phi");
  d.p = read(f, g + "/p");
  d.I = read(f, g + "/I");
  d.mu = read(f, g + "/mu");
  d.gamma_dot = read(f, g + "/gamma_dot");
  std::size_t r = 0, c = 0;
  d.valid = f.read_int64(g + "/valid", r, c);
  if (d.phi.size() != d.grid.size() || d.v.size() != 3 * d.grid.size())
    throw std::runtime_error(path + g + ": fields do not match the grid");
  return d;
}

BinnedFlow dem_flow(const DemRun& d) {
  BinnedFlow f{&d.grid, {}, d.v, d.omega, d.drum_radius, d.v_err};
  for (double phi : d.phi) f.occupancy.push_back(phi / d.bed_packing_fraction);
  return f;
}

void check_same_drum(const DemRun& dem, const ContinuumCells& c) {
  struct Pair {
    const char* what;
    double dem, foam;
    const char* unit;
  };
  const Pair pairs[] = {{"drum diameter", 2 * dem.drum_radius, 2 * c.drum_radius, "m"},
                        {"fill fraction", dem.fill, c.fill, ""},
                        {"bead diameter", dem.bead_diameter, c.particle_diameter, "m"},
                        {"bead density", dem.bead_density, c.particle_density, "kg/m3"},
                        {"drum speed", dem.rpm, c.rpm, "rpm"}};
  for (const Pair& p : pairs)
    if (!(std::abs(p.dem - p.foam) <= 1e-6 * std::max(std::abs(p.dem), std::abs(p.foam)))) {
      std::ostringstream o;
      o << "not the same drum: " << p.what << " is " << p.dem << (*p.unit ? " " : "") << p.unit << " in the DEM run "
        << dem.name << " but " << p.foam << (*p.unit ? " " : "") << p.unit << " in the continuum case " << c.case_dir;
      throw std::runtime_error(o.str());
    }
}

}  // namespace rheodrum
