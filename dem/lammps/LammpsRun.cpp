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
#include <sstream>

#include "Checkpoint.hpp"
#include "FileCommit.hpp"
#include "LammpsFiles.hpp"
#include "Progress.hpp"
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
  bool sampling_decided = false;
  std::int64_t spinup = 0, steady_snapshots = 0;
  std::vector<char> judge;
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
      << "\nsampling_decided " << (r.sampling_decided ? 1 : 0) << "\nspinup " << r.spinup << "\nsteady_snapshots "
      << r.steady_snapshots << "\njudge " << to_hex(r.judge) << "\n";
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
  r.sampling_decided = kv["sampling_decided"] == "1";
  r.spinup = std::atoll(kv["spinup"].c_str());
  r.steady_snapshots = std::atoll(kv["steady_snapshots"].c_str());
  r.judge = from_hex(kv["judge"], path);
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

RunResult run_case_lammps(const CaseConfig& c, const RunOptions& o, const LammpsOptions& lo) {
  if (c.homogenise_in_situ)
    throw ConfigError("homogenise.in_situ = true: the LAMMPS engine writes snapshots only; homogenise them with "
                      "`dem homogenise` (set homogenise.in_situ = false)");
  const std::string command = lammps_command(lo);  // before anything is written: a missing LAMMPS says so first
  prepare_run_directory(o, lammps_state_file);
  if (o.resume && fs::exists(o.out_dir + "/" + final_file)) {
    if (!o.quiet) std::fprintf(stderr, "%s: run already complete\n", o.out_dir.c_str());
    return {true, 0, 0};
  }
  std::string init_restart, init_state;
  if (!o.init_from.empty()) {
    if (!fs::exists(o.init_from + "/" + final_file))
      throw RunError(o.init_from + ": is not a finished run (no " + std::string(final_file) + "); cannot start from it");
    init_restart = lammps_final_restart(o.init_from);
    if (init_restart.empty()) init_state = o.init_from + "/" + final_file;  // a run of our engine
  }
  const std::string lammps_dir = o.out_dir + "/lammps", dumps = lammps_dir + "/dumps";
  fs::create_directories(dumps);

  SystemParameters sp = c.system_parameters();
  const System s(sp);
  const LammpsContactLaw law = lammps_contact_law(s);
  const RunPlan plan = plan_run(c, !o.init_from.empty());
  Phases ph = plan.phases;
  const std::int64_t spinup_min = plan.spinup_min, spinup_max = plan.spinup_max;
  RunState st;
  st.sampling_decided = plan.sampling_decided;
  const std::string engine_tag = "lammps";
  st.fingerprint = fnv1a(o.init_from.data(), o.init_from.size(),
                         fnv1a(c.source.data(), c.source.size(), fnv1a(engine_tag.data(), engine_tag.size())));

  LogFile log(o.out_dir + "/log.txt");
  write_case_file(o.out_dir, c.source);
  const std::int64_t n = c.resolved_bead_count();
  Judging judging = make_judging(c);
  std::unique_ptr<SteadinessJudge>& judge = judging.judge;
  const std::int64_t judge_every = judging.every;

  // Past the spin-up's minimum, a spin-up until steady goes on in tenths of a revolution: the
  // verdict at the end of each decides whether sampling starts.
  const std::int64_t spinup_chunk = std::max(c.checkpoint_interval, 10 * judge_every);
  Start start;
  if (o.resume) {
    const RunState r = read_state(o.out_dir + "/" + lammps_state_file);
    if (r.fingerprint != st.fingerprint)
      throw RunError(o.out_dir + "/" + lammps_state_file +
                     ": belongs to a different case, overrides or starting state; resume with the same ones");
    st = r;
    if (judge && !st.judge.empty()) judge->restore(st.judge);
    if (!st.sampling_decided) ph.spinup = spinup_max;
    else ph.spinup = st.spinup;
    if (!fs::exists(o.out_dir + "/" + st.restart))
      throw RunError(o.out_dir + "/" + st.restart + ": the LAMMPS restart file to resume from is missing");
    start.file = st.restart, start.from_restart = true;
  } else if (!init_restart.empty()) {
    start.file = fs::absolute(init_restart).string(), start.from_restart = true, start.reset_clock = true;
  } else {
    SnapshotData state;
    if (!init_state.empty()) {
      state = read_snapshot(init_state, false, true);
      if (static_cast<std::int64_t>(state.particles()) != n)
        throw RunError(init_state + ": holds " + std::to_string(state.particles()) + " beads, the case needs " +
                       std::to_string(n));
    } else {
      System filled(sp);
      fill_beads(c, filled.particles());
      state = capture_snapshot(filled, 0.0, false);
      state.path = "the lattice fill of " + o.out_dir;
    }
    write_lammps_data(lammps_dir + "/start.data", state, sp);
    start.file = "lammps/start.data", start.reset_clock = true;
  }

  std::fprintf(log.f, "%s rheodrum dem %s: %s run in %s on LAMMPS (%s), %lld beads, dt = %.6g s\n", now_text().c_str(),
               RHEODRUM_VERSION, o.resume ? "resumed" : (o.init_from.empty() ? "fresh" : "chained"), o.out_dir.c_str(),
               command.c_str(), static_cast<long long>(n), c.dt);
  log_phases(log.f, ph, spinup_min, spinup_max, c, o.init_from);
  std::string pair_law = law.pair_style;
  std::replace(pair_law.begin(), pair_law.end(), '\n', ';');
  std::fprintf(log.f, "  LAMMPS: %s; wall fix %s; one LAMMPS process for the run, its restart files every %lld steps (for --resume)\n",
               pair_law.c_str(), law.wall_model.c_str(), static_cast<long long>(c.checkpoint_interval));
  if (judge) {
    log_judging(log.f, judge_every, c);
    if (c.spinup_until_steady)
      std::fprintf(log.f, "  past its minimum the spin-up goes on %lld steps at a time, and ends at the first of their "
                   "ends where the flow is steady\n", static_cast<long long>(spinup_chunk));
  }
  if (o.resume) std::fprintf(log.f, "  resuming at step %lld\n", static_cast<long long>(st.step));
  std::fflush(log.f);

  SnapshotWriter writer(o.out_dir, {c.rpm, c.source, c.write_contacts});
  const double dt_sample = static_cast<double>(c.sample_interval) * c.dt;
  Progress progress(ph.total(), static_cast<std::size_t>(n), o.quiet, log.f);
  LammpsTiming timing;
  double convert_seconds = 0, dumped_bytes = 0;
  std::int64_t converted = 0;
  const std::int64_t first = st.step;
  BedMeasures last_measure;
  bool measured = false;

  const auto snapshot_attributes = [&](SnapshotData& snap, std::int64_t step) {
    snap.time = static_cast<double>(step) * c.dt;
    snap.rpm = c.rpm;
    snap.omega = step > ph.settle ? c.omega() : 0.0;
    snap.wall_angle = c.omega() * c.dt * static_cast<double>(std::max<std::int64_t>(step - ph.settle, 0));
    snap.dt = c.dt;
    snap.bead_diameter = sp.bead_diameter, snap.bead_density = sp.bead_density;
    snap.drum_radius = sp.drum_radius, snap.length_z = sp.length_z, snap.gravity = c.g;
  };

  // What the run has taken in: its measures and dumps up to a step, then the state that resumes
  // from that step's restart file.
  std::int64_t measured_to = st.step;
  const auto take_in = [&](std::int64_t upto) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<BedRow> bed;
    if (judge && fs::exists(lammps_dir + "/bed.txt")) bed = read_bed(lammps_dir + "/bed.txt", c.dt);
    std::size_t next = 0;
    const auto add_measures_to = [&](std::int64_t step) {
      for (; next < bed.size() && bed[next].step <= step; ++next) {
        if (bed[next].step <= measured_to) continue;
        const bool was = judge->verdict().steady;
        judge->add(bed[next].m);
        measured_to = bed[next].step, last_measure = bed[next].m, measured = true;
        const SteadinessVerdict& v = judge->verdict();
        if (v.judged && v.steady != was)
          std::fprintf(log.f, "  t = %.6g s (%s): %s\n", bed[next].m.time, ph.name(bed[next].step - 1), v.text().c_str());
      }
    };
    // Each snapshot carries the verdict of the measures up to its step, as in run_case.
    for (const auto& [step, suffix] : dumped_steps(dumps)) {
      if (step > upto) break;
      if (judge) add_measures_to(step);
      SnapshotData snap =
          read_lammps_dumps(dumps + "/atoms." + suffix, c.write_contacts ? dumps + "/contacts." + suffix : "", sp);
      if (static_cast<std::int64_t>(snap.particles()) != n)
        throw LammpsError(dumps + "/atoms." + suffix + ": holds " + std::to_string(snap.particles()) + " beads of " +
                          std::to_string(n) + " (LAMMPS lost beads through a fixed boundary?)");
      snapshot_attributes(snap, step);
      const std::int64_t index = (step - ph.sampling_start()) / c.sample_interval;
      if (c.write_snapshots) {
        std::vector<std::pair<std::string, double>> verdict;
        if (judge) {
          const SteadinessVerdict& v = judge->verdict();
          verdict = verdict_attributes(v);
          st.steady_snapshots += v.judged && v.steady;
        }
        writer.write(snap, SnapshotWriter::snapshot_name(index), index, verdict);
        writer.write_xdmf(index, static_cast<std::size_t>(n), static_cast<double>(ph.sampling_start()) * c.dt, dt_sample);
        ++converted;
      }
      if (step == ph.total()) writer.write(snap, final_file + std::string(".pending"), c.snapshots);
      for (const std::string& f : {dumps + "/atoms." + suffix, dumps + "/contacts." + suffix}) {
        std::error_code ec;
        const auto bytes = fs::file_size(f, ec);
        if (!ec) dumped_bytes += static_cast<double>(bytes);
        fs::remove(f, ec);
      }
    }
    if (judge && upto > ph.settle) add_measures_to(upto);
    convert_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const auto commit = [&](std::int64_t step, const std::string& restart) {
    const std::string previous = st.restart;
    st.step = step, st.restart = restart, st.spinup = ph.spinup;
    if (judge) st.judge = judge->serialise();
    write_state(o.out_dir + "/" + lammps_state_file, st);
    if (!previous.empty() && previous != st.restart) fs::remove(o.out_dir + "/" + previous);
    char kinetic[64] = "";
    if (measured) std::snprintf(kinetic, sizeof kinetic, ", kinetic %.6g J", last_measure.kinetic);
    const bool turning = step > ph.settle;
    std::fprintf(log.f, "  step %lld t = %.6g s: checkpoint (%s)%s%s%s\n", static_cast<long long>(step),
                 static_cast<double>(step) * c.dt, restart.c_str(), kinetic, judge && turning ? "; " : "",
                 judge && turning ? judge->verdict().text().c_str() : "");
    std::fflush(log.f);
  };

  // A run killed half-way leaves dumps and measures past its last restart: they go, and it
  // goes on from there. One LAMMPS process runs the rest of the run, phase after phase.
  fs::remove_all(dumps);
  fs::create_directories(dumps);
  fs::remove(lammps_dir + "/bed.txt");
  const std::string transcript = "lammps/in.session_from_" + std::to_string(st.step) + ".lmp";
  fs::remove(o.out_dir + "/" + transcript);
  start.step = st.step;
  LammpsSession lammps(command, o.out_dir, transcript);
  const auto on_line = [&](const std::string& line) {
    timing.read(line);
    std::istringstream in(line);
    long long step = 0, atoms = 0;
    double ke = 0;
    if (!(in >> step >> atoms >> ke) || atoms != n) return;  // not a thermo line
    progress.update(step, static_cast<double>(step) * c.dt, ph.name(step - 1));
    // The periodic restarts up to this step are complete (LAMMPS writes them before its thermo line).
    for (std::int64_t r = (st.step / c.checkpoint_interval + 1) * c.checkpoint_interval; r <= step;
         r += c.checkpoint_interval) {
      take_in(r);
      commit(r, "lammps/restart_" + std::to_string(r) + ".bin");
    }
  };
  lammps.send(setup_commands(start, c, s, law, ph.settle, judge ? judge_every : 0), on_line);
  std::fprintf(log.f, "  step %lld t = %.6g s: LAMMPS session started (%s)\n", static_cast<long long>(st.step),
               static_cast<double>(st.step) * c.dt, transcript.c_str());
  bool first_run = true;
  const auto run_to = [&](std::int64_t last, const std::string& before = "") {
    // After the first, a run goes on from the last one's forces (no setup, which would recompute
    // them from the velocities at the end of a step instead of the half step).
    lammps.send(before + "run " + std::to_string(last - st.step) + (first_run ? "" : " pre no post no") + "\n", on_line);
    first_run = false;
    take_in(last);
    if (last % c.checkpoint_interval != 0 || last == ph.total()) {
      const std::string restart = "lammps/restart_" + std::to_string(last) + ".bin";
      lammps.send("write_restart " + restart + "\n", on_line);
      commit(last, restart);
    }
  };
  const auto stopping = [&] { return o.stop_at >= 0 && st.step >= o.stop_at && st.step < ph.total(); };
  const auto until = [&](std::int64_t last) { return o.stop_at > st.step ? std::min(last, o.stop_at) : last; };

  if (st.step < ph.settle) run_to(until(ph.settle));
  while (!stopping() && !st.sampling_decided) {
    run_to(until(st.step < ph.settle + spinup_min ? ph.settle + spinup_min
                                                  : std::min(st.step + spinup_chunk, ph.settle + spinup_max)));
    if (st.step - ph.settle < spinup_min) continue;
    const bool steady = judge && judge->verdict().steady;
    if (steady || st.step - ph.settle >= spinup_max) {
      st.sampling_decided = true;
      ph.spinup = st.step - ph.settle;
      progress.set_total(ph.total());
      log_spinup_end(log.f, static_cast<double>(st.step) * c.dt, ph, c, steady);
      commit(st.step, st.restart);
    }
  }
  if (!stopping() && st.step < ph.total()) {
    // Snapshots every sample_interval from the sampling's start (only the last when they are not written).
    const std::int64_t from = c.write_snapshots ? ph.sampling_start() : ph.total() - c.sample_interval;
    run_to(until(ph.total()), "variable sampling_from equal " + std::to_string(from) + "\n");
  }
  lammps.quit();
  fs::remove_all(dumps);
  if (stopping()) {
    const double rate = timing.loop_seconds > 0 ? timing.particle_steps / timing.loop_seconds : 0;
    return {false, st.step - first, rate};
  }
  const std::string pending = o.out_dir + "/" + final_file + ".pending";
  if (!fs::exists(pending)) throw LammpsError(o.out_dir + ": LAMMPS left no final state");
  commit_file(pending, o.out_dir + "/" + final_file);
  progress.finish(st.step, static_cast<double>(st.step) * c.dt);
  const double rate = timing.loop_seconds > 0 ? timing.particle_steps / timing.loop_seconds : 0;
  if (judge)
    log_steadiness_summary(log.f, ph, c, st.steady_snapshots, judge->verdict());
  std::fprintf(log.f, "  LAMMPS in this invocation: %.4g s in its loops (%.3g s of them writing %lld snapshot dumps, "
               "%.4g MB of text), %.3g s converting them into snapshots\n", timing.loop_seconds, timing.output_seconds,
               static_cast<long long>(converted), dumped_bytes / 1e6, convert_seconds);
  std::fprintf(log.f, "%s complete: %lld steps in this invocation, %.4g particle-steps/s\n\n", now_text().c_str(),
               static_cast<long long>(st.step - first), rate);
  return {true, st.step - first, rate};
}

}  // namespace rheodrum
