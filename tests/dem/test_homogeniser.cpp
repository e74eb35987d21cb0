// The homogeniser (SPEC §3) against fields known exactly: uniform shear, solid rotation, a
// static pile under gravity, the contact-stress line integral, principal-axis angles, and the
// two time protocols.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <random>

#include "Bins.hpp"
#include "FieldErrors.hpp"
#include "FieldsWriter.hpp"
#include "Hdf5File.hpp"
#include "Homogeniser.hpp"
#include "SnapshotCapture.hpp"
#include "LatticeFill.hpp"
#include "PrincipalAxes.hpp"
#include "Run.hpp"
#include "System.hpp"
#include "TestSupport.hpp"

using namespace rheodrum;
namespace fs = std::filesystem;

namespace {
constexpr double d = 3e-3, R = 0.045, Lz = 0.012;

// Points on a lattice of spacing w/5 inside the square |x|, |y| < half, each bin holding a
// lattice symmetric about its centre; velocity from `field`.
template <class F>
SnapshotData lattice_snapshot(double half, F field) {
  SnapshotData s = test::drum_snapshot("lattice", d, R, Lz);
  const double w = 2.5 * d, h = w / 5;
  std::int64_t id = 0;
  for (double y = -half + 0.5 * h; y < half; y += h)
    for (double x = -half + 0.5 * h; x < half; x += h) {
      const auto v = field(x, y);
      s.position.insert(s.position.end(), {x, y, 0.5 * Lz});
      s.velocity.insert(s.velocity.end(), {v[0], v[1], v[2]});
      s.id.push_back(id++);
    }
  return s;
}

FieldSet fields_of(const SnapshotData& s, HomogeniserOptions o = {}) {
  o.min_beads = 1;
  BinAccumulator acc(DrumGeometry::of(s), o);
  acc.add(s);
  return derive(acc.primaries(), acc.bins(), DrumGeometry::of(s), o);
}

double at(const FieldSet& f, const std::string& name, std::size_t bin, int comp = 0) {
  const Field& x = f.at(name);
  return x.data[bin * static_cast<std::size_t>(x.components) + static_cast<std::size_t>(comp)];
}
}  // namespace

TEST(Homogeniser, UniformShearGradientIsExact) {
  const double rate = 7.0;
  for (const Regression reg : {Regression::PerComponent, Regression::LeastSquares}) {
    HomogeniserOptions o;
    o.regression = reg;
    const SnapshotData s = lattice_snapshot(6 * 2.5 * d, [&](double, double y) { return std::array{rate * y, 0.0, 0.0}; });
    const FieldSet f = fields_of(s, o);
    const Bins bins(2.5 * d, R, Lz);
    std::size_t checked = 0;
    for (std::size_t b = 0; b < bins.size(); ++b) {
      if (at(f, "count", b) < 20) continue;
      ++checked;
      EXPECT_NEAR(at(f, "L", b, 1), rate, 1e-10 * rate);      // dv_x/dy
      for (const int k : {0, 2, 3, 4, 5, 6, 7, 8}) EXPECT_NEAR(at(f, "L", b, k), 0.0, 1e-10 * rate) << k;
      EXPECT_NEAR(at(f, "D", b, 1), 0.5 * rate, 1e-10 * rate);
      EXPECT_NEAR(at(f, "gamma_dot", b), rate, 1e-10 * rate);
      EXPECT_NEAR(at(f, "div_v", b), 0.0, 1e-10 * rate);
    }
    EXPECT_EQ(checked, 144u);
  }
}

