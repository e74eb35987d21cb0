#include "LammpsEngine.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rheodrum {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The first word of a command line, found on PATH if it names no directory ("" if not found).
std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return fs::exists(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
    if (fs::exists(p) && access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

std::string first_word(const std::string& line) {
  std::istringstream in(line);
  std::string w;
  in >> w;
  return w;
}

// Runs a shell command, each line of its output (stdout and stderr) to on_line; its exit status.
int run_command(const std::string& command, const std::function<void(const std::string&)>& on_line) {
  std::FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) throw LammpsError("cannot start: " + command);
  std::string line;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) {
    line += buf;
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      on_line(line);
      line.clear();
    }
  }
  if (!line.empty()) on_line(line);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

std::string lammps_number(double value) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

std::string lammps_command(const LammpsOptions& o) {
  std::string exe = o.executable;
  const char* env = std::getenv("RHEODRUM_LAMMPS");
  if (exe.empty() && env && *env) exe = env;
  if (exe.empty()) exe = "lmp";
  const std::string found = find_program(exe);
  if (found.empty())
    throw LammpsError("LAMMPS not found: no executable '" + exe + "'" +
                      (exe.find('/') == std::string::npos ? " on PATH" : "") +
                      " (install Debian's lammps package, e.g. scripts/install-deps, or name the executable with "
                      "--lammps PATH or RHEODRUM_LAMMPS)");
  // The styles a drum needs come with the GRANULAR package.
  std::string help;
  const int rc = run_command(shell_quote(found) + " -h", [&](const std::string& l) { help += l + "\n"; });
  if (rc != 0) throw LammpsError(found + " -h: exits with " + std::to_string(rc) + ": is it LAMMPS?");
  for (const char* style : {"granular", "wall/gran/region", "nve/sphere", "pair/local", "property/local"})
    if (help.find(style) == std::string::npos)
      throw LammpsError(found + ": has no style " + style + " (LAMMPS built without the GRANULAR package?)");
  if (!o.launcher.empty() && o.np > 0)
    throw LammpsError("--np " + std::to_string(o.np) + " and --launcher '" + o.launcher +
                      "': give one (the launcher's own arguments say how many ranks)");
  std::string launcher = o.launcher;
  if (launcher.empty() && o.np > 0) launcher = "mpirun -np " + std::to_string(o.np);
  if (!launcher.empty()) {
    const std::string tool = first_word(launcher);
    if (find_program(tool).empty()) throw LammpsError("--launcher: '" + tool + "' not found on PATH");
    // Open MPI refuses root without these (containers, CI); other launchers ignore them.
    if (geteuid() == 0) {
      setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
      setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
    }
    return launcher + " stdbuf -oL " + shell_quote(found);
  }
  // Line-buffered, so that its output reaches the run as it is written (LammpsSession).
  return "stdbuf -oL " + shell_quote(found);
}

LammpsContactLaw lammps_contact_law(const System& s) {
  const SystemParameters& p = s.parameters();
  const auto model = [&](const PairParameters& q, double m_eff) {
    return "hooke " + lammps_number(q.kn) + " " + lammps_number(q.cn / m_eff) + " damping mass_velocity tangential linear_history " +
           lammps_number(q.kt) + " " + lammps_number(q.ct / q.cn) + " " + lammps_number(q.mu) +
           (p.clip_normal ? " limit_damping" : "");
  };
  LammpsContactLaw law;
  law.pair_style = "pair_style granular\npair_coeff * * " + model(s.bead_bead(), 0.5 * p.bead_mass());
  law.wall_model = "granular " + model(s.bead_wall(), p.bead_mass());
  return law;
}

LammpsSession::LammpsSession(const std::string& command, const std::string& work_dir, const std::string& transcript)
    : work_dir_(work_dir), transcript_(transcript) {
  int in[2], out[2];
  if (pipe(in) != 0 || pipe(out) != 0) throw LammpsError("cannot make pipes to LAMMPS");
  const std::string cmd = "cd " + shell_quote(work_dir) + " && exec " + command + " -nocite -log none -echo none";
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) throw LammpsError("cannot start LAMMPS: fork failed");
  if (pid_ == 0) {
    // LAMMPS goes when the run goes (killed, say): it must not step on beside a resumed run.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);
    dup2(in[0], STDIN_FILENO);
    dup2(out[1], STDOUT_FILENO);
    dup2(out[1], STDERR_FILENO);
    close(in[0]), close(in[1]), close(out[0]), close(out[1]);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(in[0]), close(out[1]);
  to_ = in[1];
  from_ = fdopen(out[0], "r");
}

LammpsSession::~LammpsSession() {
  if (to_ >= 0) close(to_);
  if (from_) {
    char buf[4096];
    while (std::fgets(buf, sizeof buf, from_)) {}
    std::fclose(from_);
  }
  if (pid_ > 0) waitpid(pid_, nullptr, 0);
}

void LammpsSession::fail(const std::string& why) {
  if (to_ >= 0) close(to_), to_ = -1;
  int status = 0;
  if (pid_ > 0) waitpid(pid_, &status, 0), pid_ = -1;
  std::string tail;
  for (const auto& l : last_) tail += "\n  " + l;
  throw LammpsError("LAMMPS " + why + (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")" : "") +
                    " in " + work_dir_ + ": " + (error_.empty() ? "its last lines:" + tail : error_) + " (commands: " +
                    work_dir_ + "/" + transcript_ + ")");
}

void LammpsSession::send(const std::string& commands, const std::function<void(const std::string&)>& on_line) {
  const std::string mark = "rheodrum: commands " + std::to_string(++marks_) + " done";
  {
    std::ofstream t(work_dir_ + "/" + transcript_, std::ios::app);
    t << commands;
  }
  const std::string text = commands + "print \"" + mark + "\"\n";
  for (std::size_t at = 0; at < text.size();) {
    const ssize_t n = write(to_, text.data() + at, text.size() - at);
    if (n <= 0) fail("stopped before reading its commands");
    at += static_cast<std::size_t>(n);
  }
  std::string line;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, from_)) {
    line += buf;
    if (line.back() != '\n') continue;
    line.pop_back();
    if (line == mark) return;
    if (error_.empty() && line.rfind("ERROR", 0) == 0) error_ = line;
    last_.push_back(line);
    if (last_.size() > 8) last_.erase(last_.begin());
    on_line(line);
    line.clear();
  }
  fail("stopped");
}

void LammpsSession::quit() {
  const std::string text = "quit\n";
  if (write(to_, text.data(), text.size()) != static_cast<ssize_t>(text.size())) fail("stopped before quitting");
  close(to_), to_ = -1;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, from_)) {}
  int status = 0;
  waitpid(pid_, &status, 0), pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw LammpsError("LAMMPS ended with an error in " + work_dir_ + " (see " + work_dir_ + "/lammps/log.lammps)");
}

}  // namespace rheodrum
