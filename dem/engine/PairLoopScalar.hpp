#pragma once
// The reference pair loop, plain C++: each listed pair of one thread's range in turn, the
// evaluator called for those that touch. The SIMD loop (PairLoopSimd.hpp) is its fast form.
#include "PairBuffers.hpp"

namespace rheodrum {

// The pairs of particles i0 .. i1 (one thread's range; its contacts are piece `piece` of their
// chunks), skipping the pairs that do not touch. Returns how many overlap beyond the limit.
template <class Evaluator>
std::int64_t pair_forces_skipping(const ParticleData& pd, NeighbourList& nl, const Evaluator& law,
                                  const PairLoopInput& in, std::size_t i0, std::size_t i1, std::size_t piece,
                                  PairForceBuffers& out) {
  const ParticleArrays p(pd);
  const double lz = nl.length_z();
  const auto& first = nl.first();
  const auto& partner = nl.partner();
  const auto& start = nl.start();
  auto& springs = nl.springs();
  const double contact2 = 4.0 * in.radius * in.radius;
  std::int64_t beyond = 0;
  std::uint32_t n = start[i0];  // the next slot
  for_chunk_parts(nl, i0, i1, [&](std::size_t c, std::size_t from, std::size_t to) {
    out.contact_begin[c * out.pieces + piece] = n;
    for (std::uint32_t k = start[from]; k < start[to]; ++k) {
      const std::size_t i = first[k], j = partner[k];
      const Vec3 d = pair_separation(p, lz, i, j);
      const double r2 = dot(d, d);
      if (r2 >= contact2) {  // not touching: the contact, and its history, is over
        springs[k] = Vec3{};
        continue;
      }
      const ContactKinematics ck = pair_kinematics(p, i, j, d, std::sqrt(r2), in.radius);
      beyond += ck.overlap > in.overlap_limit;
      const ContactForce f = law.evaluate(ck, springs[k]);
      out.pair[n] = k;
      out.force[n] = f.force;
      out.torque[n] = cross(-in.radius * ck.n, f.tangential);
      ++n;
    }
    out.contact_end[c * out.pieces + piece] = n;
  });
  return beyond;
}

}  // namespace rheodrum
