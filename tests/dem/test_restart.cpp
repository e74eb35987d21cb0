// Reproducibility through the `dem` command: a run stopped halfway and resumed ends in exactly
// the bytes of an uninterrupted one; thread count does not change the result; a sweep chains
// its speeds; one writer per output directory.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <thread>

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

namespace {
// `dem ARGS` started in the background; its pid.
int start_dem(const std::string& args, const std::string& log) {
  const std::string pid_file = log + ".pid";
  const std::string cmd = "sh -c '" + std::string(DEM_EXECUTABLE) + " " + args + " > " + log + " 2>&1 & echo $! > " +
                          pid_file + "'";
  if (std::system(cmd.c_str()) != 0) return -1;
  return std::stoi(test::read_file(pid_file));
}
bool alive(int pid) { return ::kill(pid, 0) == 0; }
// Waits (at most a minute) until `ready` holds; false if it never did.
template <class F>
bool wait_for(F ready) {
  for (int i = 0; i < 600; ++i) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}
// The tiny case, settling long enough (a few seconds) for a second run to meet the first.
std::string long_run_args(const std::string& dir, const std::string& extra = "") {
  return run_args(dir, "--threads 1 --set initial.settle_time=0.6 " + extra);
}
}  // namespace

TEST(OneWriter, SecondRunOnTheSameDirectoryIsRefusedAndTheFirstEndsWhole) {
  const std::string base = test::scratch_dir("one-writer");
  const std::string dir = base + "/run", alone = base + "/alone";
  const int first = start_dem(long_run_args(dir), base + "/first.log");
  ASSERT_GT(first, 0);
  ASSERT_TRUE(wait_for([&] { return fs::exists(dir + "/checkpoint.bin"); })) << test::read_file(base + "/first.log");
  ASSERT_TRUE(alive(first)) << "the first run ended before the second started; nothing was tested";
  for (const std::string& second : {long_run_args(dir, "--resume"), long_run_args(dir),
                                    "sweep " + test::quick_case_path() + " --out " + dir + " --quiet --threads 1" +
                                        test::tiny_set_flags({"sweep.rpm=[10.0]"})}) {
    const auto r = test::run_dem(second);
    EXPECT_EQ(r.exit_code, 1) << second << "\n" << r.output;
    EXPECT_NE(r.output.find("in use by another run (pid " + std::to_string(first) + ","), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("choose another --out"), std::string::npos) << r.output;
  }
  ASSERT_TRUE(alive(first)) << "the refusals must leave the first run going";
  ASSERT_TRUE(wait_for([&] { return !alive(first); }));
  EXPECT_NE(test::read_file(base + "/first.log").find("complete"), std::string::npos) << test::read_file(base + "/first.log");
  EXPECT_EQ(fs::file_size(dir + "/.lock"), 0u) << "a clean end releases the lock and says so";
  // Whole: the same bytes as the same run made alone.
  const auto r = test::run_dem(long_run_args(alone));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test::read_file(alone + "/checkpoint.bin"), test::read_file(dir + "/checkpoint.bin"));
  EXPECT_EQ(dataset(alone + "/final.h5", "/particles/position"), dataset(dir + "/final.h5", "/particles/position"));
  for (int k = 1; k <= 4; ++k) {
    const std::string snap = "/snapshots/snapshot_0000" + std::to_string(k) + ".h5";
    EXPECT_EQ(test::read_file(alone + snap), test::read_file(dir + snap)) << snap;
  }
}

TEST(OneWriter, KilledRunsLockIsRecognisedAsStale) {
  const std::string base = test::scratch_dir("stale-lock");
  const std::string dir = base + "/run";
  const int first = start_dem(long_run_args(dir), base + "/first.log");
  ASSERT_GT(first, 0);
  ASSERT_TRUE(wait_for([&] { return fs::exists(dir + "/checkpoint.bin"); })) << test::read_file(base + "/first.log");
  ASSERT_EQ(::kill(first, SIGKILL), 0) << "the first run ended before it could be killed; nothing was tested";
  ASSERT_TRUE(wait_for([&] { return !alive(first); }));
  ASSERT_NE(test::read_file(dir + "/.lock").find("pid " + std::to_string(first)), std::string::npos)
      << "the killed run's lock file names it";
  const auto r = test::run_dem(long_run_args(dir, "--resume"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("taking over from a run that ended without releasing it (pid " + std::to_string(first)),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(dir + "/final.h5"));
}
