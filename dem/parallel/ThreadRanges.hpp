#pragma once
// Contiguous particle ranges, one per thread, moved step by step towards equal measured time.
// Static halves by particle count leave one thread idle at the end of each force loop: in the
// skipping pair loop a bead's cost depends on where it is (flowing layer, resting bed, the
// surface's loose beads), not on its number of listed pairs; the loops over every bead (the
// drift; the gather, which ends an advance) cost the same per bead. So the System keeps one
// set of ranges for the pair loop and one for those, each balanced on the loops that use it.
// Not dynamic chunks: they would balance too, but lose the cache affinity of loops that find
// their particles where the last loop left them (bench/README.md has the measurements). Which
// thread does which particle never changes a result: each pair is computed on its own and
// each particle sums its forces in a fixed order.
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include <omp.h>

namespace rheodrum {

class ThreadRanges {
 public:
  // Outside a parallel region, before the loops of a step: equal ranges when the number of
  // particles or of threads changed.
  void prepare(std::size_t n) {
    const auto threads = static_cast<std::size_t>(omp_get_max_threads());
    if (bounds_.size() == threads + 1 && bounds_.back() == n) return;
    bounds_.resize(threads + 1);
    for (std::size_t t = 0; t <= threads; ++t) bounds_[t] = n * t / threads;
    busy_.assign(threads, 0.0);
  }

  // Outside a parallel region: ranges fixed by hand, bounds[t] .. bounds[t + 1] for thread t
  // (for a test that needs ranges to end at given particles); rebalance() moves them on.
  void split_at(std::vector<std::size_t> bounds) {
    bounds_ = std::move(bounds);
    busy_.assign(bounds_.size() - 1, 0.0);
  }

  // Inside a parallel region: the calling thread's range. A team other than the one prepared
  // for (nested, or fewer threads) has thread 0 do everything.
  std::pair<std::size_t, std::size_t> range() const { return range_of(static_cast<std::size_t>(omp_get_thread_num())); }
  // Inside a parallel region: the range of thread t of the calling team.
  std::pair<std::size_t, std::size_t> range_of(std::size_t t) const {
    if (full_team()) return {bounds_[t], bounds_[t + 1]};
    return t == 0 ? std::pair{bounds_.front(), bounds_.back()} : std::pair{bounds_.back(), bounds_.back()};
  }
  // Inside a region: the seconds the calling thread spent on its range, added up over the
  // loops that share these ranges until the next rebalance().
  void record(double seconds) {
    if (full_team()) busy_[static_cast<std::size_t>(omp_get_thread_num())] += seconds;
  }

  // Outside the regions, after them: move the bounds an eighth of the way (timings are noisy)
  // to where the measured cost per particle of each range would give every thread the same
  // time; the recorded times start again from zero.
  void rebalance() {
    const std::size_t threads = busy_.size();
    double total = 0;
    for (double b : busy_) total += b;
    if (threads >= 2 && total > 0) move_bounds(total);
    std::fill(busy_.begin(), busy_.end(), 0.0);
  }

 private:
  void move_bounds(double total) {
    const std::size_t threads = busy_.size();
    target_ = bounds_;
    std::size_t t = 0;
    double before = 0;  // measured time of the ranges before t
    for (std::size_t k = 1; k < threads; ++k) {
      const double want = total * static_cast<double>(k) / static_cast<double>(threads);
      while (t + 1 < threads && before + busy_[t] < want) before += busy_[t++];
      const double width = static_cast<double>(bounds_[t + 1] - bounds_[t]);
      const double share = busy_[t] > 0 ? (want - before) / busy_[t] : 0.5;
      target_[k] = bounds_[t] + static_cast<std::size_t>(std::clamp(share, 0.0, 1.0) * width);
    }
    for (std::size_t k = 1; k < threads; ++k)
      bounds_[k] = std::clamp((7 * bounds_[k] + target_[k]) / 8, bounds_[k - 1], bounds_.back());
  }

  bool full_team() const { return static_cast<std::size_t>(omp_get_num_threads()) == busy_.size(); }

  std::vector<std::size_t> bounds_;
  std::vector<double> busy_;         // seconds of each thread since the last rebalance()
  std::vector<std::size_t> target_;  // scratch of rebalance(), kept: no allocation per step
};

}  // namespace rheodrum
