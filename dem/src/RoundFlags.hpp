#pragma once
// Flags by which the threads of a team tell each other that a part of one round of a loop is
// done, without a barrier: a flag is marked with the round's number, so that none is ever reset
// (a reset would need a barrier of its own).
#include <atomic>
#include <cstdint>
#include <thread>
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

// The n-th wait of a spin loop that has long waited: after many, give the core away (more
// threads than cores: the one waited for may need it).
inline void spin_wait(std::uint32_t n) {
  if (n < (1u << 12)) {
    for (int k = 0; k < 16; ++k) cpu_relax();
  } else {
    std::this_thread::yield();
  }
}

}  // namespace rheodrum
