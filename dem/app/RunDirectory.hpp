#pragma once
// What every engine's run shares (Run.hpp, dem/lammps/LammpsRun.hpp): its phases, its output
// directory (created, checked writable, a finished or started run refused without --resume),
// its log and the case file as run.
#include <cstdint>
#include <cstdio>
#include <string>

#include "Run.hpp"

namespace rheodrum {

struct Phases {
  std::int64_t settle = 0, spinup = 0, sampling = 0;
  std::int64_t sampling_start() const { return settle + spinup; }
  std::int64_t total() const { return settle + spinup + sampling; }
  const char* name(std::int64_t step) const {
    return step < settle ? "settle" : step < sampling_start() ? "spin-up" : "sampling";
  }
};

inline std::int64_t steps_for(double seconds, double dt) { return std::llround(seconds / dt); }

// "2026-12-18 03:10:15 UTC"
std::string now_text();

// `state_file`: the file (relative to the directory) whose presence says a run has started.
void prepare_run_directory(const RunOptions& o, const std::string& state_file);

// DIR/case.toml: the case as run (write-then-rename).
void write_case_file(const std::string& dir, const std::string& source);

struct LogFile {
  explicit LogFile(const std::string& path);
  ~LogFile();
  LogFile(const LogFile&) = delete;
  LogFile& operator=(const LogFile&) = delete;
  std::FILE* f;
};

}  // namespace rheodrum
