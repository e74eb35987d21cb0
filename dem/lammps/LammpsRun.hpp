#pragma once
// One DEM run of a case on LAMMPS (`dem run --engine lammps`): the same beads, contact law,
// drum, phases and steadiness judge as run_case (Run.hpp), stepped by one LAMMPS process that
// this run drives through its input (LammpsSession), phase after phase; LAMMPS writes restart
// files every run.checkpoint_interval steps, at which the run takes in its dumps as snapshots of
// our layout and commits its own state, so that --resume goes on from the last of them. What
// lands in the directory: docs/dem-lammps.md.
#include "CaseConfig.hpp"
#include "LammpsEngine.hpp"
#include "Run.hpp"

namespace rheodrum {

// o.threads and o.fixed_threads are ours alone; LAMMPS runs as lo says (one process, or MPI).
RunResult run_case_lammps(const CaseConfig& c, const RunOptions& o, const LammpsOptions& lo);

// The run's state at its last restart file: its presence says a LAMMPS run started in the directory.
inline constexpr const char* lammps_state_file = "lammps/state.txt";

// The restart file holding a finished LAMMPS run's final state ("" if dir holds none).
std::string lammps_final_restart(const std::string& dir);

}  // namespace rheodrum
