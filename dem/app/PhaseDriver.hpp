#pragma once
// The phases of a run, as every engine goes through them (Run.cpp, dem/lammps/LammpsRun.cpp):
// settle with the drum at rest, spin up — when the case asks, until the flow is steady, between
// the spin-up's minimum and its limit — then sample. The driver holds the steadiness judge, takes
// the bed's measures, decides where the spin-up ends, gives each snapshot the verdict at its
// step and writes the log's lines about all of these; an engine steps, measures and stores.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "CaseConfig.hpp"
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

class PhaseDriver {
 public:
  // `log`: the run's log; `chained`: the run starts from another run's final state (no settling).
  PhaseDriver(const CaseConfig& c, bool chained, std::FILE* log);

  const Phases& phases() const { return phases_; }
  const RunPlan& plan() const { return plan_; }
  bool sampling_decided() const { return sampling_decided_; }
  bool judging() const { return judge_ != nullptr; }  // a turning drum's steadiness is judged
  std::int64_t judge_every() const { return judge_every_; }
  std::int64_t steady_snapshots() const { return steady_snapshots_; }

  // The bed is measured after `step`: every judge_every() steps once the drum turns.
  bool measures_at(std::int64_t step) const;
  // The bed as measured after `step`: into the judge; the verdict is logged when it changes.
  void add_measure(const BedMeasures& m, std::int64_t step);
  // Called after `step` where the engine may end the spin-up (ours after each measure and at the
  // limit, LAMMPS at the end of each of its runs): a spin-up until steady ends there when it is
  // past its minimum and the flow is steady, or at its limit. True when it ended (the run's
  // length is known from here; the end is logged).
  bool end_spinup_if_due(std::int64_t step);
  // A sampling step's snapshot: the verdict's attributes (none without a judge); counted when steady.
  std::vector<std::pair<std::string, double>> snapshot_verdict();
  // "; <verdict>" for a line about `step` once the drum turns, "" before and without a judge.
  std::string verdict_note(std::int64_t step) const;

  // What a checkpoint keeps to resume the phases where they were.
  struct State {
    bool sampling_decided = true;
    std::int64_t spinup = 0, steady_snapshots = 0;
    std::vector<char> judge;  // the judge's window; empty without a judge
  };
  State state() const;
  void restore(const State& s);

  // The log's lines: the phases and how steadiness is judged (at the start); the steadiness
  // summary (at the end).
  void log_plan(const std::string& init_from) const;
  void log_summary() const;

 private:
  const CaseConfig& c_;
  std::FILE* log_;
  RunPlan plan_;
  Phases phases_;
  bool sampling_decided_;
  std::unique_ptr<SteadinessJudge> judge_;
  std::int64_t judge_every_ = 0, steady_snapshots_ = 0;
};

}  // namespace rheodrum
