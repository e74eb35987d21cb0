// The SLEPc growth rates of the linearised μ(I) equations against the analytic dispersion
// relation at the MAC grid's modified wave vectors: a Newtonian fluid (decay at ν k̃²_min), a
// well-posed Jop state (bounded under refinement) and an ill-posed one (growth × 4 per 2× finer).
#include <gtest/gtest.h>
#include <slepcsys.h>

#include <cmath>

#include "LinearisedMuI.hpp"

using namespace rheodrum;

namespace {
struct Slepc : ::testing::Environment {
  void SetUp() override { ASSERT_EQ(SlepcInitializeNoArguments(), 0); }
  void TearDown() override { SlepcFinalize(); }
};
const auto* env = ::testing::AddGlobalTestEnvironment(new Slepc);
const double L = 0.096;  // 32 bead diameters
}  // namespace

TEST(Stability, NewtonianDecaysAtTheSlowestResolvedMode) {
  const muI::FrozenState s = {1500.0, 3.0, 0.0, 0.0};
  for (int N : {8, 16}) {
    const double h = L / N, k = 2 / h * std::sin(M_PI / L * h);  // modified wavenumber of mode 1
    EXPECT_NEAR(numerical_max_growth_rate(s, N, L), -3.0 / 1500.0 * k * k, 1e-8 * 3.0 / 1500.0 * k * k) << N;
  }
}

TEST(Stability, WellPosedStateIsBounded) {
  const muI::JopLaw law = muI::JopLaw::literature();
  ASSERT_LT(muI::wellposedness(law, 0.1), 0);
  const muI::FrozenState s = muI::frozen_state(law, 0.1, 1000.0, 1500.0, 2500.0, 0.003);
  double prev = 0;
  for (int N : {8, 16, 32}) {
    const double g = numerical_max_growth_rate(s, N, L);
    EXPECT_NEAR(g, discrete_max_growth_rate(s, N, L), 1e-6 * std::abs(g)) << N;
    EXPECT_LT(g, 0) << N;
    if (prev != 0) {
      EXPECT_NEAR(g / prev, 1.0, 0.1) << N;
    }
    prev = g;
  }
}

TEST(Stability, IllPosedStateGrowsAsKSquared) {
  const muI::JopLaw law = muI::JopLaw::literature();
  ASSERT_GT(muI::wellposedness(law, 2.0), 0);
  const muI::FrozenState s = muI::frozen_state(law, 2.0, 1000.0, 1500.0, 2500.0, 0.003);
  double prev = 0;
  for (int N : {8, 16, 32}) {
    const double g = numerical_max_growth_rate(s, N, L);
    EXPECT_NEAR(g, discrete_max_growth_rate(s, N, L), 1e-6 * g) << N;
    EXPECT_GT(g, 0) << N;
    if (prev != 0) {
      EXPECT_NEAR(g / prev, 4.0, 0.05) << N;
    }
    // Close to the continuous short-wave rate at the largest resolved wavenumber (within the
    // modified-wavenumber factor (2/π)² at the grid scale).
    EXPECT_GT(g, 0.3 * muI::max_growth_rate(s, M_PI * N / L)) << N;
    prev = g;
  }
}