// A uniform shear with random axial velocities (zero mean, as on a periodic axis): regressed, the
// axial row of L is pure noise and raises |D| above the shear rate in every bin; zeroed (the
// default), |D| is the shear rate exactly, and the in-plane gradient is untouched.
TEST(Homogeniser, ZeroedAxialGradientRemovesTheNoiseOfAPlaneFlow) {
  const double rate = 7.0, noise = 0.05;  // axial velocity spread, m/s (rate · bin ≈ 0.05 m/s)
  std::mt19937_64 rng(3);
  std::normal_distribution<double> vz(0.0, noise);
  const SnapshotData s = lattice_snapshot(6 * 2.5 * d, [&](double, double y) { return std::array{rate * y, 0.0, vz(rng)}; });
  HomogeniserOptions zero, regressed;
  regressed.axial_gradient = AxialGradient::Regressed;
  ASSERT_EQ(zero.axial_gradient, AxialGradient::Zero);
  const FieldSet fz = fields_of(s, zero), fr = fields_of(s, regressed);
  const Bins bins(2.5 * d, R, Lz);
  std::size_t checked = 0;
  double excess = 0;
  for (std::size_t b = 0; b < bins.size(); ++b) {
    if (at(fz, "count", b) < 20) continue;
    ++checked;
    EXPECT_NEAR(at(fz, "gamma_dot", b), rate, 1e-10 * rate);
    EXPECT_NEAR(at(fz, "L", b, 1), rate, 1e-10 * rate);
    EXPECT_EQ(at(fz, "L", b, 6), 0.0);
    EXPECT_EQ(at(fz, "L", b, 7), 0.0);
    EXPECT_EQ(at(fr, "L", b, 1), at(fz, "L", b, 1));
    EXPECT_GT(at(fr, "gamma_dot", b), rate);  // the noise only ever adds to |D|
    excess += at(fr, "gamma_dot", b) / rate - 1;
  }
  EXPECT_EQ(checked, 144u);
  EXPECT_GT(excess / static_cast<double>(checked), 0.01);
}

TEST(Homogeniser, SolidRotationHasNoStrainRateAndUndefinedDirections) {
  const double w = 3.0;
  const SnapshotData s = lattice_snapshot(4 * 2.5 * d, [&](double x, double y) { return std::array{-w * y, w * x, 0.0}; });
  const FieldSet f = fields_of(s);
  const Bins bins(2.5 * d, R, Lz);
  std::size_t checked = 0;
  for (std::size_t b = 0; b < bins.size(); ++b) {
    if (at(f, "count", b) < 20) continue;
    ++checked;
    EXPECT_NEAR(at(f, "L", b, 1), -w, 1e-10 * w);
    EXPECT_NEAR(at(f, "L", b, 3), w, 1e-10 * w);
    EXPECT_NEAR(at(f, "gamma_dot", b), 0.0, 1e-10 * w);
    EXPECT_TRUE(std::isnan(at(f, "theta", b)));
    EXPECT_TRUE(static_cast<int>(at(f, "flags", b)) & UndefinedDirections);
  }
  EXPECT_EQ(checked, 64u);
}

TEST(Homogeniser, KineticStressOfAUniformFlowIsZeroAndDensityIsExact) {
  const SnapshotData s = lattice_snapshot(4 * 2.5 * d, [](double, double) { return std::array{0.3, -0.1, 0.2}; });
  const FieldSet f = fields_of(s);
  const Bins bins(2.5 * d, R, Lz);
  const double m = 2500 * std::numbers::pi / 6 * d * d * d;
  for (std::size_t b = 0; b < bins.size(); ++b) {
    if (at(f, "count", b) < 20) continue;
    EXPECT_NEAR(at(f, "rho", b), 25 * m / bins.volume(), 1e-12 * at(f, "rho", b));
    EXPECT_NEAR(at(f, "v", b, 0), 0.3, 1e-14);
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(at(f, "sigma_k", b, k), 0.0, 1e-12);
  }
}

