// The `dem` command: run a drum case, sweep its speeds, or measure one collision.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <iostream>

#include "BlowUp.hpp"
#include "CaseConfig.hpp"
#include "Checkpoint.hpp"
#include "ContactExperiment.hpp"
#include "DirectoryLock.hpp"
#include "FieldsWriter.hpp"
#include "Hdf5File.hpp"
#include "LammpsCollision.hpp"
#include "LammpsFiles.hpp"
#include "LammpsRun.hpp"
#include "Homogeniser.hpp"
#include "Progress.hpp"
#include "Run.hpp"
#include "RunShared.hpp"

using namespace rheodrum;

namespace {

struct CommonOptions {
  std::string case_path, out_dir;
  int threads = 0;
  bool resume = false, quiet = false, fixed_threads = false;
  std::vector<std::string> overrides;
  std::string engine = "native";
  LammpsOptions lammps;
};

void add_engine(CLI::App* app, std::string& engine, LammpsOptions& l) {
  app->add_option("--engine", engine, "DEM engine: native (ours) or lammps (the same case on LAMMPS, docs/dem-lammps.md)")
      ->check(CLI::IsMember({"native", "lammps"}))->capture_default_str();
  app->add_option("--lammps", l.executable, "LAMMPS executable (default: $RHEODRUM_LAMMPS, else lmp on PATH)");
}

void add_common(CLI::App* app, CommonOptions& o) {
  app->add_option("case", o.case_path, "Case file (TOML), see docs/dem-case-file.md")->required();
  app->add_option("--out", o.out_dir, "Output directory")->required();
  app->add_option("--threads", o.threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 4096));
  app->add_flag("--fixed-threads", o.fixed_threads,
                "Keep every thread while they wait for cores other processes hold (by default the run gives up "
                "threads then and tries them again every while; results are the same)");
  app->add_flag("--resume", o.resume, "Continue the run in --out from its last checkpoint");
  app->add_option("--set", o.overrides, "Override a case key: section.key=value (TOML value); repeatable");
  app->add_flag("--quiet", o.quiet, "No progress on stderr");
  add_engine(app, o.engine, o.lammps);
  app->add_option("--np", o.lammps.np, "--engine lammps: MPI ranks, as mpirun -np N")->check(CLI::Range(1, 1000000));
  app->add_option("--launcher", o.lammps.launcher,
                  "--engine lammps: the command that starts LAMMPS's ranks, e.g. \"mpirun -np 64\" or srun (inside a job)");
}

// The output directory held for this process alone (DirectoryLock.hpp), and a killed run's lock
// said when taken over.
DirectoryLock hold_output(const std::string& dir, const std::string& command) {
  DirectoryLock lock(dir, command);
  if (!lock.stale_holder().empty())
    std::fprintf(stderr, "dem: %s: taking over from a run that ended without releasing it (%s)\n", dir.c_str(),
                 lock.stale_holder().c_str());
  return lock;
}

// One run of either engine.
RunResult run_with(const CommonOptions& common, const CaseConfig& c, const RunOptions& o) {
  if (common.engine == "lammps") return run_case_lammps(c, o, common.lammps);
  if (!common.lammps.launcher.empty() || common.lammps.np > 0)
    throw ConfigError("--np and --launcher are for --engine lammps (our engine runs on one machine: --threads)");
  return run_case(c, o);
}


void report(const std::string& dir, const RunResult& r) {
  if (r.complete) std::printf("%s: complete (%.3g particle-steps/s)\n", dir.c_str(), r.particle_steps_per_second);
  else std::printf("%s: stopped at a checkpoint (%.3g particle-steps/s); continue with --resume\n", dir.c_str(),
                   r.particle_steps_per_second);
}

