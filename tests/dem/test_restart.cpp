// Reproducibility through the `dem` command: a run stopped halfway and resumed ends in exactly
// the bytes of an uninterrupted one; thread count does not change the result; a sweep chains
// its speeds.
#include <gtest/gtest.h>

#include <filesystem>

#include "Hdf5File.hpp"
#include "TestSupport.hpp"

using namespace rheodrum;
namespace fs = std::filesystem;

namespace {
std::string run_args(const std::string& dir, const std::string& extra = "") {
  return "run " + test::quick_case_path() + " --out " + dir + " --quiet" + test::tiny_set_flags() + " " + extra;
}
std::vector<double> dataset(const std::string& file, const std::string& name) {
  std::size_t r = 0, c = 0;
  return Hdf5File::open_read(file).read_doubles(name, r, c);
}
}  // namespace

TEST(Restart, ResumedRunIsBitIdenticalToUninterrupted) {
  const std::string base = test::scratch_dir("restart");
  const std::string whole = base + "/whole", split = base + "/split";
  auto r = test::run_dem(run_args(whole, "--threads 1"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_dem(run_args(split, "--threads 1 --stop-at 1700"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_FALSE(fs::exists(split + "/final.h5")) << "a stopped run must not look complete";
  r = test::run_dem(run_args(split, "--threads 1 --resume"));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  EXPECT_EQ(test::read_file(whole + "/checkpoint.bin"), test::read_file(split + "/checkpoint.bin"));
  for (const char* set : {"/particles/position", "/particles/velocity", "/particles/angular_velocity",
                          "/contacts/force", "/contacts/branch"})
    EXPECT_EQ(dataset(whole + "/final.h5", set), dataset(split + "/final.h5", set)) << set;
  EXPECT_EQ(test::read_file(whole + "/snapshots/snapshot_00004.h5"),
            test::read_file(split + "/snapshots/snapshot_00004.h5"));
  EXPECT_TRUE(fs::exists(whole + "/snapshots.xdmf"));
  EXPECT_FALSE(fs::exists(whole + "/checkpoint.bin.tmp"));
}

TEST(Restart, ThreadCountDoesNotChangeTheResult) {
  const std::string base = test::scratch_dir("threads");
  auto one = test::run_dem(run_args(base + "/one", "--threads 1"));
  auto two = test::run_dem(run_args(base + "/two", "--threads 2"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_EQ(test::read_file(base + "/one/checkpoint.bin"), test::read_file(base + "/two/checkpoint.bin"));
}

TEST(Restart, RefusesToOverwriteOrToResumeAnotherCase) {
  const std::string dir = test::scratch_dir("refuse") + "/run";
  ASSERT_EQ(test::run_dem(run_args(dir, "--stop-at 600")).exit_code, 0);
  const auto again = test::run_dem(run_args(dir));
  EXPECT_NE(again.exit_code, 0);
  EXPECT_NE(again.output.find("already holds a run"), std::string::npos) << again.output;
  const auto other = test::run_dem(run_args(dir, "--resume --set drum.rpm=40.0"));
  EXPECT_NE(other.exit_code, 0);
  EXPECT_NE(other.output.find("different case"), std::string::npos) << other.output;
}

TEST(Sweep, EachSpeedStartsFromThePreviousFinalState) {
  const std::string dir = test::scratch_dir("sweep");
  const auto r = test::run_dem("sweep " + test::quick_case_path() + " --out " + dir + " --quiet" +
                               test::tiny_set_flags({"sweep.rpm=[10.0, 20.0]", "run.snapshots=1"}));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(dir + "/rpm10/final.h5"));
  ASSERT_TRUE(fs::exists(dir + "/rpm20/final.h5"));
  const std::string log = test::read_file(dir + "/rpm20/log.txt");
  EXPECT_NE(log.find("chained"), std::string::npos) << log;
  EXPECT_NE(log.find("settle 0,"), std::string::npos) << log;
  EXPECT_DOUBLE_EQ(Hdf5File::open_read(dir + "/rpm20/final.h5").read_double_attribute("/", "rpm"), 20.0);
  // Resuming a finished sweep does nothing and succeeds.
  const auto again = test::run_dem("sweep " + test::quick_case_path() + " --out " + dir + " --quiet --resume" +
                                   test::tiny_set_flags({"sweep.rpm=[10.0, 20.0]", "run.snapshots=1"}));
  EXPECT_EQ(again.exit_code, 0) << again.output;
}