TEST(Homogeniser, LineIntegralFractionsSumToOneAndStressToTheVirial) {
  const Bins bins(2.5 * d, R, Lz);
  const AveragingKernel box(KernelShape::Box, bins);
  SplitMix64 rng(11);
  for (int k = 0; k < 200; ++k) {
    const double ax = (rng.uniform() - 0.5) * 0.05, ay = (rng.uniform() - 0.5) * 0.05;
    const double th = 2 * std::numbers::pi * rng.uniform();
    const double bx = ax + d * std::cos(th), by = ay + d * std::sin(th);
    double sum = 0;
    int pieces = 0;
    box.segment(ax, ay, bx, by, [&](std::size_t, double w) {
      sum += w * bins.volume();
      ++pieces;
    });
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_GE(pieces, 1);
  }
  // Two beads in contact across a bin corner: Σ_bins σ^c V_bin = −f ⊗ b.
  SnapshotData s = lattice_snapshot(0.0, [](double, double) { return std::array{0.0, 0.0, 0.0}; });
  const double c = bins.origin() + 6 * bins.width();  // a grid corner
  s.position = {c - 0.4 * d, c - 0.3 * d, 0.005, c + 0.6 * d, c + 0.7 * d, 0.006};
  s.velocity.assign(6, 0.0);
  s.id = {0, 1};
  const double bvec[3] = {-d, -d, -0.001};
  const double fvec[3] = {-0.7, -0.5, 0.1};  // on bead 0, from bead 1
  s.pair = {0, 1};
  s.force = {fvec[0], fvec[1], fvec[2]};
  s.branch = {bvec[0], bvec[1], bvec[2]};
  const FieldSet f = fields_of(s);
  int bins_hit = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double total = 0;
      for (std::size_t k = 0; k < bins.size(); ++k) {
        const double v = at(f, "sigma_c", k, 3 * a + b);
        total += v * bins.volume();
        if (a == 0 && b == 0 && v != 0) ++bins_hit;
      }
      EXPECT_NEAR(total, -fvec[a] * bvec[b], 1e-15) << a << b;
    }
  EXPECT_GE(bins_hit, 3);  // the segment really straddles bins
}

TEST(Homogeniser, CoaxialityAngleOfRotatedPrincipalAxes) {
  const auto in_plane = [](double angle_deg, double l1, double l2, double lz) {
    const double a = angle_deg * std::numbers::pi / 180;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    r.topLeftCorner<2, 2>() << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    return Eigen::Matrix3d(r * Eigen::Vector3d(l1, l2, lz).asDiagonal() * r.transpose());
  };
  for (const double angle : {0.0, 7.0, 22.5, 40.0, 60.0, 95.0}) {
    // The axial value is the largest of each: it must be dropped, not compared.
    const Eigen::Matrix3d tau = in_plane(30.0, 1.0, -0.6, 5.0);
    const Eigen::Matrix3d D = in_plane(30.0 + angle, 0.4, -0.1, 9.0);
    const Coaxiality c = coaxiality(tau, D);
    const double m = std::fmod(angle, 90.0);
    EXPECT_NEAR(c.theta_deg, std::min(m, 90.0 - m), 1e-9) << angle;
    EXPECT_NEAR(c.xi_delta, 1.6 / 1.6, 1e-12);
    EXPECT_NEAR(c.delta_delta, 0.5 / 0.5, 1e-12);
  }
  const Coaxiality same = coaxiality(in_plane(10, 2.0, 1.0, 0), in_plane(10, 0.5, 0.25, 0));
  EXPECT_NEAR(same.theta_deg, 0.0, 1e-6);
  EXPECT_NEAR(same.ratio1, 4.0, 1e-12);  // collinear: ξ1/δ1 = ξ2/δ2
  EXPECT_NEAR(same.ratio2, 4.0, 1e-12);
}

