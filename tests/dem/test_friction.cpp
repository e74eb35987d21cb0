// Coulomb friction against the wall, compared with rigid-body mechanics:
//  - a bead launched along the drum's straight axial direction (a flat wall under it) slides,
//    decelerating at μ_c g, until it rolls at 5/7 of its launch speed;
//  - a bead at rest on the bottom of a turning drum is dragged until it rolls without slipping
//    on the wall, at 2/7 of the wall speed, after U / (3.5 μ_c g).
#include <gtest/gtest.h>

#include <cmath>

#include "System.hpp"
#include "TestSupport.hpp"

using namespace rheodrum;

namespace {
// One bead resting (at its static overlap) on the bottom of the quick case's drum.
System bead_on_drum_bottom(double vz, double omega) {
  SystemParameters p = load_case(test::quick_case_path()).system_parameters();
  p.dt = 1e-6;
  System s(p);
  auto& pd = s.particles();
  pd.resize(1);
  const double kn = s.bead_wall().kn;
  const double g = -p.gravity.y;
  pd.position.set(0, {0, -(p.drum_radius - p.bead_radius() + p.bead_mass() * g / kn), 0.5 * p.length_z});
  pd.velocity.set(0, {0, 0, vz});
  s.set_omega(omega);
  s.initialise(true);
  return s;
}
}  // namespace

TEST(Friction, SlidingBeadDeceleratesAtMuGThenRolls) {
  const double v0 = 0.5;
  System s = bead_on_drum_bottom(v0, 0.0);
  const SystemParameters& p = s.parameters();
  const double mu = p.wall_material.friction, g = -p.gravity.y, a = p.bead_radius();
  const double t_roll = 2.0 * v0 / (7.0 * mu * g);  // slip v - a ω closes at 3.5 μ g
  // Deceleration measured over the middle of the sliding phase.
  const auto steps = [&](double t) { return static_cast<int>(t / p.dt); };
  for (int k = 0; k < steps(0.2 * t_roll); ++k) s.step();
  const double t1 = s.time(), v1 = s.particles().velocity.z[0];
  for (int k = 0; k < steps(0.6 * t_roll); ++k) s.step();
  const double t2 = s.time(), v2 = s.particles().velocity.z[0];
  EXPECT_NEAR((v1 - v2) / (t2 - t1), mu * g, 0.01 * mu * g);
  // Well after t_roll: rolling, contact point at rest, 5/7 of the launch speed.
  for (int k = 0; k < steps(0.5 * t_roll); ++k) s.step();
  const double v = s.particles().velocity.z[0], w = s.particles().angular_velocity.x[0];
  EXPECT_NEAR(v, 5.0 / 7.0 * v0, 0.01 * v0);
  EXPECT_NEAR(v - a * w, 0.0, 1e-3 * v0);
}

TEST(Friction, BeadOnTurningDrumIsDraggedToRolling) {
  const double omega = 1.0;
  System s = bead_on_drum_bottom(0.0, omega);
  const SystemParameters& p = s.parameters();
  const double mu = p.wall_material.friction, g = -p.gravity.y, a = p.bead_radius();
  const double U = omega * p.drum_radius;
  const double t_roll = U / (3.5 * mu * g);
  // The slip closes at 3.5 μ_c g while sliding; near its end the dashpot alone is below the
  // cone and the last few per cent close more gently, so time the first 90 %.
  const auto slip = [&] { return s.particles().velocity.x[0] + a * s.particles().angular_velocity.z[0] - U; };
  double t90 = -1;
  for (int k = 0; k < static_cast<int>(2 * t_roll / p.dt); ++k) {
    s.step();
    if (t90 < 0 && std::abs(slip()) < 0.1 * U) t90 = s.time();
  }
  ASSERT_GT(t90, 0) << "never stopped slipping";
  EXPECT_NEAR(t90, 0.9 * t_roll, 0.01 * t_roll);
  EXPECT_NEAR(s.particles().velocity.x[0], 2.0 / 7.0 * U, 0.01 * U);
  EXPECT_NEAR(slip(), 0.0, 1e-3 * U);
}
