#include "CompareOutput.hpp"

#include <cstdio>
#include <sstream>

#include "Hdf5File.hpp"
#include "JsonText.hpp"
#include "FileCommit.hpp"

namespace rheodrum {

namespace {
using std::string;

string stats_json(const ErrorStats& s) {
  return "{\"n\": " + std::to_string(s.n) + ", \"mean\": " + json_number(s.mean) + ", \"median\": " +
         json_number(s.median) + ", \"rms\": " + json_number(s.rms) + ", \"p90\": " + json_number(s.p90) + "}";
}

string metrics_object(const DrumMetrics& m) {
  std::ostringstream o;
  o << "{\"angle_of_repose_deg\": " << json_number(m.angle_deg) << ", \"surface_slope\": " << json_number(m.slope)
    << ", \"surface_intercept_m\": " << json_number(m.intercept) << ", \"surface_on_centre_line_m\": "
    << json_number(m.surface_s) << ", \"surface_velocity_m_s\": " << json_number(m.surface_velocity)
    << ", \"flowing_layer_thickness_m\": " << json_number(m.layer_thickness)
    << ", \"equilibrium_surface_depth_m\": " << json_number(m.equilibrium_depth) << "}";
  return o.str();
}

string change_point_json(const ChangePoint& c, const std::vector<BinnedMedian>& med) {
  std::ostringstream o;
  o << "{\"method\": \"hinge fit of error against log10 I, bootstrap over bins\", \"bins\": " << c.n
    << ", \"I_star\": " << json_number(c.I_star) << ", \"I_star_16\": " << json_number(c.I_star_lo)
    << ", \"I_star_84\": " << json_number(c.I_star_hi) << ", \"log10_I_star_sd\": " << json_number(c.log10_sd)
    << ", \"resamples_with_a_rise\": " << json_number(c.rise_fraction) << ", \"plateau\": " << json_number(c.plateau) << ", \"rise_per_decade\": " << json_number(c.rise_per_decade)
    << ", \"binned_medians\": [";
  for (std::size_t k = 0; k < med.size(); ++k)
    o << (k ? ", " : "") << "{\"I_lo\": " << json_number(med[k].I_lo) << ", \"I_hi\": " << json_number(med[k].I_hi)
      << ", \"I_median\": " << json_number(med[k].I_median) << ", \"error_median\": " << json_number(med[k].e_median)
      << ", \"error_q25\": " << json_number(med[k].e_q25) << ", \"error_q75\": " << json_number(med[k].e_q75)
      << ", \"n\": " << med[k].n << "}";
  o << "]}";
  return o.str();
}

void write_profile(Hdf5File& f, const string& group, const DrumMetrics& m) {
  std::vector<double> t;
  for (const ProfilePoint& p : m.profile)
    t.insert(t.end(), {p.s, p.depth, p.occupancy, p.u_down, p.u_down_drum, p.u_down_err});
  f.write(group + "/centre_line", t, m.profile.size(), 6);
  f.attribute(group + "/centre_line", "columns", string("s depth occupancy u_down u_down_drum_frame u_down_err"));
  std::vector<double> sx = m.surface_x, sy = m.surface_y, line;
  for (std::size_t k = 0; k < sx.size(); ++k) line.insert(line.end(), {sx[k], sy[k]});
  f.write(group + "/surface_points", line, sx.size(), 2);
  f.attribute(group, "angle_of_repose_deg", m.angle_deg);
  f.attribute(group, "surface_slope", m.slope);
  f.attribute(group, "surface_intercept", m.intercept);
  f.attribute(group, "t_down_x", m.t_down[0]);
  f.attribute(group, "t_down_y", m.t_down[1]);
}

string uncertainty_json(const MeshUncertainty& u, double fine) {
  std::ostringstream o;
  o << "{\"fine\": " << json_number(fine) << ", \"extrapolated\": " << json_number(u.extrapolated)
    << ", \"gci\": " << json_number(u.gci) << ", \"order\": " << json_number(u.order) << ", \"observed_order\": "
    << json_number(u.observed_order) << ", \"safety_factor\": " << json_number(u.safety) << ", \"convergence\": "
    << json_string(u.convergence) << "}";
  return o.str();
}

string counts_json(const std::map<string, std::pair<std::size_t, std::size_t>>& m) {
  std::ostringstream o;
  bool first = true;
  for (const auto& [name, n] : m)
    o << (first ? "" : ", ") << json_string(name) << ": {\"significant\": " << n.first << ", \"compared\": " << n.second
      << "}", first = false;
  return string("{").append(o.str()).append("}");
}

// A drum measure by its name in MeshSeries::measures.
double measure_value(const DrumMetrics& m, const string& name) {
  for (const auto& [n, field] : drum_measures())
    if (n == name) return m.*field;
  return NAN;
}

string mesh_series_json(const Comparison& c) {
  std::ostringstream o;
  o << "[";
  for (std::size_t q = 0; q < c.mesh_series.size(); ++q) {
    const MeshSeries& s = c.mesh_series[q];
    const CaseComparison& fine = c.cases[s.cases[0]];
    o << (q ? ",\n    " : "\n    ") << "{\"cases\": [";
    for (std::size_t k = 0; k < s.cases.size(); ++k) o << (k ? ", " : "") << json_string(c.cases[s.cases[k]].name);
    o << "], \"cells_per_bead\": [";
    for (std::size_t k = 0; k < s.cells_per_bead.size(); ++k) o << (k ? ", " : "") << json_number(s.cells_per_bead[k]);
    o << "], \"ratio\": " << json_number(s.ratio) << ",\n     \"measures\": {";
    bool first = true;
    for (const auto& [name, u] : s.measures)
      o << (first ? "" : ", ") << json_string(name) << ": " << uncertainty_json(u, measure_value(fine.metrics, name)), first = false;
    o << "},\n     \"velocity\": {\"significant_if\": \"|U - v|/(Omega R) above both the GCI of U and the DEM's |v_err|\", "
         "\"by_class\": " << counts_json(s.significant_by_class) << ", \"by_region\": "
      << counts_json(s.significant_by_region) << "}}";
  }
  o << (c.mesh_series.empty() ? "]" : "\n  ]") << ",\n  \"mesh_notes\": [";
  for (std::size_t k = 0; k < c.mesh_notes.size(); ++k) o << (k ? ", " : "") << json_string(c.mesh_notes[k]);
  o << "]";
  return o.str();
}
}  // namespace

string metrics_json(const Comparison& c, const string& dem_h5) {
  std::ostringstream o;
  const DemRun& d = c.dem;
  o << "{\n  \"format\": \"rheodrum-compare\",\n  \"dem\": {\"file\": " << json_string(dem_h5)
    << ", \"run\": " << json_string(d.name) << ", \"rpm\": " << json_number(d.rpm)
    << ", \"wall_speed_m_s\": " << json_number(d.wall_speed()) << ", \"bin_size_m\": "
    << json_number(d.grid.x_edges[1] - d.grid.x_edges[0]) << ",\n          \"drum\": " << metrics_object(c.dem_metrics)
    << ",\n          \"bins_per_region\": {";
  for (int r : {kFlowing, kRising, kCreeping}) {
    std::size_t n = 0;
    for (int x : c.region) n += x == r;
    o << (r ? ", " : "") << json_string(region_name(r)) << ": " << n;
  }
  o << "}},\n  \"regions\": {\"definition\": \"s = |v_DEM - Omega e_z x r| / (Omega R): rising bed s < "
    << json_number(c.options.rigid_tol) << "; flowing layer s >= that and moving down-slope; creeping zone the rest\"},\n"
    << "  \"errors_normalised_by\": \"wall speed Omega R\",\n  \"cases\": [\n";
  for (std::size_t q = 0; q < c.cases.size(); ++q) {
    const CaseComparison& k = c.cases[q];
    o << "    {\"name\": " << json_string(k.name) << ", \"case\": " << json_string(k.case_dir)
      << ", \"law\": " << json_string(k.law) << ", \"regularisation\": " << json_string(k.regularisation)
      << ", \"times_averaged\": [";
    for (std::size_t t = 0; t < k.times.size(); ++t) o << (t ? ", " : "") << json_number(k.times[t]);
    o << "],\n     \"granular_volume\": {\"cells_m3\": " << json_number(k.granular_volume_cells)
      << ", \"bins_m3\": " << json_number(k.granular_volume_bins) << "},\n     \"dem_bed_bins_without_continuum_bed\": "
      << k.dem_bed_without_continuum << ",\n     \"drum\": " << metrics_object(k.metrics)
      << ",\n     \"velocity_error\": {";
    bool first = true;
    for (const auto& [name, s] : k.by_region) o << (first ? "" : ", ") << json_string(name) << ": " << stats_json(s), first = false;
    o << "},\n     \"drum_frame_speed_ratio\": {";
    first = true;
    for (const auto& [name, s] : k.drum_frame_ratio_by_region)
      o << (first ? "" : ", ") << json_string(name) << ": " << stats_json(s), first = false;
    o << "},\n     \"velocity_error_by_wellposedness\": {";
    for (const auto& [on, split] : {std::pair<const char*, const PosednessSplit*>{"on_dem_I", &k.on_dem_I},
                                    {"on_continuum_I", &k.on_continuum_I}}) {
      o << (split == &k.on_dem_I ? "" : ", ") << json_string(on) << ": {";
      for (int p : {kWellposed, kIllposedUnregularised, kRegularised})
        o << (p == kWellposed ? "" : ", ") << json_string(posedness_name(p)) << ": " << stats_json((*split)[p]);
      o << "}";
    }
    o << "},\n     \"error_rise_below_I\": " << change_point_json(k.change_point, k.medians)
      << ",\n     \"illposed_fraction\": {";
    for (std::size_t l = 0; l < k.laws.size(); ++l)
      o << (l ? ", " : "") << json_string(k.laws[l].law) << ": {\"dem_bed\": " << json_number(k.laws[l].dem_fraction)
        << ", \"continuum_bed_unregularised\": " << json_number(k.laws[l].continuum_fraction) << "}";
    o << "}}" << (q + 1 < c.cases.size() ? ",\n" : "\n");
  }
  o << "  ],\n  \"mesh_series\": " << mesh_series_json(c) << "\n}\n";
  return o.str();
}

void write_compare_h5(const Comparison& c, const string& path) {
  const DemRun& d = c.dem;
  const std::size_t ny = d.grid.ny(), nx = d.grid.nx();
  {
    Hdf5File f = Hdf5File::create(path + ".tmp");
    f.attribute("/", "format", string("rheodrum-compare"));
    f.attribute("/", "dem_run", d.name);
    f.attribute("/", "wall_speed", d.wall_speed());
    f.attribute("/", "bed_occupancy", kBedOccupancy);
    f.attribute("/", "omega", d.omega);
    f.attribute("/", "drum_radius", d.drum_radius);
    f.create_group("grid");
    f.write("grid/x_edges", d.grid.x_edges, d.grid.x_edges.size(), 1);
    f.write("grid/y_edges", d.grid.y_edges, d.grid.y_edges.size(), 1);
    f.create_group("dem");
    std::vector<double> region(c.region.begin(), c.region.end()), valid(d.valid.begin(), d.valid.end());
    f.write("dem/region", region, {ny, nx});
    f.attribute("dem/region", "values", string(kRegionCodes));
    f.write("dem/valid", valid, {ny, nx});
    f.write("dem/v", d.v, {ny, nx, 3});
    f.write("dem/phi", d.phi, {ny, nx});
    for (const auto& [name, v] : {std::pair<string, const std::vector<double>*>{"p", &d.p}, {"I", &d.I}, {"mu", &d.mu},
                                  {"gamma_dot", &d.gamma_dot}})
      f.write("dem/" + name, *v, {ny, nx});
    write_profile(f, "dem", c.dem_metrics);
    f.create_group("cases");
    for (const CaseComparison& k : c.cases) {
      const string g = "cases/" + k.name;
      f.create_group(g);
      f.attribute(g, "law", k.law);
      f.attribute(g, "regularisation", k.regularisation);
      f.attribute(g, "case", k.case_dir);
      f.write(g + "/U", k.bins.U, {ny, nx, 3});
      const std::pair<string, const std::vector<double>*> fields[] = {
          {"alpha", &k.bins.alpha}, {"p", &k.bins.p}, {"I", &k.bins.I}, {"mu", &k.bins.mu},
          {"gamma_dot", &k.bins.gamma_dot}, {"regularised", &k.bins.regularised}, {"error", &k.error},
          {"velocity_variance", &k.bins.velocity_variance},
          {"du", &k.du}, {"dv", &k.dv}, {"drum_frame_speed_ratio", &k.drum_frame_ratio}, {"speed_error", &k.speed_error}, {"C_dem", &k.C_dem},
          {"C_continuum", &k.C_continuum}};
      for (const auto& [name, v] : fields) f.write(g + "/" + name, *v, {ny, nx});
      std::vector<double> cmp(k.compared.begin(), k.compared.end());
      f.write(g + "/compared", cmp, {ny, nx});
      for (const auto& [name, cls] : {std::pair<string, const std::vector<int>*>{"posedness_dem", &k.posedness_dem},
                                      {"posedness_continuum", &k.posedness_continuum}}) {
        f.write(g + "/" + name, std::vector<double>(cls->begin(), cls->end()), {ny, nx});
        f.attribute(g + "/" + name, "values", string(kPosednessCodes));
      }
      write_profile(f, g, k.metrics);
    }
    for (const MeshSeries& s : c.mesh_series) {
      const string g = string("mesh_series/").append(c.cases[s.cases[0]].name);
      if (!f.exists("mesh_series")) f.create_group("mesh_series");
      f.create_group(g);
      f.attribute(g, "ratio", s.ratio);
      string names;
      for (std::size_t k : s.cases) names.append(names.empty() ? "" : " ").append(c.cases[k].name);
      f.attribute(g, "cases", names);
      f.write(g + "/gci_velocity", s.gci_velocity, {ny, nx});
      f.write(g + "/dem_error", s.dem_error, {ny, nx});
      if (!s.centre_line_gci.empty()) f.write(g + "/centre_line_gci", s.centre_line_gci, s.centre_line_gci.size(), 1);
      f.write(g + "/significant", std::vector<double>(s.significant.begin(), s.significant.end()), {ny, nx});
      f.attribute(g + "/significant", "values", string("-1 not compared on every mesh, 0 within the bands, 1 significant"));
    }
  }
  commit_file(path + ".tmp", path);
}

string compare_summary(const Comparison& c) {
  std::ostringstream o;
  char line[512];
  const DrumMetrics& m = c.dem_metrics;
  std::snprintf(line, sizeof line, "%-22s %-14s %8s %9s %9s %9s %9s %9s %9s %9s\n", "flow", "regularisation", "angle",
                "u_surf/ΩR", "layer/mm", "err bed", "err well", "err ill", "err reg", "I*");
  o << line;
  const double vw = c.dem.wall_speed();
  std::snprintf(line, sizeof line, "%-22s %-14s %7.1f° %9.2f %9.1f\n", ("DEM " + c.dem.name).c_str(), "", m.angle_deg,
                m.surface_velocity / vw, 1e3 * m.layer_thickness);
  o << line;
  for (const CaseComparison& k : c.cases) {
    std::snprintf(line, sizeof line, "%-22s %-14s %7.1f° %9.2f %9.1f %9.3f %9.3f %9.3f %9.3f %9.3g\n", k.name.c_str(),
                  k.regularisation.c_str(), k.metrics.angle_deg, k.metrics.surface_velocity / vw,
                  1e3 * k.metrics.layer_thickness, k.by_region.at("bed").median, k.on_dem_I.wellposed.median,
                  k.on_dem_I.illposed_unregularised.median, k.on_dem_I.regularised.median, k.change_point.I_star);
    o << line;
  }
  o << "(errors: median |U - v| / ΩR over the bins compared; well/ill: C(I_DEM) of the case's law <= 0 / > 0 where\n"
       " the continuum is unregularised, reg: bins with regularised material; I*: below it the error rises, hinge fit\n"
       " over the unregularised bins)\n";
  for (const MeshSeries& s : c.mesh_series) {
    const CaseComparison& fine = c.cases[s.cases[0]];
    string names;
    for (std::size_t k : s.cases) names.append(names.empty() ? "" : ", ").append(c.cases[k].name);
    std::snprintf(line, sizeof line, "mesh uncertainty of %s (meshes %s, ratio %.3g; GCI, SPEC §7):\n", fine.name.c_str(),
                  names.c_str(), s.ratio);
    o << line;
    for (const auto& [name, u] : s.measures) {
      const double scale = name == "angle_deg" ? 1.0 : name == "surface_velocity" ? 1.0 / vw : 1e3;
      const char* unit = name == "angle_deg" ? "°" : name == "surface_velocity" ? " ΩR" : " mm";
      std::snprintf(line, sizeof line, "  %-18s %9.4g ± %-9.3g%s (extrapolated %.4g; order %.3g, %s)\n", name.c_str(),
                    scale * measure_value(fine.metrics, name), scale * u.gci, unit, scale * u.extrapolated, u.order,
                    u.convergence.c_str());
      o << line;
    }
    o << "  velocity: bins significant (|U - v| above both the GCI and the DEM's error) / compared:";
    for (const auto& [cls, n] : s.significant_by_class) o << " " << cls << " " << n.first << "/" << n.second << ";";
    for (const auto& [reg, n] : s.significant_by_region) o << " " << reg << " " << n.first << "/" << n.second << ";";
    o << "\n";
  }
  for (const string& note : c.mesh_notes) o << "no mesh uncertainty: " << note << "\n";
  return o.str();
}

void write_drum_fields_h5(const BinGrid& g, const SampledContinuum& s, const DrumMetrics& m, const WallFilm& film,
                          const std::vector<int>& region, const ContinuumCells& c, const string& path) {
  const std::size_t ny = g.ny(), nx = g.nx();
  {
    Hdf5File f = Hdf5File::create(path + ".tmp");
    f.attribute("/", "format", string("rheodrum-drum-fields"));
    f.attribute("/", "case", c.case_dir);
    f.attribute("/", "law", c.law);
    f.attribute("/", "wall_speed", c.omega * c.drum_radius);
    f.attribute("/", "time_first", c.times.front());
    f.attribute("/", "time_last", c.times.back());
    f.attribute("/", "angle_deg", m.angle_deg);
    f.attribute("/", "surface_velocity", m.surface_velocity);
    f.attribute("/", "layer_thickness", m.layer_thickness);
    f.attribute("/", "wall_granular_fraction", film.granular_fraction);
    f.attribute("/", "wall_speed_over_wall", film.speed_over_wall);
    f.attribute("/", "bed_occupancy", kBedOccupancy);
    f.create_group("grid");
    f.write("grid/x_edges", g.x_edges, g.x_edges.size(), 1);
    f.write("grid/y_edges", g.y_edges, g.y_edges.size(), 1);
    f.write("U", s.U, {ny, nx, 3});
    const std::pair<string, const std::vector<double>*> fields[] = {
        {"alpha", &s.alpha}, {"p", &s.p}, {"I", &s.I}, {"regularised", &s.regularised}, {"C", &s.C}};
    for (const auto& [name, v] : fields) f.write(name, *v, {ny, nx});
    std::vector<double> cls(g.size());
    const auto own = c.coefficients.find(c.law);
    RuntimeLaw law;
    if (own != c.coefficients.end()) law = make_law(c.law, own->second);
    for (std::size_t b = 0; b < cls.size(); ++b) cls[b] = s.alpha[b] > 0 ? posedness(law, s.C[b], s.regularised[b]) : kUnclassified;
    f.write("posedness", cls, {ny, nx});
    f.attribute("posedness", "values", string(kPosednessCodes));
    f.write("region", std::vector<double>(region.begin(), region.end()), {ny, nx});  // the flow's own, on its bed
    f.attribute("region", "values", string(kRegionCodes));
  }
  commit_file(path + ".tmp", path);
}

}  // namespace rheodrum
