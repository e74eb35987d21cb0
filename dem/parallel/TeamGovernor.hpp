#pragma once
// The size of the OpenMP team a run steps with, changed between windows of steps by TeamPolicy
// from the time its threads waited for a core: the run delay Linux keeps per thread
// (/proc/thread-self/schedstat, second field: nanoseconds runnable but not running), beside the
// CPU time other processes took (/proc/stat's busy time less this process's own). Spinning and
// sleeping threads tell nothing; a thread waiting for a core is what makes the others wait.
// Where the kernel does not say (no schedstat), the team stays as requested.
#include <cstdint>
#include <vector>

#include "TeamPolicy.hpp"

namespace rheodrum {

class TeamGovernor {
 public:
  // The team requested is omp_get_max_threads() now; adapt false keeps it whatever happens.
  explicit TeamGovernor(bool adapt, double window_seconds = 0.2);
  // The team as requested again (a sweep's next speed starts with every thread).
  ~TeamGovernor();
  TeamGovernor(const TeamGovernor&) = delete;
  TeamGovernor& operator=(const TeamGovernor&) = delete;

  // Between two calls of the stepping, after `steps` more steps: at the end of a window,
  // measures it, decides the next team and sets it (omp_set_num_threads). True if the team
  // changed for longer than a try (a change worth telling the user).
  bool after_steps(std::int64_t steps);

  // How many steps the stepping should run before the next after_steps(), so that the window
  // ends on time (from the steps per second of the window so far; a large number when the team
  // is fixed).
  std::int64_t steps_to_window_end() const;

  bool adapting() const { return adapt_; }
  int team() const { return policy_.team(); }
  int requested() const { return policy_.requested(); }
  const TeamWindow& last_window() const { return last_; }
  // Steps run at each team size (index: threads), for the run's summary.
  const std::vector<std::int64_t>& steps_by_team() const { return steps_by_team_; }

  // The run delay of the calling thread in seconds since the thread started; < 0 if unknown.
  static double thread_run_delay();
  // CPU seconds of every process on the machine but this one, since boot (a difference of two
  // readings is what counts); < 0 if unknown.
  static double others_cpu_seconds();

 private:
  // Summed over a team of `team` threads: run delay since each one's last reading.
  static double team_run_delay(int team);

  bool adapt_;
  double window_seconds_;
  TeamPolicy policy_;
  double window_start_ = -1, others_start_ = 0;
  std::int64_t window_steps_ = 0;  // steps since the window started
  double steps_per_second_ = 0;     // of the last window
  TeamWindow last_;
  std::vector<std::int64_t> steps_by_team_;
};

}  // namespace rheodrum
