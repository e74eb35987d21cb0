// The μ(I) mathematics of continuum/muI (SPEC §4, §6). Compiled as C++11, as OpenFOAM v1912's
// wmake does, to prove the header builds there.
#include <gtest/gtest.h>

#include <cmath>

#include "MuILaws.hpp"

using namespace rheodrum::muI;

TEST(MuI, JopLiteratureWellPosedWindow) {
  const Window w = wellposed_window(JopLaw::literature());
  EXPECT_NEAR(w.low, 0.0194, 0.0005);
  EXPECT_NEAR(w.high, 0.852, 0.005);
  EXPECT_GT(wellposedness(JopLaw::literature(), 0.1), 0.0 - 1e9);  // finite
  EXPECT_LT(wellposedness(JopLaw::literature(), 0.1), 0.0);         // inside: well-posed
  EXPECT_GT(wellposedness(JopLaw::literature(), 1e-3), 0.0);        // creeping: ill-posed
  EXPECT_GT(wellposedness(JopLaw::literature(), 5.0), 0.0);         // fast: ill-posed
}

TEST(MuI, NuAndDerivatives) {
  const JopLaw j = JopLaw::literature();
  for (double I = 1e-4; I < 10; I *= 3) {
    const double h = 1e-6 * I;
    EXPECT_NEAR(j.dmu_dI(I), (j.mu(I + h) - j.mu(I - h)) / (2 * h), 1e-6 * std::abs(j.dmu_dI(I)) + 1e-12);
    EXPECT_NEAR(nu(j, I), I * j.dmu_dI(I) / j.mu(I), 1e-15);
  }
}

TEST(MuI, BarkerGrayIsContinuousAndWellPosedBelowTheWindow) {
  const JopLaw lit = JopLaw::literature();
  const BarkerGrayLaw bg = BarkerGrayLaw::make(lit.mu1, lit.mu2, lit.I0);
  EXPECT_GT(bg.I1N, 1e-3);
  EXPECT_LT(bg.I1N, 0.05);
  const double below = bg.mu(bg.I1N * (1 - 1e-9)), above = bg.mu(bg.I1N * (1 + 1e-9));
  EXPECT_NEAR(below, above, 1e-6);
  // The regularised branch: ν = μ²/(2α) exactly... and C ≤ 0 for α < 2 (Barker & Gray 2017).
  for (double I = 1e-8; I < bg.I1N; I *= 10) {
    EXPECT_NEAR(nu(bg, I), bg.mu(I) * bg.mu(I) / (2 * bg.alpha), 1e-9);
    EXPECT_LE(wellposedness(bg, I), 1e-12) << I;
  }
  const double h = 1e-7;
  const double I = 0.5 * bg.I1N;
  EXPECT_NEAR(bg.dmu_dI(I), (bg.mu(I + h * I) - bg.mu(I - h * I)) / (2 * h * I), 1e-5 * bg.dmu_dI(I));
}

// The short-wave growth rate is positive for some orientation exactly where C(I) > 0, grows as
// k², and a Newtonian state (a = b = 0) decays at ν k² for every orientation.
TEST(MuI, ShortWaveGrowthMatchesWellPosedness) {
  const JopLaw law = JopLaw::literature();
  for (double I : {1e-4, 1e-3, 0.005, 0.01, 0.03, 0.1, 0.3, 0.6, 1.0, 2.0, 5.0}) {
    const FrozenState s = frozen_state(law, I, 1000.0, 1500.0, 2500.0, 0.003);
    const double g1 = max_growth_rate(s, 100.0), g2 = max_growth_rate(s, 200.0);
    EXPECT_EQ(g1 > 0, wellposedness(law, I) > 0) << "I = " << I;
    EXPECT_NEAR(g2 / g1, 4.0, 1e-9) << "I = " << I;
  }
  const FrozenState newtonian = {1000.0, 2.0, 0.0, 0.0};
  for (double t : {0.0, 0.3, 0.8, 1.2})
    EXPECT_NEAR(growth_rate(newtonian, 50 * std::cos(t), 50 * std::sin(t)), -2.0 / 1000.0 * 2500.0, 1e-9);
}
