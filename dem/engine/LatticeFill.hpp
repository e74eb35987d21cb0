#pragma once
// Initial state of a fresh run: beads on an evenly spaced lattice in the lower part of the drum,
// with seeded random velocities (SPEC §2), ready to settle.
#include <cstdint>

#include "ParticleData.hpp"

namespace rheodrum {

// Portable, seeded generator (splitmix64): the same stream on every platform and library.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)

 private:
  std::uint64_t s_;
};

struct FillParameters {
  std::int64_t count;
  double bead_diameter, drum_radius, length_z;
  double speed;  // each velocity component uniform in [-speed, speed]
  std::uint64_t seed;
};

// Throws std::invalid_argument when the lattice cannot hold `count` beads.
void lattice_fill(const FillParameters& p, ParticleData& pd);

}  // namespace rheodrum
