#pragma once
// The engine's vectorised loops are compiled twice: for generic x86-64 and, in functions marked
// RHEODRUM_SIMD, for x86-64-v3 (AVX2, FMA, BMI...). Which runs is chosen at run time, once, by
// the whole x86-64-v3 level: the compiler may use any instruction of it in those functions.
#if defined(__x86_64__)
#define RHEODRUM_SIMD __attribute__((target("arch=x86-64-v3")))
#else
#define RHEODRUM_SIMD
#endif

namespace rheodrum {

// True where the RHEODRUM_SIMD versions can run (never off x86-64, where there are none).
inline bool cpu_has_simd() {
#if defined(__x86_64__)
  static const bool has = __builtin_cpu_supports("x86-64-v3");
  return has;
#else
  return false;
#endif
}

}  // namespace rheodrum
