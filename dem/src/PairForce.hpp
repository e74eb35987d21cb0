#pragma once
// The generic pair loop: owns the iteration over the neighbour list and the threading, and
// asks an evaluator for the force of each contact (HOOMD's PotentialPair pattern). Forces are
// written per pair, then gathered per particle in a fixed order: no atomics, and the same
// result for any number of threads.
#include <cmath>
#include <vector>

#include "BlowUp.hpp"
#include "NeighbourList.hpp"
#include "ParticleData.hpp"
#include "ThreadRanges.hpp"

namespace rheodrum {

struct PairForceBuffers {
  std::vector<Vec3> force;       // on the first member
  std::vector<Vec3> n_cross_ft;  // n × f_t: torque on either member is -radius · this
  std::vector<unsigned char> touching;
};

template <class Evaluator>
Offence compute_pair_forces(const ParticleData& pd, NeighbourList& nl, const Evaluator& law, double radius,
                            double overlap_limit, PairForceBuffers& out, ThreadRanges& ranges) {
  const std::size_t npairs = nl.pair_count();
  out.force.resize(npairs);
  out.n_cross_ft.resize(npairs);
  out.touching.resize(npairs);
  const auto& start = nl.start();
  const auto& partner = nl.partner();
  auto& springs = nl.springs();
  const auto& x = pd.position;
  const auto& v = pd.velocity;
  const auto& w = pd.angular_velocity;
  const double contact2 = 4.0 * radius * radius;
  Offence worst;

#pragma omp parallel
  {
    Offence local;
    const double started = omp_get_wtime();
    const auto [begin, end] = ranges.range();
    for (std::size_t i = begin; i < end; ++i) {
      for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
        const std::uint32_t j = partner[k];
        const Vec3 d{x.x[i] - x.x[j], x.y[i] - x.y[j], nl.min_image_z(x.z[i] - x.z[j])};
        const double r2 = dot(d, d);
        if (r2 >= contact2) {  // not touching: the contact, and its history, is over
          springs[k] = Vec3{};
          out.force[k] = Vec3{};
          out.n_cross_ft[k] = Vec3{};
          out.touching[k] = 0;
          continue;
        }
        const double r = std::sqrt(r2);
        ContactKinematics c;
        c.n = (1.0 / r) * d;
        c.overlap = 2.0 * radius - r;
        if (c.overlap > overlap_limit) local.consider(c.overlap, static_cast<std::int64_t>(i), j);
        c.v_rel = v.get(i) - v.get(j) - cross(radius * (w.get(i) + w.get(j)), c.n);
        const ContactForce f = law.evaluate(c, springs[k]);
        out.force[k] = f.force;
        out.n_cross_ft[k] = cross(c.n, f.tangential);
        out.touching[k] = 1;
      }
    }
    ranges.record(omp_get_wtime() - started);
#pragma omp critical(rheodrum_offence)
    worst.merge(local);
  }
  ranges.rebalance();
  return worst;
}

}  // namespace rheodrum
