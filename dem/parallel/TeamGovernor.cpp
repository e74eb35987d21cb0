#include "TeamGovernor.hpp"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rheodrum {

namespace {
thread_local double last_reading = -1;  // this thread's run delay when last read, seconds
}

double TeamGovernor::thread_run_delay() {
  std::FILE* f = std::fopen("/proc/thread-self/schedstat", "r");
  if (!f) return -1;
  unsigned long long on_cpu = 0, waiting = 0;
  const int got = std::fscanf(f, "%llu %llu", &on_cpu, &waiting);
  std::fclose(f);
  return got == 2 ? 1e-9 * static_cast<double>(waiting) : -1;
}

double TeamGovernor::others_cpu_seconds() {
  std::FILE* f = std::fopen("/proc/stat", "r");
  if (!f) return -1;
  unsigned long long user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0;
  const int got = std::fscanf(f, "cpu %llu %llu %llu %llu %llu %llu %llu", &user, &nice, &system, &idle, &iowait, &irq,
                              &softirq);
  std::fclose(f);
  rusage self{};
  if (got != 7 || getrusage(RUSAGE_SELF, &self) != 0) return -1;
  const double tick = 1.0 / static_cast<double>(sysconf(_SC_CLK_TCK));
  const double busy = tick * static_cast<double>(user + nice + system + irq + softirq);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return busy - seconds(self.ru_utime) - seconds(self.ru_stime);
}

double TeamGovernor::team_run_delay(int team) {
  double sum = 0;
#pragma omp parallel num_threads(team) reduction(+ : sum)
  {
    const double now = thread_run_delay();
    if (last_reading >= 0 && now >= last_reading) sum += now - last_reading;
    last_reading = now;
  }
  return sum;
}

TeamGovernor::TeamGovernor(bool adapt, double window_seconds)
    : adapt_(adapt && thread_run_delay() >= 0 && others_cpu_seconds() >= 0), window_seconds_(window_seconds), policy_(omp_get_max_threads()),
      steps_by_team_(static_cast<std::size_t>(policy_.requested()) + 1, 0) {}

TeamGovernor::~TeamGovernor() {
  if (policy_.team() != policy_.requested()) omp_set_num_threads(policy_.requested());
}

std::int64_t TeamGovernor::steps_to_window_end() const {
  constexpr std::int64_t unlimited = std::int64_t(1) << 40;
  if (!adapt_ || policy_.requested() == 1) return unlimited;
  if (window_start_ < 0 || window_steps_ == 0) {  // a window's start: at the last window's rate
    constexpr std::int64_t probe = 16;               // (the first: a few steps to measure it)
    return steps_per_second_ > 0 ? std::max<std::int64_t>(1, static_cast<std::int64_t>(window_seconds_ * steps_per_second_))
                                 : probe;
  }
  const double elapsed = omp_get_wtime() - window_start_;
  const double left = window_seconds_ - elapsed;
  if (left <= 0 || elapsed <= 0) return 1;
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(left * static_cast<double>(window_steps_) / elapsed)));
}

bool TeamGovernor::after_steps(std::int64_t steps) {
  steps_by_team_[static_cast<std::size_t>(policy_.team())] += steps;
  if (!adapt_ || policy_.requested() == 1) return false;
  window_steps_ += steps;
  const double now = omp_get_wtime();
  if (window_start_ < 0) {  // the first window starts here: its team's readings are the baseline
    team_run_delay(policy_.team());
    window_start_ = now;
    window_steps_ = 0;
    others_start_ = others_cpu_seconds();
    return false;
  }
  if (now - window_start_ < window_seconds_) return false;
  const double others = others_cpu_seconds();
  last_ = {now - window_start_, team_run_delay(policy_.team()), std::max(0.0, others - others_start_)};
  steps_per_second_ = static_cast<double>(window_steps_) / last_.wall_seconds;
  others_start_ = others;
  const int before = policy_.settled();
  const int was = policy_.team(), team = policy_.decide(last_);
  if (team != was) {
    omp_set_num_threads(team);
    team_run_delay(team);  // the baseline of the next window, for threads that were not in this one
  }
  window_start_ = omp_get_wtime();
  window_steps_ = 0;
  return policy_.settled() != before;
}

}  // namespace rheodrum