// A frictionless bed settled by the engine in a drum at rest. Rows of the central bins carry the
// weight of the material above them: the vertical stress −σ_yy = Σ ρ g Δy from the surface
// (φ ρ_p g × depth) by force balance; the kinetic stress is negligible. The mean pressure p is
// printed: a settled packing is a solid whose horizontal stress grows towards the curved bottom,
// so p departs from the hydrostatic value by up to ≈10 % there (see docs/homogenisation.md).
TEST(Homogeniser, StaticPileIsHydrostatic) {
  const double radius = 0.09, length = 0.012;  // the quick drum, 4 d long: ≈5 200 beads
  const CaseConfig c = load_case(test::quick_case_path(), {"drum.length=0.012", "materials.beads.friction=0.0",
                                                           "materials.drum.friction=0.0"});
  System s(c.system_parameters());
  lattice_fill({c.resolved_bead_count(), d, radius, length, 0.05, 5}, s.particles());
  s.initialise(true);
  for (int k = 0; k < 50000; ++k) s.step();
  HomogeniserOptions o;
  const DrumGeometry geometry{d, 2500, radius, length};
  BinAccumulator acc(geometry, o);
  for (int snap = 0; snap < 5; ++snap) {
    for (int k = 0; k < 1000; ++k) s.step();
    acc.add(capture_snapshot(s, 0.0));
  }
  const FieldSet f = derive(acc.primaries(), acc.bins(), geometry, o);
  const Bins& bins = acc.bins();
  const double g = 9.81, w = bins.width();
  // Rows of the central bins, from the top down: mean p against the mean weight above.
  const std::size_t mid = bins.nx() / 2;
  std::vector<double> weight(bins.nx(), 0.0);
  struct Row {
    double p, load, syy;
  };
  std::vector<Row> rows;
  for (std::size_t iy = bins.ny(); iy-- > 0;) {
    double p_row = 0, load_row = 0, kc = 0, syy = 0;
    int n = 0;
    bool all_valid = true;
    for (std::size_t ix = mid - 3; ix < mid + 3; ++ix) {
      const std::size_t b = bins.index(ix, iy);
      const double rho = at(f, "rho", b);
      load_row += weight[ix] + 0.5 * rho * g * w;
      weight[ix] += rho * g * w;
      p_row += at(f, "p", b);
      syy -= at(f, "sigma", b, 4);
      kc = std::max(kc, at(f, "kinetic_contact_ratio", b));
      all_valid = all_valid && at(f, "valid", b) == 1.0;
      ++n;
    }
    if (!all_valid) continue;
    EXPECT_LT(kc, 1e-3);
    rows.push_back({p_row / n, load_row / n, syy / n});
  }
  // Away from the surface (three rows, 7.5 d) and from the curved bottom (two rows). A static
  // pile is one random packing: over three fills and two engines the rows' -sigma_yy / weight
  // ranged over 0.946 .. 1.041 and their mean over 0.971 .. 1.015; each row is held to 7 % and
  // the mean to 4 %.
  ASSERT_GE(rows.size(), 7u);
  double ratio_sum = 0;
  int interior = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::printf("row %zu from the surface: p %.1f Pa, weight above %.1f Pa (ratio %.3f), -sigma_yy ratio %.3f\n", k, rows[k].p,
                rows[k].load, rows[k].p / rows[k].load, rows[k].syy / rows[k].load);
    if (k >= 3 && k + 2 < rows.size()) {
      EXPECT_NEAR(rows[k].syy, rows[k].load, 0.07 * rows[k].load) << k;
      ratio_sum += rows[k].syy / rows[k].load;
      ++interior;
    }
  }
  EXPECT_NEAR(ratio_sum / interior, 1.0, 0.04);
}

// Stream pools all snapshots; groups of 10 from 10 snapshots is one group: the same numbers.
TEST(Homogeniser, StreamAndGroupsAgreeOnTenSnapshots) {
  const std::string dir = test::scratch_dir("hom-protocols") + "/run";
  RunOptions ro;
  ro.out_dir = dir;
  ro.quiet = true;
  run_case(test::tiny_case({"run.snapshots=10", "run.sample_interval=100"}), ro);
  HomogeniserOptions stream, groups;
  groups.protocol = TimeProtocol::Groups;
  const HomogenisedRun a = homogenise(run_snapshots(dir), stream, dir);
  const HomogenisedRun b = homogenise(run_snapshots(dir), groups, dir);
  EXPECT_EQ(a.snapshots, 10);
  EXPECT_EQ(b.groups, 1);
  for (const auto& [name, field] : a.fields) {
    const auto& other = b.fields.at(name).data;
    ASSERT_EQ(field.data.size(), other.size());
    for (std::size_t k = 0; k < other.size(); ++k)
      if (!(std::isnan(field.data[k]) && std::isnan(other[k]))) {
        ASSERT_EQ(field.data[k], other[k]) << name << k;
      }
  }
  groups.group_size = 5;
  const HomogenisedRun c = homogenise(run_snapshots(dir), groups, dir);
  EXPECT_EQ(c.groups, 2);
  groups.group_size = 3;
  EXPECT_THROW(homogenise(run_snapshots(dir), groups, dir), std::invalid_argument);

  // The file: written whole, with its sidecar, readable.
  const std::string out = fs::path(dir).parent_path().string() + "/dem.h5";
  write_fields(out, {a}, stream);
  EXPECT_TRUE(fs::exists(out));
  EXPECT_TRUE(fs::exists(fs::path(dir).parent_path().string() + "/dem.xdmf"));
  EXPECT_FALSE(fs::exists(out + ".tmp"));
}