int contact_command(const std::string& case_path, const std::string& pair, const CollisionSetup& setup_in,
                    double dt, bool no_clip, const std::string& model, const std::string& engine,
                    const LammpsOptions& lammps) {
  std::vector<std::string> overrides;
  if (no_clip) overrides.push_back("contact.clip_normal_force=false");
  if (!model.empty()) overrides.push_back("contact.tangential_model=\"" + model + "\"");
  const CaseConfig c = load_case(case_path, overrides);
  SystemParameters p = c.system_parameters();
  if (dt > 0) p.dt = dt;
  CollisionSetup setup = setup_in;
  setup.pair = pair == "bead-wall" ? CollisionPair::BeadWall : CollisionPair::BeadBead;
  const bool on_lammps = engine == "lammps";
  const CollisionMeasurement m = on_lammps ? run_collision_lammps(p, setup, lammps) : run_collision(p, setup);
  std::printf("%s collision at %g m/s, %g deg from the normal; dt = %g s (t_c/dt = %.1f); normal force %s; "
              "tangential model %s; engine %s\n",
              pair.c_str(), setup.speed, setup.angle_deg, m.dt, m.material.contact_duration / m.dt,
              p.clip_normal ? "clipped at 0" : "not clipped", p.tangential_model == TangentialModel::Paper ? "paper" : "yade",
              on_lammps ? (setup.pair == CollisionPair::BeadWall && p.clip_normal
                               ? "LAMMPS (its wall force is not clipped)" : "LAMMPS")
                        : "native");
  std::printf("%-30s %12s %12s %14s\n", "", "measured", "table", "linear law");
  std::printf("%-30s %12.5f %12.5f %14.5f\n", "normal restitution", m.normal_restitution,
              m.material.normal_restitution, m.predicted.restitution);
  std::printf("%-30s %12.5g %12.5g %14.5g\n", "contact duration [s]", m.duration, m.material.contact_duration,
              m.predicted.duration);
  std::printf("%-30s %12.5f %12.5f %14.5f  (if it sticks throughout)\n", "tangential restitution",
              m.tangential_restitution, m.material.tangential_restitution, m.predicted_tangential_restitution);
  std::printf("%-30s %12.5f %12.5f %14s\n", "impulse ratio |dv_t|/|dv_n|", m.impulse_ratio, m.material.friction,
              "(= mu_c if sliding)");
  return 0;
}

// The last "N particle-steps/s" a run logged under dir (0 if none).
double logged_rate(const std::string& dir) {
  double rate = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(
           dir, std::filesystem::directory_options::skip_permission_denied)) {
    if (e.path().filename() != "log.txt") continue;
    std::ifstream f(e.path());
    for (std::string line; std::getline(f, line);) {
      const auto at = line.find(" particle-steps/s");
      const auto from = line.rfind(", ", at);
      if (line.find("complete:") != std::string::npos && at != std::string::npos && from != std::string::npos)
        rate = std::atof(line.c_str() + from + 2);
    }
  }
  return rate;
}

// The speeds of a sweep, each case resolved on its own (spin-up and sampling may be given in
// revolutions) and planned as its run plans it: settling only at the first.
struct SweepSpeed {
  double rpm;
  CaseConfig c;
  RunPlan plan;
  std::int64_t least_steps() const { return plan.phases.settle + plan.spinup_min + plan.phases.sampling; }
  std::int64_t most_steps() const {
    return c.spinup_until_steady ? plan.phases.settle + plan.spinup_max + plan.phases.sampling : least_steps();
  }
};
std::vector<SweepSpeed> sweep_speeds(const std::string& case_path, const std::vector<std::string>& overrides) {
  const CaseConfig base = load_case(case_path, overrides);
  std::vector<SweepSpeed> speeds;
  for (const double rpm : base.sweep_rpm) {
    std::vector<std::string> ov = overrides;
    ov.push_back("drum.rpm=" + std::to_string(rpm));
    CaseConfig c = load_case(case_path, ov);
    const RunPlan plan = plan_run(c, !speeds.empty());
    speeds.push_back({rpm, std::move(c), plan});
  }
  return speeds;
}

// The particle-steps of the speeds from `from` on: least (every until-steady spin-up at its
// minimum) and most (at its limit).
struct SweepSteps {
  double least = 0, most = 0;
};
SweepSteps particle_steps(const std::vector<SweepSpeed>& speeds, std::size_t from) {
  const auto n = static_cast<double>(speeds.front().c.resolved_bead_count());
  SweepSteps r;
  for (std::size_t k = from; k < speeds.size(); ++k)
    r.least += n * static_cast<double>(speeds[k].least_steps()), r.most += n * static_cast<double>(speeds[k].most_steps());
  return r;
}

