// The periodic axis: a collision straddling z = L_z is the same collision as one in the middle
// (the contact, with its tangential spring, survives a bead wrapping from L_z to 0), and a
// flowing drum shifted along z evolves as the unshifted one.
#include <gtest/gtest.h>

#include <cmath>

#include "LatticeFill.hpp"
#include "System.hpp"
#include "TestSupport.hpp"

using namespace rheodrum;

namespace {
struct Trace {
  std::vector<Vec3> velocity, spin;
  std::size_t steps_in_contact = 0, wraps = 0;
};

// Two beads meeting along z (oblique: sliding past each other in x), centred at z = zc.
Trace axial_collision(double zc) {
  SystemParameters p = load_case(test::paper_case_path()).system_parameters();
  p.wall = false;
  p.gravity = Vec3{};
  p.length_z = 10 * p.bead_diameter;
  System s(p);
  auto& pd = s.particles();
  pd.resize(2);
  const double h = 0.505 * p.bead_diameter;
  const auto wrap = [&](double z) { return z < 0 ? z + p.length_z : (z >= p.length_z ? z - p.length_z : z); };
  pd.position.set(0, {0, 0, wrap(zc - h)});
  pd.position.set(1, {0, 0, wrap(zc + h)});
  pd.velocity.set(0, {0.3, 0, 0.5});
  pd.velocity.set(1, {-0.3, 0, -0.5});
  s.initialise(true);
  Trace t;
  std::vector<double> z0 = pd.position.z;
  for (int k = 0; k < 400; ++k) {
    s.step();
    const bool touching = !s.contacts().empty();
    if (touching) ++t.steps_in_contact;
    for (std::size_t i = 0; i < 2; ++i)
      if (touching && std::abs(pd.position.z[i] - z0[i]) > 0.5 * p.length_z) ++t.wraps;
    z0 = pd.position.z;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    t.velocity.push_back(pd.velocity.get(i));
    t.spin.push_back(pd.angular_velocity.get(i));
  }
  return t;
}
}  // namespace

TEST(Periodic, CollisionAcrossTheBoundaryEqualsOneInside) {
  const double lz = 30e-3;
  const Trace inside = axial_collision(0.5 * lz);
  // Bead 1 starts just above L_z (so at z ≈ 0) and crosses back below it while in contact.
  const Trace across = axial_collision(lz - 1.5e-3 + 0.005e-3);
  EXPECT_GT(inside.steps_in_contact, 70u);
  EXPECT_EQ(across.steps_in_contact, inside.steps_in_contact);
  EXPECT_EQ(inside.wraps, 0u);
  EXPECT_GE(across.wraps, 1u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(across.velocity[i].x, inside.velocity[i].x, 1e-9);
    EXPECT_NEAR(across.velocity[i].z, inside.velocity[i].z, 1e-9);
    EXPECT_NEAR(across.spin[i].y, inside.spin[i].y, 1e-6);
    EXPECT_GT(std::abs(inside.spin[i].y), 1.0);  // friction acted: the spring mattered
  }
}

// A settled, turning drum and the same drum shifted along z: the same contacts, the same forces.
TEST(Periodic, ShiftedDrumHasTheSameContactsAndForces) {
  const CaseConfig c = test::tiny_case();
  const SystemParameters p = c.system_parameters();
  System settle(p);
  lattice_fill({c.resolved_bead_count(), p.bead_diameter, p.drum_radius, p.length_z, 0.1, 3}, settle.particles());
  settle.set_omega(c.omega());
  settle.initialise(true);
  for (int k = 0; k < 20000; ++k) settle.step();

  const double shift = 0.37 * p.length_z;
  System a(p), b(p);
  a.particles() = settle.particles();
  b.particles() = settle.particles();
  for (auto& z : b.particles().position.z) z = std::fmod(z + shift, p.length_z);
  std::size_t straddling = 0;  // pairs in contact across z = L_z in the shifted drum
  for (System* s : {&a, &b}) {
    s->set_omega(c.omega());
    s->initialise(true);
    for (int k = 0; k < 50; ++k) s->step();
  }
  for (const ContactRecord& r : b.contacts())
    if (r.j >= 0 && std::abs(b.particles().position.z[r.i] - b.particles().position.z[r.j]) > 0.5 * p.length_z)
      ++straddling;
  ASSERT_GT(a.contacts().size(), 300u);
  EXPECT_GT(straddling, 10u);
  ASSERT_EQ(a.contacts().size(), b.contacts().size());
  const auto ca = a.contacts(), cb = b.contacts();
  const double scale = p.bead_mass() * 9.81;
  for (std::size_t k = 0; k < ca.size(); ++k) {
    EXPECT_EQ(ca[k].i, cb[k].i);
    EXPECT_EQ(ca[k].j, cb[k].j);
    EXPECT_NEAR(norm(ca[k].force - cb[k].force), 0.0, 1e-6 * scale);
  }
}
