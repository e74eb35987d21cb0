// Steadiness of the DEM drum (SPEC §2): the judge against series whose drift is known, its
// state through a checkpoint, spin-up and sampling given in revolutions, and a run whose spin-up
// lasts until steady — logged, recorded in every snapshot and in dem.h5, resumed bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "Hdf5File.hpp"
#include "Steadiness.hpp"
#include "TestSupport.hpp"

using namespace rheodrum;
namespace fs = std::filesystem;

namespace {
constexpr double period = 2.0, radius = 0.09;

// A revolution of measures (100 of them) with noise; `ke_trend`, `centre_trend` [m] and
// `angle_trend` [deg] are the changes over half a revolution.
std::vector<BedMeasures> series(double ke_trend, double centre_trend, double angle_trend, unsigned seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<BedMeasures> out;
  for (int k = 0; k <= 100; ++k) {
    const double t = k * period / 100, f = t / (0.5 * period);
    out.push_back({t, 1.0 * (1 + ke_trend * f) + 0.01 * noise(rng), 0.01 + centre_trend * f + 1e-5 * noise(rng),
                   -0.03 + 1e-5 * noise(rng), 30 + angle_trend * f + 0.1 * noise(rng)});
  }
  return out;
}

SteadinessVerdict judged(const std::vector<BedMeasures>& s) {
  SteadinessJudge j(period, radius, {});
  for (const auto& m : s) j.add(m);
  return j.verdict();
}
}  // namespace

TEST(Steadiness, JudgesTheDriftOverHalfARevolution) {
  SteadinessJudge early(period, radius, {});
  for (const auto& m : series(0, 0, 0)) {
    if (m.time > 0.45 * period) break;
    early.add(m);
  }
  EXPECT_FALSE(early.verdict().judged);  // less than half a revolution
  EXPECT_TRUE(std::isnan(early.steady_since()));

  const SteadinessVerdict flat = judged(series(0, 0, 0));
  EXPECT_TRUE(flat.judged);
  EXPECT_TRUE(flat.steady) << flat.text();
  EXPECT_LT(flat.kinetic_drift, 0.01);
  EXPECT_NEAR(flat.angle_deg, 30, 0.1);

  const SteadinessVerdict ke = judged(series(0.20, 0, 0));  // +20 % per half revolution
  EXPECT_FALSE(ke.steady);
  EXPECT_NEAR(ke.kinetic_drift, 0.20 / 1.30, 0.02);  // relative to the window's mean (1.30)
  const SteadinessVerdict centre = judged(series(0, 0.02 * radius, 0));
  EXPECT_FALSE(centre.steady);
  EXPECT_NEAR(centre.centre_drift, 0.02, 0.002);
  const SteadinessVerdict angle = judged(series(0, 0, 3.0));
  EXPECT_FALSE(angle.steady);
  EXPECT_NEAR(angle.angle_drift_deg, 3.0, 0.3);
  // Within tolerance: a drift of 5 % of the kinetic energy is steady at the default 10 %.
  EXPECT_TRUE(judged(series(0.05, 0, 0)).steady);
}

TEST(Steadiness, StateSurvivesACheckpoint) {
  const auto s = series(0.01, 0, 0.2, 5);
  SteadinessJudge a(period, radius, {}), b(period, radius, {});
  for (std::size_t k = 0; k < 70; ++k) a.add(s[k]);
  b.restore(a.serialise());
  for (std::size_t k = 70; k < s.size(); ++k) a.add(s[k]), b.add(s[k]);
  EXPECT_EQ(a.serialise(), b.serialise());
  EXPECT_EQ(a.verdict().kinetic_drift, b.verdict().kinetic_drift);
  EXPECT_EQ(a.steady_since(), b.steady_since());
  EXPECT_THROW(b.restore(std::vector<char>(13)), std::invalid_argument);
}

TEST(Steadiness, SpinUpAndSamplingInRevolutions) {
  const std::string q = test::quick_case_path();
  const CaseConfig c = load_case(q, {"run.spinup_revolutions=1", "run.sample_revolutions=0.5", "run.snapshots=100"});
  const double T = 60.0 / c.rpm;
  // spin-up: the longer of run.spinup_time and the revolutions; sampling: 100 snapshots over half a revolution.
  EXPECT_NEAR(c.spinup_time, std::max(T, load_case(q, {"run.spinup_revolutions=0"}).spinup_time), 1e-12);
  EXPECT_EQ(c.sample_interval, std::llround(0.5 * T / 100 / c.dt));
  try {
    load_case(q, {"run.sample_revolutions=0.5", "run.sample_interval=100"});
    ADD_FAILURE() << "both sampling keys accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("run.sample_revolutions"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run.sample_interval"), std::string::npos) << e.what();
  }
  try {
    load_case(q, {"run.spinup_revolutions=2", "run.spinup_until_steady=true", "run.spinup_max_revolutions=1.5"});
    ADD_FAILURE() << "a spin-up cap below the spin-up accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("run.spinup_max_revolutions"), std::string::npos) << e.what();
  }
}