// `dem sweep --dry-run`: what the sweep would run, and how long at a given speed.
int sweep_plan(const std::string& case_path, const std::vector<std::string>& overrides, const std::string& out,
               double rate) {
  const std::vector<SweepSpeed> speeds = sweep_speeds(case_path, overrides);
  const auto n = static_cast<double>(speeds.front().c.resolved_bead_count());
  const SweepSteps all = particle_steps(speeds, 0);
  const double total = all.least, longest = all.most;
  std::printf("%-10s %12s %12s %12s %16s\n", "speed", "settle", "spin-up", "sampling", "particle-steps");
  for (const SweepSpeed& s : speeds) {
    const Phases& p = s.plan.phases;
    const double ps = n * static_cast<double>(s.least_steps());
    std::printf("%-10s %12lld %12lld %12lld %16.4g%s\n", run_group_name(s.rpm).c_str(), static_cast<long long>(p.settle),
                static_cast<long long>(s.plan.spinup_min), static_cast<long long>(p.sampling), ps,
                s.c.spinup_until_steady
                    ? (" (spin-up until steady: up to " + std::to_string(s.plan.spinup_max) + ")").c_str()
                    : "");
  }
  const bool range = longest > total;
  std::printf("total: %.4g particle-steps (%lld beads)", total, static_cast<long long>(n));
  if (range) std::printf("; %.4g if every spin-up lasts to its limit", longest);
  std::printf("\n");
  if (rate <= 0 && std::filesystem::is_directory(out)) rate = logged_rate(out);
  if (rate > 0) {
    std::printf("estimated wall time at %.3g particle-steps/s: %s (%.1f h)", rate, format_duration(total / rate).c_str(),
                total / rate / 3600.0);
    if (range)
      std::printf(" to %s (%.1f h)", format_duration(longest / rate).c_str(), longest / rate / 3600.0);
    std::printf("\n");
  } else {
    std::printf("no speed known: pass --rate R (particle-steps/s, e.g. from bench/dem-long-run)\n");
  }
  return 0;
}

// `dem sweep`: every speed in order, each from the previous one's final state, with the whole
// sweep's ETA (the rest at its least and its most steps, at this invocation's rate so far, else
// the rate a run under the output directory logged) before each speed.
void run_sweep(const CommonOptions& o) {
  const DirectoryLock lock = hold_output(o.out_dir, "dem sweep " + o.case_path);
  const std::vector<SweepSpeed> speeds = sweep_speeds(o.case_path, o.overrides);
  const auto n = static_cast<double>(speeds.front().c.resolved_bead_count());
  const auto started = std::chrono::steady_clock::now();
  double done_particle_steps = 0;
  const double logged = std::filesystem::is_directory(o.out_dir) ? logged_rate(o.out_dir) : 0.0;
  std::string previous;
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    const SweepSpeed& s = speeds[k];
    const std::string dir = o.out_dir + "/" + run_group_name(s.rpm);
    const bool finished = std::filesystem::exists(dir + "/" + final_file);
    if (!o.quiet && !(o.resume && finished)) {
      const auto [least, most] = particle_steps(speeds, k);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      const double rate = done_particle_steps > 0 ? done_particle_steps / secs : logged;
      std::fprintf(stderr, "sweep: speed %zu of %zu, %g rpm in %s", k + 1, speeds.size(), s.rpm, dir.c_str());
      if (rate > 0)
        std::fprintf(stderr, "; the sweep's rest %s to %s at %.3g particle-steps/s", format_duration(least / rate).c_str(),
                     format_duration(most / rate).c_str(), rate);
      std::fprintf(stderr, "\n");
    }
    const DirectoryLock speed_lock = hold_output(dir, "dem sweep " + o.case_path);
    const bool started_here = std::filesystem::exists(dir + "/" + (o.engine == "lammps" ? lammps_state_file : checkpoint_file));
    RunOptions ro{dir, o.threads, o.resume && started_here, previous, -1, o.quiet, o.fixed_threads};
    const RunResult r = run_with(o, s.c, ro);
    report(dir, r);
    done_particle_steps += n * static_cast<double>(r.steps);
    previous = dir;
  }
}

