// compare dem.h5 CASE: the exact cell–bin overlap, the comparison on a synthetic drum (a
// continuum made of the DEM's own fields gives zero error; an offset in one region is found
// there only), the geometry refusal, the change-point estimate and the wall film's measure.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "BinSampling.hpp"
#include "ChangePoint.hpp"
#include "Comparison.hpp"
#include "MeshUncertainty.hpp"
#include "MuILaws.hpp"
#include "WallFilm.hpp"

using namespace rheodrum;

namespace {
double area(const std::vector<double>& xy) {
  double a = 0;
  const std::size_t n = xy.size() / 2;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    a += xy[2 * i] * xy[2 * j + 1] - xy[2 * j] * xy[2 * i + 1];
  }
  return 0.5 * a;
}

BinGrid grid(std::size_t n, double w) {
  BinGrid g;
  for (std::size_t k = 0; k <= n; ++k) g.x_edges.push_back((static_cast<double>(k) - 0.5 * static_cast<double>(n)) * w);
  g.y_edges = g.x_edges;
  return g;
}

// A quick drum: R = 0.09 m, 22.1 rpm; the bed below a 30° surface through y0; in it a down-slope
// flowing layer 3 bins thick over a bed turning with the drum.
DemRun synthetic_dem() {
  DemRun d;
  d.name = "rpm22.1";
  d.grid = grid(24, 0.0075);
  d.drum_radius = 0.09, d.bead_diameter = 0.003, d.bead_density = 2500, d.length_z = 0.024;
  d.rpm = 22.1, d.omega = 2 * M_PI * 22.1 / 60, d.fill = 0.4, d.bed_packing_fraction = 0.6;
  const std::size_t nb = d.grid.size(), n = d.grid.nx();
  d.v.assign(3 * nb, NAN);
  for (auto* q : {&d.phi, &d.p, &d.I, &d.mu, &d.gamma_dot}) q->assign(nb, 0);
  d.valid.assign(nb, 0);
  const double slope = std::tan(M_PI / 6), y0 = -0.012, vw = d.omega * d.drum_radius;
  const double t[2] = {-std::cos(M_PI / 6), -std::sin(M_PI / 6)};  // down-slope
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t b = j * n + i;
      const double x = d.grid.x(i), y = d.grid.y(j);
      const double depth = (y0 + slope * x - y) * std::cos(M_PI / 6);
      if (std::hypot(x, y) > 0.08 || depth < -0.004) continue;
      d.phi[b] = depth < 0 ? 0.0 : 0.6;  // a bin of air above the surface, for the surface fit
      if (depth < 0) continue;
      d.valid[b] = 1;
      double* v = &d.v[3 * b];
      v[0] = -d.omega * y, v[1] = d.omega * x, v[2] = 0;  // with the drum
      if (depth < 0.0225)
        for (int k = 0; k < 2; ++k) v[k] += 2.0 * vw * (1 - depth / 0.0225) * t[k] + 0.2 * vw * t[k];
      d.p[b] = 1500 * 9.81 * depth + 1;
      d.I[b] = 0.3 * std::exp(-depth / 0.01) + 1e-4;
      d.mu[b] = 0.4;
      d.gamma_dot[b] = d.I[b] / d.bead_diameter * std::sqrt(d.p[b] / 2500);
    }
  return d;
}

