// System::advance: n steps in one go leave the second half kick of each but the last to the
// next step's drift. That changes no operation, only where it is done: the bits are those of
// n single steps, through list rebuilds (which renumber the beads) and a rotating wall.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <vector>

#include "LatticeFill.hpp"
#include "System.hpp"
#include "TestSupport.hpp"
#include "VelocityVerlet.hpp"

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

// Two runs of the same drum, through list rebuilds, to the bit.
void expect_same_state(const System& one, const System& other) {
  ASSERT_GE(one.neighbours().rebuild_count(), 5u) << "the test needs list rebuilds";
  const ParticleData &a = one.particles(), &b = other.particles();
  EXPECT_TRUE(same_bits(a.id, b.id));
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
  EXPECT_TRUE(same_bits(a.force, b.force));
  EXPECT_TRUE(same_bits(a.torque, b.torque));
  EXPECT_TRUE(same_bits(one.neighbours().springs(), other.neighbours().springs()));
  EXPECT_TRUE(same_bits(one.wall_springs(), other.wall_springs()));
  EXPECT_EQ(one.energies().total(), other.energies().total());
}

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
  expect_same_state(one, many);
}

TEST(Advance, ATeamThatChangesBetweenAdvancesGivesTheBitsOfOneThread) {
  // TeamGovernor changes the team between any two advances; the ranges start again from equal
  // parts and the pair buffers are prepared for the new team, which must change no bit.
  const int steps = 3000, was = omp_get_max_threads();
  omp_set_dynamic(0);
  omp_set_num_threads(1);
  System one = filled_drum(), changing = filled_drum();
  one.advance(steps);
  const int teams[] = {2, 1, 3, 2, 2, 1, 3};
  for (int done = 0, k = 0; done < steps; ++k) {
    omp_set_num_threads(teams[k % 7]);
    const int n = std::min(37 + 50 * (k % 5), steps - done);
    changing.advance(n);
    done += n;
  }
  omp_set_num_threads(was);
  expect_same_state(one, changing);
}

// Beads in free flight, spinning, in a turning drum (weight only, no contact): the engine's fused
// step, single steps and advances alike, gives the very bits of velocity Verlet stage by stage.
TEST(Advance, TheEngineIsVelocityVerletToTheBit) {
  const CaseConfig c = test::tiny_case();
  SystemParameters p = c.system_parameters();
  System s(p);
  ParticleData& pd = s.particles();
  pd.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    const double k = static_cast<double>(i);
    pd.position.set(i, Vec3{-0.006 + 0.006 * k, 0.004 * k - 0.004, 0.3 * p.length_z + 0.2 * k * p.length_z});
    pd.velocity.set(i, Vec3{0.05 - 0.04 * k, 0.03 * k, 0.07 - 0.05 * k});
    pd.angular_velocity.set(i, Vec3{10 * k, -5.0, 3 + k});
    pd.id[i] = static_cast<std::int64_t>(i);
  }
  s.set_omega(c.omega());
  s.initialise(true);
  ParticleData ref = s.particles();
  const velocity_verlet::Constants k{p.dt, 0.5 * p.dt / p.bead_mass(), 0.5 * p.dt / p.bead_inertia(), p.length_z};
  const Vec3 weight = p.bead_weight();
  const auto weight_only = [&](ParticleData& d) {
    for (std::size_t i = 0; i < d.size(); ++i) d.force.set(i, weight), d.torque.set(i, Vec3{});
  };
  int steps = 0;
  for (const int run : {1, 1, 5, 40, 300}) {
    if (run == 1) s.step(); else s.advance(run);
    for (int q = 0; q < run; ++q) velocity_verlet::step(ref, k, weight_only);
    steps += run;
    ASSERT_EQ(s.step_count(), steps);
    EXPECT_TRUE(test::same_bits(s.particles().position, ref.position)) << steps;
    EXPECT_TRUE(test::same_bits(s.particles().velocity, ref.velocity)) << steps;
    EXPECT_TRUE(test::same_bits(s.particles().angular_velocity, ref.angular_velocity)) << steps;
  }
  EXPECT_EQ(s.contacts().size(), 0u) << "the beads must fly free";
}

}  // namespace
}  // namespace rheodrum
