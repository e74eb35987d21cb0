#pragma once
// One isolated collision (bead–bead, or bead against the drum wall at rest), run through the
// same System, contact evaluators and integrator as a drum run, and measured: normal
// restitution, contact duration, tangential restitution. Used by `dem contact` and the tests.
// The start and the measurement are apart from the stepping, so that another engine's
// trajectory of the same start is measured the same way (dem/lammps/LammpsCollision.hpp).
#include <cstdint>
#include <vector>

#include "System.hpp"

namespace rheodrum {

enum class CollisionPair { BeadBead, BeadWall };

struct CollisionSetup {
  CollisionPair pair = CollisionPair::BeadBead;
  double speed = 1.0;      // relative approach speed [m/s]
  double angle_deg = 0.0;  // between the relative velocity and the normal
};

// The linear spring-dashpot's own answer for a head-on collision.
struct NormalLawPrediction {
  double restitution, duration;
};
// Without clipping this is exactly (δ_n, t_c) of the table; with the normal force clipped at 0
// the beads leave when the force vanishes, a little before t_c and a little faster.
NormalLawPrediction predict_normal_collision(double normal_restitution, double contact_duration, bool clipped);

// Tangential restitution of a contact that sticks throughout (small angles): the contact point's
// tangential oscillator u'' = -Σ (k_t ∫u + c_t u), started at u0 with an unstretched spring,
// read at the end of the contact. Σ = 1/m_eff + R²/I terms (see PairParameters.hpp).
double predict_sticking_tangential_restitution(const PairParameters& p, double sigma, double duration);

struct CollisionMeasurement {
  double normal_restitution = 0;      // -v_n after / v_n before
  double duration = 0;                // time with overlap > 0, interpolated within a step
  double tangential_restitution = 0;  // -v_t after / v_t before, at the contact point (0 for head-on)
  double impulse_ratio = 0;           // |Δv_t| / |Δv_n| of a bead's centre: μ_c when sliding throughout
  Material material;                  // of the pair
  NormalLawPrediction predicted{};    // for this pair's δ_n, t_c and clipping
  double predicted_tangential_restitution = 0;  // if the contact sticks throughout
  double dt = 0;
};

// The bodies' state: bead 0, and bead 1 of a bead–bead collision.
struct CollisionBodies {
  Vec3 position[2], velocity[2], angular_velocity[2];
};

struct CollisionStart {
  SystemParameters parameters;  // no gravity, a periodic length of 20 d; wall on for bead–wall
  bool wall = false;
  std::size_t beads = 0;        // 1 or 2
  CollisionBodies bodies;
  std::int64_t max_steps = 0;   // 20 contact durations and the gap's closing
};

// `base` gives the materials, bead, drum radius, time step and contact options.
CollisionStart collision_start(const SystemParameters& base, const CollisionSetup& setup);
// trajectory[k]: the bodies after k steps (trajectory[0] the start); it must reach the end of
// the contact.
CollisionMeasurement measure_collision(const CollisionStart& start, const CollisionSetup& setup,
                                       const std::vector<CollisionBodies>& trajectory);
CollisionMeasurement run_collision(const SystemParameters& base, const CollisionSetup& setup);

}  // namespace rheodrum
