#pragma once
// What every engine's run shares (Run.hpp, dem/lammps/LammpsRun.hpp): its phases from the case,
// the steadiness judge, the fill, its output directory (created, checked writable, a finished or
// started run refused without --resume), the case file as run, its log and the lines both
// engines write to it, and the steadiness verdict's attributes of a snapshot.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "CaseConfig.hpp"
#include "Run.hpp"
#include "Steadiness.hpp"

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

// A run's phases from its case: no settling when it starts from another run (chained); the
// spin-up from its minimum to its limit. Until a spin-up that lasts until steady has been judged
// steady, sampling is put off to the latest it may start (phases.spinup = the limit).
struct RunPlan {
  Phases phases;
  std::int64_t spinup_min = 0, spinup_max = 0;
  bool sampling_decided = true;
};
RunPlan plan_run(const CaseConfig& c, bool chained);

// The judge of a turning drum's steadiness (none at rest) and the steps between its measures.
struct Judging {
  std::unique_ptr<SteadinessJudge> judge;
  std::int64_t every = 0;
};
Judging make_judging(const CaseConfig& c);

// The case's beads on the lattice, with its random velocities; the error names the keys.
void fill_beads(const CaseConfig& c, ParticleData& pd);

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

// The log's lines: the phases (spin-up from its minimum to its limit when it lasts until
// steady); how steadiness is judged; the end of a spin-up until steady, at `time`; the
// steadiness summary at the end of the run.
void log_phases(std::FILE* log, const Phases& ph, std::int64_t spinup_min, std::int64_t spinup_max, const CaseConfig& c,
                const std::string& init_from);
void log_judging(std::FILE* log, std::int64_t judge_every, const CaseConfig& c);
void log_spinup_end(std::FILE* log, double time, const Phases& ph, const CaseConfig& c, bool steady);
void log_steadiness_summary(std::FILE* log, const Phases& ph, const CaseConfig& c, std::int64_t steady_snapshots,
                            const SteadinessVerdict& end);

// A snapshot's attributes of the run's verdict when it was taken (docs/dem-output.md).
std::vector<std::pair<std::string, double>> verdict_attributes(const SteadinessVerdict& v);

}  // namespace rheodrum
