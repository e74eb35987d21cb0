#pragma once
// Shared by the DEM tests: a tiny drum case, and running the `dem` command.
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "CaseConfig.hpp"
#include "ParticleData.hpp"
#include "SnapshotReader.hpp"

namespace rheodrum::test {

// The same values to the bit (results that must not depend on how the work was split).
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
inline bool same_bits(const VecArray& a, const VecArray& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

inline std::string quick_case_path() { return std::string(RHEODRUM_SOURCE_DIR) + "/cases/drum-d60/dem.toml"; }
inline std::string paper_case_path() { return std::string(RHEODRUM_SOURCE_DIR) + "/cases/drum14rpm/dem.toml"; }

// The quick case shrunk to a 15 d drum, 4 d long (about 320 beads) and a few thousand steps.
inline std::vector<std::string> tiny_overrides() {
  return {"drum.diameter=0.045",     "drum.length=0.012",   "initial.settle_time=0.005",
          "run.spinup_time=0.005",   "run.snapshots=4",     "run.sample_interval=250",
          "run.checkpoint_interval=500", "drum.rpm=30.0",
          "run.spinup_revolutions=0", "run.sample_revolutions=0", "run.spinup_until_steady=false"};
}

inline CaseConfig tiny_case(std::vector<std::string> extra = {}) {
  std::vector<std::string> o = tiny_overrides();
  o.insert(o.end(), extra.begin(), extra.end());
  return load_case(quick_case_path(), o);
}

// A snapshot of a drum (radius R, length Lz, beads of diameter d and density 2500) with no bead
// yet, for tests that place beads by hand.
inline SnapshotData drum_snapshot(const std::string& path, double d, double R, double Lz) {
  SnapshotData s;
  s.path = path;
  s.bead_diameter = d;
  s.bead_density = 2500;
  s.drum_radius = R;
  s.length_z = Lz;
  return s;
}

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

inline CommandResult run_dem(const std::string& args) {
  const std::string cmd = std::string(DEM_EXECUTABLE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  CommandResult r{-1, {}};
  if (!p) return r;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string tiny_set_flags(const std::vector<std::string>& extra = {}) {
  std::string s;
  for (const auto& o : tiny_overrides()) s += " --set " + o;
  for (const auto& o : extra) s += " --set '" + o + "'";
  return s;
}

// A fresh, empty scratch directory for one test.
inline std::string scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("rheodrum-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace rheodrum::test