TEST(HomogeniserCommand, BadInput) {
  const std::string base = test::scratch_dir("hom-bad");
  const auto run = [&](const std::string& name, const std::vector<std::string>& extra) {
    return test::run_dem("run " + test::quick_case_path() + " --out " + base + "/" + name + " --quiet" +
                         test::tiny_set_flags(extra));
  };
  ASSERT_EQ(run("a", {"run.snapshots=2"}).exit_code, 0);
  ASSERT_EQ(run("b", {"run.snapshots=2", "drum.diameter=0.051"}).exit_code, 0);
  const auto mixed = test::run_dem("homogenise " + base + "/a " + base + "/b -o " + base + "/dem.h5");
  EXPECT_NE(mixed.exit_code, 0);
  EXPECT_NE(mixed.output.find("another drum"), std::string::npos) << mixed.output;
  EXPECT_FALSE(fs::exists(base + "/dem.h5"));
  const auto bin = test::run_dem("homogenise " + base + "/a --bin 0 -o " + base + "/dem.h5");
  EXPECT_NE(bin.exit_code, 0);
  EXPECT_NE(bin.output.find("--bin"), std::string::npos) << bin.output;
  const auto none = test::run_dem("homogenise " + base + "/nothing -o " + base + "/dem.h5");
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.output.find(base + "/nothing"), std::string::npos) << none.output;
  const std::string snap = base + "/a/snapshots/snapshot_00002.h5";
  fs::resize_file(snap, fs::file_size(snap) / 3);
  const auto trunc = test::run_dem("homogenise " + base + "/a -o " + base + "/dem.h5");
  EXPECT_NE(trunc.exit_code, 0);
  EXPECT_NE(trunc.output.find(snap), std::string::npos) << trunc.output;
  fs::remove(snap);
  EXPECT_THROW(read_snapshot(snap), std::exception);
}

// In situ: `dem run` accumulating as it goes gives the very fields of homogenising its snapshot
// files afterwards, and a run stopped and resumed gives the same dem.h5 as an uninterrupted one.
TEST(Homogeniser, InSituEqualsPostProcessingAndSurvivesResume) {
  const std::string base = test::scratch_dir("hom-insitu");
  const std::string args = "run " + test::quick_case_path() + " --quiet --threads 1" +
                           test::tiny_set_flags({"homogenise.in_situ=true", "run.snapshots=6", "run.sample_interval=100"});
  ASSERT_EQ(test::run_dem(args + " --out " + base + "/whole").exit_code, 0);
  ASSERT_EQ(test::run_dem(args + " --out " + base + "/split --stop-at 2400").exit_code, 0);
  ASSERT_EQ(test::run_dem(args + " --out " + base + "/split --resume").exit_code, 0);
  const auto post = test::run_dem("homogenise " + base + "/whole -o " + base + "/post.h5");
  ASSERT_EQ(post.exit_code, 0) << post.output;
  for (const char* name : {"rho", "v", "sigma_c", "sigma_k", "L", "mu", "I", "flags"}) {
    const auto read = [&](const std::string& file) {
      std::size_t r = 0, c = 0;
      return Hdf5File::open_read(file).read_doubles(std::string("/rpm30/") + name, r, c);
    };
    const auto in_situ = read(base + "/whole/dem.h5"), after = read(base + "/post.h5"), resumed = read(base + "/split/dem.h5");
    ASSERT_EQ(in_situ.size(), after.size());
    for (std::size_t k = 0; k < after.size(); ++k) {
      if (std::isnan(after[k])) continue;
      ASSERT_EQ(in_situ[k], after[k]) << name << k;
      ASSERT_EQ(resumed[k], after[k]) << name << k;
    }
  }
}

