#pragma once
// The generic pair loop: owns the iteration over the neighbour list and the threading, and
// asks an evaluator for the force of each contact (HOOMD's PotentialPair pattern). The
// contacts of each chunk of the list are packed, then their forces added to both members, each
// chunk after the chunks of lower colour it shares particles with (NeighbourList.hpp), which
// flags tell: no atomics, no barriers, and each particle sums its forces in a fixed order, the
// same for any number of threads.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "BlowUp.hpp"
#include "NeighbourList.hpp"
#include "ParticleData.hpp"
#include "RoundFlags.hpp"
#include "Simd.hpp"
#include "ThreadRanges.hpp"

namespace rheodrum {

// The loops' results. The contacts (touching pairs) of one thread's range of particles are
// packed into the slots from the range's first pair on, in pair order. A chunk's contacts are
// pieces, one per thread range that holds some of its particles (a range need not end where a
// chunk does): piece t of chunk c is the slots contact_begin[c * pieces + t] .. contact_end[..].
// The sums per particle come after, then the flags by which the threads of a loop wait for
// each other's parts of it (RoundFlags.hpp).
struct PairForceBuffers {
  std::vector<std::uint32_t> pair;  // per slot: the contact's pair
  std::vector<Vec3> force;          // per slot: on the first member
  std::vector<Vec3> torque;         // per slot: on either member, -radius n × f_t
  std::vector<Vec3> spring;         // per slot: the SIMD loop's scratch
  std::size_t pieces = 1;           // per chunk: the most threads
  std::vector<std::uint32_t> contact_begin, contact_end;  // per chunk and piece, all empty until a loop writes them
  std::vector<Vec3> particle_force, particle_torque;  // per particle: the sums over its contacts
  std::uint64_t round = 0;                           // the loop's, one more for each
  std::vector<std::uint64_t> chunk_ready;            // per chunk: its particles' sums zeroed, wall forces in
  std::vector<std::uint64_t> chunk_pushed;           // per chunk: its contacts' forces added
  std::vector<std::uint64_t> thread_done;            // per thread: the contacts of its range computed

