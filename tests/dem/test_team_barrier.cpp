// TeamBarrier: no thread passes before every thread of its team has arrived, and what each
// wrote before it is seen by all after it, also with more threads than cores (where the
// waiting threads must go to sleep for the others to run).
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "TeamBarrier.hpp"

namespace rheodrum {
namespace {

// Each round, every thread writes the round into its own slot, waits, and checks that every
// slot holds the round; a second wait keeps the next round's writes from racing the checks.
int rounds_seen_out_of_step(int threads, int rounds) {
  TeamBarrier barrier;
  std::vector<int> slot(static_cast<std::size_t>(threads), -1);
  int wrong = 0;
#pragma omp parallel num_threads(threads) reduction(+ : wrong)
  {
    const int me = omp_get_thread_num();
    const int team = omp_get_num_threads();
    for (int r = 0; r < rounds; ++r) {
      // An uneven load, different for each thread and round, so that arrivals change order.
      volatile double sink = 0;
      for (int k = 0; k < ((me + r) % team) * 200; ++k) sink = sink + k;
      slot[static_cast<std::size_t>(me)] = r;
      barrier.wait();
      for (int t = 0; t < team; ++t) wrong += slot[static_cast<std::size_t>(t)] != r;
      barrier.wait();
    }
  }
  return wrong;
}

TEST(TeamBarrier, HoldsEveryThreadUntilAllArrive) {
  omp_set_dynamic(0);
  for (int threads : {1, 2, 3, 5}) EXPECT_EQ(rounds_seen_out_of_step(threads, 2000), 0) << threads << " threads";
}

}  // namespace
}  // namespace rheodrum
