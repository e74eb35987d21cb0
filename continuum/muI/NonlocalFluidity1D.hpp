#ifndef RHEODRUM_NONLOCAL_FLUIDITY_1D_HPP
#define RHEODRUM_NONLOCAL_FLUIDITY_1D_HPP
// The non-local fluidity equations (MuILaws.hpp, NonlocalFluidityLaw) on a 1-D layer
// 0 ≤ y ≤ H of N equal cells, by second-order finite volumes: the reference solutions the
// OpenFOAM model is verified against (planar shear, the inclined layer and its stopping height).
// The stress of a 1-D layer is known from statics, so μ(y) and p(y) are inputs; the unknown is
// g(y). Header-only, C++11, OpenFOAM-free.
#include <cmath>
#include <cstddef>
#include <vector>

#include "MuILaws.hpp"

namespace rheodrum {
namespace muI {

// A boundary of the layer: g given there, or no flux of g through it (∂g/∂n = 0).
struct FluidityBoundary {
  enum Kind { value, zero_flux };
  Kind kind;
  double g;  // for value
  static FluidityBoundary fixed(double g) {
    FluidityBoundary b = {value, g};
    return b;
  }
  static FluidityBoundary no_flux() {
    FluidityBoundary b = {zero_flux, 0.0};
    return b;
  }
};

// The layer: cell centres y_i = (i + ½) H/N, μ and p there, the grains' density and size.
struct Layer1D {
  double H;
  std::vector<double> mu, p;
  double rho_s, d;
  std::size_t cells() const { return mu.size(); }
  double dy() const { return H / static_cast<double>(cells()); }
  double y(std::size_t i) const { return (static_cast<double>(i) + 0.5) * dy(); }
};

namespace detail {
// Solves a_i x_{i-1} + b_i x_i + c_i x_{i+1} = r_i (Thomas); a_0 and c_{n-1} unused.
inline std::vector<double> tridiagonal(std::vector<double> a, std::vector<double> b, std::vector<double> c,
                                       std::vector<double> r) {
  const std::size_t n = b.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double m = a[i] / b[i - 1];
    b[i] -= m * c[i - 1];
    r[i] -= m * r[i - 1];
  }
  std::vector<double> x(n);
  x[n - 1] = r[n - 1] / b[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) x[i] = (r[i] - c[i] * x[i + 1]) / b[i];
  return x;
}

// The diffusion A² d² g'' of cell i as coefficients of g_{i-1}, g_i, g_{i+1} and a constant
// (from a boundary value, through a ghost cell: g_ghost = 2 g_b − g_i, or g_ghost = g_i).
struct Stencil {
  double west, centre, east, constant;
};
inline Stencil diffusion(std::size_t i, std::size_t n, double D, double dy, const FluidityBoundary& bottom,
                         const FluidityBoundary& top) {
  const double k = D / (dy * dy);
  Stencil s = {k, -2.0 * k, k, 0.0};
  // The ghost cell's coefficient k moves onto the centre (and a constant).
  const auto close = [&](double& neighbour, const FluidityBoundary& b) {
    neighbour = 0.0;
    s.centre += b.kind == FluidityBoundary::value ? -k : k;
    if (b.kind == FluidityBoundary::value) s.constant += 2.0 * k * b.g;
  };
  if (i == 0) close(s.west, bottom);
  if (i + 1 == n) close(s.east, top);
  return s;
}
}  // namespace detail

// The steady form, A² d² g'' = |μ − μs| (g − g_loc): linear in g for a given stress, one solve.
inline std::vector<double> steady_fluidity(const NonlocalFluidityLaw& law, const Layer1D& layer,
                                           const FluidityBoundary& bottom, const FluidityBoundary& top) {
  const std::size_t n = layer.cells();
  const double D = law.A * law.A * layer.d * layer.d;
  std::vector<double> a(n), b(n), c(n), r(n);
  for (std::size_t i = 0; i < n; ++i) {
    const detail::Stencil s = detail::diffusion(i, n, D, layer.dy(), bottom, top);
    const double dm = std::fabs(layer.mu[i] - law.mu_s);
    a[i] = s.west;
    b[i] = s.centre - dm;
    c[i] = s.east;
    r[i] = -dm * law.local_fluidity(layer.mu[i], layer.p[i], layer.rho_s, layer.d) - s.constant;
  }
  return detail::tridiagonal(a, b, c, r);
}

// The dynamic form's steady state reached from g0 by implicit steps in τ = t/t₀ (every cell at
// its own t₀: only the end state is physical; the quadratic term taken with the last iterate:
// each step one tridiagonal solve), until the largest change of a step is below tol times the
// largest g, g vanishes, or `steps` steps. dtau 0: half the inverse of the fastest local
// growth rate, max(μ − μs).
inline std::vector<double> dynamic_steady_fluidity(const NonlocalFluidityLaw& law, const Layer1D& layer,
                                                   const FluidityBoundary& bottom, const FluidityBoundary& top,
                                                   std::vector<double> g, double dtau = 0.0, int steps = 200000,
                                                   double tol = 1e-12) {
  const std::size_t n = layer.cells();
  const double D = law.A * law.A * layer.d * layer.d;
  if (dtau <= 0.0) {
    double fastest = 0.01;
    for (std::size_t i = 0; i < n; ++i) fastest = std::fmax(fastest, law.dynamic_growth(layer.mu[i]));
    dtau = 0.5 / fastest;
  }
  std::vector<double> a(n), b(n), c(n), r(n);
  for (int k = 0; k < steps; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const detail::Stencil s = detail::diffusion(i, n, D, layer.dy(), bottom, top);
      const double mu = layer.mu[i];
      const double saturation = law.dynamic_saturation(mu, layer.p[i], layer.rho_s, layer.d);
      a[i] = -dtau * s.west;
      b[i] = 1.0 - dtau * (s.centre + law.dynamic_growth(mu) - saturation * std::fabs(g[i]));
      c[i] = -dtau * s.east;
      r[i] = g[i] + dtau * s.constant;
    }
    const std::vector<double> next = detail::tridiagonal(a, b, c, r);
    double change = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      change = std::fmax(change, std::fabs(next[i] - g[i]));
      largest = std::fmax(largest, std::fabs(next[i]));
    }
    g = next;
    if (change <= tol * largest || largest == 0.0) break;
  }
  return g;
}

