// Without damping and friction the contact law is conservative: total energy (kinetic +
// elastic) of a dense periodic packing drifts by less than 1e-4 over 10^5 steps.
#include <gtest/gtest.h>

#include <cmath>

#include "LatticeFill.hpp"
#include "System.hpp"
#include "TestSupport.hpp"

using namespace rheodrum;

TEST(Energy, ConservedWithoutDampingOrFriction) {
  SystemParameters p = load_case(test::paper_case_path()).system_parameters();
  for (Material* m : {&p.bead_material, &p.wall_material}) *m = Material{0.0, 1.0, 1.0, 1e-4};
  p.gravity = Vec3{};
  const double d_fill = p.bead_diameter;
  p.length_z = 4 * 1.1 * d_fill;  // four lattice layers
  // Fill a 16 d drum on the 1.1 d lattice, then grow the beads to 1.105 d: a dense packing
  // (solid fraction 0.53) that relaxes into a liquid, every bead colliding all the time.
  ParticleData fill;
  lattice_fill({560, d_fill, 0.024, p.length_z, 0.1, 7}, fill);
  p.bead_diameter = 1.105 * d_fill;
  p.drum_radius = 0.024;
  System s(p);
  s.particles() = fill;
  s.initialise(true);

  const double e0 = s.energies().total();
  double worst = 0;
  std::size_t contacts_seen = 0;
  for (int k = 1; k <= 100000; ++k) {
    s.step();
    if (k % 1000 == 0) {
      worst = std::max(worst, std::abs(s.energies().total() - e0) / e0);
      contacts_seen += s.contacts().size();
    }
  }
  const double final_drift = std::abs(s.energies().total() - e0) / e0;
  std::printf("energy drift over 1e5 steps: final %.3g, worst sampled %.3g, mean contacts %.1f\n", final_drift, worst,
              static_cast<double>(contacts_seen) / 100.0);
  EXPECT_LT(final_drift, 1e-4);
  EXPECT_LT(worst, 2e-4);  // bounded fluctuation of velocity Verlet during contacts, not drift
  EXPECT_GT(contacts_seen / 100, 50u);  // ~15 % of the beads are in a contact at any instant
}
