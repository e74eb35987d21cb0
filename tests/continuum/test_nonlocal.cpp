// The non-local granular fluidity of continuum/muI (MuILaws.hpp's NonlocalFluidityLaw) and its
// 1-D reference solver (NonlocalFluidity1D.hpp): the local fluidity inverts the local law, the
// steady form meets its analytic solutions at second order, the local limit is Bagnold's
// profile, creep below μs decays over ξ, and the dynamic form stops a layer thinner than h_stop.
// Compiled as C++11, as OpenFOAM v1912's wmake does.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "MuILaws.hpp"
#include "NonlocalFluidity1D.hpp"

using namespace rheodrum::muI;

namespace {

const double d = 0.003, rho_s = 2500.0, rho_bulk_g = 0.6 * 2500.0 * 9.81;
const double pi = 3.14159265358979323846;

Layer1D uniform_layer(double mu, double p, double H, std::size_t cells) {
  Layer1D l;
  l.H = H;
  l.mu.assign(cells, mu);
  l.p.assign(cells, p);
  l.rho_s = rho_s;
  l.d = d;
  return l;
}

double max_relative_error(const std::vector<double>& got, const std::vector<double>& want) {
  double e = 0, scale = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    e = std::fmax(e, std::fabs(got[i] - want[i]));
    scale = std::fmax(scale, std::fabs(want[i]));
  }
  return e / scale;
}

}  // namespace

TEST(NonlocalFluidity, LocalFluidityInvertsTheLocalLaw) {
  const NonlocalFluidityLaw law = NonlocalFluidityLaw::literature();
  EXPECT_NEAR(law.b(), (0.6435 - 0.3819) / 0.278, 1e-12);
  const double p = 800.0;
  for (double I : {1e-4, 1e-3, 1e-2, 0.1, 0.3}) {
    const double mu = law.mu(I);
    const double gamma_dot = law.local_fluidity(mu, p, rho_s, d) * mu;
    EXPECT_NEAR(gamma_dot * d / std::sqrt(p / rho_s), I, 1e-12 * I) << "I = " << I;
    // The homogeneous state is a steady state of the dynamic form.
    EXPECT_NEAR(law.dynamic_source(law.local_fluidity(mu, p, rho_s, d), mu, p, rho_s, d), 0.0, 1e-12);
  }
  EXPECT_EQ(law.local_fluidity(0.3, p, rho_s, d), 0.0);  // below μs: no local flow
  EXPECT_EQ(law.local_fluidity(law.mu_s, p, rho_s, d), 0.0);
}

// The Jop law on the fluidity's coefficients (localLaw Jop of the OpenFOAM model): μ₁ = μs, and
// its inverse gives back I; it agrees with the linearisation to first order at μs.
TEST(NonlocalFluidity, TheJopLocalLawHasTheSameCoefficientsAndInverts) {
  const NonlocalFluidityLaw law = NonlocalFluidityLaw::literature();
  const JopLaw jop = law.jop();
  EXPECT_EQ(jop.mu1, law.mu_s);
  EXPECT_EQ(jop.mu2, law.mu2);
  EXPECT_EQ(jop.I0, law.I0);
  for (double I : {1e-4, 1e-3, 1e-2, 0.1, 0.3, 3.0}) EXPECT_NEAR(jop.inertial_number(jop.mu(I)), I, 1e-9 * I) << I;
  EXPECT_NEAR(jop.dmu_dI(0.0), law.b(), 1e-12);
  EXPECT_EQ(jop.inertial_number(law.mu_s), 0.0);
  EXPECT_TRUE(std::isinf(jop.inertial_number(law.mu2)));
}

TEST(NonlocalFluidity, CooperativityLengthAndStoppingHeight) {
  const NonlocalFluidityLaw law = NonlocalFluidityLaw::literature();
  EXPECT_NEAR(law.cooperativity_length(law.mu_s + 0.04, d), 0.48 * d / 0.2, 1e-15);
  EXPECT_NEAR(law.cooperativity_length(law.mu_s - 0.04, d), 0.48 * d / 0.2, 1e-15);
  EXPECT_TRUE(std::isinf(law.cooperativity_length(law.mu_s, d)));
  EXPECT_NEAR(law.stopping_height(law.mu_s + 0.01, d), 0.5 * pi * 0.48 * d / 0.1, 1e-12);
  EXPECT_TRUE(std::isinf(law.stopping_height(law.mu_s, d)));
  // Steeper slopes stop thinner layers.
  EXPECT_GT(law.stopping_height(0.40, d), law.stopping_height(0.45, d));
  EXPECT_NEAR(law.time_scale(1000.0, rho_s, d), d * std::sqrt(2.5), 1e-15);
}