// u(y) at the cell centres from γ̇ = g μ, u(0) = u0 (midpoint rule between centres, half a
// cell from the wall to the first).
inline std::vector<double> velocity_from_fluidity(const Layer1D& layer, const std::vector<double>& g, double u0 = 0.0) {
  std::vector<double> u(layer.cells());
  double at = u0;
  for (std::size_t i = 0; i < layer.cells(); ++i) {
    const double rate = g[i] * layer.mu[i];
    at += (i == 0 ? 0.5 : 1.0) * layer.dy() * (i == 0 ? rate : 0.5 * (rate + g[i - 1] * layer.mu[i - 1]));
    u[i] = at;
  }
  return u;
}

// Planar shear under gravity (Henann & Kamrin's problem): a layer between a fixed bottom wall
// and a top plate at velocity V pressing with p_top, the grains' weight ρ_b g_y across it, so
// that p(y) = p_top + ρ_b g_y (H − y) and μ(y) = τ/p(y) with the shear stress τ uniform; τ is
// found (bisection) so that u reaches V at the plate.
struct PlanarShearResult {
  double tau;
  Layer1D layer;
  std::vector<double> g, u;
  double plate_velocity;  // u at the top plate, extrapolated from the last cell
};
inline PlanarShearResult planar_shear(const NonlocalFluidityLaw& law, double H, std::size_t cells, double p_top,
                                      double rho_bulk_g, double V, double rho_s, double d,
                                      const FluidityBoundary& bottom, const FluidityBoundary& top) {
  PlanarShearResult out;
  out.layer.H = H;
  out.layer.rho_s = rho_s;
  out.layer.d = d;
  out.layer.mu.assign(cells, 0.0);
  out.layer.p.assign(cells, 0.0);
  for (std::size_t i = 0; i < cells; ++i) out.layer.p[i] = p_top + rho_bulk_g * (H - out.layer.y(i));
  const auto plate = [&](double tau) {
    for (std::size_t i = 0; i < cells; ++i) out.layer.mu[i] = tau / out.layer.p[i];
    out.g = steady_fluidity(law, out.layer, bottom, top);
    out.u = velocity_from_fluidity(out.layer, out.g);
    const std::size_t n = cells - 1;
    return out.u[n] + 0.5 * out.layer.dy() * out.g[n] * out.layer.mu[n];
  };
  double lo = 0.0, hi = law.mu2 * p_top;
  while (plate(hi) < V) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (plate(mid) < V ? lo : hi) = mid;
  }
  out.tau = 0.5 * (lo + hi);
  out.plate_velocity = plate(out.tau);
  return out;
}

// A layer of thickness H on a slope tan θ (y normal to the base): μ = tan θ,
// p = p_top + ρ_b g cos θ (H − y), p_top the weight of any material above it (0: a free surface).
inline Layer1D inclined_layer(double tan_theta, double H, std::size_t cells, double rho_bulk_g, double rho_s, double d,
                              double p_top = 0.0) {
  Layer1D l;
  l.H = H;
  l.rho_s = rho_s;
  l.d = d;
  l.mu.assign(cells, tan_theta);
  l.p.assign(cells, 0.0);
  const double cos_theta = 1.0 / std::sqrt(1.0 + tan_theta * tan_theta);
  for (std::size_t i = 0; i < cells; ++i) l.p[i] = p_top + rho_bulk_g * cos_theta * (H - l.y(i));
  return l;
}

}  // namespace muI
}  // namespace rheodrum

#endif