// Derived quantities of a case, as `key = value` lines (read by bench/ and by people).
int info_command(const std::string& case_path, const std::vector<std::string>& overrides) {
  const CaseConfig c = load_case(case_path, overrides);
  const System s(c.system_parameters());
  const SystemParameters& p = s.parameters();
  std::printf("case = %s\nbeads = %lld\nbead_mass = %.17g\nbead_inertia = %.17g\ndt = %.17g\nomega = %.17g\n",
              case_path.c_str(), static_cast<long long>(c.resolved_bead_count()), p.bead_mass(), p.bead_inertia(),
              p.dt, c.omega());
  std::printf("drum_radius = %.17g\nlength_z = %.17g\nbead_diameter = %.17g\ndensity = %.17g\ng = %.17g\n",
              p.drum_radius, p.length_z, p.bead_diameter, p.bead_density, c.g);
  const auto pair = [](const char* name, const PairParameters& q, double m_eff) {
    std::printf("%s.m_eff = %.17g\n%s.kn = %.17g\n%s.cn = %.17g\n%s.kt = %.17g\n%s.ct = %.17g\n%s.mu = %.17g\n", name,
                m_eff, name, q.kn, name, q.cn, name, q.kt, name, q.ct, name, q.mu);
  };
  pair("bead_bead", s.bead_bead(), 0.5 * p.bead_mass());
  pair("bead_wall", s.bead_wall(), p.bead_mass());
  return 0;
}

// `dem run`'s own options beside the common ones.
struct RunCli {
  CommonOptions common;
  std::string init_from;
  long long stop_at = -1;
};
CLI::App* add_run(CLI::App& app, RunCli& o) {
  CLI::App* run = app.add_subcommand("run", "Run one case: fill/settle (or --init), spin up, sample snapshots");
  add_common(run, o.common);
  run->add_option("--init", o.init_from, "Start from the final state of a finished run in this directory (no settling)");
  run->add_option("--stop-at", o.stop_at, "Stop after checkpointing at this step (testing restarts)")->group("");
  return run;
}
void run_command(const RunCli& r) {
  const CommonOptions& co = r.common;
  const CaseConfig c = load_case(co.case_path, co.overrides);
  const DirectoryLock lock = hold_output(co.out_dir, "dem run " + co.case_path);
  RunOptions o{co.out_dir, co.threads, co.resume, r.init_from, r.stop_at, co.quiet, co.fixed_threads};
  report(co.out_dir, run_with(co, c, o));
}

struct SweepCli {
  CommonOptions common;
  bool dry_run = false;
  double rate = 0;
};
CLI::App* add_sweep(CLI::App& app, SweepCli& o) {
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Run every speed of sweep.rpm in order, each from the previous one's final state, in DIR/rpmNN");
  add_common(sweep, o.common);
  sweep->add_flag("--dry-run", o.dry_run, "Print the plan (steps, particle-steps) and a wall-time estimate; run nothing");
  sweep->add_option("--rate", o.rate, "Particle-steps/s for the estimate (e.g. from bench/dem-throughput); "
                                      "default: the last rate logged in DIR, if any")->check(CLI::PositiveNumber);
  return sweep;
}

struct ContactCli {
  std::string case_path = RHEODRUM_DEFAULT_CASE, pair = "bead-bead", model, engine = "native";
  CollisionSetup setup;
  double dt = 0;
  bool no_clip = false;
  LammpsOptions lammps;
};
CLI::App* add_contact(CLI::App& app, ContactCli& o) {
  CLI::App* contact = app.add_subcommand("contact", "Measure one collision: restitution, duration, tangential restitution");
  contact->add_option("--case", o.case_path, "Case file giving materials and time step")->capture_default_str();
  contact->add_option("--pair", o.pair, "bead-bead or bead-wall")->check(CLI::IsMember({"bead-bead", "bead-wall"}))
      ->capture_default_str();
  contact->add_option("--speed", o.setup.speed, "Approach speed [m/s]")->check(CLI::PositiveNumber)->capture_default_str();
  contact->add_option("--angle", o.setup.angle_deg, "Angle between approach velocity and normal [deg]")
      ->check(CLI::Range(0.0, 89.999))->capture_default_str();
  contact->add_option("--dt", o.dt, "Time step [s] (default: the case's integration.dt)")->check(CLI::PositiveNumber);
  contact->add_flag("--no-clip", o.no_clip, "Let the normal force pull (the pure linear law)");
  contact->add_option("--model", o.model, "Tangential parameters: paper or yade")->check(CLI::IsMember({"paper", "yade"}));
  add_engine(contact, o.engine, o.lammps);
  return contact;
}