// A continuum whose cells are the DEM's bins, carrying the DEM's own fields.
ContinuumCells continuum_from(const DemRun& d) {
  ContinuumCells c;
  c.name = "synthetic", c.case_dir = "synthetic", c.law = "JopMuI", c.regularisation = "viscosityCap";
  c.coefficients["JopMuI"] = {{"mu1", 0.38186}, {"mu2", 0.64346}, {"I0", 0.279}};
  c.drum_radius = d.drum_radius, c.particle_diameter = d.bead_diameter, c.particle_density = d.bead_density;
  c.omega = d.omega, c.fill = d.fill, c.rpm = d.rpm, c.thickness = 0.006, c.times = {1.0};
  const std::size_t n = d.grid.nx();
  c.width = 4;
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t b = j * n + i;
      const double x0 = d.grid.x_edges[i], x1 = d.grid.x_edges[i + 1], y0 = d.grid.y_edges[j], y1 = d.grid.y_edges[j + 1];
      c.polygon.insert(c.polygon.end(), {x0, y0, x1, y0, x1, y1, x0, y1});
      c.hz.push_back(c.thickness);
      const double a = d.phi[b] / 0.6;
      c.alpha.push_back(a);
      for (int k = 0; k < 3; ++k) c.alpha_U.push_back(a * (d.valid[b] ? d.v[3 * b + k] : 0.0));
      c.alpha_p.push_back(a * d.p[b]), c.alpha_I.push_back(a * d.I[b]), c.alpha_mu.push_back(a * d.mu[b]);
      c.alpha_C.push_back(0), c.alpha_regularised.push_back(0), c.alpha_gamma_dot.push_back(a * d.gamma_dot[b]);
      c.alpha_velocity_variance.push_back(0);
      ++c.n;
    }
  return c;
}

// A disc of R = 0.09 m in 12 rings × 40 sectors, each cell an annular-sector quad through its
// corners; cell(x, y, ring) gives its α and lab velocity (x, y: the corners' mean).
template <class Cell>
ContinuumCells polar_disc(Cell cell) {
  ContinuumCells c;
  c.width = 4, c.thickness = 0.003;
  for (int r = 0; r < 12; ++r)
    for (int s = 0; s < 40; ++s) {
      const double r0 = 0.0075 * r, r1 = 0.0075 * (r + 1), a0 = 2 * M_PI * s / 40, a1 = 2 * M_PI * (s + 1) / 40;
      const std::vector<double> q = {r0 * std::cos(a0), r0 * std::sin(a0), r1 * std::cos(a0), r1 * std::sin(a0),
                                     r1 * std::cos(a1), r1 * std::sin(a1), r0 * std::cos(a1), r0 * std::sin(a1)};
      c.polygon.insert(c.polygon.end(), q.begin(), q.end());
      c.hz.push_back(c.thickness);
      double u[2];
      const double a = cell(0.25 * (q[0] + q[2] + q[4] + q[6]), 0.25 * (q[1] + q[3] + q[5] + q[7]), r, u);
      c.alpha.push_back(a);
      c.alpha_U.insert(c.alpha_U.end(), {a * u[0], a * u[1], 0});
      for (auto* f : {&c.alpha_p, &c.alpha_I, &c.alpha_mu, &c.alpha_C, &c.alpha_regularised, &c.alpha_gamma_dot,
                      &c.alpha_velocity_variance})
        f->push_back(a);
      ++c.n;
    }
  return c;
}
}  // namespace

TEST(Compare, ClippedAreaIsExact) {
  const std::vector<double> square = {0, 0, 1, 0, 1, 1, 0, 1};
  EXPECT_NEAR(clipped_area(square.data(), 4, -1, 2, -1, 2), 1.0, 1e-14);    // inside
  EXPECT_NEAR(clipped_area(square.data(), 4, 0.5, 2, -1, 2), 0.5, 1e-14);   // half
  EXPECT_NEAR(clipped_area(square.data(), 4, 0.5, 2, 0.5, 2), 0.25, 1e-14); // corner
  EXPECT_EQ(clipped_area(square.data(), 4, 2, 3, 2, 3), 0.0);               // outside
  const std::vector<double> diamond = {0, -1, 1, 0, 0, 1, -1, 0};           // area 2, clipped to x > 0
  EXPECT_NEAR(clipped_area(diamond.data(), 4, 0, 5, -5, 5), 1.0, 1e-14);
}

