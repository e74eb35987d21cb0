#pragma once
// The generic pair loop: owns the iteration over the neighbour list and the threading, and
// asks an evaluator for the force of each contact (HOOMD's PotentialPair pattern). Forces are
// written per pair, then gathered per particle in a fixed order: no atomics, and the same
// result for any number of threads.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "BlowUp.hpp"
#include "NeighbourList.hpp"
#include "ParticleData.hpp"
#include "ThreadRanges.hpp"

namespace rheodrum {

struct PairForceBuffers {
  std::vector<Vec3> force;       // on the first member
  std::vector<Vec3> n_cross_ft;  // n × f_t: torque on either member is -radius · this
};  // (no touching flag: a byte store per pair costs the vectorised loop a tenth of its speed)

// What a pair loop needs besides the particles and the list.
struct PairLoopInput {
  double radius;
  double overlap_limit;  // beyond it the run stops
};

// Raw views of the particle arrays, copied into a loop's locals, so that no store in it forces
// them to be reloaded (a requirement for the all-lanes loop to vectorise).
struct ParticleArrays {
  const double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz;
  explicit ParticleArrays(const ParticleData& pd)
      : x(pd.position.x.data()), y(pd.position.y.data()), z(pd.position.z.data()),
        vx(pd.velocity.x.data()), vy(pd.velocity.y.data()), vz(pd.velocity.z.data()),
        wx(pd.angular_velocity.x.data()), wy(pd.angular_velocity.y.data()), wz(pd.angular_velocity.z.data()) {}
};

// x_i - x_j, the minimum image along the periodic length lz.
inline Vec3 pair_separation(const ParticleArrays& p, double lz, std::size_t i, std::size_t j) {
  return {p.x[i] - p.x[j], p.y[i] - p.y[j], NeighbourList::min_image(p.z[i] - p.z[j], lz)};
}

// The kinematics the evaluator needs, from the separation d and its length r.
inline ContactKinematics pair_kinematics(const ParticleArrays& p, std::size_t i, std::size_t j, const Vec3& d,
                                         double r, double radius) {
  ContactKinematics c;
  c.n = (1.0 / r) * d;
  c.overlap = 2.0 * radius - r;
  const Vec3 v_i{p.vx[i], p.vy[i], p.vz[i]}, v_j{p.vx[j], p.vy[j], p.vz[j]};
  const Vec3 w_i{p.wx[i], p.wy[i], p.wz[i]}, w_j{p.wx[j], p.wy[j], p.wz[j]};
  c.v_rel = v_i - v_j - cross(radius * (w_i + w_j), c.n);
  return c;
}

// Pairs k0 .. k1 (those of particles in one thread's range), skipping the pairs that do not
// touch. Returns how many overlap beyond the limit.
template <class Evaluator>
std::int64_t pair_forces_skipping(const ParticleData& pd, NeighbourList& nl, const Evaluator& law,
                                  const PairLoopInput& in, std::int64_t k0, std::int64_t k1, PairForceBuffers& out) {
  const ParticleArrays p(pd);
  const double lz = nl.length_z();
  const auto& first = nl.first();
  const auto& partner = nl.partner();
  auto& springs = nl.springs();
  const double contact2 = 4.0 * in.radius * in.radius;
  std::int64_t beyond = 0;
  for (std::int64_t k = k0; k < k1; ++k) {
    const std::size_t i = first[k], j = partner[k];
    const Vec3 d = pair_separation(p, lz, i, j);
    const double r2 = dot(d, d);
    if (r2 >= contact2) {  // not touching: the contact, and its history, is over
      springs[k] = Vec3{};
      out.force[k] = Vec3{};
      out.n_cross_ft[k] = Vec3{};
      continue;
    }
    const ContactKinematics c = pair_kinematics(p, i, j, d, std::sqrt(r2), in.radius);
    beyond += c.overlap > in.overlap_limit;
    const ContactForce f = law.evaluate(c, springs[k]);
    out.force[k] = f.force;
    out.n_cross_ft[k] = cross(c.n, f.tangential);
  }
  return beyond;
}

// The all-lanes loop works in blocks of this many consecutive pairs, partial blocks through
// scratch copies: every pair is then computed by the same instructions whatever the thread
// ranges (a compiler's scalar remainder loop rounds differently from its vector body).
constexpr std::int64_t pair_block = 8;

// One block of pairs (the arrays point at its first pair), evaluated all alike: the law is
// applied to every listed pair and the result of those that do not touch replaced by zeros
// with selects. No branch, so the compiler runs 4 pairs per instruction. Only a third of the
// listed pairs touch, yet this is faster on SIMD hardware than skipping them (a branch that
// mispredicts); without SIMD it is slower.
template <class Evaluator>
__attribute__((always_inline)) inline std::int64_t pair_block_all_lanes(const ParticleArrays& p, double lz,
                                                                         const Evaluator& law, double radius,
                                                                         double limit, const std::uint32_t* first,
                                                                         const std::uint32_t* partner, Vec3* springs,
                                                                         Vec3* force, Vec3* n_cross_ft) {
  const double contact2 = 4.0 * radius * radius;
  std::int64_t beyond = 0;
#pragma GCC ivdep
  for (std::int64_t k = 0; k < pair_block; ++k) {
    const std::size_t i = first[k], j = partner[k];
    const Vec3 d = pair_separation(p, lz, i, j);
    const double r2 = dot(d, d);
    const bool touches = r2 < contact2;
    const ContactKinematics c = pair_kinematics(p, i, j, d, std::sqrt(r2), radius);
    beyond += touches & (c.overlap > limit);
    Vec3 spring = springs[k];
    const ContactForce f = law.evaluate(c, spring);
    springs[k] = select(touches, spring, Vec3{});
    force[k] = select(touches, f.force, Vec3{});
    n_cross_ft[k] = select(touches, cross(c.n, f.tangential), Vec3{});
  }
  return beyond;
}

// Pairs k0 .. k1 in whole blocks; a last, partial block goes through a full block of scratch
// copies (its spare lanes repeat its last pair), so it runs the same code.
template <class Evaluator>
__attribute__((always_inline)) inline std::int64_t pair_forces_all_lanes(const ParticleData& pd, NeighbourList& nl,
                                                                          const Evaluator& law, const PairLoopInput& in,
                                                                          std::int64_t k0, std::int64_t k1,
                                                                          PairForceBuffers& out) {
  const ParticleArrays p(pd);
  const Evaluator local_law = law;  // a copy that no store in the loop can alias either
  const double lz = nl.length_z();
  const std::uint32_t* first = nl.first().data();
  const std::uint32_t* partner = nl.partner().data();
  Vec3* springs = nl.springs().data();
  Vec3* force = out.force.data();
  Vec3* n_cross_ft = out.n_cross_ft.data();
  std::int64_t beyond = 0, k = k0;
  for (; k + pair_block <= k1; k += pair_block)
    beyond += pair_block_all_lanes(p, lz, local_law, in.radius, in.overlap_limit, first + k, partner + k, springs + k,
                                   force + k, n_cross_ft + k);
  if (k < k1) {
    std::uint32_t f[pair_block], j[pair_block];
    Vec3 s[pair_block], fo[pair_block], t[pair_block];
    for (std::int64_t l = 0; l < pair_block; ++l) {
      const std::int64_t m = std::min(k + l, k1 - 1);
      f[l] = first[m];
      j[l] = partner[m];
      s[l] = springs[m];
    }
    beyond += pair_block_all_lanes(p, lz, local_law, in.radius, in.overlap_limit, f, j, s, fo, t);
    for (std::int64_t l = 0; k + l < k1; ++l) {
      springs[k + l] = s[l];
      force[k + l] = fo[l];
      n_cross_ft[k + l] = t[l];
    }
  }
  return beyond;
}

#if defined(__x86_64__)
// The all-lanes loop compiled for x86-64-v3 (AVX2, FMA), chosen at run time where the CPU has
// it. Its results differ from the portable loop's in the last bits (fused multiply-adds); on
// one machine every run, at any thread count, takes the same loop.
template <class Evaluator>
__attribute__((target("arch=x86-64-v3"))) std::int64_t pair_forces_simd(const ParticleData& pd, NeighbourList& nl,
                                                                         const Evaluator& law, const PairLoopInput& in,
                                                                         std::int64_t k0, std::int64_t k1,
                                                                         PairForceBuffers& out) {
  return pair_forces_all_lanes(pd, nl, law, in, k0, k1, out);
}
inline bool cpu_has_simd_pair_loop() {
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}
#else
template <class Evaluator>
std::int64_t pair_forces_simd(const ParticleData& pd, NeighbourList& nl, const Evaluator& law,
                              const PairLoopInput& in, std::int64_t k0, std::int64_t k1, PairForceBuffers& out) {
  return pair_forces_skipping(pd, nl, law, in, k0, k1, out);
}
inline bool cpu_has_simd_pair_loop() { return false; }
#endif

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

template <class Evaluator>
Offence compute_pair_forces(const ParticleData& pd, NeighbourList& nl, const Evaluator& law, const PairLoopInput& in,
                            PairForceBuffers& out, ThreadRanges& ranges) {  // ranges: the caller rebalances
  const std::size_t npairs = nl.pair_count();
  out.force.resize(npairs);
  out.n_cross_ft.resize(npairs);
  const auto& start = nl.start();
  const bool simd = cpu_has_simd_pair_loop();
  Offence worst;

#pragma omp parallel
  {
    const double started = omp_get_wtime();
    const auto [begin, end] = ranges.range();
    const std::int64_t k0 = start[begin], k1 = start[end];
    const std::int64_t beyond = simd ? pair_forces_simd(pd, nl, law, in, k0, k1, out)
                                     : pair_forces_skipping(pd, nl, law, in, k0, k1, out);
    ranges.record(omp_get_wtime() - started);
    if (beyond > 0) {
      const Offence local = worst_pair_overlap(pd, nl, in.radius, in.overlap_limit, k0, k1);
#pragma omp critical(rheodrum_offence)
      worst.merge(local);
    }
  }
  return worst;
}

}  // namespace rheodrum
