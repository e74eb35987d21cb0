#pragma once
// The bead–drum loop: each bead against the cylinder, with one tangential spring per bead (a
// sphere inside a convex cylinder touches it at one point at most).
#include <vector>

#include "BlowUp.hpp"
#include "DrumWall.hpp"
#include "ParticleData.hpp"
#include "ThreadRanges.hpp"

namespace rheodrum {

struct WallForceBuffers {
  std::vector<Vec3> force;   // on the bead
  std::vector<Vec3> torque;  // on the bead
  std::vector<Vec3> contact_point;
  std::vector<unsigned char> touching;
};

template <class Evaluator>
Offence compute_wall_forces(const ParticleData& pd, const DrumWall& wall, const Evaluator& law, double radius,
                            double overlap_limit, std::vector<Vec3>& springs, WallForceBuffers& out,
                            const ThreadRanges& ranges) {
  const std::size_t n = pd.size();
  out.force.resize(n);
  out.torque.resize(n);
  out.contact_point.resize(n);
  out.touching.resize(n);
  Offence worst;
#pragma omp parallel
  {
    Offence local;
    const auto [begin, end] = ranges.range();  // those of the pair loop: the same cache affinity
    for (std::size_t i = begin; i < end; ++i) {
      WallContact c;
      if (!wall.contact(pd.position.get(i), pd.velocity.get(i), pd.angular_velocity.get(i), radius, c)) {
        springs[i] = Vec3{};
        out.force[i] = Vec3{};
        out.torque[i] = Vec3{};
        out.touching[i] = 0;
        continue;
      }
      if (c.kin.overlap > overlap_limit) local.consider(c.kin.overlap, static_cast<std::int64_t>(i), -1);
      const ContactForce f = law.evaluate(c.kin, springs[i]);
      out.force[i] = f.force;
      out.torque[i] = cross(-radius * c.kin.n, f.tangential);
      out.contact_point[i] = c.contact_point;
      out.touching[i] = 1;
    }
#pragma omp critical(rheodrum_offence)
    worst.merge(local);
  }
  return worst;
}

}  // namespace rheodrum