TEST(Compare, SamplingConservesGranularVolumeOnAPolarMesh) {
  // A polar disc with random α: the granular volume over the bins equals that over the cells.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0, 1);
  const ContinuumCells c = polar_disc([&](double, double, int, double* u) {
    u[0] = 1, u[1] = 0;
    return uniform(rng);
  });
  const BinGrid g = grid(25, 0.0075);
  const SampledContinuum s = sample_onto_bins(c, g);
  double bins = 0, total_area = 0;
  for (double v : s.granular_volume) bins += v;
  for (std::size_t k = 0; k < c.n; ++k)
    total_area += std::abs(area({c.polygon.begin() + 8 * k, c.polygon.begin() + 8 * (k + 1)}));
  EXPECT_NEAR(bins, granular_volume(c), 1e-12 * granular_volume(c));
  EXPECT_GT(total_area, 0.95 * M_PI * 0.09 * 0.09);
  for (std::size_t b = 0; b < g.size(); ++b)  // U = 1 everywhere there is material: its mean is 1
    if (s.granular_volume[b] > 0) {
      EXPECT_NEAR(s.U[3 * b], 1.0, 1e-12);
    }
}

TEST(Compare, WallFilmIsTheWallCellsUnderTheBedOnly) {
  // A polar disc, the bed below y = -0.012 m turning with the drum. Its wall cells under the bed
  // hold 60 % granular phase moving at 0.8 of the wall's speed; those within 15 mm of the surface
  // (the contact lines) 10 %; the rest of the bed is whole. The measure must give 0.6 and 0.8:
  // neither the contact lines, the air above nor the inner cells count.
  const double y0 = -0.012, min_depth = 0.015, omega = 2.3;
  std::size_t expected = 0;
  ContinuumCells c = polar_disc([&](double x, double y, int ring, double* u) {
    const double depth = y0 - y;
    double a = depth > 0 ? 1.0 : 0.0, speed = 1.0;
    if (ring == 11 && depth >= min_depth) a = 0.6, speed = 0.8, ++expected;
    else if (ring == 11 && depth > 0) a = 0.1;
    u[0] = -speed * omega * y, u[1] = speed * omega * x;
    return a;
  });
  c.omega = omega;
  DrumMetrics m;
  m.slope = 0, m.intercept = y0;
  const WallFilm f = wall_film(c, m, min_depth);
  ASSERT_GT(expected, 5u);
  EXPECT_EQ(f.cells, expected);
  EXPECT_NEAR(f.granular_fraction, 0.6, 1e-12);
  EXPECT_NEAR(f.speed_over_wall, 0.8, 1e-12);
  m.intercept = -0.2;  // a surface below the drum: no wall cell under the bed
  EXPECT_EQ(wall_film(c, m, min_depth).cells, 0u);
  EXPECT_TRUE(std::isnan(wall_film(c, m, min_depth).granular_fraction));
}

TEST(Compare, TheDemsOwnFieldsGiveZeroError) {
  const DemRun d = synthetic_dem();
  const Comparison c = compare_runs(d, {continuum_from(d)});
  const CaseComparison& k = c.cases.at(0);
  ASSERT_GT(k.by_region.at("bed").n, 100u);
  EXPECT_LT(k.by_region.at("bed").rms, 1e-12);
  EXPECT_EQ(k.dem_bed_without_continuum, 0u);
  EXPECT_NEAR(k.metrics.angle_deg, c.dem_metrics.angle_deg, 1e-9);
  EXPECT_NEAR(c.dem_metrics.angle_deg, 30.0, 1.0);
  EXPECT_NEAR(k.metrics.layer_thickness, c.dem_metrics.layer_thickness, 1e-12);
  for (const char* r : {"flowing", "rising", "creeping"}) EXPECT_GT(k.by_region.at(r).n, 0u) << r;
}

TEST(Compare, AnOffsetInOneRegionIsFoundThereOnly) {
  const DemRun d = synthetic_dem();
  ContinuumCells cells = continuum_from(d);
  const Comparison clean = compare_runs(d, {cells});
  const double dv = 0.1 * d.omega * d.drum_radius;
  for (std::size_t b = 0; b < d.grid.size(); ++b)
    if (clean.region[b] == kRising) cells.alpha_U[3 * b] += cells.alpha[b] * dv;  // +0.1 ΩR in x
  const CaseComparison k = compare_runs(d, {cells}).cases.at(0);
  EXPECT_NEAR(k.by_region.at("rising").median, 0.1, 1e-9);
  EXPECT_NEAR(k.by_region.at("rising").rms, 0.1, 1e-9);
  EXPECT_LT(k.by_region.at("flowing").rms, 1e-12);
  EXPECT_LT(k.by_region.at("creeping").rms, 1e-12);
}