// Uniform stress, g held at g_w at both walls: g = g_loc + (g_w − g_loc) cosh((y − H/2)/ξ) / cosh(H/2ξ).
TEST(NonlocalFluidity, SteadyFormMeetsTheWallLayerSolutionAtSecondOrder) {
  const NonlocalFluidityLaw law = NonlocalFluidityLaw::literature();
  const double mu = 0.45, p = 500.0, H = 40 * d, gw = 0.0;
  const double gloc = law.local_fluidity(mu, p, rho_s, d), xi = law.cooperativity_length(mu, d);
  double previous = 0;
  for (std::size_t n : {100u, 200u, 400u}) {  // ξ over 4.6, 9 and 18 cells
    const Layer1D l = uniform_layer(mu, p, H, n);
    const std::vector<double> g = steady_fluidity(law, l, FluidityBoundary::fixed(gw), FluidityBoundary::fixed(gw));
    std::vector<double> exact(n);
    for (std::size_t i = 0; i < n; ++i)
      exact[i] = gloc + (gw - gloc) * std::cosh((l.y(i) - 0.5 * H) / xi) / std::cosh(0.5 * H / xi);
    const double e = max_relative_error(g, exact);
    EXPECT_LT(e, n == 400u ? 5e-4 : 6e-3) << n << " cells";
    if (previous > 0) {
      EXPECT_NEAR(previous / e, 4.0, 0.6) << n << " cells: not second order";
    }
    previous = e;
  }
  // No flux through either wall: the homogeneous state itself.
  const Layer1D l = uniform_layer(mu, p, H, 64);
  for (double g : steady_fluidity(law, l, FluidityBoundary::no_flux(), FluidityBoundary::no_flux()))
    EXPECT_NEAR(g, gloc, 1e-12 * gloc);
}

