#include "SnapshotCapture.hpp"

#include <string>

namespace rheodrum {

SnapshotData capture_snapshot(const System& sys, double rpm, bool with_contacts) {
  SnapshotData s;
  const SystemParameters& p = sys.parameters();
  const ParticleData& pd = sys.particles();
  s.path = "step " + std::to_string(sys.step_count());
  s.step = sys.step_count();
  s.time = sys.time();
  s.rpm = rpm;
  s.omega = sys.omega();
  s.wall_angle = sys.wall_angle();
  s.dt = p.dt;
  s.bead_diameter = p.bead_diameter;
  s.bead_density = p.bead_density;
  s.drum_radius = p.drum_radius;
  s.length_z = p.length_z;
  s.gravity = -p.gravity.y;
  const std::size_t n = pd.size();
  s.position.resize(3 * n);
  s.velocity.resize(3 * n);
  s.angular_velocity.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = pd.position.get(i), v = pd.velocity.get(i), w = pd.angular_velocity.get(i);
    s.position[3 * i] = x.x, s.position[3 * i + 1] = x.y, s.position[3 * i + 2] = x.z;
    s.velocity[3 * i] = v.x, s.velocity[3 * i + 1] = v.y, s.velocity[3 * i + 2] = v.z;
    s.angular_velocity[3 * i] = w.x, s.angular_velocity[3 * i + 1] = w.y, s.angular_velocity[3 * i + 2] = w.z;
  }
  s.id = pd.id;
  if (with_contacts)
    for (const ContactRecord& c : sys.contacts()) {
      s.pair.insert(s.pair.end(), {c.i, c.j});
      s.force.insert(s.force.end(), {c.force.x, c.force.y, c.force.z});
      s.branch.insert(s.branch.end(), {c.branch.x, c.branch.y, c.branch.z});
    }
  return s;
}

}  // namespace rheodrum
