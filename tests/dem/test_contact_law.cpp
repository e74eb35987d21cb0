// The contact evaluators on their own: the Pournin law's forces, its Coulomb truncation and
// spring rotation, the pair parameters of SPEC §2, and the drum wall's geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ContactLaw.hpp"
#include "DrumWall.hpp"

using namespace rheodrum;

namespace {
Material glass() { return {0.5, 0.56, 0.46, 1e-4}; }
constexpr double m = 3.534e-5;  // a 3 mm glass bead [kg]
const double sigma = 2.0 / m + 2.0 * 2.5 / m;  // bead–bead: 1/m_eff + 2 R²/I with I = 2/5 m R²
}  // namespace

TEST(PairParameters, PaperFormsAsPrinted) {
  const Material g = glass();
  const PairParameters p = make_pair_parameters(g, 0.5 * m, sigma, TangentialModel::Paper);
  const double ln_n = std::log(0.56), ln_t = std::log(0.46), pi2 = std::numbers::pi * std::numbers::pi;
  EXPECT_DOUBLE_EQ(p.kn, 0.5 * m / 1e-8 * (pi2 + ln_n * ln_n));
  EXPECT_DOUBLE_EQ(p.cn, -2 * 0.5 * m / 1e-4 * ln_n);
  EXPECT_DOUBLE_EQ(p.kt, (pi2 + ln_n * ln_n) / (1e-8 * sigma));  // k_t uses ln δ_n, as printed
  EXPECT_DOUBLE_EQ(p.ct, -ln_t / (1e-4 * sigma));
  EXPECT_DOUBLE_EQ(p.mu, 0.5);
}

TEST(PairParameters, YadeVariantUsesTangentialRestitutionAndDoubledDamping) {
  const PairParameters paper = make_pair_parameters(glass(), 0.5 * m, sigma, TangentialModel::Paper);
  const PairParameters yade = make_pair_parameters(glass(), 0.5 * m, sigma, TangentialModel::Yade);
  const double ln_t = std::log(0.46), pi2 = std::numbers::pi * std::numbers::pi;
  EXPECT_DOUBLE_EQ(yade.kt, (pi2 + ln_t * ln_t) / (1e-8 * sigma));
  EXPECT_DOUBLE_EQ(yade.ct, 2.0 * paper.ct);
  EXPECT_DOUBLE_EQ(yade.kn, paper.kn);
}

TEST(ContactLaw, NormalForceIsSpringPlusDashpotAndNeverPulls) {
  const PairParameters p = make_pair_parameters(glass(), 0.5 * m, sigma, TangentialModel::Paper);
  const ContactLaw clipped(p, true, 1e-6), linear(p, false, 1e-6);
  ContactKinematics c{{1, 0, 0}, 1e-6, {-0.1, 0, 0}};  // approaching: damping adds to the spring
  Vec3 s{};
  EXPECT_NEAR(clipped.evaluate(c, s).force.x, p.kn * 1e-6 + p.cn * 0.1, 1e-9);
  c.v_rel = {2.0, 0, 0};  // separating fast: the dashpot would pull
  s = {};
  EXPECT_EQ(clipped.evaluate(c, s).force.x, 0.0);
  s = {};
  EXPECT_LT(linear.evaluate(c, s).force.x, 0.0);
}

TEST(ContactLaw, TangentialForceIsTruncatedToTheCoulombCone) {
  const PairParameters p = make_pair_parameters(glass(), 0.5 * m, sigma, TangentialModel::Paper);
  const ContactLaw law(p, true, 1e-6);
  const ContactKinematics c{{1, 0, 0}, 1e-5, {0, 3.0, 0}};  // fast sliding along y
  Vec3 s{};
  ContactForce f{};
  for (int k = 0; k < 50; ++k) f = law.evaluate(c, s);
  const double fn = p.kn * 1e-5;
  EXPECT_NEAR(norm(f.tangential), p.mu * fn, 1e-12 * fn);
  EXPECT_LT(f.tangential.y, 0.0);  // opposes the slip
  // The spring is reset so that spring + dashpot give exactly the truncated force.
  const Vec3 rebuilt = -(p.kt * s + p.ct * c.v_rel);
  EXPECT_NEAR(rebuilt.y, f.tangential.y, 1e-9 * fn);
}

TEST(ContactLaw, SpringTurnsWithTheContactPlaneKeepingItsLength) {
  const PairParameters p = make_pair_parameters(glass(), 0.5 * m, sigma, TangentialModel::Paper);
  const ContactLaw law(p, true, 1e-6);
  Vec3 s{0, 1e-6, 0};  // stretched along y, in the plane normal to x
  const double th = 0.1;
  const ContactKinematics c{{std::cos(th), std::sin(th), 0}, 1e-5, {}};  // the pair has turned
  law.evaluate(c, s);
  EXPECT_NEAR(norm(s), 1e-6, 1e-18);
  EXPECT_NEAR(dot(s, c.n), 0.0, 1e-18);
}

TEST(DrumWall, RigidRotationAndInwardNormal) {
  const DrumWall wall(0.09, 2.0);
  const Vec3 u = wall.velocity_at({0, -0.09, 0});
  EXPECT_DOUBLE_EQ(u.x, 0.18);  // Ω e_z × r at the bottom: +x
  EXPECT_DOUBLE_EQ(u.y, 0.0);
  WallContact c;
  EXPECT_FALSE(wall.contact({0, -0.08, 0}, {}, {}, 0.0015, c));
  ASSERT_TRUE(wall.contact({0.0, -0.0889, 0.01}, {}, {}, 0.0015, c));
  EXPECT_NEAR(c.kin.overlap, 0.0004, 1e-15);
  EXPECT_NEAR(c.kin.n.y, 1.0, 1e-15);  // from the wall towards the axis
  EXPECT_NEAR(c.kin.v_rel.x, -0.18, 1e-15);  // a bead at rest slips backwards on the wall
  EXPECT_NEAR(c.contact_point.y, -0.09, 1e-15);
}