// One rule of regions for any flow on the bins: the synthetic drum's rising bed is where it was
// built turning with the drum, its top is the flowing layer, the air and bins without a velocity
// are outside; and the same flow as a continuum (occupancy α = φ/φ_bed, bed at kBedOccupancy)
// gets the DEM comparison's regions bin for bin.
TEST(Compare, RegionsAreOneRuleForTheDemAndTheContinuum) {
  DemRun d = synthetic_dem();
  const Comparison c = compare_runs(d, {});
  const double slope = std::tan(M_PI / 6), y0 = -0.012;  // synthetic_dem's surface
  const std::size_t n = d.grid.nx();
  std::size_t flowing = 0, rising = 0;
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t b = j * n + i;
      const double depth = (y0 + slope * d.grid.x(i) - d.grid.y(j)) * std::cos(M_PI / 6);
      if (d.valid[b] != 1) {
        EXPECT_EQ(c.region[b], kOutside) << b;
      } else if (depth >= 0.0225) {
        EXPECT_EQ(c.region[b], kRising) << "depth " << depth;
        ++rising;
      } else if (depth < 0.005) {
        EXPECT_EQ(c.region[b], kFlowing) << "depth " << depth;
        ++flowing;
      }
    }
  EXPECT_GT(rising, 20u);
  EXPECT_GT(flowing, 5u);
  BinnedFlow continuum{&d.grid, {}, d.v, d.omega, d.drum_radius};
  std::vector<char> bed;
  for (double phi : d.phi) {
    continuum.occupancy.push_back(phi / d.bed_packing_fraction);
    bed.push_back(continuum.occupancy.back() >= kBedOccupancy);
  }
  const DrumMetrics m = drum_metrics(continuum);
  EXPECT_EQ(classify_regions(continuum, m, bed, CompareOptions{}.rigid_tol), c.region);
  // A bed bin without a velocity is outside, not classified from NaN.
  std::size_t b = 0;
  while (c.region[b] != kRising) ++b;
  continuum.v[3 * b] = NAN;
  EXPECT_EQ(classify_regions(continuum, m, bed, CompareOptions{}.rigid_tol)[b], kOutside);
}

TEST(Compare, RefusesADifferentDrumNamingBothValues) {
  const DemRun d = synthetic_dem();
  ContinuumCells c = continuum_from(d);
  c.rpm = 14, c.omega = 2 * M_PI * 14 / 60;
  try {
    compare_runs(d, {c});
    FAIL() << "a 14 rpm continuum against a 22.1 rpm DEM was accepted";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("drum speed"), std::string::npos) << m;
    EXPECT_NE(m.find("22.1"), std::string::npos) << m;
    EXPECT_NE(m.find("14"), std::string::npos) << m;
  }
  c = continuum_from(d);
  c.fill = 0.35;
  EXPECT_THROW(compare_runs(d, {c}), std::runtime_error);
}

TEST(Compare, ChangePointOfAHingeIsFound) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> logI(-4, 0);
  std::normal_distribution<double> noise(0, 0.005);
  std::vector<double> I, e, flat;
  for (int k = 0; k < 300; ++k) {
    const double x = logI(rng);
    I.push_back(std::pow(10, x));
    e.push_back(0.05 + 0.1 * std::max(0.0, -2 - x) + noise(rng));  // rises below I = 0.01
    flat.push_back(0.05 + noise(rng));
  }
  const ChangePoint c = hinge_change_point(I, e);
  EXPECT_NEAR(std::log10(c.I_star), -2, 0.15);
  EXPECT_LT(c.I_star_lo, c.I_star);
  EXPECT_GT(c.I_star_hi, c.I_star);
  EXPECT_NEAR(c.rise_per_decade, 0.1, 0.01);
  EXPECT_GT(c.rise_fraction, 0.95);
  const ChangePoint none = hinge_change_point(I, flat);
  EXPECT_TRUE(std::isnan(none.I_star));  // no rise in a flat error
  EXPECT_LT(none.rise_fraction, 0.2);
}