// A tiny, fast-turning drum (600 rpm: half a revolution in 10 000 steps) whose spin-up lasts
// until steady, at most 3 revolutions; in-situ fields. Its 324 beads never settle into the
// default tolerances (the spin-up ends at its limit, not steady); with wide ones it is steady at
// the first verdict after the minimum spin-up, so sampling starts early. Stopped during the
// spin-up and resumed, that run ends in the bytes of the uninterrupted one.
TEST(Steadiness, SpinUpAtItsLimitWhenNeverSteady) {
  const std::string base = test::scratch_dir("steadiness-limit");
  const auto r = test::run_dem("run " + test::quick_case_path() + " --out " + base + "/run --quiet --threads 1" +
                               test::tiny_set_flags({"drum.rpm=600.0", "run.spinup_revolutions=1",
                                                     "run.spinup_until_steady=true", "run.spinup_max_revolutions=3"}));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string log = test::read_file(base + "/run/log.txt");
  EXPECT_NE(log.find("NOT steady by the spin-up's limit"), std::string::npos) << log;
  const auto ends = log.find("spin-up ends after");
  ASSERT_NE(ends, std::string::npos) << log;
  EXPECT_NEAR(std::atof(log.c_str() + log.find('(', ends) + 1), 3.0, 0.02);
}

TEST(Steadiness, SpinUpUntilSteadyIsLoggedRecordedAndResumable) {
  const std::string base = test::scratch_dir("steadiness");
  const std::string flags = test::tiny_set_flags({"drum.rpm=600.0", "run.spinup_revolutions=1", "run.spinup_until_steady=true",
                                                  "run.spinup_max_revolutions=3", "homogenise.in_situ=true",
                                                  "run.steady_tolerance_kinetic=10.0", "run.steady_tolerance_centre=10.0",
                                                  "run.steady_tolerance_angle=90.0"});
  const auto run = [&](const std::string& dir, const std::string& extra) {
    return test::run_dem("run " + test::quick_case_path() + " --out " + dir + " --quiet --threads 1" + flags + " " + extra);
  };
  auto r = run(base + "/whole", "");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(base + "/split", "--stop-at 15000");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(base + "/split", "--resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test::read_file(base + "/whole/checkpoint.bin"), test::read_file(base + "/split/checkpoint.bin"));
  EXPECT_EQ(test::read_file(base + "/whole/snapshots/snapshot_00004.h5"),
            test::read_file(base + "/split/snapshots/snapshot_00004.h5"));

  const std::string log = test::read_file(base + "/whole/log.txt");
  EXPECT_NE(log.find("steadiness: judged every"), std::string::npos) << log;
  const auto ends = log.find("spin-up ends after");
  ASSERT_NE(ends, std::string::npos) << log;
  const double revs = std::atof(log.c_str() + log.find('(', ends) + 1);
  EXPECT_NE(log.find("), steady; sampling starts"), std::string::npos) << log;
  EXPECT_GE(revs, 1.0 - 1e-9);
  EXPECT_LT(revs, 1.1);  // at the first verdict after the minimum, well before the limit
  EXPECT_NE(log.find("snapshots taken steady"), std::string::npos) << log;

  const Hdf5File snap = Hdf5File::open_read(base + "/whole/snapshots/snapshot_00001.h5");
  for (const char* a : {"steady", "kinetic_drift", "centre_drift", "angle_drift_deg", "bed_angle_deg"})
    EXPECT_TRUE(snap.has_attribute("/", a)) << a;
  // The XDMF sidecar's times are the snapshots' own, though sampling began only when decided.
  const std::string xdmf = test::read_file(base + "/whole/snapshots.xdmf");
  const auto at = xdmf.find("<Time Value=\"");
  ASSERT_NE(at, std::string::npos) << xdmf;
  EXPECT_NEAR(std::atof(xdmf.c_str() + at + 13), snap.read_double_attribute("/", "time"), 1e-9);
  const double steady = snap.read_double_attribute("/", "steady");
  EXPECT_TRUE(steady == 0.0 || steady == 1.0) << steady;  // judged: the spin-up was a revolution at least
  const Hdf5File fields = Hdf5File::open_read(base + "/whole/dem.h5");
  const auto group = fields.group_names("/");
  const std::string g = "/" + group.at(group.size() - 1);
  EXPECT_TRUE(fields.has_attribute(g, "steady_snapshots")) << g;
  EXPECT_TRUE(fields.has_attribute(g, "first_snapshot_time")) << g;
  EXPECT_GE(fields.read_double_attribute(g, "first_snapshot_time"), 0.005 + revs * 0.1 - 1e-6);
}
