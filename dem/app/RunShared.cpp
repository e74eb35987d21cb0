#include "RunShared.hpp"

#include <ctime>
#include <filesystem>
#include <fstream>

#include "FileCommit.hpp"
#include "LatticeFill.hpp"

namespace rheodrum {

namespace fs = std::filesystem;

RunPlan plan_run(const CaseConfig& c, bool chained) {
  RunPlan r;
  r.phases.settle = chained ? 0 : steps_for(c.settle_time, c.dt);
  r.phases.spinup = r.spinup_min = steps_for(c.spinup_time, c.dt);
  r.phases.sampling = c.snapshots * c.sample_interval;
  r.spinup_max = steps_for(c.spinup_max_time, c.dt);
  r.sampling_decided = !c.spinup_until_steady;
  if (!r.sampling_decided) r.phases.spinup = r.spinup_max;
  return r;
}

Judging make_judging(const CaseConfig& c) {
  Judging j;
  if (!(c.rpm > 0)) return j;
  const double period = 60.0 / c.rpm;
  j.every = steadiness_interval(period, c.dt);
  j.judge = std::make_unique<SteadinessJudge>(period, c.system_parameters().drum_radius, c.steady_tolerance);
  return j;
}

void fill_beads(const CaseConfig& c, ParticleData& pd) {
  const SystemParameters sp = c.system_parameters();
  const FillParameters fp{c.resolved_bead_count(), sp.bead_diameter, sp.drum_radius, sp.length_z, c.initial_speed, c.seed};
  try {
    lattice_fill(fp, pd);
  } catch (const std::invalid_argument& e) {
    throw RunError(std::string("drum.fill / beads.count: ") + e.what());
  }
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

void prepare_run_directory(const RunOptions& o, const std::string& state_file) {
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec || !fs::is_directory(o.out_dir))
    throw RunError(o.out_dir + ": cannot create output directory" + (ec ? ": " + ec.message() : std::string()));
  const std::string probe = o.out_dir + "/.write-test";
  {
    std::ofstream f(probe);
    if (!f || !(f << "x") || !f.flush()) throw RunError(o.out_dir + ": output directory is not writable");
  }
  fs::remove(probe, ec);
  const bool has_run = fs::exists(o.out_dir + "/" + state_file) || fs::exists(o.out_dir + "/" + final_file);
  if (has_run && !o.resume)
    throw RunError(o.out_dir + ": already holds a run; pass --resume to continue it, or choose another --out");
  if (o.resume && !fs::exists(o.out_dir + "/" + state_file))
    throw RunError(o.out_dir + ": nothing to resume (no " + state_file + ")");
}

void write_case_file(const std::string& dir, const std::string& source) {
  const std::string path = dir + "/case.toml";
  std::ofstream f(path + ".tmp");
  f << source;
  if (!f.flush()) throw RunError(path + ": cannot write");
  f.close();
  commit_file(path + ".tmp", path);
}

LogFile::LogFile(const std::string& path) : f(std::fopen(path.c_str(), "a")) {
  if (!f) throw RunError(path + ": cannot open log");
}
LogFile::~LogFile() { std::fclose(f); }

void log_phases(std::FILE* log, const Phases& ph, std::int64_t spinup_min, std::int64_t spinup_max, const CaseConfig& c,
                const std::string& init_from) {
  std::fprintf(log, "  phases [steps]: settle %lld, spin-up %lld%s, sampling %lld (%lld snapshots every %lld)%s%s\n",
               static_cast<long long>(ph.settle), static_cast<long long>(spinup_min),
               c.spinup_until_steady ? (" or more, until steady (at most " + std::to_string(spinup_max) + ")").c_str() : "",
               static_cast<long long>(ph.sampling), static_cast<long long>(c.snapshots),
               static_cast<long long>(c.sample_interval), init_from.empty() ? "" : ", from ", init_from.c_str());
}

void log_judging(std::FILE* log, std::int64_t judge_every, const CaseConfig& c) {
  std::fprintf(log, "  steadiness: judged every %lld steps on the drift over half a revolution; tolerances: kinetic "
               "energy %.3g %%, centre of mass %.3g %% R, angle of repose %.3g deg\n", static_cast<long long>(judge_every),
               100 * c.steady_tolerance.kinetic, 100 * c.steady_tolerance.centre, c.steady_tolerance.angle_deg);
}

void log_spinup_end(std::FILE* log, double time, const Phases& ph, const CaseConfig& c, bool steady) {
  const double spin = static_cast<double>(ph.spinup) * c.dt;
  std::fprintf(log, "  t = %.6g s: spin-up ends after %.4g s (%.3g revolutions), %s; sampling starts\n", time, spin,
               spin * c.rpm / 60.0, steady ? "steady" : "NOT steady by the spin-up's limit (run.spinup_max_revolutions)");
}

void log_steadiness_summary(std::FILE* log, const Phases& ph, const CaseConfig& c, std::int64_t steady_snapshots,
                            const SteadinessVerdict& end) {
  const double spin = static_cast<double>(ph.spinup) * c.dt;
  std::fprintf(log, "  steadiness: spin-up %.4g s (%.3g revolutions); %lld of %lld snapshots taken steady; at the end %s\n",
               spin, spin * c.rpm / 60.0, static_cast<long long>(steady_snapshots), static_cast<long long>(c.snapshots),
               end.text().c_str());
}

std::vector<std::pair<std::string, double>> verdict_attributes(const SteadinessVerdict& v) {
  return {{"steady", v.judged ? (v.steady ? 1.0 : 0.0) : -1.0}, {"kinetic_drift", v.kinetic_drift},
          {"centre_drift", v.centre_drift}, {"angle_drift_deg", v.angle_drift_deg}, {"bed_angle_deg", v.angle_deg}};
}

}  // namespace rheodrum