  // Before each loop over nl (outside its parallel region): sizes, empty pieces, a new round.
  void prepare(const NeighbourList& nl, std::size_t particles, std::size_t threads) {
    const std::size_t pairs = nl.pair_count(), chunks = nl.chunk_count();
    ++round;
    chunk_ready.resize(std::max(chunk_ready.size(), chunks));  // flags of older rounds are never equal to this one
    chunk_pushed.resize(std::max(chunk_pushed.size(), chunks));
    thread_done.resize(std::max(thread_done.size(), threads));
    pair.resize(pairs);
    force.resize(pairs);
    torque.resize(pairs);
    spring.resize(pairs);
    pieces = threads;
    contact_begin.assign(chunks * pieces, 0);
    contact_end.assign(chunks * pieces, 0);
    particle_force.resize(particles);
    particle_torque.resize(particles);
  }
  // f(m) for each contact m of chunk c, in pair order.
  template <class F>
  void for_contacts_of(std::size_t c, F&& f) const {
    for (std::size_t t = c * pieces; t < (c + 1) * pieces; ++t)
      for (std::uint32_t m = contact_begin[t]; m < contact_end[t]; ++m) f(m);
  }
};

// f(c, from, to) for each chunk c that holds particles of i0 .. i1, with its part from .. to.
template <class F>
void for_chunk_parts(const NeighbourList& nl, std::size_t i0, std::size_t i1, F&& f) {
  if (i0 >= i1) return;
  const auto& chunk = nl.chunk_start();
  auto c = static_cast<std::size_t>(std::upper_bound(chunk.begin(), chunk.end(), i0) - chunk.begin()) - 1;
  for (; c < nl.chunk_count() && chunk[c] < i1; ++c)
    f(c, std::max<std::size_t>(chunk[c], i0), std::min<std::size_t>(chunk[c + 1], i1));
}

// What a pair loop needs besides the particles and the list.
struct PairLoopInput {
  double radius;
  double overlap_limit;  // beyond it the run stops
};

// Raw views of the particle arrays, copied into a loop's locals, so that no store in it forces
// them to be reloaded (a requirement for the SIMD loop to vectorise).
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
// in blocks. (Evaluating every listed pair with selects spent two thirds of the law's time on
// pairs that do not touch.) The springs go back to their pairs at the end. Its results differ from the skipping loop's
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

// The pair forces summed per particle into out.particle_force and out.particle_torque, run by
// every thread of a team (after out.prepare for the list): each thread takes the chunks that
// start in its range, zeroes their particles' sums, runs also(begin, end) on those particles
// (other per-particle work whose cost the same ranges should balance; it may add to their sums
// first), computes the contacts of its range of particles, then adds the pair forces of its
// chunks, colour by colour, each as soon as the flags say it may (chunk_may_be_pushed): the
// threads wait for each other only where their chunks meet, not at barriers.
// The sums are complete once the team has passed a barrier after this; worst collects the
// overlaps beyond the limit. ranges: the caller rebalances them.
template <class Evaluator, class Also>
void pair_forces_in_team(const ParticleData& pd, NeighbourList& nl, const Evaluator& law, const PairLoopInput& in,
                         PairForceBuffers& out, ThreadRanges& ranges, Offence& worst, const Also& also) {
  const auto& chunk = nl.chunk_start();
  const bool simd = cpu_has_simd();
  const double started = omp_get_wtime();
  const auto [begin, end] = ranges.range();
  const auto first_chunk_from = [&](std::size_t particle) {  // chunk_count() if none starts there or later
    return static_cast<std::size_t>(std::lower_bound(chunk.begin(), chunk.end() - 1, particle) - chunk.begin());
  };
  const std::size_t c0 = first_chunk_from(begin), c1 = first_chunk_from(end);
  const auto t = static_cast<std::size_t>(omp_get_thread_num());  // threads beyond the ranges' team have none
  const auto threads = static_cast<std::size_t>(omp_get_num_threads());
  const std::uint64_t round = out.round;
  std::fill(out.particle_force.begin() + chunk[c0], out.particle_force.begin() + chunk[c1], Vec3{});
  std::fill(out.particle_torque.begin() + chunk[c0], out.particle_torque.begin() + chunk[c1], Vec3{});
  Offence local = also(std::size_t{chunk[c0]}, std::size_t{chunk[c1]});
  for (std::size_t c = c0; c < c1; ++c) mark_done(out.chunk_ready[c], round);
  const std::int64_t beyond = simd ? pair_forces_simd(pd, nl, law, in, begin, end, t, out)
                                   : pair_forces_skipping(pd, nl, law, in, begin, end, t, out);
  if (t < out.thread_done.size()) mark_done(out.thread_done[t], round);
  double waited = 0;
  const std::uint32_t limit = spin_limit(static_cast<std::uint32_t>(threads));
  for (std::size_t left = c1 - c0, idle = 0; left > 0;) {
    bool pushed = false;
    for (std::size_t colour = 0; colour < NeighbourList::chunk_colours; ++colour)
      for (std::size_t c = c0; c < c1; ++c)
        if (c % NeighbourList::chunk_colours == colour && !is_done(out.chunk_pushed[c], round) &&
            chunk_may_be_pushed(nl, ranges, out, c, t, threads, c1)) {
          add_chunk_forces(nl, c, out);
          mark_done(out.chunk_pushed[c], round);
          --left;
          pushed = true;
        }
    if (!pushed && left > 0) {  // waiting for another thread: not this range's cost
      const double from = omp_get_wtime();
      spin_wait(static_cast<std::uint32_t>(idle++), limit);
      waited += omp_get_wtime() - from;
    }
  }
  ranges.record(omp_get_wtime() - started - waited);
  if (beyond > 0) local.merge(worst_pair_overlap(pd, nl, in.radius, in.overlap_limit, nl.start()[begin],
                                                 nl.start()[end]));
  if (local.any()) {
#pragma omp critical(rheodrum_offence)
    worst.merge(local);
  }
}

// The same as a parallel region of its own.
template <class Evaluator>
Offence compute_pair_forces(const ParticleData& pd, NeighbourList& nl, const Evaluator& law, const PairLoopInput& in,
                            PairForceBuffers& out, ThreadRanges& ranges) {
  out.prepare(nl, pd.size(), static_cast<std::size_t>(omp_get_max_threads()));
  Offence worst;
#pragma omp parallel
  pair_forces_in_team(pd, nl, law, in, out, ranges, worst, [](std::size_t, std::size_t) { return Offence{}; });
  return worst;
}

}  // namespace rheodrum
