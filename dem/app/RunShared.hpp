#pragma once
// What every engine's run shares besides its phases (PhaseDriver.hpp): the fill, its output
// directory, the case file as run, its log.
#include <cstdint>
#include <cstdio>
#include <string>

#include "CaseConfig.hpp"
#include "PhaseDriver.hpp"
#include "Run.hpp"
#include "TimeText.hpp"

namespace rheodrum {

// The case's beads on the lattice, with its random velocities; the error names the keys.
void fill_beads(const CaseConfig& c, ParticleData& pd);


// The run's directory made ready (created, checked writable; a finished or started run refused
// without --resume) and the run it starts from checked (a finished run). `state_file`: the file,
// relative to the directory, whose presence says a run has started. False when the run to resume
// is complete already: nothing to do.
bool open_run_directory(const RunOptions& o, const std::string& state_file);

// DIR/case.toml: the case as run (write-then-rename).
void write_case_file(const std::string& dir, const std::string& source);

struct LogFile {
  explicit LogFile(const std::string& path);
  ~LogFile();
  LogFile(const LogFile&) = delete;
  LogFile& operator=(const LogFile&) = delete;
  std::FILE* f;
};

// The last line of a finished run's log: the steps of this invocation and their rate.
void log_completion(std::FILE* log, std::int64_t steps, double rate);

}  // namespace rheodrum
