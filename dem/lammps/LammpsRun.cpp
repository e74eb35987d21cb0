#include "LammpsRun.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <utility>

#include "Checkpoint.hpp"
#include "FileCommit.hpp"
#include "LammpsFiles.hpp"
#include "Progress.hpp"
#include "PhaseDriver.hpp"
#include "RunShared.hpp"
#include "SnapshotCapture.hpp"
#include "SnapshotWriter.hpp"
#include "Steadiness.hpp"

namespace rheodrum {

namespace fs = std::filesystem;

namespace {

constexpr const char* state_format = "rheodrum-lammps-run 1";

// What the run knows at a restart file besides the file itself.
struct RunState {
  std::uint64_t fingerprint = 0;
  std::int64_t step = 0;
  std::string restart;  // relative to the run directory
  PhaseDriver::State phases;
};

std::string to_hex(const std::vector<char>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (const char c : bytes) {
    const auto u = static_cast<unsigned char>(c);
    out += digits[u >> 4], out += digits[u & 15];
  }
  return out;
}

std::vector<char> from_hex(const std::string& s, const std::string& path) {
  if (s.size() % 2) throw RunError(path + ": judge: an odd number of hex digits");
  std::vector<char> out(s.size() / 2);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const std::string byte = s.substr(2 * k, 2);
    char* end = nullptr;
    out[k] = static_cast<char>(std::strtoul(byte.c_str(), &end, 16));
    if (end != byte.c_str() + 2) throw RunError(path + ": judge: not hex");
  }
  return out;
}

void write_state(const std::string& path, const RunState& r) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << state_format << "\nfingerprint " << r.fingerprint << "\nstep " << r.step << "\nrestart " << r.restart
      << "\nsampling_decided " << (r.phases.sampling_decided ? 1 : 0) << "\nspinup " << r.phases.spinup
      << "\nsteady_snapshots " << r.phases.steady_snapshots << "\njudge " << to_hex(r.phases.judge) << "\n";
    if (!f.flush()) throw RunError(tmp + ": cannot write");
  }
  commit_file(tmp, path);
}

RunState read_state(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  if (!f || !std::getline(f, line) || line != state_format)
    throw RunError(path + ": not the state of a LAMMPS run (first line '" + std::string(state_format) + "')");
  std::map<std::string, std::string> kv;
  while (std::getline(f, line)) {
    const auto sp = line.find(' ');
    kv[line.substr(0, sp)] = sp == std::string::npos ? "" : line.substr(sp + 1);
  }
  for (const char* key : {"fingerprint", "step", "restart", "sampling_decided", "spinup", "steady_snapshots", "judge"})
    if (!kv.count(key)) throw RunError(path + ": has no '" + key + "' (a damaged state file)");
  RunState r;
  r.fingerprint = std::strtoull(kv["fingerprint"].c_str(), nullptr, 10);
  r.step = std::atoll(kv["step"].c_str());
  r.restart = kv["restart"];
  r.phases.sampling_decided = kv["sampling_decided"] == "1";
  r.phases.spinup = std::atoll(kv["spinup"].c_str());
  r.phases.steady_snapshots = std::atoll(kv["steady_snapshots"].c_str());
  r.phases.judge = from_hex(kv["judge"], path);
  return r;
}

// Where the session starts: a data file (a fill, or our engine's final state: the clock set to
// `step`), or a restart file (this run's, or a finished LAMMPS run's: the clock set to `step`
// when reset_clock).
struct Start {
  std::string file;
  bool from_restart = false, reset_clock = false;
  std::int64_t step = 0;
};

// An equal-style variable `name`: the first step after the current one that is origin + k·every
// with k ≥ 1 (a dump's or a print's next step; origin may be a variable, v_...).
std::string next_step_variable(const std::string& name, const std::string& origin, std::int64_t every) {
  const std::string e = std::to_string(every), k = "v_" + name + "_k";
  return "variable " + name + "_k equal floor((step-" + origin + ")/" + e + "+1)\nvariable " + name + " equal " +
         origin + "+" + e + "*(" + k + "*(" + k + ">=1)+(" + k + "<1))\n";
}

