#include "Comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "LawCoefficients.hpp"

namespace rheodrum {

const char* const kPosednessCodes = "-1 unclassified, 0 well-posed, 1 ill-posed and unregularised, 2 regularised";

const char* posedness_name(int p) {
  switch (p) {
    case kWellposed: return "wellposed";
    case kIllposedUnregularised: return "illposed_unregularised";
    case kRegularised: return "regularised";
    default: return "unclassified";
  }
}

bool bin_regularised(double regularised_fraction) { return regularised_fraction > 0; }

int posedness(double C, double regularised_fraction) {
  if (bin_regularised(regularised_fraction)) return kRegularised;
  if (!std::isfinite(C)) return kUnclassified;
  return C > 0 ? kIllposedUnregularised : kWellposed;
}

int posedness(const RuntimeLaw& law, double C, double regularised_fraction) {
  if (law.bounded_short_waves && !bin_regularised(regularised_fraction) && std::isfinite(C)) return kWellposed;
  return posedness(C, regularised_fraction);
}

const ErrorStats& PosednessSplit::operator[](int p) const {
  switch (p) {
    case kWellposed: return wellposed;
    case kIllposedUnregularised: return illposed_unregularised;
    case kRegularised: return regularised;
    default: throw std::out_of_range("PosednessSplit: not a class");
  }
}

ErrorStats error_stats(const std::vector<double>& e) {
  std::vector<double> v;
  for (double x : e)
    if (std::isfinite(x)) v.push_back(x);
  ErrorStats s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0, sq = 0;
  for (double x : v) sum += x, sq += x * x;
  s.mean = sum / static_cast<double>(v.size());
  s.rms = std::sqrt(sq / static_cast<double>(v.size()));
  s.median = quantile(v, 0.5);
  s.p90 = quantile(v, 0.9);
  return s;
}

namespace {

std::vector<double> select(const std::vector<double>& e, const std::vector<int>& keep) {
  std::vector<double> out;
  for (std::size_t b = 0; b < e.size(); ++b)
    if (keep[b]) out.push_back(e[b]);
  return out;
}

CaseComparison compare_case(const Comparison& c, const ContinuumCells& cells) {
  const DemRun& d = c.dem;
  const std::size_t nb = d.grid.size();
  CaseComparison k;
  k.name = cells.name, k.case_dir = cells.case_dir, k.law = cells.law, k.regularisation = cells.regularisation;
  k.times = cells.times;
  k.bins = sample_onto_bins(cells, d.grid);
  k.granular_volume_cells = granular_volume(cells);
  for (double v : k.bins.granular_volume) k.granular_volume_bins += v;
  const auto own = cells.coefficients.find(cells.law);
  if (own == cells.coefficients.end())
    throw std::runtime_error(cells.case_dir + ": constant/muICoefficients has no " + cells.law + "Coeffs (the case's law)");
  const RuntimeLaw law = make_law(cells.law, own->second);
  const double vw = d.wall_speed();
  k.compared.assign(nb, 0);
  for (auto* v : {&k.du, &k.dv, &k.error, &k.speed_error, &k.C_dem, &k.C_continuum, &k.drum_frame_ratio})
    v->assign(nb, NAN);
  k.posedness_dem.assign(nb, kUnclassified), k.posedness_continuum.assign(nb, kUnclassified);
  for (std::size_t b = 0; b < nb; ++b) {
    const bool dem_bed = d.valid[b] == 1, foam_bed = k.bins.alpha[b] >= kBedOccupancy;
    if (dem_bed && !foam_bed) ++k.dem_bed_without_continuum;
    if (dem_bed && d.I[b] > 0) k.C_dem[b] = law.wellposedness(d.I[b]);
    if (foam_bed && k.bins.I[b] > 0) k.C_continuum[b] = law.wellposedness(k.bins.I[b]);
    if (dem_bed) k.posedness_dem[b] = posedness(law, k.C_dem[b], foam_bed ? k.bins.regularised[b] : 0.0);
    if (foam_bed) k.posedness_continuum[b] = posedness(law, k.C_continuum[b], k.bins.regularised[b]);
    if (!(dem_bed && foam_bed)) continue;
    k.compared[b] = 1;
    const double* v = &d.v[3 * b];
    const double* U = &k.bins.U[3 * b];
    k.du[b] = (U[0] - v[0]) / vw;
    k.dv[b] = (U[1] - v[1]) / vw;
    k.error[b] = std::hypot(k.du[b], k.dv[b]);
    k.speed_error[b] = (std::hypot(U[0], U[1]) - std::hypot(v[0], v[1])) / vw;
    const double x = d.grid.x(b % d.grid.nx()), y = d.grid.y(b / d.grid.nx());
    const double dem_rel = std::hypot(v[0] + d.omega * y, v[1] - d.omega * x);
    if (dem_rel > 0.01 * vw) k.drum_frame_ratio[b] = std::hypot(U[0] + d.omega * y, U[1] - d.omega * x) / dem_rel;
  }
  k.by_region["bed"] = error_stats(select(k.error, k.compared));
  k.drum_frame_ratio_by_region["bed"] = error_stats(select(k.drum_frame_ratio, k.compared));
  for (int r : {kFlowing, kRising, kCreeping}) {
    std::vector<int> in(nb);
    for (std::size_t b = 0; b < nb; ++b) in[b] = k.compared[b] && c.region[b] == r;
    k.by_region[region_name(r)] = error_stats(select(k.error, in));
    k.drum_frame_ratio_by_region[region_name(r)] = error_stats(select(k.drum_frame_ratio, in));
  }
  auto split = [&](const std::vector<int>& cls) {
    auto of = [&](int p) {
      std::vector<int> in(nb);
      for (std::size_t b = 0; b < nb; ++b) in[b] = k.compared[b] && cls[b] == p;
      return error_stats(select(k.error, in));
    };
    return PosednessSplit{of(kWellposed), of(kIllposedUnregularised), of(kRegularised)};
  };
  k.on_dem_I = split(k.posedness_dem), k.on_continuum_I = split(k.posedness_continuum);
  std::vector<int> unregularised(nb);
  for (std::size_t b = 0; b < nb; ++b) unregularised[b] = k.compared[b] && !bin_regularised(k.bins.regularised[b]);
  const std::vector<double> I_cmp = select(d.I, unregularised), e_cmp = select(k.error, unregularised);
  k.change_point = hinge_change_point(I_cmp, e_cmp);
  k.medians = binned_medians(I_cmp, e_cmp);
  BinnedFlow flow{&d.grid, k.bins.alpha, k.bins.U, d.omega, d.drum_radius};
  k.metrics = drum_metrics(flow, c.options.span, c.options.rigid_tol);
  for (const auto& [name, coeffs] : cells.coefficients) {
    const RuntimeLaw l = make_law(name, coeffs);
    LawIllposedness li{name};
    std::size_t dem_n = 0, dem_ill = 0, foam_n = 0, foam_ill = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      if (d.valid[b] == 1 && d.I[b] > 0) ++dem_n, dem_ill += posedness(l, l.wellposedness(d.I[b]), 0.0) == kIllposedUnregularised;
      if (k.bins.alpha[b] >= kBedOccupancy && k.bins.I[b] > 0)
        ++foam_n, foam_ill += posedness(l, l.wellposedness(k.bins.I[b]), k.bins.regularised[b]) == kIllposedUnregularised;
    }
    if (dem_n) li.dem_fraction = static_cast<double>(dem_ill) / static_cast<double>(dem_n);
    if (foam_n) li.continuum_fraction = static_cast<double>(foam_ill) / static_cast<double>(foam_n);
    k.laws.push_back(li);
  }
  return k;
}
}  // namespace

