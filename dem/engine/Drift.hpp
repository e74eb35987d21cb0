#pragma once
// The first half kick and the drift of velocity Verlet (after, where the previous step left it
// for this pass, that step's second half kick), with the checks that follow a drift:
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
  // Where the previous step's second half kick is still to do: the contact forces and torques
  // per particle (the pair loop's sums) and the weight, whose sum is the force. Otherwise null,
  // and the first half kick uses the particle data's force and torque.
  const Vec3* pending_force = nullptr;
  const Vec3* pending_torque = nullptr;
  Vec3 weight{};
};

struct DriftCounts {
  std::int64_t beyond_half_skin = 0;  // particles that moved more than skin/2 from the reference
  std::int64_t non_finite = 0;        // particles with a non-finite position or velocity
};

// Particles begin .. end.
DriftCounts kick_and_drift(ParticleData& pd, const VecArray& reference, const DriftInput& in, std::size_t begin,
                           std::size_t end);

}  // namespace rheodrum
