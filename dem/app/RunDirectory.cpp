#include "RunDirectory.hpp"

#include <ctime>
#include <filesystem>
#include <fstream>

#include "FileCommit.hpp"

namespace rheodrum {

namespace fs = std::filesystem;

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

}  // namespace rheodrum