Comparison compare_runs(DemRun dem, const std::vector<ContinuumCells>& cases, const CompareOptions& o) {
  Comparison c;
  c.dem = std::move(dem);
  c.options = o;
  c.dem_metrics = drum_metrics(dem_flow(c.dem), o.span, o.rigid_tol);
  std::vector<char> valid(c.dem.valid.size());
  for (std::size_t b = 0; b < valid.size(); ++b) valid[b] = c.dem.valid[b] == 1;
  c.region = classify_regions(dem_flow(c.dem), c.dem_metrics, valid, o.rigid_tol);
  for (const ContinuumCells& cells : cases) {
    check_same_drum(c.dem, cells);
    c.cases.push_back(compare_case(c, cells));
  }
  find_mesh_series(c, cases);
  return c;
}

namespace {
// A centre-line profile's u_down at a depth below its own free surface (linear between its
// points); NaN outside it or where it has no flow.
double u_down_at_depth(const std::vector<ProfilePoint>& p, double depth) {
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double a = p[k - 1].depth, b = p[k].depth;
    if (!(std::isfinite(a) && std::isfinite(b)) || depth < std::min(a, b) || depth > std::max(a, b)) continue;
    const double w = b == a ? 0.0 : (depth - a) / (b - a);
    return p[k - 1].u_down + w * (p[k].u_down - p[k - 1].u_down);
  }
  return NAN;
}
}  // namespace