// Everything a session defines once: the drum, the law, the integrator, the bed measures, the
// dumps (at the steps of v_next_snapshot: none until sampling_from is set) and the restart files.
// The drum is at rest until settle_end; measures from there on, every measure_every steps.
std::string setup_commands(const Start& start, const CaseConfig& c, const System& s, const LammpsContactLaw& law,
                           std::int64_t settle_end, std::int64_t measure_every) {
  const SystemParameters& p = s.parameters();
  const auto num = lammps_number;
  const std::string settle = std::to_string(settle_end);
  std::ostringstream x;
  x << "# rheodrum: a LAMMPS session of dem run --engine lammps (docs/dem-lammps.md)\n"
    << "log lammps/log.lammps append\n"
       "units si\natom_style sphere\natom_modify map array\nboundary f f p\nnewton off\n"
       "processors * * 1  # the axis is short; the x and y cuts follow the bed (balance below)\n"
    << (start.from_restart ? "read_restart " : "read_data ") << start.file << "\n";
  if (start.reset_clock) x << "reset_timestep " << start.step << "\n";
  // Also after read_restart: the same style keeps the pair and its contact history, and the
  // coefficients give it its cutoff again (without, this LAMMPS builds no neighbour list).
  x << "comm_modify vel yes\n" << law.pair_style << "\n"
    << "neighbor " << num(c.skin * p.bead_diameter) << " bin\nneigh_modify delay 0 every 1 check yes\n"
    << "timestep " << num(p.dt) << "\n"
    << "balance 1.05 shift xy 10 1.05\nfix rebalance all balance 10000 1.05 shift xy 10 1.05\n"
    << "fix integrate all nve/sphere\n"
    << "fix gravity all gravity " << num(c.g) << " vector 0 -1 0\n"
    << "variable theta equal " << num(c.omega()) << "*dt*(step-" << settle << ")*(step>" << settle << ")\n"
    << "region drum cylinder z 0 0 " << num(p.drum_radius) << " INF INF side in rotate v_theta 0 0 0 0 0 1\n"
    << "fix wall all wall/gran/region " << law.wall_model << " region drum contacts\n";
  if (measure_every > 0) {
    x << "compute kinetic all ke\ncompute rotational all erotate/sphere\n"
      << next_step_variable("next_measure", settle, measure_every)
      << "fix bed all print v_next_measure \"$(step) $(c_kinetic:%.17g) $(c_rotational:%.17g) $(xcm(all,x):%.17g) "
         "$(xcm(all,y):%.17g)\" file lammps/bed.txt screen no\n";
  }
  x << "variable sampling_from equal 1e15\n" << next_step_variable("next_snapshot", "v_sampling_from", c.sample_interval)
    << "dump beads all custom 1 lammps/dumps/atoms.*.txt " << lammps_atom_columns << "\n"
    << "dump_modify beads every v_next_snapshot format float %.17g\n";
  if (c.write_contacts)
    x << "compute contact all pair/local fx fy fz p1 p2 p3\ncompute contact_ids all property/local patom1 patom2\n"
      << "dump contacts all local 1 lammps/dumps/contacts.*.txt " << lammps_contact_columns << "\n"
      << "dump_modify contacts every v_next_snapshot format float %.17g\n";
  x << "thermo " << Progress::interval << "\nthermo_style custom step atoms ke\nthermo_modify flush yes\n"
    << "restart " << c.checkpoint_interval << " lammps/restart_*.bin\n";
  return x.str();
}

struct BedRow {
  std::int64_t step;
  BedMeasures m;
};

std::vector<BedRow> read_bed(const std::string& path, double dt) {
  std::vector<BedRow> out;
  std::ifstream f(path);
  for (std::string line; std::getline(f, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    long long step = 0;
    double ke = 0, er = 0, x = 0, y = 0;
    if (!(in >> step >> ke >> er >> x >> y)) throw RunError(path + ": a bed measure line is damaged: " + line);
    out.push_back({step, bed_measures(static_cast<double>(step) * dt, ke + er, x, y)});
  }
  return out;
}

// The dumps LAMMPS has written, by step.
std::map<std::int64_t, std::string> dumped_steps(const std::string& dir) {
  std::map<std::int64_t, std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("atoms.", 0) == 0) out[std::atoll(name.c_str() + 6)] = name.substr(6);
  }
  return out;
}

