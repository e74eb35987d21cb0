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

// At N = 8, 16, 32: the SLEPc rate equals the discrete theory, has the sign expected, and changes
// by `ratio` per refinement (1: bounded; 4: ∝ k²).
static void expect_levels(const muI::FrozenState& s, bool grows, double ratio, double tolerance) {
  double prev = 0;
  for (int N : {8, 16, 32}) {
    const double g = numerical_max_growth_rate(s, N, L);
    EXPECT_NEAR(g, discrete_max_growth_rate(s, N, L), 1e-6 * std::abs(g)) << N;
    EXPECT_EQ(g > 0, grows) << N;
    if (prev != 0) {
      EXPECT_NEAR(g / prev, ratio, tolerance) << N;
    }
    prev = g;
  }
}

TEST(Stability, WellPosedStateIsBounded) {
  const muI::JopLaw law = muI::JopLaw::literature();
  ASSERT_LT(muI::wellposedness(law, 0.1), 0);
  expect_levels(muI::frozen_state(law, 0.1, 1000.0, 1500.0, 2500.0, 0.003), false, 1.0, 0.1);
}

TEST(Stability, IllPosedStateGrowsAsKSquared) {
  const muI::JopLaw law = muI::JopLaw::literature();
  ASSERT_GT(muI::wellposedness(law, 2.0), 0);
  const muI::FrozenState s = muI::frozen_state(law, 2.0, 1000.0, 1500.0, 2500.0, 0.003);
  expect_levels(s, true, 4.0, 0.05);
  // Close to the continuous short-wave rate at the largest resolved wavenumber (within the
  // modified-wavenumber factor (2/π)² at the grid scale).
  for (int N : {8, 16, 32}) EXPECT_GT(numerical_max_growth_rate(s, N, L), 0.3 * muI::max_growth_rate(s, M_PI * N / L)) << N;
}

// The non-local fluidity with δg as an unknown of the eigenproblem: the SLEPc rate equals the
// discrete theory (δg eliminated at the modified wavenumber), and where the Jop law is ill-posed
// (I = 0.001) the rates stay bounded under refinement instead of growing × 4.
TEST(Stability, NonlocalFluidityIsBoundedWhereJopGrows) {
  const muI::NonlocalFluidityLaw law = muI::NonlocalFluidityLaw::literature();
  const muI::NonlocalFrozenState s = muI::nonlocal_linearisation(law, 0.001, 1000.0, 1500.0, 2500.0, 0.003);
  double prev = 0;
  for (int N : {8, 16, 32}) {
    const double g = numerical_max_growth_rate(s.base, N, L, &s.fluidity);
    EXPECT_NEAR(g, discrete_max_growth_rate(s.base, N, L, &s.fluidity), 1e-6 * std::abs(g)) << N;
    if (prev != 0) {
      EXPECT_LT(g / prev, 1.1) << N << ": growing with refinement";
    }
    prev = g;
  }
  // The same state's local limit grows × 4 per refinement.
  muI::NonlocalFluidityLaw local = law;
  local.A = 0.0;
  const muI::NonlocalFrozenState l = muI::nonlocal_linearisation(local, 0.001, 1000.0, 1500.0, 2500.0, 0.003);
  const double g16 = numerical_max_growth_rate(l.base, 16, L, &l.fluidity), g32 = numerical_max_growth_rate(l.base, 32, L, &l.fluidity);
  EXPECT_GT(g16, 0.0);
  EXPECT_NEAR(g32 / g16, 4.0, 0.05);
}
