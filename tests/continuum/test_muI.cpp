// The μ(I) mathematics of continuum/muI (SPEC §4, §6). Compiled as C++11, as OpenFOAM v1912's
// wmake does, to prove the header builds there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <cmath>

#include "MuILaws.hpp"

using namespace rheodrum::muI;

TEST(MuI, JopLiteratureWellPosedWindow) {
  const Window w = wellposed_window(JopLaw::literature());
  EXPECT_NEAR(w.low, 0.0194, 0.0005);
  EXPECT_NEAR(w.high, 0.852, 0.005);
  EXPECT_NEAR(wellposedness(JopLaw::literature(), 0.1), -0.2189, 1e-4);  // inside: well-posed (docs/stability.md)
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

// The regularised frozen states: below γ̇_min the stress |τ| = μ(I_m) p |γ̇|/γ̇_min, so the
// pressure coefficient a is its p-derivative at fixed |γ̇| (a central difference here) and b = 0;
// at γ̇_min the viscosity and a meet the law's own. The cap replaces a too-large viscosity and
// makes the material Newtonian; below the cap the state is the law's.
TEST(MuI, RegularisedFrozenStatesAreTheirStressesDerivatives) {
  const JopLaw j = JopLaw::literature();
  const double rho = 1500, rho_p = 2500, d = 0.003, gmin = 1e-2;
  for (double p : {10.0, 300.0, 2000.0})
    for (double gd : {1e-5, 1e-3, 5e-3}) {
      const double I = gd * d / std::sqrt(p / rho_p);
      const FrozenState s = min_strain_rate_frozen_state(j, I, p, rho, rho_p, d, gmin);
      const auto tau = [&](double q) { return j.mu(gmin * d * std::sqrt(rho_p / q)) * q * gd / gmin; };
      const double h = 1e-6 * p;
      EXPECT_NEAR(s.a, (tau(p + h) - tau(p - h)) / (2 * h), 1e-7 * std::abs(s.a)) << p << " " << gd;
      EXPECT_EQ(s.b, 0.0);
      EXPECT_NEAR(s.eta * gd, tau(p), 1e-12 * tau(p));
    }
  const double p = 300, Im = gmin * d / std::sqrt(p / rho_p);
  const FrozenState at = min_strain_rate_frozen_state(j, Im, p, rho, rho_p, d, gmin), law = frozen_state(j, Im, p, rho, rho_p, d);
  EXPECT_NEAR(at.eta, law.eta, 1e-12 * law.eta);
  EXPECT_NEAR(at.a, law.a, 1e-12);
  const FrozenState fast = min_strain_rate_frozen_state(j, 0.1, p, rho, rho_p, d, gmin);
  EXPECT_EQ(fast.b, frozen_state(j, 0.1, p, rho, rho_p, d).b);
  const FrozenState slow = frozen_state(j, 1e-6, p, rho, rho_p, d);
  const FrozenState cap = capped_frozen_state(slow, 0.1);
  EXPECT_EQ(cap.eta, rho * 0.1);
  EXPECT_EQ(cap.a, 0.0);
  EXPECT_EQ(cap.b, 0.0);
  EXPECT_EQ(capped_frozen_state(slow, 10 * slow.eta / rho).eta, slow.eta);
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

// A small μ(I₁ᴺ) (the quick drum's fitted Jop law, μ₁ 0.264) puts A₋ = I₁ᴺ e^{α/μ²} near 1e8: at
// the solver's smallest I (its strain-rate floor VSMALL, I ~ 1e-301) the law stays finite and
// raises no overflow, where A₋/I would (a trapped floating-point exception in foamRun).
TEST(MuI, BarkerGrayStaysFiniteAtTheSolversSmallestI) {
  const BarkerGrayLaw bg = BarkerGrayLaw::make(0.2637, 0.5499, 0.01536);
  EXPECT_GT(bg.ln_A_minus, std::log(1e7));
  std::feclearexcept(FE_ALL_EXCEPT);
  for (double I = 1e-301; I < 1; I *= 1e10) {
    const double m = bg.mu(I), dm = bg.dmu_dI(I), C = wellposedness(bg, I);
    EXPECT_TRUE(std::isfinite(m) && std::isfinite(dm) && std::isfinite(C)) << I;
    EXPECT_GT(m, 0.0) << I;
  }
  EXPECT_FALSE(std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO));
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

// The collocated grid's semi-discrete rate: the continuous formula as h → 0 for both stencils,
// in any frame (simple shear is the principal frame turned by 45°); at finite h the cell
// stencil is the continuous formula at k̂ with the Laplacian at k̃ (an independent evaluation in
// the principal frame); in the 32 d box at I = 0.005 the cell stencil grows nowhere on 64
// cells while the face stencil keeps the continuous growth of the (8, 1) wave within 20 %.
TEST(MuI, CollocatedGrowthRateStencils) {
  const FrozenState s = frozen_state(JopLaw::literature(), 0.005, 1000.0, 1500.0, 2500.0, 0.003);
  const double L = 32 * 0.003, w = 2 * 3.14159265358979323846 / L, r = std::sqrt(0.5);
  for (int mx : {1, 4, 8}) {
    for (int my : {-3, 1, 8}) {
      const double kx = w * mx, ky = w * my;
      // principal frame: e1 = (1, 1)/√2, e2 = (−1, 1)/√2
      const double exact = growth_rate(s, r * (kx + ky), r * (ky - kx));
      const double scale = s.eta * (kx * kx + ky * ky) / s.rho;  // the rate is a difference of terms this size
      for (ViscosityStencil st : {ViscosityStencil::continuous, ViscosityStencil::cell, ViscosityStencil::face})
        EXPECT_NEAR(collocated_growth_rate(s, 0.0, 1.0, kx, ky, L / 16384, st), exact, 1e-5 * scale);
      const double h = L / 32, khx = std::sin(kx * h) / h, khy = std::sin(ky * h) / h;
      const double ktx = 2 / h * std::sin(0.5 * kx * h), kty = 2 / h * std::sin(0.5 * ky * h);
      const double at_khat = growth_rate(s, r * (khx + khy), r * (khy - khx));
      const double k2hat = khx * khx + khy * khy, k2tilde = ktx * ktx + kty * kty;
      EXPECT_NEAR(collocated_growth_rate(s, 0.0, 1.0, kx, ky, h, ViscosityStencil::cell),
                  at_khat - s.eta * (k2tilde - k2hat) / s.rho, 1e-9 * s.eta * k2tilde / s.rho);
    }
  }
  double best_cell = -1e300;
  for (int mx = 0; mx <= 32; ++mx)
    for (int my = -31; my <= 32; ++my)
      if (mx || my > 0)
        best_cell = std::max(best_cell, collocated_growth_rate(s, 0, 1, w * mx, w * my, L / 64, ViscosityStencil::cell));
  EXPECT_LT(best_cell, 0.0);
  const double cont = collocated_growth_rate(s, 0, 1, 8 * w, w, L / 64, ViscosityStencil::continuous);
  const double face = collocated_growth_rate(s, 0, 1, 8 * w, w, L / 64, ViscosityStencil::face);
  EXPECT_GT(cont, 1000.0);
  EXPECT_NEAR(face / cont, 1.0, 0.2);
}

// The fully discrete step: for a Newtonian state (a = b = 0, no transpose part for a wave the
// grid's divergence sees as divergence-free) implicit Euler's exact amplification 1/(1 + τ),
// τ = η|k̃|²Δt/ρ; as Δt → 0 the semi-discrete rate (the Rhie–Chow term 1/A → Δt/ρ vanishes);
// the growing wave keeps the semi-discrete rate within 10 % at a step of a twentieth of its
// viscous time ρ/(η|k̃|²) (λΔt ≈ 0.001: the Rhie–Chow term, of relative size τ, is what needs
// it), not at λΔt = 0.05; and with one corrector at a step 100× longer than 1/λ the lagged
// viscosity grows by only about −N per step.
TEST(MuI, CollocatedStepRate) {
  const double L = 32 * 0.003, w = 2 * 3.14159265358979323846 / L, h = L / 32;
  const FrozenState newtonian = {1500.0, 300.0, 0.0, 0.0};
  for (double dt : {1e-6, 1e-4}) {
    const TimeStepping one = {dt, 1};
    const GridWave g = grid_wave(0, 1, 8 * w, w, h, ViscosityStencil::cell);
    const double tau = newtonian.eta * g.laplacian * dt / newtonian.rho;
    // the Rhie–Chow term makes the velocity slightly compressible: bounded by the exact decay
    EXPECT_NEAR(collocated_step_rate(newtonian, 0, 1, 8 * w, w, h, ViscosityStencil::cell, one),
                -std::log(1 + tau) / dt, 0.02 * std::log(1 + tau) / dt);
  }
  const FrozenState s = frozen_state(JopLaw::literature(), 0.005, 1000.0, 1500.0, 2500.0, 0.003);
  for (ViscosityStencil st : {ViscosityStencil::cell, ViscosityStencil::face}) {
    const double semi = collocated_growth_rate(s, 0, 1, 8 * w, w, h, st);
    const TimeStepping tiny = {1e-10, 1};
    EXPECT_NEAR(collocated_step_rate(s, 0, 1, 8 * w, w, h, st, tiny), semi, 1e-3 * std::abs(semi));
  }
  const double semi = collocated_growth_rate(s, 0, 1, 8 * w, w, L / 64, ViscosityStencil::face);
  ASSERT_GT(semi, 1000.0);
  const GridWave g = grid_wave(0, 1, 8 * w, w, L / 64, ViscosityStencil::face);
  const TimeStepping resolving = {0.05 * s.rho / (s.eta * g.laplacian), 1};
  EXPECT_NEAR(collocated_step_rate(s, 0, 1, 8 * w, w, L / 64, ViscosityStencil::face, resolving), semi, 0.1 * semi);
  const TimeStepping short_of_it = {0.05 / semi, 8};
  EXPECT_LT(collocated_step_rate(s, 0, 1, 8 * w, w, L / 64, ViscosityStencil::face, short_of_it), 0.9 * semi);
  const TimeStepping lagged = {100.0 / semi, 1};
  const double slow = collocated_step_rate(s, 0, 1, 8 * w, w, L / 64, ViscosityStencil::face, lagged);
  EXPECT_GT(slow, 0.0);
  EXPECT_LT(slow * lagged.dt, 0.05);  // ln(1 − N) with N ≈ −0.02: a rate set by Δt, not by k²
}