void find_mesh_series(Comparison& c, const std::vector<ContinuumCells>& cases, const GciOptions& o) {
  // Alike: the same law and coefficients, regularisation, wall and speed.
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const ContinuumCells& x = cases[k];
    if (!std::isfinite(x.cells_per_bead)) continue;
    std::string key = x.law + "|" + x.regularisation + "|" + std::to_string(x.rpm) + "|" + x.wall + "|" +
                      std::to_string(x.wall_friction);
    const auto own = x.coefficients.find(x.law);
    if (own != x.coefficients.end())
      for (const auto& [name, v] : own->second) key += "|" + name + "=" + std::to_string(v);
    groups[key].push_back(k);
  }
  const DemRun& d = c.dem;
  const double vw = d.wall_speed();
  for (auto& [key, members] : groups) {
    if (members.size() < 2) continue;
    std::sort(members.begin(), members.end(),
              [&](std::size_t a, std::size_t b) { return cases[a].cells_per_bead > cases[b].cells_per_bead; });
    std::string names;
    for (std::size_t k : members) names.append(names.empty() ? "" : ", ").append(cases[k].name);
    if (members.size() > 3) {
      c.mesh_notes.push_back(names + ": more than three meshes of one drum; give two or three");
      continue;
    }
    MeshSeries s;
    s.cases = members;
    for (std::size_t k : members) s.cells_per_bead.push_back(cases[k].cells_per_bead);
    s.ratio = s.cells_per_bead[0] / s.cells_per_bead[1];
    bool one_ratio = s.ratio > 1 + 1e-9;
    for (std::size_t k = 2; k < members.size(); ++k)
      one_ratio = one_ratio && std::fabs(s.cells_per_bead[k - 1] / s.cells_per_bead[k] / s.ratio - 1) <= 1e-6;
    if (!one_ratio) {
      c.mesh_notes.push_back(names + ": the meshes are not refined by one ratio (cellsPerBead), so no mesh uncertainty");
      continue;
    }
    const std::size_t nb = d.grid.size();
    s.gci_velocity.assign(nb, NAN), s.dem_error.assign(nb, NAN), s.significant.assign(nb, -1);
    s.bin_x.resize(nb), s.bin_y.resize(nb);
    const CaseComparison& fine = c.cases[members[0]];
    for (std::size_t b = 0; b < nb; ++b) {
      std::vector<double> ux, uy;
      for (std::size_t k : members) ux.push_back(c.cases[k].du[b]), uy.push_back(c.cases[k].dv[b]);
      if (!std::all_of(ux.begin(), ux.end(), [](double v) { return std::isfinite(v); }) ||
          !std::all_of(uy.begin(), uy.end(), [](double v) { return std::isfinite(v); }))
        continue;  // not compared on every mesh
      s.bin_x[b] = mesh_uncertainty(ux, s.ratio, o);
      s.bin_y[b] = mesh_uncertainty(uy, s.ratio, o);
      s.gci_velocity[b] = std::hypot(s.bin_x[b].gci, s.bin_y[b].gci);
      s.dem_error[b] = std::hypot(d.v_err[3 * b], d.v_err[3 * b + 1]) / vw;
      // No DEM error (too few snapshots): then the mesh band alone decides.
      const double dem_band = std::isfinite(s.dem_error[b]) ? s.dem_error[b] : 0.0;
      const double round_off = 1e-9;  // [ΩR] meshes that agree exactly leave no band
      s.significant[b] = fine.error[b] > std::max({s.gci_velocity[b], dem_band, round_off});
      const auto count = [&](std::map<std::string, std::pair<std::size_t, std::size_t>>& m, const std::string& name) {
        m[name].first += s.significant[b] == 1, m[name].second += 1;
      };
      count(s.significant_by_class, "all");
      if (fine.posedness_dem[b] >= 0) count(s.significant_by_class, posedness_name(fine.posedness_dem[b]));
      if (c.region[b] >= 0) count(s.significant_by_region, region_name(c.region[b]));
    }
    const std::vector<ProfilePoint>& line = fine.metrics.profile;
    s.centre_line_gci.assign(line.size(), NAN);
    for (std::size_t q = 0; q < line.size(); ++q) {
      std::vector<double> u;
      for (std::size_t k : members) u.push_back(u_down_at_depth(c.cases[k].metrics.profile, line[q].depth) / vw);
      if (std::all_of(u.begin(), u.end(), [](double v) { return std::isfinite(v); }))
        s.centre_line_gci[q] = mesh_uncertainty(u, s.ratio, o).gci;
    }
    for (const auto& [name, field] : drum_measures()) {
      std::vector<double> f;
      for (std::size_t k : members) f.push_back(c.cases[k].metrics.*field);
      s.measures[name] = mesh_uncertainty(f, s.ratio, o);
    }
    c.mesh_series.push_back(std::move(s));
  }
}

}  // namespace rheodrum
