#pragma once
// The pair loop's results and inputs: the buffers its contacts, per-particle sums and flags go
// to, the chunk parts of a thread's range, and each pair's separation and kinematics.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "BlowUp.hpp"
#include "NeighbourList.hpp"
#include "ParticleData.hpp"
#include "RoundFlags.hpp"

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

}  // namespace rheodrum
