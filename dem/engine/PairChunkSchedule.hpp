#pragma once
// The order in which a team adds its chunks' contact forces to the particles: the flags that
// tell a thread when it may push a chunk, the push itself, and the overlap check.
#include "PairBuffers.hpp"
#include "ThreadRanges.hpp"

namespace rheodrum {

// Adds the forces of chunk c's contacts to both members: force on the first, its opposite on
// the second, the torque on both.
inline void add_chunk_forces(const NeighbourList& nl, std::size_t c, PairForceBuffers& out) {
  const std::uint32_t* first = nl.first().data();
  const std::uint32_t* partner = nl.partner().data();
  Vec3* f = out.particle_force.data();
  Vec3* t = out.particle_torque.data();
  out.for_contacts_of(c, [&](std::uint32_t m) {
    const std::uint32_t k = out.pair[m], i = first[k], j = partner[k];
    f[i] += out.force[m];
    f[j] -= out.force[m];
    t[i] += out.torque[m];
    t[j] += out.torque[m];
  });
}

// The worst overlap among pairs k0 .. k1, looked for only once a loop has counted one.
inline Offence worst_pair_overlap(const ParticleData& pd, const NeighbourList& nl, double radius, double limit,
                                  std::int64_t k0, std::int64_t k1) {
  Offence worst;
  for (std::int64_t k = k0; k < k1; ++k) {
    const std::size_t i = nl.first()[k], j = nl.partner()[k];
    const double overlap = 2.0 * radius - norm(pair_separation(ParticleArrays(pd), nl.length_z(), i, j));
    if (overlap > limit) worst.consider(overlap, static_cast<std::int64_t>(i), static_cast<std::int64_t>(j));
  }
  return worst;
}

// Whether thread t (of `threads`) may add chunk c's contact forces now: every piece of its
// contacts computed (by t and the threads after it whose ranges reach into the chunk), the
// sums of the later chunks it adds to zeroed (by their threads), and each chunk of a lower
// colour that adds to particles of its own already added (so that each particle's sum runs
// in colour order, whichever thread gets there first).
inline bool chunk_may_be_pushed(const NeighbourList& nl, const ThreadRanges& ranges, PairForceBuffers& out,
                                std::size_t c, std::size_t t, std::size_t threads, std::size_t own_end) {
  constexpr std::size_t colours = NeighbourList::chunk_colours;
  const auto& chunk = nl.chunk_start();
  const std::size_t count = nl.chunk_count(), r = out.round;
  for (std::size_t u = t + 1; u < threads; ++u) {
    const auto [b, e] = ranges.range_of(u);
    if (b >= chunk[c + 1]) break;
    if (b < e && !is_done(out.thread_done[u], r)) return false;
  }
  const std::size_t reach = std::min(c + colours, count);  // a chunk's pairs reach colours - 1 chunks on
  for (std::size_t k = own_end; k < reach; ++k)
    if (!is_done(out.chunk_ready[k], r)) return false;
  for (std::size_t k = c >= colours - 1 ? c - (colours - 1) : 0; k < reach; ++k)
    if (k % colours < c % colours && !is_done(out.chunk_pushed[k], r)) return false;
  return true;
}

}  // namespace rheodrum