struct InfoCli {
  std::string case_path;
  std::vector<std::string> overrides;
};
CLI::App* add_info(CLI::App& app, InfoCli& o) {
  CLI::App* info = app.add_subcommand("info", "Print a case's derived quantities: bead count, mass, pair parameters");
  info->add_option("case", o.case_path, "Case file (TOML)")->required();
  info->add_option("--set", o.overrides, "Override a case key: section.key=value");
  return info;
}

struct LammpsDataCli {
  std::string state, out;
};
CLI::App* add_lammps_data(CLI::App& app, LammpsDataCli& o) {
  CLI::App* data = app.add_subcommand("lammps-data", "A state (final.h5 or a snapshot) as a LAMMPS data file (atom_style sphere)");
  data->add_option("state", o.state, "final.h5 or snapshot_NNNNN.h5")->required()->check(CLI::ExistingFile);
  data->add_option("out", o.out, "The data file to write")->required();
  return data;
}
void lammps_data_command(const LammpsDataCli& o) {
  SnapshotData state = read_snapshot(o.state, false, true);
  SystemParameters p;
  p.drum_radius = state.drum_radius, p.length_z = state.length_z;
  p.bead_diameter = state.bead_diameter, p.bead_density = state.bead_density;
  write_lammps_data(o.out, state, p);
  std::printf("%s: %zu beads\n", o.out.c_str(), state.particles());
}

struct HomogeniseCli {
  std::vector<std::string> runs;
  std::string out = "dem.h5", kernel = "box", protocol = "stream", regression = "per-component", axial = "zero";
  HomogeniserOptions hom;
};
CLI::App* add_homogenise(CLI::App& app, HomogeniseCli& o) {
  CLI::App* homog = app.add_subcommand("homogenise", "Snapshots of runs -> continuum fields on bins (dem.h5, SPEC 3)");
  homog->add_option("runs", o.runs, "Run directories (each: one speed)")->required();
  homog->add_option("-o,--out", o.out, "Output file")->capture_default_str();
  homog->add_option("--bin", o.hom.bin_size, "Bin size in bead diameters")->capture_default_str();
  homog->add_option("--kernel", o.kernel, "Averaging kernel")->check(CLI::IsMember({"box", "lucy", "gauss"}))
      ->capture_default_str();
  homog->add_option("--protocol", o.protocol, "stream: pool all snapshots; groups: the reference study's groups")
      ->check(CLI::IsMember({"stream", "groups"}))->capture_default_str();
  homog->add_option("--group-size", o.hom.group_size, "Snapshots per group (groups protocol)")->capture_default_str();
  homog->add_option("--regression", o.regression, "Velocity-gradient regression")
      ->check(CLI::IsMember({"per-component", "least-squares"}))->capture_default_str();
  homog->add_option("--axial-gradient", o.axial,
                    "The axial row of L (dv_z/dx, dv_z/dy): zero (the mean flow is plane) or regressed")
      ->check(CLI::IsMember({"zero", "regressed"}))->capture_default_str();
  homog->add_option("--min-beads", o.hom.min_beads, "Beads per snapshot below which a bin is flagged")->capture_default_str();
  homog->add_option("--wall-sectors", o.hom.wall_sectors,
                    "Angular sectors of the drum wall for its stresses, friction and slip (RUN/wall; 0: none)")
      ->check(CLI::Range(0, 3600))->capture_default_str();
  return homog;
}

