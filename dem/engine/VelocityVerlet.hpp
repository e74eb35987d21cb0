#pragma once
// The step: velocity Verlet, for the translation and the rotation of every bead.
//
//   1. half kick   v ← v + (Δt/2m) f,   ω ← ω + (Δt/2I) τ     (f, τ: the last step's forces)
//   2. drift       x ← x + Δt v,        z wrapped into [0, L_z)
//   3. forces      f, τ ← forces(x, v, ω)                       (pair loop, wall, weight)
//   4. half kick   v ← v + (Δt/2m) f,   ω ← ω + (Δt/2I) τ
//
// velocity_verlet_step below is that, one stage after the other: the readable reference. The
// engine (System::step_once) runs the same arithmetic — the functions kick, drift and
// wrap_axial — fused: stages 1 and 2 in one pass over the beads with the checks that follow a
// drift (kick_and_drift, Drift.cpp, vectorised where the CPU allows), stage 3 in the same
// parallel region, stage 4 where the forces are gathered (System::gather) or, between the steps
// of one System::advance, at the start of the next step's pass (the same operations in the same
// order). Test Advance.TheEngineIsVelocityVerletToTheBit holds it to the reference's bits.
#include <cstddef>

#include "ParticleData.hpp"

namespace rheodrum {
namespace velocity_verlet {

// A half kick of one component: h = Δt/2m (or Δt/2I), f the force (or torque) component.
inline double kick(double v, double h, double f) { return v + h * f; }
// The drift of one component.
inline double drift(double x, double dt, double v) { return x + dt * v; }
// The axial coordinate back into [0, lz) after a drift (moves of less than lz).
inline double wrap_axial(double z, double lz) {
  z = z >= lz ? z - lz : z;
  return z < 0 ? z + lz : z;
}

struct Constants {
  double dt, half_dt_m, half_dt_I, length_z;  // Δt, Δt/2m, Δt/2I, L_z
};

// One step, stage by stage. forces(pd) sets pd.force and pd.torque from the state.
template <class Forces>
void step(ParticleData& pd, const Constants& c, Forces&& forces) {
  const auto half_kick = [&] {
    for (std::size_t i = 0; i < pd.size(); ++i) {
      const Vec3 v = pd.velocity.get(i), w = pd.angular_velocity.get(i), f = pd.force.get(i), t = pd.torque.get(i);
      pd.velocity.set(i, {kick(v.x, c.half_dt_m, f.x), kick(v.y, c.half_dt_m, f.y), kick(v.z, c.half_dt_m, f.z)});
      pd.angular_velocity.set(i, {kick(w.x, c.half_dt_I, t.x), kick(w.y, c.half_dt_I, t.y), kick(w.z, c.half_dt_I, t.z)});
    }
  };
  half_kick();
  for (std::size_t i = 0; i < pd.size(); ++i) {
    const Vec3 x = pd.position.get(i), v = pd.velocity.get(i);
    pd.position.set(i, {drift(x.x, c.dt, v.x), drift(x.y, c.dt, v.y), wrap_axial(drift(x.z, c.dt, v.z), c.length_z)});
  }
  forces(pd);
  half_kick();
}

}  // namespace velocity_verlet
}  // namespace rheodrum
