// TeamPolicy: a team that waits for cores other processes hold gives threads up and tries them
// again, ever less often while the cores stay shared; TeamGovernor: the kernel's run delay, read
// per thread, and the other processes' CPU time tell a team beside busy processes from one with
// cores of its own.
#include <gtest/gtest.h>
#include <omp.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <vector>

#include "TeamGovernor.hpp"
#include "TeamPolicy.hpp"

namespace rheodrum {
namespace {

constexpr double window = 0.25;
const TeamWindow free_cores{window, 0.0};
// A window in which the team waited `cores` cores' worth for a core while other processes ran
// on `others` cores.
TeamWindow waited(double cores, double others = 1.0) { return {window, cores * window, others * window}; }

// A smaller team beside a lasting competitor: its threads have cores, the other process runs on
// the one they gave up.
const TeamWindow others_elsewhere{window, 0.0, window};

// Windows until the policy next tries a larger team (or `limit` windows), the competitor lasting.
int windows_to_next_try(TeamPolicy& p, int limit = 1000) {
  for (int k = 1; k <= limit; ++k) {
    p.decide(others_elsewhere);
    if (p.probing()) return k;
  }
  return -1;
}

TEST(TeamPolicy, KeepsTheTeamWhileEachThreadHasACore) {
  TeamPolicy p(4);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(p.decide(waited(0.05)), 4);
  EXPECT_FALSE(p.probing());
}

TEST(TeamPolicy, KeepsTheTeamWhenItsThreadsWaitOnlyForEachOther) {
  // Waits with no other process running: the kernel put two of the team's threads on one core
  // for a while; fewer threads would not help.
  TeamPolicy p(2);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(p.decide(waited(0.44, 0.02)), 2);
}

// The team after `patience` windows like w.
int after_patience(TeamPolicy& p, const TeamWindow& w) {
  for (int k = 1; k < TeamPolicy::patience; ++k) p.decide(w);
  return p.decide(w);
}

TEST(TeamPolicy, GivesUpAThreadPerCoreOfWaitingDownToOne) {
  TeamPolicy two(2);
  EXPECT_EQ(after_patience(two, waited(0.67)), 1);  // 2 threads beside 1 busy process on 2 cores
  EXPECT_EQ(after_patience(two, waited(0.9)), 1);   // never below one
  TeamPolicy sixteen(16);
  EXPECT_EQ(after_patience(sixteen, waited(3.2, 4.0)), 13);  // 16 beside 4 busy processes on 16 cores
  EXPECT_EQ(after_patience(sixteen, waited(0.8, 4.0)), 12);
  EXPECT_EQ(after_patience(sixteen, waited(3.2, 1.0)), 11);  // no more threads than the others' cores
  TeamPolicy one(1);
  EXPECT_EQ(after_patience(one, waited(1.0)), 1);
}

TEST(TeamPolicy, AShortCompetitorIsWaitedOut) {
  TeamPolicy p(2);
  for (int k = 0; k < 50; ++k) {
    for (int w = 1; w < TeamPolicy::patience; ++w) EXPECT_EQ(p.decide(waited(0.67)), 2);
    EXPECT_EQ(p.decide(free_cores), 2);
  }
}

TEST(TeamPolicy, TriesAgainEverLessOftenWhileTheCoresStayShared) {
  TeamPolicy p(2);
  after_patience(p, waited(0.67));
  int every = windows_to_next_try(p);
  EXPECT_EQ(every, static_cast<int>(TeamPolicy::first_probe / window));
  EXPECT_EQ(p.team(), 2);
  for (int failed = 0; failed < 8; ++failed) {
    EXPECT_EQ(p.decide(waited(0.67)), 1) << "a try that waits goes back";
    const int next = windows_to_next_try(p);
    EXPECT_EQ(next, std::min(2 * every, static_cast<int>(TeamPolicy::last_probe / window)));
    every = next;
  }
  // A try that finds the cores free keeps the team, and it stays.
  EXPECT_EQ(p.decide(free_cores), 2);
  EXPECT_FALSE(p.probing());
  EXPECT_EQ(p.settled(), 2);
  for (int k = 0; k < 500; ++k) EXPECT_EQ(p.decide(free_cores), 2);
}

TEST(TeamPolicy, TriesAtOnceWhenTheOtherProcessesAreGone) {
  TeamPolicy p(2);
  after_patience(p, waited(0.67));
  ASSERT_EQ(p.team(), 1);
  EXPECT_EQ(p.decide(free_cores), 2);
  EXPECT_TRUE(p.probing());
  EXPECT_EQ(p.decide(free_cores), 2);
  EXPECT_EQ(p.settled(), 2);
}

TEST(TeamPolicy, ClimbsBackOneThreadAtATime) {
  TeamPolicy p(8);
  after_patience(p, waited(4.0, 4.0));
  ASSERT_EQ(p.team(), 4);
  int windows = 0;
  while (p.settled() < 8 && windows < 1000) {
    p.decide(others_elsewhere);
    ++windows;
    EXPECT_LE(p.team(), p.settled() + 1);
  }
  EXPECT_EQ(p.settled(), 8);
  // first_probe / window windows per thread regained, one more each for the try itself
  EXPECT_EQ(windows, 4 * (static_cast<int>(TeamPolicy::first_probe / window) + 1));
}

// Busy processes, one per core, until end(): beside them a team of two waits for cores whatever
// the machine's size.
struct Competitors {
  std::vector<pid_t> pids;
  Competitors() {
    for (int k = 0; k < omp_get_num_procs(); ++k) {
      const pid_t pid = fork();
      if (pid == 0) {
        alarm(120);  // bounded, whatever becomes of the test
        for (;;) asm volatile("");
      }
      if (pid > 0) pids.push_back(pid);
    }
  }
  ~Competitors() { end(); }
  void end() {
    for (const pid_t pid : pids) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
    pids.clear();
  }
};

// Steps of a team: each thread of the current team spins for 1 ms, then all meet (as the
// engine's threads do at its barriers).
void team_steps(double seconds) {
  const double until = omp_get_wtime() + seconds;
  while (omp_get_wtime() < until) {
#pragma omp parallel
    {
      const double t = omp_get_wtime() + 1e-3;
      while (omp_get_wtime() < t) {
      }
    }
  }
}

// Team steps under g for at most `seconds`, until a measured window leaves the team at
// `until_team`; the team then.
int run_until(TeamGovernor& g, double seconds, int until_team) {
  const double until = omp_get_wtime() + seconds;
  g.after_steps(0);
  while (omp_get_wtime() < until && (g.team() != until_team || g.last_window().wall_seconds == 0)) {
    team_steps(0.05);
    g.after_steps(1);
  }
  return g.team();
}

// A team of two on a kernel that reports the waits; the caller's team back afterwards.
class TeamOfTwo : public ::testing::Test {
 protected:
  void SetUp() override {
    if (TeamGovernor::thread_run_delay() < 0 || TeamGovernor::others_cpu_seconds() < 0)
      GTEST_SKIP() << "no /proc/thread-self/schedstat or /proc/stat here";
    omp_set_dynamic(0);
    omp_set_num_threads(2);
  }
  void TearDown() override { omp_set_num_threads(was_); }
  const int was_ = omp_get_max_threads();
};

TEST_F(TeamOfTwo, GivesUpAThreadBesideBusyProcessesAndTakesItBackWhenTheyEnd) {
  TeamGovernor g(true, window);
  ASSERT_TRUE(g.adapting());
  const auto run_for = [&](double seconds, int until_team) { return run_until(g, seconds, until_team); };
  {
    Competitors busy;
    EXPECT_EQ(run_for(10.0, 1), 1) << "the team waited " << g.last_window().waited_seconds << " s of "
                                   << g.last_window().wall_seconds << " s, others ran "
                                   << g.last_window().others_seconds << " s, and it kept its threads";
    busy.end();
  }
  EXPECT_EQ(run_for(3 * TeamPolicy::last_probe, 2), 2) << "the team did not come back to 2 threads";
}

TEST_F(TeamOfTwo, ARunEndsWithTheTeamItWasGiven) {
  // A sweep runs its speeds one after another in one process: each must start with every
  // thread, whatever the last one gave up.
  {
    TeamGovernor g(true, window);
    Competitors busy;
    run_until(g, 10.0, 1);
    ASSERT_EQ(omp_get_max_threads(), 1) << "the test needs a team that gave up a thread";
  }
  EXPECT_EQ(omp_get_max_threads(), 2);
}

TEST(TeamGovernor, AFixedTeamStaysWhateverHappens) {
  const int was = omp_get_max_threads();
  omp_set_num_threads(2);
  TeamGovernor g(false, window);
  EXPECT_FALSE(g.adapting());
  Competitors busy;
  for (int k = 0; k < 20; ++k) {
    team_steps(0.05);
    EXPECT_FALSE(g.after_steps(1));
  }
  EXPECT_EQ(g.team(), 2);
  EXPECT_EQ(omp_get_max_threads(), 2);
  omp_set_num_threads(was);
}

}  // namespace
}  // namespace rheodrum