// What homogenising a run gave, on stderr: its cost, its errors, its steadiness.
void report_homogenised(const std::string& dir, const HomogenisedRun& r, double secs) {
  std::fprintf(stderr, "homogenise: %s: %lld snapshots, %lld contacts in %.2f s (%.3g contacts/s)\n", dir.c_str(),
               static_cast<long long>(r.snapshots), static_cast<long long>(r.contacts), secs,
               static_cast<double>(r.contacts) / secs);
  if (r.errors.blocks > 0)
    std::fprintf(stderr, "homogenise: %s: errors by batch means: autocorrelation time %.3g snapshots, %lld blocks of %lld; "
                 "smallest I resolved at 2 sigma: %.3g\n", dir.c_str(), r.errors.autocorrelation_snapshots,
                 static_cast<long long>(r.errors.blocks), static_cast<long long>(r.errors.block_length),
                 r.errors.smallest_resolved_I);
  else
    std::fprintf(stderr, "homogenise: %s: no errors: autocorrelation time %.3g snapshots leaves fewer than 4 blocks of %lld\n",
                 dir.c_str(), r.errors.autocorrelation_snapshots, static_cast<long long>(r.errors.block_length));
  if (r.steady_snapshots >= 0)
    std::fprintf(stderr, "homogenise: %s: %lld of the %lld snapshots taken when the run judged the flow steady%s\n",
                 dir.c_str(), static_cast<long long>(r.steady_snapshots), static_cast<long long>(r.snapshots),
                 r.steady_snapshots < r.snapshots ? " (see its log.txt)" : "");
  else
    std::fprintf(stderr, "homogenise: %s: its snapshots carry no steadiness verdict (an older run)\n", dir.c_str());
}

void homogenise_command(HomogeniseCli& o) {
  HomogeniserOptions& hom = o.hom;
  hom.kernel = kernel_shape(o.kernel);
  hom.protocol = o.protocol == "stream" ? TimeProtocol::Stream : TimeProtocol::Groups;
  hom.regression = o.regression == "per-component" ? Regression::PerComponent : Regression::LeastSquares;
  hom.axial_gradient = o.axial == "zero" ? AxialGradient::Zero : AxialGradient::Regressed;
  if (!(hom.bin_size > 0)) throw ConfigError("--bin = " + std::to_string(hom.bin_size) + " must be > 0 (bead diameters)");
  std::vector<HomogenisedRun> runs;
  for (const auto& dir : o.runs) {
    const auto t0 = std::chrono::steady_clock::now();
    runs.push_back(homogenise(run_snapshots(dir), hom, dir));
    report_homogenised(dir, runs.back(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (runs.size() > 1 && !(runs.back().geometry == runs.front().geometry))
      throw std::invalid_argument(dir + ": is another drum than " + runs.front().source +
                                  "; one dem.h5 holds runs of one drum");
  }
  write_fields(o.out, runs, hom);
  std::printf("%s: %zu run(s) written\n", o.out.c_str(), runs.size());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rheodrum DEM: glass beads in a rotating drum (see README.md)"};
  app.set_version_flag("--version", std::string("rheodrum dem ") + RHEODRUM_VERSION);
  app.require_subcommand(1);
  RunCli run_o;
  SweepCli sweep_o;
  ContactCli contact_o;
  InfoCli info_o;
  LammpsDataCli data_o;
  HomogeniseCli homog_o;
  CLI::App* run = add_run(app, run_o);
  CLI::App* sweep = add_sweep(app, sweep_o);
  CLI::App* contact = add_contact(app, contact_o);
  CLI::App* info = add_info(app, info_o);
  CLI::App* data = add_lammps_data(app, data_o);
  CLI::App* homog = add_homogenise(app, homog_o);
  CLI11_PARSE(app, argc, argv);

  try {
    if (*run) {
      run_command(run_o);
    } else if (*sweep && sweep_o.dry_run) {
      const CommonOptions& co = sweep_o.common;
      return sweep_plan(co.case_path, co.overrides, co.out_dir, sweep_o.rate);
    } else if (*sweep) {
      run_sweep(sweep_o.common);
    } else if (*homog) {
      homogenise_command(homog_o);
    } else if (*data) {
      lammps_data_command(data_o);
    } else if (*info) {
      return info_command(info_o.case_path, info_o.overrides);
    } else if (*contact) {
      const ContactCli& o = contact_o;
      return contact_command(o.case_path, o.pair, o.setup, o.dt, o.no_clip, o.model, o.engine, o.lammps);
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "dem: error: %s\n", e.what());
    return 2;
  } catch (const BlowUpError& e) {
    std::fprintf(stderr, "dem: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
