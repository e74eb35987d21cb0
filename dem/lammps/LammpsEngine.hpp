#pragma once
// How rheodrum drives LAMMPS (docs/dem-lammps.md): finding the executable and its launcher, the
// contact law as LAMMPS's granular styles from the engine's own pair parameters, and one run of
// an input script with its screen output read line by line.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "System.hpp"

namespace rheodrum {

// LAMMPS is missing, lacks a style, or stopped with an error: the message says which.
class LammpsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LammpsOptions {
  std::string executable;  // empty: $RHEODRUM_LAMMPS, else `lmp` on PATH
  std::string launcher;    // e.g. "mpirun -np 4" or "srun"; empty: one process (or --np)
  int np = 0;              // > 0 without a launcher: "mpirun -np N"
};

// The command line's head (launcher and executable), checked: the executable runs and has the
// styles a drum needs (GRANULAR package). Throws LammpsError naming what is missing.
std::string lammps_command(const LammpsOptions& o);

// The contact law in LAMMPS's words. gran/hooke/history and the wall fix's hooke/history are
// the linear spring-dashpot with a tangential history spring and the Coulomb cut of spring and
// dashpot together (as ContactLaw.hpp); LAMMPS takes the dashpots per effective mass (γ = c/m_eff,
// m_eff = m/2 between beads, m at the wall). limit_damping, when the normal force is clipped,
// keeps the pair force from pulling; the wall fix of this LAMMPS has no such keyword (its force
// pulls while the dashpot outweighs the spring: docs/dem-lammps.md).
struct LammpsContactLaw {
  std::string pair_style;  // "pair_style gran/hooke/history ..."
  std::string wall_model;  // "hooke/history kn kt gn gt mu 1": the model of fix wall/gran/region
};
LammpsContactLaw lammps_contact_law(const System& s);

// One LAMMPS process driven through its standard input (which mpirun and srun forward to rank 0,
// the one that reads it): commands are sent as the run decides them, so that a run is one
// process with no restart between its phases. Its output is read line by line. Paths in the
// commands are relative to `work_dir`; every batch sent is appended to `transcript` (relative
// to it too), so that what LAMMPS was told can be read and replayed.
class LammpsSession {
 public:
  LammpsSession(const std::string& command, const std::string& work_dir, const std::string& transcript);
  ~LammpsSession();  // closes LAMMPS's input (it ends) and waits for it
  LammpsSession(const LammpsSession&) = delete;
  LammpsSession& operator=(const LammpsSession&) = delete;

  // Sends `commands` and reads LAMMPS's output until they are done, each line to `on_line`.
  // Throws LammpsError with LAMMPS's own ERROR line (or its last lines) when LAMMPS stops.
  void send(const std::string& commands, const std::function<void(const std::string&)>& on_line);
  void quit();  // ends LAMMPS; throws if it exits with an error

 private:
  [[noreturn]] void fail(const std::string& why);
  std::string work_dir_, transcript_;
  int pid_ = -1, to_ = -1;
  std::FILE* from_ = nullptr;
  long marks_ = 0;
  std::string error_;
  std::vector<std::string> last_;
};

// `value` as a LAMMPS input token, to every digit.
std::string lammps_number(double value);

}  // namespace rheodrum
