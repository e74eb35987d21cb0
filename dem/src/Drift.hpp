#pragma once
// The first half kick and the drift of velocity Verlet, with the checks that follow a drift:
// did a particle move more than half the skin since the list was built, and is everything
// still finite. Vectorised for x86-64-v3 where the CPU has it (Simd.hpp), with the same bits
// as the portable loop: Drift.cpp is compiled without contracted multiply-adds, so that a
// vector lane and a scalar remainder round every operation alike.
#include <cstddef>
#include <cstdint>

#include "ParticleData.hpp"

namespace rheodrum {

struct DriftInput {
  double dt, half_dt_m, half_dt_I;  // step; half step over mass and over moment of inertia
  double length_z;                  // periodic length
  double half_skin2;                // (skin/2)²: a displacement beyond it calls for a rebuild
};

struct DriftCounts {
  std::int64_t beyond_half_skin = 0;  // particles that moved more than skin/2 from the reference
  std::int64_t non_finite = 0;        // particles with a non-finite position or velocity
};

// Particles begin .. end.
DriftCounts kick_and_drift(ParticleData& pd, const VecArray& reference, const DriftInput& in, std::size_t begin,
                           std::size_t end);

}  // namespace rheodrum