TEST(FieldErrors, AutocorrelationTimeOfKnownSeries) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<double> white(20000), ar(20000);
  double x = 0;
  const double phi = 0.8;  // AR(1): tau_int = (1 + phi) / (2 (1 - phi)) = 4.5
  for (std::size_t k = 0; k < white.size(); ++k) {
    white[k] = n01(rng);
    ar[k] = x = phi * x + n01(rng);
  }
  EXPECT_NEAR(integrated_autocorrelation_time(white), 0.5, 0.05);
  EXPECT_NEAR(integrated_autocorrelation_time(ar), 4.5, 0.5);
  EXPECT_EQ(integrated_autocorrelation_time(std::vector<double>(50, 1.0)), 0.5);
}

// A uniform shear with random velocity fluctuations, snapshots independent: the batch-means error
// of each run's pooled I must match the scatter of I over independent runs; identical snapshots
// give zero error (to round-off); too few snapshots for 4 blocks give none.
TEST(FieldErrors, BatchMeansErrorMatchesTheScatterOverIndependentRuns) {
  const double rate = 7.0, noise = 0.02;
  const Bins bins(2.5 * d, R, Lz);
  HomogeniserOptions o;
  o.min_beads = 1;
  const auto pooled = [&](std::mt19937_64& rng, int snapshots, bool frozen, FieldErrorSummary* summary) {
    std::normal_distribution<double> dv(0.0, noise);
    const SnapshotData first = lattice_snapshot(6 * 2.5 * d, [&](double, double y) {
      return std::array{rate * y + dv(rng), dv(rng), dv(rng)};
    });
    BinAccumulator acc(DrumGeometry::of(first), o);
    FieldErrorEstimator err(DrumGeometry::of(first), o, snapshots);
    for (int s = 0; s < snapshots; ++s) {
      const SnapshotData snap = frozen || s == 0 ? first : lattice_snapshot(6 * 2.5 * d, [&](double, double y) {
        return std::array{rate * y + dv(rng), dv(rng), dv(rng)};
      });
      acc.add(snap);
      err.add(snap);
    }
    FieldSet f = derive(acc.primaries(), acc.bins(), DrumGeometry::of(first), o);
    *summary = err.finish(f);
    return f;
  };
  std::mt19937_64 rng(21);
  const std::size_t runs = 24;
  std::vector<std::vector<double>> I(runs);
  std::vector<double> mean_err(bins.size(), 0.0);
  FieldErrorSummary sum;
  for (std::size_t k = 0; k < runs; ++k) {
    const FieldSet f = pooled(rng, 40, false, &sum);
    I[k] = f.at("I").data;
    for (std::size_t b = 0; b < bins.size(); ++b) mean_err[b] += f.at("I_err").data[b] / runs;
  }
  // Independent snapshots: tau = 1/2 (its 90th percentile over bins, from 40 snapshots each, a
  // little above), blocks of 2 snapshots (>= 2 tau).
  EXPECT_GE(sum.autocorrelation_snapshots, 0.5);
  EXPECT_LT(sum.autocorrelation_snapshots, 1.0);
  EXPECT_EQ(sum.blocks, 20);
  std::size_t checked = 0;
  double ratio = 0;
  for (std::size_t b = 0; b < bins.size(); ++b) {
    if (!(mean_err[b] > 0)) continue;
    double m = 0, m2 = 0;
    for (std::size_t k = 0; k < runs; ++k) m += I[k][b] / runs, m2 += I[k][b] * I[k][b] / runs;
    ratio += mean_err[b] / std::sqrt((m2 - m * m) * runs / (runs - 1));
    ++checked;
  }
  ASSERT_GT(checked, 100u);
  EXPECT_NEAR(ratio / static_cast<double>(checked), 1.0, 0.15);  // the error estimates the scatter

  const FieldSet frozen = pooled(rng, 40, true, &sum);
  for (std::size_t b = 0; b < bins.size(); ++b)
    if (std::isfinite(frozen.at("I_err").data[b])) {
      EXPECT_LT(frozen.at("I_err").data[b], 1e-12 * frozen.at("I").data[b]) << b;
    }
  const FieldSet few = pooled(rng, 6, false, &sum);
  EXPECT_EQ(sum.blocks, 0);
  for (double e : few.at("mu_err").data) EXPECT_TRUE(std::isnan(e));
}

