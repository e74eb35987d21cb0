// One collision, measured through the full engine (`dem contact` runs the same code):
// SPEC's test of the normal law is that a head-on collision lasts t_c and leaves with δ_n.
#include <gtest/gtest.h>

#include <regex>

#include "ContactExperiment.hpp"
#include "System.hpp"
#include "TestSupport.hpp"

using namespace rheodrum;

namespace {
SystemParameters paper_parameters(std::vector<std::string> overrides = {}) {
  return load_case(test::paper_case_path(), overrides).system_parameters();
}
CollisionSetup head_on(CollisionPair pair, double speed = 1.0) { return {pair, speed, 0.0}; }
}  // namespace

// The pure linear spring-dashpot (normal force allowed to pull): exactly the table's values.
TEST(Collision, LinearLawGivesTableRestitutionAndDuration) {
  const SystemParameters p = paper_parameters({"contact.clip_normal_force=false"});
  for (const auto pair : {CollisionPair::BeadBead, CollisionPair::BeadWall}) {
    const Material& mat = pair == CollisionPair::BeadBead ? p.bead_material : p.wall_material;
    for (const double speed : {0.1, 1.0, 3.0}) {
      const CollisionMeasurement m = run_collision(p, head_on(pair, speed));
      EXPECT_NEAR(m.normal_restitution, mat.normal_restitution, 0.01 * mat.normal_restitution) << speed;
      EXPECT_NEAR(m.duration, mat.contact_duration, 0.01 * mat.contact_duration) << speed;
    }
  }
}

// SPEC's default clips the normal force at 0: the beads leave when it vanishes, slightly before
// t_c and faster than δ_n. The engine must match that oscillator's analytic answer.
TEST(Collision, ClippedLawMatchesTheAnalyticClippedOscillator) {
  const SystemParameters p = paper_parameters();
  ASSERT_TRUE(p.clip_normal);
  for (const auto pair : {CollisionPair::BeadBead, CollisionPair::BeadWall}) {
    const CollisionMeasurement m = run_collision(p, head_on(pair));
    EXPECT_NEAR(m.normal_restitution, m.predicted.restitution, 0.01 * m.predicted.restitution);
    EXPECT_NEAR(m.duration, m.predicted.duration, 0.01 * m.predicted.duration);
    // ... and that answer is within a few per cent of the table (the SPEC's two statements conflict).
    EXPECT_GT(m.predicted.restitution, m.material.normal_restitution);
    EXPECT_LT(m.predicted.restitution, 1.15 * m.material.normal_restitution);
    EXPECT_LT(m.predicted.duration, m.material.contact_duration);
    EXPECT_GT(m.predicted.duration, 0.99 * m.material.contact_duration);
  }
}

TEST(Collision, AnalyticClippedOscillatorKnownValues) {
  const NormalLawPrediction beads = predict_normal_collision(0.56, 1e-4, true);
  EXPECT_NEAR(beads.restitution, 0.5990, 5e-4);
  EXPECT_NEAR(beads.duration, 0.9974e-4, 1e-8);
  const NormalLawPrediction free = predict_normal_collision(0.56, 1e-4, false);
  EXPECT_EQ(free.restitution, 0.56);
  EXPECT_EQ(free.duration, 1e-4);
}

// Gross sliding throughout the contact: the tangential impulse is μ_c times the normal one.
TEST(Collision, ObliqueSlidingImpulseRatioIsTheFrictionCoefficient) {
  const SystemParameters p = paper_parameters();
  const CollisionMeasurement wall = run_collision(p, {CollisionPair::BeadWall, 1.0, 85.0});
  EXPECT_NEAR(wall.impulse_ratio, p.wall_material.friction, 0.01 * p.wall_material.friction);
  const CollisionMeasurement beads = run_collision(p, {CollisionPair::BeadBead, 1.0, 85.0});
  EXPECT_NEAR(beads.impulse_ratio, p.bead_material.friction, 0.01 * p.bead_material.friction);
}

// Without friction the tangential velocity is untouched (up to the normal turning by about
// 0.02 rad while the beads slide past each other).
TEST(Collision, FrictionlessObliqueKeepsTangentialVelocity) {
  const SystemParameters p = paper_parameters({"materials.beads.friction=0.0"});
  const CollisionMeasurement m = run_collision(p, {CollisionPair::BeadBead, 1.0, 40.0});
  EXPECT_NEAR(m.tangential_restitution, -1.0, 2e-3);
  EXPECT_NEAR(m.impulse_ratio, 0.0, 1e-3);
}

namespace {
double measured(const std::string& out, const std::string& label) {
  const std::regex re(label + R"(\s+(-?[0-9.eE+-]+))");
  std::smatch mt;
  if (!std::regex_search(out, mt, re)) return NAN;
  return std::stod(mt[1]);
}
}  // namespace

TEST(ContactCommand, PrintsMeasuredRestitutionAndDurationForBothPairs) {
  const auto bb = test::run_dem("contact --pair bead-bead --speed 0.5 --no-clip --case " + test::paper_case_path());
  ASSERT_EQ(bb.exit_code, 0) << bb.output;
  EXPECT_NEAR(measured(bb.output, "normal restitution"), 0.56, 0.0056) << bb.output;
  EXPECT_NEAR(measured(bb.output, R"(contact duration \[s\])"), 1e-4, 1e-6) << bb.output;
  const auto bw = test::run_dem("contact --pair bead-wall --speed 0.5 --angle 30 --no-clip");
  ASSERT_EQ(bw.exit_code, 0) << bw.output;
  EXPECT_NEAR(measured(bw.output, "normal restitution"), 0.46, 0.0046) << bw.output;
  EXPECT_FALSE(std::isnan(measured(bw.output, "tangential restitution"))) << bw.output;
  const auto bad = test::run_dem("contact --pair bead-floor --speed 1");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--pair"), std::string::npos) << bad.output;
}

// The wall loop looks only at beads that were within reach + skin of the wall when the list was
// built. A bead just outside reach, moving outwards by less than skin/2 (so no rebuild), must
// still feel the wall.
TEST(Collision, BeadReachingTheWallBetweenListBuildsFeelsIt) {
  SystemParameters p = paper_parameters();
  p.gravity = Vec3{};
  System s(p);
  ParticleData& pd = s.particles();
  pd.resize(1);
  const double reach = p.drum_radius - p.bead_radius();
  pd.position.set(0, Vec3{reach - 0.3 * p.skin, 0.0, 0.5 * p.length_z});
  const double speed = 0.5;
  pd.velocity.set(0, Vec3{speed, 0.0, 0.0});
  s.initialise(true);
  const std::size_t builds = s.neighbours().rebuild_count();
  // After 0.32 skin it is 0.02 skin deep in the wall (well within one contact time) and has
  // not moved the skin/2 that triggers a rebuild.
  const auto steps = static_cast<int>(0.32 * p.skin / (speed * p.dt));
  for (int k = 0; k < steps; ++k) s.step();
  ASSERT_EQ(s.neighbours().rebuild_count(), builds) << "the test needs the bead to stay within skin/2";
  EXPECT_LT(pd.force.x[0], 0.0) << "the wall pushes the bead back";
  EXPECT_LT(pd.velocity.x[0], speed);
}
