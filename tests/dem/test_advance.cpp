// System::advance: n steps in one go leave the second half kick of each but the last to the
// next step's drift. That changes no operation, only where it is done: the bits are those of
// n single steps, through list rebuilds (which renumber the beads) and a rotating wall.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "LatticeFill.hpp"
#include "System.hpp"
#include "TestSupport.hpp"

namespace rheodrum {
namespace {

System filled_drum() {
  const CaseConfig c = test::tiny_case();
  SystemParameters p = c.system_parameters();
  p.sort_particles = true;
  System s(p);
  lattice_fill({c.resolved_bead_count(), p.bead_diameter, p.drum_radius, p.length_z, c.initial_speed, c.seed},
               s.particles());
  s.set_omega(c.omega());
  s.initialise(true);
  return s;
}

using test::same_bits;

TEST(Advance, ManyStepsAtOnceGiveTheBitsOfSingleSteps) {
  const int steps = 3000;  // the beads fall off the lattice: contacts, rebuilds
  System one = filled_drum(), many = filled_drum();
  for (int k = 0; k < steps; ++k) one.step();
  // Runs of several lengths, each ending with a complete state.
  for (int done = 0, run = 1; done < steps; run = 2 * run + 1) {
    const int n = std::min(run, steps - done);
    many.advance(n);
    done += n;
  }
  ASSERT_EQ(many.step_count(), steps);
  ASSERT_GE(one.neighbours().rebuild_count(), 5u) << "the test needs list rebuilds";
  const ParticleData &a = one.particles(), &b = many.particles();
  EXPECT_TRUE(same_bits(a.id, b.id));
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
  EXPECT_TRUE(same_bits(a.force, b.force));
  EXPECT_TRUE(same_bits(a.torque, b.torque));
  EXPECT_TRUE(same_bits(one.neighbours().springs(), many.neighbours().springs()));
  EXPECT_TRUE(same_bits(one.wall_springs(), many.wall_springs()));
  EXPECT_EQ(one.energies().total(), many.energies().total());
}

}  // namespace
}  // namespace rheodrum
