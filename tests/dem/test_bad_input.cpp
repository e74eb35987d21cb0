// Bad input gets a clear message naming the key or file, and a non-zero exit; never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "TestSupport.hpp"

using namespace rheodrum;
namespace fs = std::filesystem;

namespace {
std::string quick_text() { return test::read_file(test::quick_case_path()); }

// The ConfigError message from parsing `text` with `overrides`, or "" if it parsed.
std::string config_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_case(text, "case.toml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
void expect_mentions(const std::string& msg, const std::vector<std::string>& words) {
  ASSERT_FALSE(msg.empty()) << "no error raised";
  for (const auto& w : words) EXPECT_NE(msg.find(w), std::string::npos) << "'" << w << "' not in: " << msg;
}
}  // namespace

TEST(BadInput, ShippedCasesParse) {
  EXPECT_EQ(config_error(quick_text()), "");
  const CaseConfig big = load_case(test::paper_case_path());
  EXPECT_NEAR(static_cast<double>(big.resolved_bead_count()), 6.5e4, 0.02e4);
  EXPECT_NEAR(static_cast<double>(load_case(test::quick_case_path()).resolved_bead_count()), 10400, 100);
  // Every speed of each sweep, as `dem sweep` resolves it (spin-up and sampling in revolutions).
  for (const std::string& path : {test::quick_case_path(), test::paper_case_path()})
    for (const double rpm : load_case(path).sweep_rpm)
      EXPECT_NO_THROW(load_case(path, {"drum.rpm=" + std::to_string(rpm)})) << path << " at " << rpm << " rpm";
}

TEST(BadInput, MalformedToml) {
  expect_mentions(config_error(quick_text() + "\n[drum\n"), {"case.toml", "malformed TOML"});
}

TEST(BadInput, UnknownKey) {
  expect_mentions(config_error(quick_text() + "\n[extra]\ncolour = 1\n"), {"unknown key 'extra.colour'"});
  expect_mentions(config_error(quick_text(), {"drum.diamter=0.2"}), {"drum.diamter"});
}

TEST(BadInput, MissingKey) {
  const std::string text = std::regex_replace(quick_text(), std::regex("density = 2500.0"), "");
  expect_mentions(config_error(text), {"beads.density", "missing"});
}

TEST(BadInput, OutOfRangeValues) {
  expect_mentions(config_error(quick_text(), {"beads.diameter=0.0"}), {"beads.diameter", "> 0"});
  expect_mentions(config_error(quick_text(), {"beads.diameter=-0.003"}), {"beads.diameter", "out of range"});
  expect_mentions(config_error(quick_text(), {"drum.fill=0.0"}), {"drum.fill", "(0, 1)"});
  expect_mentions(config_error(quick_text(), {"drum.fill=1.2"}), {"drum.fill", "(0, 1)"});
  expect_mentions(config_error(quick_text(), {"integration.dt=2e-5"}), {"integration.dt", "(0, 1e-05]"});
  expect_mentions(config_error(quick_text(), {"drum.rpm=-3.0"}), {"drum.rpm", ">= 0"});
  expect_mentions(config_error(quick_text(), {"materials.beads.normal_restitution=1.5"}),
                  {"materials.beads.normal_restitution"});
  expect_mentions(config_error(quick_text(), {"contact.tangential_model=\"hertz\""}), {"contact.tangential_model", "yade"});
  expect_mentions(config_error(quick_text(), {"run.sample_revolutions=0", "run.sample_interval=0"}),
                  {"run.sample_interval", ">= 1"});
}

TEST(BadInputCommand, ConfigErrorsExitNonZeroNamingTheKey) {
  const std::string out = test::scratch_dir("bad-cli");
  const auto r = test::run_dem("run " + test::quick_case_path() + " --out " + out + "/x --set drum.fill=1.5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("drum.fill"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/x/checkpoint.bin"));
  const auto missing = test::run_dem("run /nonexistent/case.toml --out " + out + "/y");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("/nonexistent/case.toml"), std::string::npos) << missing.output;
}

TEST(BadInputCommand, UnwritableOutputDirectory) {
  const std::string base = test::scratch_dir("unwritable");
  std::ofstream(base + "/a-file") << "not a directory";
  const auto r = test::run_dem("run " + test::quick_case_path() + " --out " + base + "/a-file/run" + test::tiny_set_flags());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(base + "/a-file/run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot create output directory"), std::string::npos) << r.output;
}

TEST(BadInputCommand, TruncatedCheckpoint) {
  const std::string dir = test::scratch_dir("truncated") + "/run";
  const std::string args = "run " + test::quick_case_path() + " --out " + dir + " --quiet" + test::tiny_set_flags();
  ASSERT_EQ(test::run_dem(args + " --stop-at 600").exit_code, 0);
  const std::string ckpt = dir + "/checkpoint.bin";
  fs::resize_file(ckpt, fs::file_size(ckpt) / 2);
  const auto r = test::run_dem(args + " --resume");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(ckpt), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
}

TEST(BadInputCommand, BlowUpNamesStepParticleAndCause) {
  const std::string dir = test::scratch_dir("blowup") + "/run";
  // An absurdly strict overlap limit stands in for a time step that is too large.
  const auto r = test::run_dem("run " + test::quick_case_path() + " --out " + dir + " --quiet" +
                               test::tiny_set_flags({"contact.overlap_limit=1e-5"}));
  EXPECT_EQ(r.exit_code, 3);
  for (const char* w : {"blow-up at step", "particle", "time step too large", "integration.dt"})
    EXPECT_NE(r.output.find(w), std::string::npos) << w << " not in: " << r.output;
  EXPECT_FALSE(fs::exists(dir + "/final.h5"));
}
