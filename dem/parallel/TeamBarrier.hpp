#pragma once
// A barrier for the threads of one OpenMP team that spins before it sleeps. libgomp's barrier
// ends with a futex system call every time, slept on or not; this one costs only the cores'
// cache-line transfers, and nothing for a team of one (bench/README.md has the timings). A
// step waits at one (after the drift), two at the end of an advance. Here the last thread to
// arrive only stores a new generation; the others spin on it, and go
// to sleep (C++20 atomic wait, which costs the waker a system call) only after a spin far
// longer than the loops between two barriers are out of balance (a short one where there are
// more threads than cores, so that the others can run).
#include <atomic>
#include <cstdint>

#include <omp.h>

#include "RoundFlags.hpp"

namespace rheodrum {

class TeamBarrier {
 public:
  TeamBarrier() = default;
  // A copy is a new barrier, so that an owner (System) can be returned by value; no thread can
  // be waiting on a barrier that is being copied.
  TeamBarrier(const TeamBarrier&) {}
  TeamBarrier& operator=(const TeamBarrier&) { return *this; }

  // By every thread of the calling team; memory written before it by any of them is seen
  // after it by all.
  void wait() {
    const auto team = static_cast<std::uint32_t>(omp_get_num_threads());
    if (team == 1) return;
    // Read before arriving: the generation moves on only once every thread has arrived.
    const std::uint32_t generation = generation_.load(std::memory_order_relaxed);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == team) {
      arrived_.store(0, std::memory_order_relaxed);  // seen by all through the generation's release
      generation_.store(generation + 1, std::memory_order_release);
      generation_.notify_all();  // no system call unless a thread sleeps
      return;
    }
    const std::uint32_t limit = spin_limit(team);
    for (std::uint32_t spins = 0; generation_.load(std::memory_order_acquire) == generation;) {
      if (spins < limit) {
        ++spins;
        cpu_relax();
      } else {
        generation_.wait(generation, std::memory_order_acquire);
      }
    }
  }

 private:
  alignas(64) std::atomic<std::uint32_t> arrived_{0};
  alignas(64) std::atomic<std::uint32_t> generation_{0};
};

}  // namespace rheodrum