// "Loop time of 12.3 on 2 procs for 1000 steps with 10368 atoms" and the timing table's Output row.
struct LammpsTiming {
  double loop_seconds = 0, output_seconds = 0, particle_steps = 0;
  void read(const std::string& line) {
    double secs = 0, atoms = 0;
    long long steps = 0;
    int procs = 0;
    if (std::sscanf(line.c_str(), "Loop time of %lf on %d procs for %lld steps with %lf atoms", &secs, &procs, &steps,
                    &atoms) == 4) {
      loop_seconds += secs, particle_steps += static_cast<double>(steps) * atoms;
    }
    double mn = 0, avg = 0;
    if (std::sscanf(line.c_str(), "Output  | %lf | %lf", &mn, &avg) == 2) output_seconds += avg;
  }
};

}  // namespace

std::string lammps_final_restart(const std::string& dir) {
  const std::string state = dir + "/" + lammps_state_file;
  if (!fs::exists(state) || !fs::exists(dir + "/" + final_file)) return "";
  return dir + "/" + read_state(state).restart;
}

namespace {

// One run on LAMMPS: one session stepping the phases, its dumps and bed measures taken in at
// each restart file (the phases' driver told what the bed does), the run's state committed there.
class LammpsRun {
 public:
  // `command`: how LAMMPS is started (lammps_command).
  LammpsRun(const CaseConfig& c, const RunOptions& o, std::string command);
  RunResult run();

 private:
  Start start();
  Start resume();
  void log_start() const;
  void on_line(const std::string& line);
  void run_to(std::int64_t last, const std::string& before = "");
  void run_phases();
  void take_in(std::int64_t upto);
  void add_measures(const std::vector<BedRow>& bed, std::size_t& next, std::int64_t upto);
  void take_in_dump(std::int64_t step, const std::string& suffix);
  void set_attributes(SnapshotData& snap, std::int64_t step) const;
  void commit(std::int64_t step, const std::string& restart);
  bool stopping() const { return o_.stop_at >= 0 && st_.step >= o_.stop_at && st_.step < driver_.phases().total(); }
  std::int64_t until(std::int64_t last) const { return o_.stop_at > st_.step ? std::min(last, o_.stop_at) : last; }
  double rate() const { return timing_.loop_seconds > 0 ? timing_.particle_steps / timing_.loop_seconds : 0; }
  void finish();

