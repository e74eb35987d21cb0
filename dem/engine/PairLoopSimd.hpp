#pragma once
// The pair loop in SIMD blocks (x86-64-v3, chosen at run time; elsewhere the scalar loop).
#include "PairBuffers.hpp"
#include "PairLoopScalar.hpp"
#include "Simd.hpp"

namespace rheodrum {

#if defined(__x86_64__)
// The SIMD loop, compiled for x86-64-v3 (Simd.hpp) and chosen at run time where the CPU has
// it. It works in blocks of this many pairs (or contacts), a partial block through scratch
// copies, and each block through one function that is never inlined: every pair is then
// computed by the same instructions whatever the thread ranges (a compiler's scalar remainder
// loop rounds differently from its vector body, and an inlined copy for scratch arrays may be
// vectorised differently again).
constexpr std::int64_t pair_block = 8;

// Which pairs of one block touch (1) or not (0); the springs of those that do not are zeroed.
// All lanes alike, so it vectorises.
RHEODRUM_SIMD __attribute__((noinline)) inline void touching_in_block(const ParticleArrays p, double lz,
                                                                      double contact2, const std::uint32_t* first,
                                                                      const std::uint32_t* partner, Vec3* springs,
                                                                      std::uint32_t* touches) {
#pragma GCC ivdep
  for (std::int64_t k = 0; k < pair_block; ++k) {
    const Vec3 d = pair_separation(p, lz, first[k], partner[k]);
    const bool t = dot(d, d) < contact2;
    touches[k] = t;
    springs[k] = select(t, springs[k], Vec3{});
  }
}

// Appends the touching pairs among k0 .. k1 to pair[n ..] (the counting is a select, not a branch).
RHEODRUM_SIMD inline void pack_touching(const ParticleArrays& p, double lz, double contact2,
                                        const std::uint32_t* first, const std::uint32_t* partner, Vec3* springs,
                                        std::int64_t k0, std::int64_t k1, std::uint32_t* pair, std::int64_t& n) {
  std::uint32_t touches[pair_block];
  const auto append = [&](std::int64_t k, std::int64_t count) {
    for (std::int64_t l = 0; l < count; ++l) {
      pair[n] = static_cast<std::uint32_t>(k + l);
      n += touches[l];
    }
  };
  std::int64_t k = k0;
  for (; k + pair_block <= k1; k += pair_block) {
    touching_in_block(p, lz, contact2, first + k, partner + k, springs + k, touches);
    append(k, pair_block);
  }
  if (k < k1) {  // the last, partial block: its spare lanes repeat its last pair
    std::uint32_t f[pair_block], j[pair_block];
    Vec3 s[pair_block];
    for (std::int64_t l = 0; l < pair_block; ++l) {
      const std::int64_t m = std::min(k + l, k1 - 1);
      f[l] = first[m];
      j[l] = partner[m];
      s[l] = springs[m];
    }
    touching_in_block(p, lz, contact2, f, j, s, touches);
    for (std::int64_t l = 0; k + l < k1; ++l) springs[k + l] = s[l];
    append(k, k1 - k);
  }
}

// The law for one block of contacts (pair: their pairs), every lane alike, so that the compiler
// runs 4 contacts per instruction; spring, force and torque written to the block's slots.
template <class Evaluator>
RHEODRUM_SIMD __attribute__((noinline)) std::int64_t contacts_in_block(
    const ParticleArrays p, double lz, const Evaluator law, double radius, double limit, const std::uint32_t* first,
    const std::uint32_t* partner, const Vec3* springs, const std::uint32_t* pair, Vec3* spring, Vec3* force,
    Vec3* torque) {
  std::int64_t beyond = 0;
#pragma GCC ivdep
  for (std::int64_t m = 0; m < pair_block; ++m) {
    const std::uint32_t k = pair[m];
    const std::size_t i = first[k], j = partner[k];
    const Vec3 d = pair_separation(p, lz, i, j);
    const ContactKinematics c = pair_kinematics(p, i, j, d, std::sqrt(dot(d, d)), radius);
    beyond += c.overlap > limit;
    Vec3 s = springs[k];
    const ContactForce f = law.evaluate(c, s);
    const Vec3 t = cross(-radius * c.n, f.tangential);
    // Stored component by component: a whole-struct store does not vectorise.
    spring[m] = Vec3{s.x, s.y, s.z};
    force[m] = Vec3{f.force.x, f.force.y, f.force.z};
    torque[m] = Vec3{t.x, t.y, t.z};
  }
  return beyond;
}

// The pairs of particles i0 .. i1 (as the skipping loop's): first which touch (about a third),
// packed in pair order into the slots from the first pair on; then the law over those alone,
// in blocks, so that the law is evaluated on touching pairs only (bench/README.md has what
// evaluating every listed pair with selects cost). The springs go back to their pairs at the end. Its results differ from the skipping loop's
// in the last bits (fused multiply-adds); on one machine every run, at any thread count,
// takes the same loop.
template <class Evaluator>
RHEODRUM_SIMD std::int64_t pair_forces_simd(const ParticleData& pd, NeighbourList& nl, const Evaluator& law,
                                            const PairLoopInput& in, std::size_t i0, std::size_t i1,
                                            std::size_t piece, PairForceBuffers& out) {
  const ParticleArrays p(pd);
  const Evaluator local_law = law;  // a copy that no store in the loops can alias
  const double lz = nl.length_z();
  const double contact2 = 4.0 * in.radius * in.radius;
  const std::uint32_t* first = nl.first().data();
  const std::uint32_t* partner = nl.partner().data();
  const std::uint32_t* start = nl.start().data();
  Vec3* springs = nl.springs().data();
  const std::int64_t base = start[i0];
  std::uint32_t* pair = out.pair.data() + base;

  std::int64_t n = 0;  // contacts so far
  for_chunk_parts(nl, i0, i1, [&](std::size_t c, std::size_t from, std::size_t to) {
    out.contact_begin[c * out.pieces + piece] = static_cast<std::uint32_t>(base + n);
    pack_touching(p, lz, contact2, first, partner, springs, start[from], start[to], pair, n);
    out.contact_end[c * out.pieces + piece] = static_cast<std::uint32_t>(base + n);
  });

  Vec3* spring = out.spring.data() + base;
  Vec3* force = out.force.data() + base;
  Vec3* torque = out.torque.data() + base;
  std::int64_t beyond = 0, m = 0;
  for (; m + pair_block <= n; m += pair_block)
    beyond += contacts_in_block(p, lz, local_law, in.radius, in.overlap_limit, first, partner, springs, pair + m,
                                spring + m, force + m, torque + m);
  if (m < n) {  // the last, partial block: its spare lanes repeat the last contact
    std::uint32_t c[pair_block];
    Vec3 s[pair_block], f[pair_block], t[pair_block];
    for (std::int64_t l = 0; l < pair_block; ++l) c[l] = pair[std::min(m + l, n - 1)];
    beyond += contacts_in_block(p, lz, local_law, in.radius, in.overlap_limit, first, partner, springs, c, s, f, t);
    for (std::int64_t l = 0; m + l < n; ++l) {
      spring[m + l] = s[l];
      force[m + l] = f[l];
      torque[m + l] = t[l];
    }
  }
  for (std::int64_t c = 0; c < n; ++c) springs[pair[c]] = spring[c];
  return beyond;
}

#else
template <class Evaluator>
std::int64_t pair_forces_simd(const ParticleData& pd, NeighbourList& nl, const Evaluator& law,
                              const PairLoopInput& in, std::size_t i0, std::size_t i1, std::size_t piece,
                              PairForceBuffers& out) {
  return pair_forces_skipping(pd, nl, law, in, i0, i1, piece, out);
}
#endif

}  // namespace rheodrum
