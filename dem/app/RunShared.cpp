#include "RunShared.hpp"

#include <filesystem>
#include <fstream>

#include "FileCommit.hpp"
#include "LatticeFill.hpp"

namespace rheodrum {

namespace fs = std::filesystem;

void fill_beads(const CaseConfig& c, ParticleData& pd) {
  const SystemParameters sp = c.system_parameters();
  const FillParameters fp{c.resolved_bead_count(), sp.bead_diameter, sp.drum_radius, sp.length_z, c.initial_speed, c.seed};
  try {
    lattice_fill(fp, pd);
  } catch (const std::invalid_argument& e) {
    throw RunError(std::string("drum.fill / beads.count: ") + e.what());
  }
}

bool open_run_directory(const RunOptions& o, const std::string& state_file) {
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
  if (o.resume && fs::exists(o.out_dir + "/" + final_file)) {
    if (!o.quiet) std::fprintf(stderr, "%s: run already complete\n", o.out_dir.c_str());
    return false;
  }
  if (!o.init_from.empty() && !fs::exists(o.init_from + "/" + final_file))
    throw RunError(o.init_from + ": is not a finished run (no " + std::string(final_file) + "); cannot start from it");
  return true;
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

void log_completion(std::FILE* log, std::int64_t steps, double rate) {
  std::fprintf(log, "%s complete: %lld steps in this invocation, %.4g particle-steps/s\n\n", now_text().c_str(),
               static_cast<long long>(steps), rate);
}

}  // namespace rheodrum