  const CaseConfig& c_;
  const RunOptions& o_;
  const std::string command_, lammps_dir_, dumps_;
  const SystemParameters sp_;
  const System s_;  // the parameters' derived values (the law's coefficients), never stepped
  const LammpsContactLaw law_;
  const std::int64_t n_;
  RunState st_;
  LogFile log_;
  PhaseDriver driver_;
  // Past the spin-up's minimum, a spin-up until steady goes on in runs of this many steps: the
  // verdict at the end of each decides whether sampling starts.
  const std::int64_t spinup_chunk_;
  SnapshotWriter writer_;
  std::optional<Progress> progress_;
  std::optional<LammpsSession> lammps_;
  LammpsTiming timing_;
  double convert_seconds_ = 0, dumped_bytes_ = 0;
  std::int64_t converted_ = 0, first_ = 0, measured_to_ = 0;
  BedMeasures last_measure_;
  bool measured_ = false, first_run_ = true;
};

LammpsRun::LammpsRun(const CaseConfig& c, const RunOptions& o, std::string command)
    : c_(c),
      o_(o),
      command_(std::move(command)),
      lammps_dir_(o.out_dir + "/lammps"),
      dumps_(lammps_dir_ + "/dumps"),
      sp_(c.system_parameters()),
      s_(sp_),
      law_(lammps_contact_law(s_)),
      n_(c.resolved_bead_count()),
      log_(o.out_dir + "/log.txt"),
      driver_(c, !o.init_from.empty(), log_.f),
      spinup_chunk_(std::max(c.checkpoint_interval, 10 * driver_.judge_every())),
      writer_(o.out_dir, {c.rpm, c.source, c.write_contacts}) {
  const std::string engine_tag = "lammps";
  st_.fingerprint = fnv1a(o.init_from.data(), o.init_from.size(),
                          fnv1a(c.source.data(), c.source.size(), fnv1a(engine_tag.data(), engine_tag.size())));
  st_.phases = driver_.state();
  fs::create_directories(dumps_);
  write_case_file(o.out_dir, c.source);
}

// Where the session starts: this run's last restart file (resumed), a finished LAMMPS run's
// (chained), or a data file of our engine's final state or of the lattice fill.
Start LammpsRun::start() {
  if (o_.resume) return resume();
  Start start;
  if (!o_.init_from.empty()) {
    const std::string init_restart = lammps_final_restart(o_.init_from);
    if (!init_restart.empty()) {
      start.file = fs::absolute(init_restart).string(), start.from_restart = true, start.reset_clock = true;
      return start;
    }
  }
  SnapshotData state;
  if (!o_.init_from.empty()) {  // a run of our engine
    const std::string init_state = o_.init_from + "/" + final_file;
    state = read_snapshot(init_state, false, true);
    if (static_cast<std::int64_t>(state.particles()) != n_)
      throw RunError(init_state + ": holds " + std::to_string(state.particles()) + " beads, the case needs " +
                     std::to_string(n_));
  } else {
    System filled(sp_);
    fill_beads(c_, filled.particles());
    state = capture_snapshot(filled, 0.0, false);
    state.path = "the lattice fill of " + o_.out_dir;
  }
  write_lammps_data(lammps_dir_ + "/start.data", state, sp_);
  start.file = "lammps/start.data", start.reset_clock = true;
  return start;
}

Start LammpsRun::resume() {
  const std::string path = o_.out_dir + "/" + lammps_state_file;
  const RunState r = read_state(path);
  if (r.fingerprint != st_.fingerprint)
    throw RunError(path + ": belongs to a different case, overrides or starting state; resume with the same ones");
  st_ = r;
  driver_.restore(r.phases);
  if (!fs::exists(o_.out_dir + "/" + st_.restart))
    throw RunError(o_.out_dir + "/" + st_.restart + ": the LAMMPS restart file to resume from is missing");
  Start start;
  start.file = st_.restart, start.from_restart = true;
  return start;
}

void LammpsRun::log_start() const {
  std::fprintf(log_.f, "%s rheodrum dem %s: %s run in %s on LAMMPS (%s), %lld beads, dt = %.6g s\n", now_text().c_str(),
               RHEODRUM_VERSION, o_.resume ? "resumed" : (o_.init_from.empty() ? "fresh" : "chained"), o_.out_dir.c_str(),
               command_.c_str(), static_cast<long long>(n_), c_.dt);
  driver_.log_plan(o_.init_from);
  std::string pair_law = law_.pair_style;
  std::replace(pair_law.begin(), pair_law.end(), '\n', ';');
  std::fprintf(log_.f, "  LAMMPS: %s; wall fix %s; one LAMMPS process for the run, its restart files every %lld steps (for --resume)\n",
               pair_law.c_str(), law_.wall_model.c_str(), static_cast<long long>(c_.checkpoint_interval));
  if (driver_.judging() && c_.spinup_until_steady)
    std::fprintf(log_.f, "  past its minimum the spin-up goes on %lld steps at a time, and ends at the first of their "
                 "ends where the flow is steady\n", static_cast<long long>(spinup_chunk_));
  if (o_.resume) std::fprintf(log_.f, "  resuming at step %lld\n", static_cast<long long>(st_.step));
  std::fflush(log_.f);
}

RunResult LammpsRun::run() {
  Start start = this->start();
  log_start();
  progress_.emplace(driver_.phases().total(), static_cast<std::size_t>(n_), o_.quiet, log_.f);
  first_ = measured_to_ = st_.step;
  // A run killed half-way leaves dumps and measures past its last restart: they go, and it
  // goes on from there. One LAMMPS process runs the rest of the run, phase after phase.
  fs::remove_all(dumps_);
  fs::create_directories(dumps_);
  fs::remove(lammps_dir_ + "/bed.txt");
  const std::string transcript = "lammps/in.session_from_" + std::to_string(st_.step) + ".lmp";
  fs::remove(o_.out_dir + "/" + transcript);
  start.step = st_.step;
  lammps_.emplace(command_, o_.out_dir, transcript);
  const Phases& ph = driver_.phases();
  lammps_->send(setup_commands(start, c_, s_, law_, ph.settle, driver_.judging() ? driver_.judge_every() : 0),
                [this](const std::string& line) { on_line(line); });
  std::fprintf(log_.f, "  step %lld t = %.6g s: LAMMPS session started (%s)\n", static_cast<long long>(st_.step),
               static_cast<double>(st_.step) * c_.dt, transcript.c_str());
  run_phases();
  lammps_->quit();
  fs::remove_all(dumps_);
  if (stopping()) return {false, st_.step - first_, rate()};
  finish();
  return {true, st_.step - first_, rate()};
}

// The settling, the spin-up (on in chunks past its minimum while it lasts until steady), the
// sampling: each a LAMMPS run, up to the stop if one is asked for.
void LammpsRun::run_phases() {
  const Phases& ph = driver_.phases();
  const std::int64_t spinup_min = driver_.plan().spinup_min, spinup_max = driver_.plan().spinup_max;
  if (st_.step < ph.settle) run_to(until(ph.settle));
  while (!stopping() && !driver_.sampling_decided()) {
    run_to(until(st_.step < ph.settle + spinup_min ? ph.settle + spinup_min
                                                   : std::min(st_.step + spinup_chunk_, ph.settle + spinup_max)));
    // This engine may end the spin-up at the end of each of its runs.
    if (driver_.end_spinup_if_due(st_.step)) {
      progress_->set_total(ph.total());
      commit(st_.step, st_.restart);
    }
  }
  if (stopping() || st_.step >= ph.total()) return;
  // Snapshots every sample_interval from the sampling's start (only the last when they are not written).
  const std::int64_t from = c_.write_snapshots ? ph.sampling_start() : ph.total() - c_.sample_interval;
  run_to(until(ph.total()), "variable sampling_from equal " + std::to_string(from) + "\n");
}

// LAMMPS's thermo lines: progress, and the periodic restarts up to the line's step complete
// (LAMMPS writes them before its thermo line), each taken in and committed.
void LammpsRun::on_line(const std::string& line) {
  timing_.read(line);
  std::istringstream in(line);
  long long step = 0, atoms = 0;
  double ke = 0;
  if (!(in >> step >> atoms >> ke) || atoms != n_) return;  // not a thermo line
  progress_->update(step, static_cast<double>(step) * c_.dt, driver_.phases().name(step - 1));
  for (std::int64_t r = (st_.step / c_.checkpoint_interval + 1) * c_.checkpoint_interval; r <= step;
       r += c_.checkpoint_interval) {
    take_in(r);
    commit(r, "lammps/restart_" + std::to_string(r) + ".bin");
  }
}

void LammpsRun::run_to(std::int64_t last, const std::string& before) {
  // After the first, a run goes on from the last one's forces (no setup, which would recompute
  // them from the velocities at the end of a step instead of the half step).
  const auto on_line = [this](const std::string& line) { this->on_line(line); };
  lammps_->send(before + "run " + std::to_string(last - st_.step) + (first_run_ ? "" : " pre no post no") + "\n", on_line);
  first_run_ = false;
  take_in(last);
  if (last % c_.checkpoint_interval != 0 || last == driver_.phases().total()) {
    const std::string restart = "lammps/restart_" + std::to_string(last) + ".bin";
    lammps_->send("write_restart " + restart + "\n", on_line);
    commit(last, restart);
  }
}

// What the run has taken in: its measures and dumps up to a step, each snapshot with the
// verdict of the measures up to its step (as in our engine).
void LammpsRun::take_in(std::int64_t upto) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<BedRow> bed;
  if (driver_.judging() && fs::exists(lammps_dir_ + "/bed.txt")) bed = read_bed(lammps_dir_ + "/bed.txt", c_.dt);
  std::size_t next = 0;
  for (const auto& [step, suffix] : dumped_steps(dumps_)) {
    if (step > upto) break;
    if (driver_.judging()) add_measures(bed, next, step);
    take_in_dump(step, suffix);
  }
  if (driver_.judging() && upto > driver_.phases().settle) add_measures(bed, next, upto);
  convert_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void LammpsRun::add_measures(const std::vector<BedRow>& bed, std::size_t& next, std::int64_t upto) {
  for (; next < bed.size() && bed[next].step <= upto; ++next) {
    if (bed[next].step <= measured_to_) continue;
    driver_.add_measure(bed[next].m, bed[next].step);
    measured_to_ = bed[next].step, last_measure_ = bed[next].m, measured_ = true;
  }
}

void LammpsRun::take_in_dump(std::int64_t step, const std::string& suffix) {
  const Phases& ph = driver_.phases();
  SnapshotData snap =
      read_lammps_dumps(dumps_ + "/atoms." + suffix, c_.write_contacts ? dumps_ + "/contacts." + suffix : "", sp_);
  if (static_cast<std::int64_t>(snap.particles()) != n_)
    throw LammpsError(dumps_ + "/atoms." + suffix + ": holds " + std::to_string(snap.particles()) + " beads of " +
                      std::to_string(n_) + " (LAMMPS lost beads through a fixed boundary?)");
  set_attributes(snap, step);
  if (c_.write_snapshots) {
    const std::int64_t index = (step - ph.sampling_start()) / c_.sample_interval;
    writer_.write(snap, SnapshotWriter::snapshot_name(index), index, driver_.snapshot_verdict());
    writer_.write_xdmf(index, static_cast<std::size_t>(n_), static_cast<double>(ph.sampling_start()) * c_.dt,
                       static_cast<double>(c_.sample_interval) * c_.dt);
    ++converted_;
  }
  if (step == ph.total()) writer_.write(snap, final_file + std::string(".pending"), c_.snapshots);
  for (const std::string& f : {dumps_ + "/atoms." + suffix, dumps_ + "/contacts." + suffix}) {
    std::error_code ec;
    const auto bytes = fs::file_size(f, ec);
    if (!ec) dumped_bytes_ += static_cast<double>(bytes);
    fs::remove(f, ec);
  }
}

void LammpsRun::set_attributes(SnapshotData& snap, std::int64_t step) const {
  const std::int64_t settle = driver_.phases().settle;
  snap.time = static_cast<double>(step) * c_.dt;
  snap.rpm = c_.rpm;
  snap.omega = step > settle ? c_.omega() : 0.0;
  snap.wall_angle = c_.omega() * c_.dt * static_cast<double>(std::max<std::int64_t>(step - settle, 0));
  snap.dt = c_.dt;
  snap.bead_diameter = sp_.bead_diameter, snap.bead_density = sp_.bead_density;
  snap.drum_radius = sp_.drum_radius, snap.length_z = sp_.length_z, snap.gravity = c_.g;
}

// The run's state at `step`, resumable from `restart`; the restart file before it goes.
void LammpsRun::commit(std::int64_t step, const std::string& restart) {
  const std::string previous = st_.restart;
  st_.step = step, st_.restart = restart, st_.phases = driver_.state();
  write_state(o_.out_dir + "/" + lammps_state_file, st_);
  if (!previous.empty() && previous != st_.restart) fs::remove(o_.out_dir + "/" + previous);
  char kinetic[64] = "";
  if (measured_) std::snprintf(kinetic, sizeof kinetic, ", kinetic %.6g J", last_measure_.kinetic);
  std::fprintf(log_.f, "  step %lld t = %.6g s: checkpoint (%s)%s%s\n", static_cast<long long>(step),
               static_cast<double>(step) * c_.dt, restart.c_str(), kinetic, driver_.verdict_note(step).c_str());
  std::fflush(log_.f);
}

void LammpsRun::finish() {
  const std::string pending = o_.out_dir + "/" + final_file + ".pending";
  if (!fs::exists(pending)) throw LammpsError(o_.out_dir + ": LAMMPS left no final state");
  commit_file(pending, o_.out_dir + "/" + final_file);
  progress_->finish(st_.step, static_cast<double>(st_.step) * c_.dt);
  driver_.log_summary();
  std::fprintf(log_.f, "  LAMMPS in this invocation: %.4g s in its loops (%.3g s of them writing %lld snapshot dumps, "
               "%.4g MB of text), %.3g s converting them into snapshots\n", timing_.loop_seconds, timing_.output_seconds,
               static_cast<long long>(converted_), dumped_bytes_ / 1e6, convert_seconds_);
  log_completion(log_.f, st_.step - first_, rate());
}

}  // namespace

RunResult run_case_lammps(const CaseConfig& c, const RunOptions& o, const LammpsOptions& lo) {
  if (c.homogenise_in_situ)
    throw ConfigError("homogenise.in_situ = true: the LAMMPS engine writes snapshots only; homogenise them with "
                      "`dem homogenise` (set homogenise.in_situ = false)");
  std::string command = lammps_command(lo);  // before anything is written: a missing LAMMPS says so first
  if (!open_run_directory(o, lammps_state_file)) return {true, 0, 0};
  LammpsRun run(c, o, std::move(command));
  return run.run();
}

}  // namespace rheodrum
