// ThreadRanges: every particle in exactly one thread's range, and the ranges move to where the
// measured times balance.
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "ThreadRanges.hpp"

namespace rheodrum {
namespace {

// One parallel region of `threads` threads: each records the cost of its range (cost[i] per
// particle); returns the ranges they worked on.
std::vector<std::pair<std::size_t, std::size_t>> step(ThreadRanges& r, const std::vector<double>& cost, int threads) {
  std::vector<std::pair<std::size_t, std::size_t>> got(static_cast<std::size_t>(threads));
  r.prepare(cost.size());
#pragma omp parallel num_threads(threads)
  {
    const auto [begin, end] = r.range();
    double busy = 0;
    for (std::size_t i = begin; i < end; ++i) busy += cost[i];
    got[static_cast<std::size_t>(omp_get_thread_num())] = {begin, end};
    r.record(busy);
  }
  r.rebalance();
  return got;
}

TEST(ThreadRanges, CoverEveryParticleOnceAndBalanceTheMeasuredCost) {
  const int threads = 2;
  omp_set_dynamic(0);
  omp_set_num_threads(threads);
  // The second half costs three times as much per particle: balanced, thread 0 takes
  // n/2 + n/6 = 2n/3 particles (cost n of the total 2n).
  const std::size_t n = 9000;
  std::vector<double> cost(n, 1.0);
  for (std::size_t i = n / 2; i < n; ++i) cost[i] = 3.0;
  ThreadRanges r;
  auto got = step(r, cost, threads);
  EXPECT_EQ(got[0].first, 0u);
  EXPECT_EQ(got[0].second, n / 2);  // equal halves to begin with
  for (int s = 0; s < 200; ++s) got = step(r, cost, threads);
  EXPECT_EQ(got[0].first, 0u);
  EXPECT_EQ(got[0].second, got[1].first);
  EXPECT_EQ(got[1].second, n);
  EXPECT_NEAR(static_cast<double>(got[0].second), 2.0 * n / 3.0, 0.01 * n);
  // A different number of particles starts again from equal halves.
  cost.resize(1000, 1.0);
  got = step(r, cost, threads);
  EXPECT_EQ(got[0].second, 500u);
  EXPECT_EQ(got[1].second, 1000u);
}

TEST(ThreadRanges, ComeBackToBalanceWithinBoundedStepsAfterAPerturbation) {
  // A thread slowed down (its core shared with another process) records longer times, and its
  // range shrinks; once the other process is gone the ranges must return to balance, within a
  // number of steps set by the eighth of the way moved per step: (7/8)^k of the offset is left
  // after k steps, under 1 % of n from any offset after 40.
  const int threads = 2;
  omp_set_dynamic(0);
  omp_set_num_threads(threads);
  const std::size_t n = 8000;
  const std::vector<double> even(n, 1.0);
  std::vector<double> slowed(n, 1.0);
  std::fill(slowed.begin() + n / 2, slowed.end(), 3.0);  // thread 1's half, while slowed
  ThreadRanges r;
  auto got = step(r, even, threads);
  for (int s = 0; s < 200; ++s) got = step(r, slowed, threads);
  ASSERT_LT(static_cast<double>(got[1].second - got[1].first), 0.42 * n) << "the perturbation moved the ranges";
  for (int s = 0; s < 40; ++s) got = step(r, even, threads);
  EXPECT_NEAR(static_cast<double>(got[0].second), 0.5 * n, 0.01 * n);
  // From the most lopsided ranges too.
  r.split_at({0, n - 1, n});
  for (int s = 0; s < 40; ++s) got = step(r, even, threads);
  EXPECT_NEAR(static_cast<double>(got[0].second), 0.5 * n, 0.01 * n);
}

}  // namespace
}  // namespace rheodrum
