#include "Progress.hpp"

#include <unistd.h>

#include <cmath>

namespace rheodrum {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  char buf[32];
  const auto t = static_cast<long long>(s + 0.5);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%lldh%02lldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%lldm%02llds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%llds", t);
  return buf;
}

Progress::Progress(std::int64_t total, std::size_t particles, bool quiet, std::FILE* log)
    : total_(total), particles_(particles), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0), log_(log),
      start_(clock::now()), last_print_(start_), last_log_(start_) {}

double Progress::rate(std::int64_t step) const {
  const double secs = std::chrono::duration<double>(clock::now() - start_).count();
  if (first_step_ < 0 || secs <= 0) return 0;
  return static_cast<double>(step - first_step_) * static_cast<double>(particles_) / secs;
}

std::string Progress::line(std::int64_t step, double t, const std::string& phase, std::int64_t since_step,
                           clock::time_point since) const {
  const double r = rate(step);
  const double eta = r > 0 ? static_cast<double>(total_ - step) * static_cast<double>(particles_) / r : NAN;
  const double secs = std::chrono::duration<double>(clock::now() - since).count();
  const double recent = secs > 0 ? static_cast<double>(step - since_step) * static_cast<double>(particles_) / secs : NAN;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "[%s] t = %.4f s  step %lld/%lld (%.1f %%)  %.3g particle-steps/s (since the last line %.3g)  ETA %s",
                phase.c_str(), t, static_cast<long long>(step), static_cast<long long>(total_),
                total_ > 0 ? 100.0 * static_cast<double>(step) / static_cast<double>(total_) : 100.0, r, recent,
                format_duration(eta).c_str());
  return buf;
}

void Progress::maybe_print(std::int64_t step, double t, const std::string& phase) {
  if (first_step_ < 0) {
    first_step_ = last_print_step_ = last_log_step_ = step;
    start_ = last_print_ = last_log_ = clock::now();
    return;
  }
  const auto now = clock::now();
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  const double since_log = std::chrono::duration<double>(now - last_log_).count();
  if (!quiet_ && since_print >= (tty_ ? 1.0 : 30.0)) {
    std::fprintf(stderr, tty_ ? "\r%s\033[K" : "%s\n", line(step, t, phase, last_print_step_, last_print_).c_str());
    std::fflush(stderr);
    last_print_ = now, last_print_step_ = step;
  }
  if (log_ && since_log >= 60.0) {
    std::fprintf(log_, "%s\n", line(step, t, phase, last_log_step_, last_log_).c_str());
    std::fflush(log_);
    last_log_ = now, last_log_step_ = step;
  }
}

void Progress::finish(std::int64_t step, double t) {
  const std::string l = line(step, t, "done", last_log_step_, last_log_);
  if (!quiet_) std::fprintf(stderr, tty_ ? "\r%s\033[K\n" : "%s\n", l.c_str());
  if (log_) std::fprintf(log_, "%s\n", l.c_str());
}

}  // namespace rheodrum
