#pragma once
// Progress of a long run on stderr: phase, simulated time, steps, particle-steps per second,
// ETA. On a terminal it redraws one line; otherwise (logs, CI) it prints a line every while.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace rheodrum {

class Progress {
 public:
  Progress(std::int64_t total_steps, std::size_t particles, bool quiet, std::FILE* log = nullptr);

  // A line may be printed after every `interval` steps, and after the last.
  static constexpr std::int64_t interval = 256;

  // Called with the step just completed, at least at each multiple of interval and at the
  // last; cheap unless it is time to print.
  void update(std::int64_t step, double sim_time, const std::string& phase) {
    if (step % interval == 0 || step == total_) maybe_print(step, sim_time, phase);
  }
  void finish(std::int64_t step, double sim_time);
  void set_total(std::int64_t total_steps) { total_ = total_steps; }  // the run's length became known
  // Particle-steps per second since construction.
  double rate(std::int64_t step) const;

 private:
  using clock = std::chrono::steady_clock;
  void maybe_print(std::int64_t step, double sim_time, const std::string& phase);
  // The line, with the rate since `since` (the last line to the same place) beside the mean.
  std::string line(std::int64_t step, double sim_time, const std::string& phase, std::int64_t since_step,
                   clock::time_point since) const;

  std::int64_t total_;
  std::size_t particles_;
  bool quiet_, tty_;
  std::FILE* log_;
  clock::time_point start_, last_print_, last_log_;
  std::int64_t first_step_ = -1, last_print_step_ = -1, last_log_step_ = -1;
};

std::string format_duration(double seconds);

}  // namespace rheodrum
