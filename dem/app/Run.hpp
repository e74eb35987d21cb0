#pragma once
// One DEM run of a case: fill (or start from a previous run's final state), settle with the
// drum at rest, spin up at the case's speed, then sample snapshots. Checkpoints on the way,
// resumable bit for bit. See docs/dem-output.md for what lands in the output directory.
#include <cstdint>
#include <string>

#include "CaseConfig.hpp"

namespace rheodrum {

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::string out_dir;
  int threads = 0;              // 0: OpenMP's default
  bool resume = false;          // continue from out_dir/checkpoint.bin
  std::string init_from;        // a finished run's directory: start from its final state, no settling
  std::int64_t stop_at = -1;    // stop (after checkpointing) once this step is reached; for tests
  bool quiet = false;           // no progress on stderr
  bool fixed_threads = false;   // keep every thread even while they wait for cores (TeamGovernor.hpp)
};

struct RunResult {
  bool complete = false;        // false when stopped by stop_at
  std::int64_t steps = 0;       // steps taken in this invocation
  double particle_steps_per_second = 0;
};

RunResult run_case(const CaseConfig& c, const RunOptions& o);

// Names of the files a run leaves (relative to its directory).
inline constexpr const char* checkpoint_file = "checkpoint.bin";
inline constexpr const char* final_file = "final.h5";  // present only when the run completed

}  // namespace rheodrum