// A → 0 on a slope: g = g_loc everywhere, so I = (tan θ − μs)/b uniform and
// u(y) = (2/3) (I/d) sqrt(ρ_b g cos θ / ρs) (H^{3/2} − (H − y)^{3/2})  (Bagnold).
TEST(NonlocalFluidity, LocalLimitOnASlopeIsBagnold) {
  NonlocalFluidityLaw law = NonlocalFluidityLaw::literature();
  law.A = 1e-4;
  const double tan_theta = 0.5, H = 30 * d;
  const Layer1D l = inclined_layer(tan_theta, H, 400, rho_bulk_g, rho_s, d);
  const std::vector<double> g = steady_fluidity(law, l, FluidityBoundary::no_flux(), FluidityBoundary::no_flux());
  const std::vector<double> u = velocity_from_fluidity(l, g);
  const double I = law.local_inertial_number(tan_theta), cos_theta = 1 / std::sqrt(1 + tan_theta * tan_theta);
  std::vector<double> bagnold(u.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    bagnold[i] = 2.0 / 3.0 * I / d * std::sqrt(rho_bulk_g * cos_theta / rho_s) *
                 (std::pow(H, 1.5) - std::pow(H - l.y(i), 1.5));
  EXPECT_LT(max_relative_error(u, bagnold), 0.005);
}

// Planar shear under gravity: μ = τ/p falls below μs with depth; the local law stops there,
// NGF creeps, g decaying with depth as sqrt(ξ) exp(−∫dy/ξ) (WKB, ξ varying slowly: the
// logarithmic slope is 1/ξ + ξ'/(2ξ) up to O(ξ'²)/ξ), and the plate keeps its velocity.
TEST(NonlocalFluidity, PlanarShearCreepsBelowTheYieldOverTheCooperativityLength) {
  const NonlocalFluidityLaw law = NonlocalFluidityLaw::literature();
  const double H = 60 * d, V = 0.05, p_top = 200.0;
  const PlanarShearResult r = planar_shear(law, H, 600, p_top, rho_bulk_g, V, rho_s, d,
                                           FluidityBoundary::no_flux(), FluidityBoundary::no_flux());
  EXPECT_NEAR(r.plate_velocity, V, 1e-9 * V);
  const Layer1D& l = r.layer;
  ASSERT_GT(l.mu.back(), law.mu_s) << "the top must flow";
  ASSERT_LT(l.mu.front(), law.mu_s - 0.05) << "the bottom must be below the yield";
  // Creep below the yield point: g > 0 where g_loc = 0, and its logarithmic slope is 1/ξ.
  std::size_t checked = 0;
  for (std::size_t i = 10; i + 10 < l.cells(); ++i) {
    if (l.mu[i] > law.mu_s - 0.05) continue;
    EXPECT_GT(r.g[i], 0.0);
    const double slope = (std::log(r.g[i + 1]) - std::log(r.g[i - 1])) / (2 * l.dy());
    const double xi = law.cooperativity_length(l.mu[i], d);
    const double dxi = (law.cooperativity_length(l.mu[i + 1], d) - law.cooperativity_length(l.mu[i - 1], d)) /
                       (2 * l.dy());
    if (l.y(i) > 10 * xi) {  // away from the bottom wall's reflection
      // WKB's remainder O(ξ'²), and the grid's (ξ over 9-20 cells)
      EXPECT_NEAR(slope * xi, 1.0 + 0.5 * dxi, dxi * dxi + 0.01) << "y = " << l.y(i) / d << " d";
      ++checked;
    }
  }
  EXPECT_GT(checked, 20u);
}

// The dynamic form on a slope, g = 0 at the rough base and no flux at the free surface: a layer
// thinner than h_stop decays to rest, a thicker one flows, and the threshold is h_stop.
TEST(NonlocalFluidity, DynamicFormStopsALayerThinnerThanHStop) {
  const NonlocalFluidityLaw law = NonlocalFluidityLaw::literature();
  for (double tan_theta : {0.42, 0.45, 0.50}) {
    const double hs = law.stopping_height(tan_theta, d);
    const auto flows = [&](double H) {
      const Layer1D l = inclined_layer(tan_theta, H, 80, rho_bulk_g, rho_s, d);
      std::vector<double> g0(l.cells());
      for (std::size_t i = 0; i < l.cells(); ++i) g0[i] = law.local_fluidity(tan_theta, l.p[i], rho_s, d);
      const std::vector<double> g =
          dynamic_steady_fluidity(law, l, FluidityBoundary::fixed(0.0), FluidityBoundary::no_flux(), g0);
      double largest = 0, initial = 0;
      for (std::size_t i = 0; i < g.size(); ++i) {
        largest = std::fmax(largest, g[i]);
        initial = std::fmax(initial, g0[i]);
      }
      return largest > 1e-6 * initial;
    };
    EXPECT_FALSE(flows(0.9 * hs)) << "tan theta = " << tan_theta;
    EXPECT_TRUE(flows(1.1 * hs)) << "tan theta = " << tan_theta;
    double lo = 0.9 * hs, hi = 1.1 * hs;
    for (int k = 0; k < 8; ++k) (flows(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
    EXPECT_NEAR(0.5 * (lo + hi) / hs, 1.0, 0.02) << "tan theta = " << tan_theta;
  }
}

// The frozen-coefficient growth rate (SPEC §6) of NGF against its local limit, on the same
// states: the local limit (A = 0) is the linearised Jop law's, ill-posed at low I with growth
// ∝ k²; with A > 0 the growth is bounded over k and short waves decay as a Newtonian fluid's.
TEST(NonlocalFluidity, ShortWavesAreBoundedWhereTheLocalLawGrowsAsKSquared) {
  NonlocalFluidityLaw law = NonlocalFluidityLaw::literature();
  const double p = 1000.0, rho = 1500.0;
  const double I = 1e-3;  // creeping: the local law is ill-posed here
  const double m = law.mu(I), nu_local = (m - law.mu_s) / m;
  {
    NonlocalFluidityLaw local = law;
    local.A = 0.0;
    const FrozenState s = nonlocal_frozen_state(local, I, p, rho, rho_s, d, 1e4);
    EXPECT_NEAR(s.a, m * (1 - 0.5 * nu_local), 1e-12);
    EXPECT_NEAR(s.b, s.eta * (nu_local - 1), 1e-9 * s.eta);
    const double g1 = max_growth_rate(s, 1e3), g2 = max_growth_rate(nonlocal_frozen_state(local, I, p, rho, rho_s, d, 2e3), 2e3);
    ASSERT_GT(g1, 0.0) << "the local limit must be ill-posed at I = " << I;
    EXPECT_NEAR(g2 / g1, 4.0, 1e-9);
  }
  double largest = -1e300, at = 0;
  for (double kd = 1e-3; kd < 1e3; kd *= 1.1) {
    const double k = kd / d;
    const double g = max_growth_rate(nonlocal_frozen_state(law, I, p, rho, rho_s, d, k), k, 401);
    if (g > largest) largest = g, at = kd;
  }
  EXPECT_GT(largest, 0.0) << "NGF keeps the long waves' growth of the local law";
  EXPECT_LT(at, 10.0) << "the fastest growth must be at a finite wavenumber";
  // Short waves decay at the rate of a Newtonian fluid of viscosity η, at 45° too (where the
  // local law's N(0) = ν is small).
  const double k = 100.0 / d;
  const FrozenState s = nonlocal_frozen_state(law, I, p, rho, rho_s, d, k);
  EXPECT_LT(max_growth_rate(s, k), 0.0);
  EXPECT_NEAR(growth_rate(s, k / std::sqrt(2.0), k / std::sqrt(2.0)) / (-s.eta * k * k / rho), 1.0, 1e-3);
}
