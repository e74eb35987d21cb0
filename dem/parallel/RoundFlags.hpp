#pragma once
// Flags by which the threads of a team tell each other that a part of one round of a loop is
// done, without a barrier: a flag is marked with the round's number, so that none is ever reset
// (a reset would need a barrier of its own).
#include <atomic>
#include <cstdint>
#include <thread>

#include <omp.h>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace rheodrum {

// What was written before the mark is seen by a thread that then finds it done.
inline void mark_done(std::uint64_t& flag, std::uint64_t round) {
  std::atomic_ref<std::uint64_t>(flag).store(round, std::memory_order_release);
}
inline bool is_done(std::uint64_t& flag, std::uint64_t round) {
  return std::atomic_ref<std::uint64_t>(flag).load(std::memory_order_acquire) == round;
}

// One short wait in a spin loop (it tells the core, and its sibling thread, that this one spins).
inline void cpu_relax() {
#if defined(__x86_64__)
  _mm_pause();
#endif
}

// How many cpu_relax() a thread of a team of `team` spends waiting for another before it gives
// its core away: about 0.1–1 ms where each thread has a core (far longer than the loops are
// out of balance), a few where there are more threads than cores (the one waited for may need
// the core). The number of cores is asked once: omp_get_num_procs() is a system call, and a
// waiting thread that makes it notices its release that much later (bench/README.md).
inline std::uint32_t spin_limit(std::uint32_t team) {
  static const auto cores = static_cast<std::uint32_t>(omp_get_num_procs());
  return team <= cores ? 1u << 14 : 64;
}

// The n-th wait of a loop that polls flags between waits: 16 pauses (polling the other
// threads' cache lines less often slows their writes less) while 16 n < limit (spin_limit),
// then the core given away.
inline void spin_wait(std::uint32_t n, std::uint32_t limit) {
  constexpr std::uint32_t burst = 16;
  if (n < limit / burst) {
    for (std::uint32_t k = 0; k < burst; ++k) cpu_relax();
  } else {
    std::this_thread::yield();
  }
}

}  // namespace rheodrum