// v_fluct: a bin velocity that oscillates about a mean as a sin(2π t/T) over whole periods has rms a/√2, no
// bead noise (a uniform flow has no kinetic stress); beads moving independently about rest give
// the noise level sqrt(2 s²/n) both measured and predicted (v_fluct_noise), and their mean
// velocity's error v_err is the scatter of a mean of n beads over the snapshots.
TEST(FieldErrors, VelocityFluctuationOfAnOscillatingFlowAndOfIndependentBeads) {
  HomogeniserOptions o;
  o.min_beads = 1;
  const auto pooled = [&](int snapshots, const std::function<SnapshotData(int)>& snapshot) {
    const SnapshotData first = snapshot(0);
    BinAccumulator acc(DrumGeometry::of(first), o);
    FieldErrorEstimator err(DrumGeometry::of(first), o, snapshots);
    for (int s = 0; s < snapshots; ++s) {
      const SnapshotData snap = s == 0 ? first : snapshot(s);
      acc.add(snap);
      err.add(snap);
    }
    FieldSet f = derive(acc.primaries(), acc.bins(), DrumGeometry::of(first), o);
    err.finish(f);
    return f;
  };
  const double a = 0.01;
  const FieldSet wave = pooled(40, [&](int s) {
    const double v = a * std::sin(2 * std::numbers::pi * s / 8.0);
    return lattice_snapshot(4 * 2.5 * d, [&](double, double) { return std::array{0.05 + v, -0.5 * v, 0.0}; });
  });
  std::size_t checked = 0;
  for (std::size_t b = 0; b < wave.at("valid").data.size(); ++b) {
    if (wave.at("valid").data[b] != 1) continue;
    EXPECT_NEAR(at(wave, "v_fluct", b), a * std::sqrt(1.25 / 2), 1e-12) << b;
    EXPECT_NEAR(at(wave, "v_fluct_noise", b), 0.0, 1e-9) << b;
    EXPECT_GT(at(wave, "v_fluct_err", b), 0.0) << b;
    ++checked;
  }
  ASSERT_GT(checked, 20u);

  std::mt19937_64 rng(5);
  const double noise = 0.02;
  std::normal_distribution<double> dv(0.0, noise);
  const FieldSet beads = pooled(200, [&](int) {
    return lattice_snapshot(4 * 2.5 * d, [&](double, double) { return std::array{dv(rng), dv(rng), 0.0}; });
  });
  double ratio = 0, err_ratio = 0;
  checked = 0;
  for (std::size_t b = 0; b < beads.at("valid").data.size(); ++b) {
    if (beads.at("valid").data[b] != 1) continue;
    const double n = at(beads, "count", b), expected = noise * std::sqrt(2.0 / n);  // n beads of variance noise² per component
    EXPECT_NEAR(at(beads, "v_fluct_noise", b), expected, 0.1 * expected) << b;
    EXPECT_LT(std::fabs(at(beads, "v_fluct", b) - expected), 4 * at(beads, "v_fluct_err", b) + 0.05 * expected) << b;
    ratio += at(beads, "v_fluct", b) / at(beads, "v_fluct_noise", b);
    // The mean velocity's error: each component's bin mean scatters by noise/sqrt(n) per snapshot.
    for (int c = 0; c < 2; ++c) err_ratio += at(beads, "v_err", b, c) / (noise / std::sqrt(n * 200.0)) / 2;
    ++checked;
  }
  ASSERT_GT(checked, 20u);
  EXPECT_NEAR(ratio / static_cast<double>(checked), 1.0, 0.05);
  EXPECT_NEAR(err_ratio / static_cast<double>(checked), 1.0, 0.1);
}
