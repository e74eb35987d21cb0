#pragma once
// The bead–drum loop: each bead near the cylinder against it, with one tangential spring per
// bead (a sphere inside a convex cylinder touches it at one point at most).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "BlowUp.hpp"
#include "DrumWall.hpp"
#include "ParticleData.hpp"

namespace rheodrum {

// What the snapshots' contact lists need of the wall contacts.
struct WallForceBuffers {
  std::vector<Vec3> force;  // on the bead
  std::vector<Vec3> contact_point;
  std::vector<unsigned char> touching;
};

// The beads that may touch the wall before the neighbour list is next rebuilt, in index order:
// those within reach + skin of it at the list's reference positions (between two builds no
// bead moves more than skin/2). Only they are looked at, and only their entries of the buffers
// are written (every step) and read (System::contacts): the others' are left as they are (most
// beads are far from the wall, and zeroing the buffers of all at each build would be serial work).
inline void find_beads_near_wall(const VecArray& reference, const DrumWall& wall, double radius, double skin,
                                 std::vector<std::uint32_t>& near, WallForceBuffers& out) {
  const std::size_t n = reference.size();
  const double from_axis = std::max(wall.radius() - radius - skin, 0.0);
  near.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (reference.x[i] * reference.x[i] + reference.y[i] * reference.y[i] > from_axis * from_axis)
      near.push_back(static_cast<std::uint32_t>(i));
  out.force.resize(n);
  out.contact_point.resize(n);
  out.touching.resize(n);
}

// The wall forces on the near beads among particles begin .. end (run by each thread of a team
// on its own range), added to force_sum and torque_sum; returns the worst overlap among them.
template <class Evaluator>
Offence wall_forces_between(const ParticleData& pd, const DrumWall& wall, const Evaluator& law, double radius,
                            double overlap_limit, std::vector<Vec3>& springs, WallForceBuffers& out,
                            const std::vector<std::uint32_t>& near, std::size_t begin, std::size_t end,
                            Vec3* force_sum, Vec3* torque_sum) {
  Offence worst;
  const auto first = std::lower_bound(near.begin(), near.end(), begin);
  const auto last = std::lower_bound(first, near.end(), end);
  for (auto it = first; it != last; ++it) {
    const std::size_t i = *it;
    WallContact c;
    if (!wall.contact(pd.position.get(i), pd.velocity.get(i), pd.angular_velocity.get(i), radius, c)) {
      springs[i] = Vec3{};
      out.force[i] = Vec3{};
      out.touching[i] = 0;
      continue;
    }
    if (c.kin.overlap > overlap_limit) worst.consider(c.kin.overlap, static_cast<std::int64_t>(i), -1);
    const ContactForce f = law.evaluate(c.kin, springs[i]);
    out.force[i] = f.force;
    out.contact_point[i] = c.contact_point;
    out.touching[i] = 1;
    force_sum[i] += f.force;
    torque_sum[i] += cross(-radius * c.kin.n, f.tangential);
  }
  return worst;
}

}  // namespace rheodrum