TEST(Compare, PosednessHasThreeClasses) {
  EXPECT_EQ(posedness(-0.1, 0.0), kWellposed);
  EXPECT_EQ(posedness(0.1, 0.0), kIllposedUnregularised);
  EXPECT_EQ(posedness(0.1, 1e-9), kRegularised);  // any regularised material: Newtonian there
  EXPECT_EQ(posedness(-0.1, 0.3), kRegularised);
  EXPECT_EQ(posedness(NAN, 0.0), kUnclassified);
}

// The non-local fluidity's C(I) is its local limit's (ill-posed at low I), but its short waves are
// bounded for A > 0: well-posed unless regularised; at A = 0 it is the local linear law.
TEST(Compare, NonlocalFluidityIsWellposedWhereItsLocalLimitIsNot) {
  const muI::NonlocalFluidityLaw lit = muI::NonlocalFluidityLaw::literature();
  Coefficients c = {{"muS", lit.mu_s}, {"mu2", lit.mu2}, {"I0", lit.I0}, {"A", lit.A}};
  const RuntimeLaw ngf = make_law(muI::NonlocalFluidityLaw::name(), c);
  const double C = ngf.wellposedness(1e-3);
  ASSERT_GT(C, 0.0);
  EXPECT_EQ(posedness(ngf, C, 0.0), kWellposed);
  EXPECT_EQ(posedness(ngf, C, 0.2), kRegularised);
  c["A"] = 0.0;
  const RuntimeLaw local = make_law(muI::NonlocalFluidityLaw::name(), c);
  EXPECT_EQ(posedness(local, C, 0.0), kIllposedUnregularised);
  EXPECT_EQ(posedness(local, -0.1, 0.0), kWellposed);
}

// The bottom of the synthetic bed (I → 1e-4) is ill-posed for Jop's law. Regularise half of those
// bins (some only in part) and give them a large error: they must leave the ill-posed class on
// both I's, its statistics and the change-point fit, and make up the regularised class.
TEST(Compare, ARegularisedBinIsNeverCountedAsIllposed) {
  const DemRun d = synthetic_dem();
  ContinuumCells cells = continuum_from(d);
  const CaseComparison clean = compare_runs(d, {cells}).cases.at(0);
  ASSERT_GT(clean.on_dem_I.illposed_unregularised.n, 10u);
  std::size_t marked = 0, ill = 0;
  for (std::size_t b = 0; b < d.grid.size(); ++b) {
    if (clean.posedness_dem[b] != kIllposedUnregularised || !clean.compared[b]) continue;
    if (ill++ % 2) continue;
    cells.alpha_regularised[b] = cells.alpha[b] * (marked % 3 ? 1.0 : 0.2);
    cells.alpha_U[3 * b] += cells.alpha[b] * 0.5 * d.omega * d.drum_radius;  // +0.5 ΩR
    ++marked;
  }
  const CaseComparison k = compare_runs(d, {cells}).cases.at(0);
  for (std::size_t b = 0; b < d.grid.size(); ++b)
    if (cells.alpha_regularised[b] > 0) {
      EXPECT_EQ(k.posedness_dem[b], kRegularised) << b;
      EXPECT_EQ(k.posedness_continuum[b], kRegularised) << b;
    }
  EXPECT_EQ(k.on_dem_I.regularised.n, marked);
  EXPECT_NEAR(k.on_dem_I.regularised.median, 0.5, 1e-9);
  EXPECT_EQ(k.on_dem_I.illposed_unregularised.n, clean.on_dem_I.illposed_unregularised.n - marked);
  EXPECT_LT(k.on_dem_I.illposed_unregularised.rms, 1e-12);  // the offset bins are not in it
  EXPECT_LT(k.on_continuum_I.illposed_unregularised.rms, 1e-12);
  EXPECT_EQ(k.on_dem_I.wellposed.n, clean.on_dem_I.wellposed.n);
  std::size_t in_fit = 0, in_clean_fit = 0;
  for (const BinnedMedian& m : k.medians) in_fit += m.n;
  for (const BinnedMedian& m : clean.medians) in_clean_fit += m.n;
  EXPECT_EQ(in_fit, in_clean_fit - marked);  // the change point is fitted over unregularised bins
  for (const BinnedMedian& m : k.medians) EXPECT_LT(m.e_median, 1e-12);
}

