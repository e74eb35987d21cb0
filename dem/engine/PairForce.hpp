#pragma once
// The generic pair loop: owns the iteration over the neighbour list and the threading, and
// asks an evaluator for the force of each contact (HOOMD's PotentialPair pattern). The
// contacts of each chunk of the list are packed, then their forces added to both members, each
// chunk after the chunks of lower colour it shares particles with (NeighbourList.hpp), which
// flags tell: no atomics, no barriers, and each particle sums its forces in a fixed order, the
// same for any number of threads.
// The loops themselves: PairLoopScalar.hpp (the reference), PairLoopSimd.hpp (its fast form),
// the order of the pushes PairChunkSchedule.hpp, the buffers PairBuffers.hpp.
#include <omp.h>

#include "PairBuffers.hpp"
#include "PairChunkSchedule.hpp"
#include "PairLoopScalar.hpp"
#include "PairLoopSimd.hpp"
#include "Simd.hpp"
#include "ThreadRanges.hpp"

namespace rheodrum {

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