// Richardson and Roache's GCI (SPEC §7) on f(h) = f0 + C h^p, exact: three levels give the
// order p, the extrapolation f0 and GCI = 1.25 |f1 - f0|; two give the same with the order
// assumed (F_s = 3); oscillating or diverging levels fall back to two, and say so.
TEST(MeshUncertainty, RichardsonAndTheGciOfAKnownOrder) {
  const double f0 = 2.26, C = -0.8, p = 1.5, r = 2;
  std::vector<double> f;
  for (double h : {0.25, 0.5, 1.0}) f.push_back(f0 + C * std::pow(h, p));
  const MeshUncertainty three = mesh_uncertainty(f, r);
  EXPECT_EQ(three.convergence, "monotone");
  EXPECT_NEAR(three.observed_order, p, 1e-12);
  EXPECT_NEAR(three.order, p, 1e-12);
  EXPECT_NEAR(three.extrapolated, f0, 1e-12);
  EXPECT_NEAR(three.gci, 1.25 * std::fabs(f[0] - f0), 1e-12);
  EXPECT_DOUBLE_EQ(three.safety, 1.25);
  GciOptions o;
  o.assumed_order = p;
  const MeshUncertainty two = mesh_uncertainty({f[0], f[1]}, r, o);
  EXPECT_EQ(two.convergence, "two levels");
  EXPECT_NEAR(two.extrapolated, f0, 1e-12);
  EXPECT_NEAR(two.gci, 3 * std::fabs(f[0] - f0), 1e-12);
  // An observed order above the formal one: the GCI takes the formal order.
  std::vector<double> fast;
  for (double h : {0.25, 0.5, 1.0}) fast.push_back(f0 + C * std::pow(h, 3.0));
  const MeshUncertainty capped = mesh_uncertainty(fast, r);
  EXPECT_NEAR(capped.observed_order, 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(capped.order, 2.0);
  EXPECT_NEAR(capped.gci, 1.25 * std::fabs(fast[0] - fast[1]) / 3.0, 1e-12);
  const MeshUncertainty osc = mesh_uncertainty({1.0, 1.1, 0.8}, r);
  EXPECT_EQ(osc.convergence, "oscillatory");
  EXPECT_DOUBLE_EQ(osc.safety, 3.0);
  EXPECT_NEAR(osc.gci, 3 * 0.1 / (r - 1), 1e-12);
  EXPECT_EQ(mesh_uncertainty({1.0, 1.2, 1.3}, r).convergence, "divergent");
  EXPECT_EQ(mesh_uncertainty({1.0, 1.0, 1.0}, r).gci, 0.0);
  EXPECT_TRUE(std::isnan(mesh_uncertainty({1.0, NAN}, r).gci));
}

// A drum on three meshes whose velocity in the rising bed departs from the DEM's by e(h) =
// A h^1.5 (h = 1/cellsPerBead) converges to the DEM: the GCI bounds its finest error, so no bin is
// significant; add an offset of 0.3 ΩR that no refinement removes and every such bin is, unless the
// DEM's own error is larger. Cases alike on one mesh level make no series and say so.
TEST(Compare, MeshSeriesCallsSignificantOnlyWhatTheMeshesDoNotExplain) {
  DemRun d = synthetic_dem();
  d.v_err.assign(d.v.size(), 0.0);
  const double vw = d.omega * d.drum_radius;
  const Comparison plain = compare_runs(d, {continuum_from(d)});
  const auto series = [&](double offset) {
    std::vector<ContinuumCells> cases;
    for (double cpb : {0.5, 2.0, 1.0}) {  // any order: the finest first is compare's
      ContinuumCells c = continuum_from(d);
      c.name = "level-" + std::to_string(cpb), c.cells_per_bead = cpb;
      const double e = 0.2 * vw * std::pow(1 / cpb, 1.5) + offset * vw;
      for (std::size_t b = 0; b < d.grid.size(); ++b)
        if (plain.region[b] == kRising) c.alpha_U[3 * b] += c.alpha[b] * e;
      cases.push_back(c);
    }
    return compare_runs(d, cases);
  };
  const Comparison converging = series(0.0);
  ASSERT_EQ(converging.mesh_series.size(), 1u);
  const MeshSeries& s = converging.mesh_series[0];
  EXPECT_EQ(converging.cases[s.cases[0]].name, "level-2.000000");
  EXPECT_DOUBLE_EQ(s.ratio, 2.0);
  const auto rising = s.significant_by_region.at("rising");
  ASSERT_GT(rising.second, 10u);
  EXPECT_EQ(rising.first, 0u);
  EXPECT_EQ(s.significant_by_class.at("all").first, 0u);
  for (std::size_t b = 0; b < d.grid.size(); ++b)
    if (plain.region[b] == kRising && s.significant[b] >= 0) {
      EXPECT_NEAR(s.bin_x[b].observed_order, 1.5, 1e-9) << b;
      EXPECT_NEAR(s.gci_velocity[b], 1.25 * 0.2 * std::pow(0.5, 1.5), 1e-9) << b;
    }
  EXPECT_EQ(s.measures.at("angle_deg").convergence, "unchanged");
  // The centre line: each point's band is the GCI of the levels' u_down at its depth (here the
  // levels share their free surface, so their points); it crosses the rising bed, where they differ.
  const auto& line = converging.cases[s.cases[0]].metrics.profile;
  ASSERT_EQ(s.centre_line_gci.size(), line.size());
  std::size_t banded = 0;
  for (std::size_t q = 0; q < line.size(); ++q) {
    if (!std::isfinite(s.centre_line_gci[q])) continue;
    std::vector<double> u;
    for (std::size_t k : s.cases) u.push_back(converging.cases[k].metrics.profile[q].u_down / vw);
    EXPECT_NEAR(s.centre_line_gci[q], mesh_uncertainty(u, s.ratio).gci, 1e-12) << q;
    banded += s.centre_line_gci[q] > 1e-6;
  }
  EXPECT_GT(banded, 3u);

  const Comparison offset = series(0.3);
  const MeshSeries& o = offset.mesh_series.at(0);
  EXPECT_EQ(o.significant_by_region.at("rising").first, o.significant_by_region.at("rising").second);
  EXPECT_EQ(o.significant_by_region.at("flowing").first, 0u);
  d.v_err.assign(d.v.size(), 0.5 * vw);  // a DEM too noisy to tell
  const Comparison noisy = series(0.3);
  EXPECT_EQ(noisy.mesh_series.at(0).significant_by_region.at("rising").first, 0u);
  // Its centre line carries the error of u_down: 0.5 ΩR in each component is 0.5 ΩR along any
  // direction in the plane; none where the DEM gives none.
  std::size_t with_error = 0;
  for (const ProfilePoint& p : noisy.dem_metrics.profile)
    if (std::isfinite(p.u_down)) {
      EXPECT_NEAR(p.u_down_err, 0.5 * vw, 1e-12);
      ++with_error;
    }
  EXPECT_GT(with_error, 10u);
  for (const ProfilePoint& p : converging.dem_metrics.profile)
    if (std::isfinite(p.u_down)) {
      EXPECT_EQ(p.u_down_err, 0.0);
    }

  std::vector<ContinuumCells> same(2, continuum_from(d));
  same[0].cells_per_bead = same[1].cells_per_bead = 1.0, same[1].name = "twin";
  const Comparison none = compare_runs(d, same);
  EXPECT_TRUE(none.mesh_series.empty());
  ASSERT_EQ(none.mesh_notes.size(), 1u);
  EXPECT_NE(none.mesh_notes[0].find("not refined by one ratio"), std::string::npos) << none.mesh_notes[0];
}
