#ifndef RHEODRUM_MUI_LAWS_HPP
#define RHEODRUM_MUI_LAWS_HPP
// The friction laws μ(I) of SPEC §4, their derivatives and ν = I μ'(I) / μ(I). Header-only and
// OpenFOAM-free: the one place this mathematics lives, for the fits (compare/) and the OpenFOAM
// viscosity models (continuum/). C++11, because OpenFOAM v1912's wmake rules compile with it.
//
// Each law that a continuum can run (JopLaw, DaCruzLaw, LogLinearLaw, BarkerGrayLaw) carries its
// one name — the OpenFOAM model's TypeName, its <name>Coeffs dictionary, fits.json's key — its
// coefficients' names, and its construction from them in that order (`from`); the OpenFOAM
// models, the coefficient files, `compare` and `compare fit` all derive from these.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>

namespace rheodrum {
namespace muI {

// Jop et al. (2006): μ = μ₁ + (μ₂ − μ₁) / (I₀/I + 1).
struct JopLaw {
  double mu1, mu2, I0;
  static const char* name() { return "JopMuI"; }
  static const std::size_t coefficients = 3;
  static const char* coefficient(std::size_t k) {
    static const char* const n[coefficients] = {"mu1", "mu2", "I0"};
    return n[k];
  }
  static JopLaw from(const double* c) {
    JopLaw l = {c[0], c[1], c[2]};
    return l;
  }
  // The coefficients of the same law for μ in a stress norm f times larger (μ → f μ).
  static void scale_stress(double f, double* c) { c[0] *= f, c[1] *= f; }
  double mu(double I) const { return mu1 + (mu2 - mu1) / (I0 / I + 1.0); }
  double dmu_dI(double I) const { return (mu2 - mu1) * I0 / ((I0 + I) * (I0 + I)); }
  // The inverse: 0 at μ ≤ μ₁, infinite at μ ≥ μ₂ (no flow rate gives it).
  double inertial_number(double mu_) const {
    return mu_ <= mu1 ? 0.0 : mu_ >= mu2 ? HUGE_VAL : I0 * (mu_ - mu1) / (mu2 - mu_);
  }
  // ∂μ/∂(μ₁, μ₂, I₀), for fitting.
  void gradient(double I, double g[3]) const {
    const double s = I / (I0 + I);
    g[0] = 1.0 - s;
    g[1] = s;
    g[2] = -(mu2 - mu1) * I / ((I0 + I) * (I0 + I));
  }
  static JopLaw literature() {  // μ₁ = tan 20.9°, μ₂ = tan 32.76°, I₀ = 0.279
    const double deg = 3.14159265358979323846 / 180.0;
    JopLaw l = {std::tan(20.9 * deg), std::tan(32.76 * deg), 0.279};
    return l;
  }
};

// da Cruz et al. (2005): μ = μ_min + b I.
struct DaCruzLaw {
  double mu_min, b;
  static const char* name() { return "daCruzMuI"; }
  static const std::size_t coefficients = 2;
  static const char* coefficient(std::size_t k) {
    static const char* const n[coefficients] = {"muMin", "b"};
    return n[k];
  }
  static DaCruzLaw from(const double* c) {
    DaCruzLaw l = {c[0], c[1]};
    return l;
  }
  static void scale_stress(double f, double* c) { c[0] *= f, c[1] *= f; }
  double mu(double I) const { return mu_min + b * I; }
  double dmu_dI(double) const { return b; }
  void gradient(double I, double g[2]) const {
    g[0] = 1.0;
    g[1] = I;
  }
  static DaCruzLaw literature() {
    DaCruzLaw l = {0.25, 1.1};
    return l;
  }
};

// Log-linear: μ = c + d ln I + e I (natural log).
struct LogLinearLaw {
  double c, d, e;
  static const char* name() { return "logLinearMuI"; }
  static const std::size_t coefficients = 3;
  static const char* coefficient(std::size_t k) {
    static const char* const n[coefficients] = {"c", "d", "e"};
    return n[k];
  }
  static LogLinearLaw from(const double* v) {
    LogLinearLaw l = {v[0], v[1], v[2]};
    return l;
  }
  static void scale_stress(double f, double* v) { v[0] *= f, v[1] *= f, v[2] *= f; }
  double mu(double I) const { return c + d * std::log(I) + e * I; }
  double dmu_dI(double I) const { return d / I + e; }
  void gradient(double I, double g[3]) const {
    g[0] = 1.0;
    g[1] = std::log(I);
    g[2] = I;
  }
};

// ν(I) = I μ'(I) / μ(I), the exponent in the well-posedness analysis (SPEC §6).
template <class Law>
double nu(const Law& law, double I) {
  return I * law.dmu_dI(I) / law.mu(I);
}

// Well-posedness coefficient (Barker et al. 2015): the 2-D incompressible equations are
// well-posed where C(I) = 4ν² − 4ν + μ²(1 − ν/2)² < 0, ill-posed where C > 0.
template <class Law>
double wellposedness(const Law& law, double I) {
  const double n = nu(law, I), m = law.mu(I);
  return 4.0 * n * n - 4.0 * n + m * m * (1.0 - 0.5 * n) * (1.0 - 0.5 * n);
}

// A root of C(I) in [lo, hi] where C changes sign, by bisection in ln I.
template <class Law>
double wellposedness_root(const Law& law, double lo, double hi) {
  double a = std::log(lo), b = std::log(hi);
  const bool rising = wellposedness(law, lo) < 0.0;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    const bool below = wellposedness(law, std::exp(m)) < 0.0;
    if (below == rising) a = m;
    else b = m;
  }
  return std::exp(0.5 * (a + b));
}

// The well-posed window (I_low, I_high) of a law: C < 0 between them. Scans ln I over
// [1e-8, 1e3] for the first sign change into and out of C < 0; {0, 0} when never well-posed.
struct Window {
  double low, high;
};
template <class Law>
Window wellposed_window(const Law& law) {
  const int n = 2200;
  const double l0 = std::log(1e-8), l1 = std::log(1e3);
  double prev = std::exp(l0);
  bool inside = wellposedness(law, prev) < 0.0;
  Window w = {inside ? prev : 0.0, 0.0};
  for (int k = 1; k <= n; ++k) {
    const double I = std::exp(l0 + (l1 - l0) * k / n);
    const bool now = wellposedness(law, I) < 0.0;
    if (now && !inside) w.low = wellposedness_root(law, prev, I);
    if (!now && inside) {
      w.high = wellposedness_root(law, prev, I);
      return w;
    }
    inside = now;
    prev = I;
  }
  w.high = inside ? std::exp(l1) : 0.0;
  return w;
}

// Linear stability of a frozen, uniform μ(I) state (SPEC §6), in the principal frame of its
// strain rate (S = D/‖D‖ = diag(1, −1)): the perturbed deviatoric stress is
//   δτ = 2η δD + S (a δp + b S:δD),
// with a = μ* = μ(1 − ν/2) and b = η(ν − 1) for the unregularised law; a = b = 0 where a
// regularisation makes the material Newtonian. The short-wave growth rate of a perturbation with
// wave vector k (cos ϑ, sin ϑ), c = cos 2ϑ, incompressible:
//   λ = −(η k²/ρ) N(c) / (1 − a c),  N(c) = (1 − ν) c² − a c + ν,  ν = 1 + b/η.
// min over c of N is positive exactly where C(I) < 0.
struct FrozenState {
  double rho;  // density [kg/m³]
  double eta;  // viscosity [Pa s]
  double a;    // pressure coefficient of the stress (μ* unregularised)
  double b;    // strain-rate coefficient [Pa s] (η(ν − 1) unregularised)
};

// The frozen state of a law at (I, p): η = μ p/|γ̇|, |γ̇| = I sqrt(p/ρ_p)/d.
template <class Law>
FrozenState frozen_state(const Law& law, double I, double p, double rho, double rho_p, double d) {
  const double m = law.mu(I), n = nu(law, I);
  const double gamma_dot = I * std::sqrt(p / rho_p) / d;
  const double eta = m * p / gamma_dot;
  FrozenState s = {rho, eta, m * (1.0 - 0.5 * n), eta * (n - 1.0)};
  return s;
}

// The regularised frozen states (SPEC §6). The viscosity cap makes the material Newtonian,
// η = ρ ν_max, where the law's η would exceed it.
inline FrozenState capped_frozen_state(const FrozenState& s, double nu_max) {
  if (s.eta <= s.rho * nu_max) return s;
  FrozenState c = {s.rho, s.rho * nu_max, 0.0, 0.0};
  return c;
}

// The minimum strain rate: below γ̇_min the law is evaluated at γ̇_min (I_m = γ̇_min d/sqrt(p/ρ_p)),
// η = μ(I_m) p/γ̇_min, so |τ| = μ(I_m) p |γ̇|/γ̇_min: a = ∂|τ|/∂p = (|γ̇|/γ̇_min) μ(I_m)(1 − ν(I_m)/2)
// and b = 0 (η does not depend on the strain rate); above γ̇_min the law's own state.
template <class Law>
FrozenState min_strain_rate_frozen_state(const Law& law, double I, double p, double rho, double rho_p, double d,
                                         double gamma_dot_min) {
  const double gamma_dot = I * std::sqrt(p / rho_p) / d;
  if (gamma_dot >= gamma_dot_min) return frozen_state(law, I, p, rho, rho_p, d);
  const double Im = gamma_dot_min * d * std::sqrt(rho_p / p), m = law.mu(Im);
  FrozenState s = {rho, m * p / gamma_dot_min, gamma_dot / gamma_dot_min * m * (1.0 - 0.5 * nu(law, Im)), 0.0};
  return s;
}

inline double growth_rate(const FrozenState& s, double kx, double ky) {
  const double k2 = kx * kx + ky * ky;
  if (k2 == 0.0) return 0.0;
  const double c = (kx * kx - ky * ky) / k2;  // cos 2ϑ
  const double nu1 = 1.0 + s.b / s.eta;
  const double N = (1.0 - nu1) * c * c - s.a * c + nu1;
  return -(s.eta * k2 / s.rho) * N / (1.0 - s.a * c);
}

// The largest short-wave growth rate over orientations at |k| = k (n samples of ϑ in [0, π/2]).
inline double max_growth_rate(const FrozenState& s, double k, int n = 2001) {
  double best = -1e300;
  for (int i = 0; i < n; ++i) {
    const double t = 0.5 * 3.14159265358979323846 * i / (n - 1);
    const double g = growth_rate(s, k * std::cos(t), k * std::sin(t));
    if (g > best) best = g;
  }
  return best;
}

// The same short-wave problem on a uniform collocated finite-volume grid of spacing h, as
// OpenFOAM discretises it (Gauss linear gradient, linear interpolation, compact Laplacian). The
// state's unit strain S (S:S = 2) is given in the grid's axes: simple shear u = γ̇ y e_x has
// S_xx = 0, S_xy = 1. Each derivative has its stencil's symbol: the compact Laplacian −|k̃|²,
// k̃_j = (2/h) sin(k_j h/2); the cell gradient, the divergence of interpolated values and the
// pressure force i k̂_j, k̂_j = sin(k_j h)/h = k̃_j cos(k_j h/2). The stress δτ − 2η δD = S σ,
// σ = a δp + b S:δD, reaches the momentum through faces: on a face normal to e_j, force S e_j σ_j
// differenced across the cell (symbol i o_j), σ_j made of derivatives q⁽ʲ⁾ there, so that the
// force is −b W δu + i a S k̂ δp with W = Σ_j o_j S e_j (q⁽ʲ⁾)ᵀ S.
// - cell: the viscosity from the cell strain rate and interpolated (OpenFOAM's laminar stress):
//   q⁽ʲ⁾ = k̂, o_j = k̂_j: the continuous law at k̂ beside the Laplacian at k̃, so the growing
//   part −b(...) loses cos²(k h/2) against η|k̃|²; growth, a few per cent of the two (min N ≈
//   −0.026 at I = 0.005), needs some 20 cells per wavelength.
// - face: the viscosity from each face's strain rate (the normal derivative compact, the others
//   interpolated): q⁽ʲ⁾_j = k̃_j, q⁽ʲ⁾_m = k̂_m cos(k_j h/2), o_j = k̃_j.
// - continuous: every symbol k.
enum class ViscosityStencil { continuous, cell, face };

struct GridWave {
  double kt[2], kh[2], c[2];  // k̃, k̂ and cos(k h/2) per axis
  double laplacian;           // |k̃|²
  double W[2][2];             // the stress's force per unit of δu, less the factor −b
  double H[2];                // S k̂: its force per unit of i a δp
};

inline GridWave grid_wave(double Sxx, double Sxy, double kx, double ky, double h, ViscosityStencil stencil) {
  GridWave g;
  const double k[2] = {kx, ky};
  const bool exact = stencil == ViscosityStencil::continuous;
  for (int j = 0; j < 2; ++j) {
    g.kt[j] = exact ? k[j] : 2.0 / h * std::sin(0.5 * k[j] * h);
    g.c[j] = exact ? 1.0 : std::cos(0.5 * k[j] * h);
    g.kh[j] = g.kt[j] * g.c[j];
  }
  g.laplacian = g.kt[0] * g.kt[0] + g.kt[1] * g.kt[1];
  const double S[2][2] = {{Sxx, Sxy}, {Sxy, -Sxx}};
  for (int r = 0; r < 2; ++r) {
    g.H[r] = S[r][0] * g.kh[0] + S[r][1] * g.kh[1];
    g.W[r][0] = g.W[r][1] = 0.0;
  }
  for (int j = 0; j < 2; ++j) {
    double q[2], o;
    if (stencil == ViscosityStencil::face) {
      for (int m = 0; m < 2; ++m) q[m] = m == j ? g.kt[m] : g.kh[m] * g.c[j];
      o = g.kt[j];
    } else {
      q[0] = g.kh[0], q[1] = g.kh[1];
      o = g.kh[j];
    }
    const double qS[2] = {q[0] * S[0][0] + q[1] * S[1][0], q[0] * S[0][1] + q[1] * S[1][1]};
    for (int r = 0; r < 2; ++r)
      for (int col = 0; col < 2; ++col) g.W[r][col] += o * S[r][j] * qS[col];
  }
  return g;
}

// The semi-discrete rate, continuity k̂·δu = 0 (δu = û t, t ⊥ k̂; the Rhie–Chow term, O(Δt) or
// O(h²/η), dropped). With K = |k̂|, n = k̂/K, G = W t:
//   ρλ = −η |k̃|² − b [t·G + a (t·H)(n·G) / (K − a n·H)].
inline double collocated_growth_rate(const FrozenState& s, double Sxx, double Sxy, double kx, double ky, double h,
                                     ViscosityStencil stencil) {
  const GridWave g = grid_wave(Sxx, Sxy, kx, ky, h, stencil);
  const double K = std::sqrt(g.kh[0] * g.kh[0] + g.kh[1] * g.kh[1]);
  if (K == 0.0) return -s.eta * g.laplacian / s.rho;  // a wave the cell gradient cannot see: Newtonian
  const double n[2] = {g.kh[0] / K, g.kh[1] / K}, t[2] = {-n[1], n[0]};
  const double G[2] = {g.W[0][0] * t[0] + g.W[0][1] * t[1], g.W[1][0] * t[0] + g.W[1][1] * t[1]};
  const double tG = t[0] * G[0] + t[1] * G[1], nG = n[0] * G[0] + n[1] * G[1];
  const double tH = t[0] * g.H[0] + t[1] * g.H[1], nH = n[0] * g.H[0] + n[1] * g.H[1];
  return -(s.eta * g.laplacian + s.b * (tG + s.a * tH * nG / (K - s.a * nH))) / s.rho;
}

// The same wave through granularInterFoam's time step (SPEC §6b), fully discrete: implicit Euler
// with the isotropic viscous term implicit; the viscosity's perturbation (σ) and the explicit
// transpose part of the stress, −(η/3) k̂ (k̂·δu), from the latest iterate — the step's start
// for one outer corrector, re-evaluated by each further one; the pressure converged (PISO),
// continuity on the fluxes with the Rhie–Chow term 1/A (A = ρ/Δt + 4η/h², the momentum
// matrix's diagonal): i k̂·δu + (|k̃|² − |k̂|²) δp / A = 0 (granularInterFoam with ddtCorr no).
// Returns ln|g|/Δt for the step's largest amplification g (of the state δu, δp).
struct TimeStepping {
  double dt;
  int outer_correctors;
};

namespace detail {
typedef std::complex<double> cplx;
// x = A⁻¹ b for a 3 × 3 system (Gaussian elimination, partial pivoting).
inline void solve3(cplx A[3][3], cplx b[3], cplx x[3]) {
  for (int c = 0; c < 3; ++c) {
    int piv = c;
    for (int r = c + 1; r < 3; ++r)
      if (std::abs(A[r][c]) > std::abs(A[piv][c])) piv = r;
    for (int k = 0; k < 3; ++k) std::swap(A[c][k], A[piv][k]);
    std::swap(b[c], b[piv]);
    for (int r = c + 1; r < 3; ++r) {
      const cplx f = A[r][c] / A[c][c];
      for (int k = c; k < 3; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = 2; r >= 0; --r) {
    cplx v = b[r];
    for (int k = r + 1; k < 3; ++k) v -= A[r][k] * x[k];
    x[r] = v / A[r][r];
  }
}
// The eigenvalue of largest modulus of a 3 × 3 matrix (its characteristic cubic by Durand–Kerner).
inline double largest_eigenvalue_modulus(const cplx M[3][3]) {
  const cplx tr = M[0][0] + M[1][1] + M[2][2];
  const cplx minors = M[0][0] * M[1][1] - M[0][1] * M[1][0] + M[0][0] * M[2][2] - M[0][2] * M[2][0] +
                      M[1][1] * M[2][2] - M[1][2] * M[2][1];
  const cplx det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                   M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                   M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  const double scale = 1.0 + std::abs(tr) + std::sqrt(std::abs(minors)) + std::cbrt(std::abs(det));
  cplx z[3] = {cplx(0.4, 0.9) * scale, cplx(0.4, 0.9) * cplx(0.4, 0.9) * scale,
               cplx(0.4, 0.9) * cplx(0.4, 0.9) * cplx(0.4, 0.9) * scale};
  for (int it = 0; it < 500; ++it) {
    for (int i = 0; i < 3; ++i) {
      const cplx f = ((z[i] - tr) * z[i] + minors) * z[i] - det;
      cplx d = 1.0;
      for (int j = 0; j < 3; ++j)
        if (j != i) d *= z[i] - z[j];
      z[i] -= f / d;
    }
  }
  return std::max(std::abs(z[0]), std::max(std::abs(z[1]), std::abs(z[2])));
}
}  // namespace detail

inline double collocated_step_rate(const FrozenState& s, double Sxx, double Sxy, double kx, double ky, double h,
                                   ViscosityStencil stencil, const TimeStepping& ts) {
  using detail::cplx;
  const GridWave g = grid_wave(Sxx, Sxy, kx, ky, h, stencil);
  const cplx I(0.0, 1.0);
  const double dt = ts.dt, rho = s.rho, eta = s.eta;
  const double A = rho / dt + 4.0 * eta / (h * h);
  const double khat2 = g.kh[0] * g.kh[0] + g.kh[1] * g.kh[1];
  cplx M[3][3];
  for (int col = 0; col < 3; ++col) {
    cplx start[3] = {0.0, 0.0, 0.0};
    start[col] = 1.0;
    cplx x[3] = {start[0], start[1], start[2]};
    for (int k = 0; k < std::max(1, ts.outer_correctors); ++k) {
      const cplx div = g.kh[0] * x[0] + g.kh[1] * x[1];
      cplx rhs[3];
      for (int r = 0; r < 2; ++r)
        rhs[r] = rho / dt * start[r] - s.b * (g.W[r][0] * x[0] + g.W[r][1] * x[1]) + I * s.a * g.H[r] * x[2] -
                 eta / 3.0 * g.kh[r] * div;
      rhs[2] = 0.0;
      cplx S[3][3] = {{rho / dt + eta * g.laplacian, 0.0, I * g.kh[0]},
                      {0.0, rho / dt + eta * g.laplacian, I * g.kh[1]},
                      {I * g.kh[0], I * g.kh[1], (g.laplacian - khat2) / A}};
      detail::solve3(S, rhs, x);
    }
    for (int r = 0; r < 3; ++r) M[r][col] = x[r];
  }
  return std::log(detail::largest_eigenvalue_modulus(M)) / dt;
}

// The Jop law with a μ_∞ I term at large I (Barker & Gray 2017, above I₁ᴺ):
// μ = (μ₁ I₀ + μ₂ I + μ_∞ I²) / (I₀ + I).
struct JopInfinityLaw {
  double mu1, mu2, I0, mu_inf;
  double mu(double I) const { return (mu1 * I0 + mu2 * I + mu_inf * I * I) / (I0 + I); }
  double dmu_dI(double I) const {
    return ((mu2 + 2.0 * mu_inf * I) * (I0 + I) - (mu1 * I0 + mu2 * I + mu_inf * I * I)) / ((I0 + I) * (I0 + I));
  }
};

// Barker & Gray (2017) partially regularised law: JopInfinityLaw above I₁ᴺ (the lower root of
// its C), sqrt(α / ln(A₋/I)) below, with A₋ making μ continuous. α < 2 is required; α = 1.9,
// μ_∞ = 0.05 are the usual values. ln A₋ = ln I₁ᴺ + α/μ(I₁ᴺ)² is kept, not A₋: A₋/I overflows
// at the creeping bed's I for a small μ(I₁ᴺ).
struct BarkerGrayLaw {
  JopInfinityLaw upper;
  double alpha, I1N, ln_A_minus;

  static const char* name() { return "BarkerGrayMuI"; }
  static const std::size_t coefficients = 5;
  static const char* coefficient(std::size_t k) {
    static const char* const n[coefficients] = {"mu1", "mu2", "I0", "muInf", "alpha"};
    return n[k];
  }
  static BarkerGrayLaw from(const double* c) { return make(c[0], c[1], c[2], c[3], c[4]); }
  static BarkerGrayLaw make(double mu1, double mu2, double I0, double mu_inf = 0.05, double alpha = 1.9) {
    const JopInfinityLaw up = {mu1, mu2, I0, mu_inf};
    const double i1 = wellposed_window(up).low;
    const double m = up.mu(i1);
    BarkerGrayLaw l = {up, alpha, i1, std::log(i1) + alpha / (m * m)};
    return l;
  }
  double mu(double I) const { return I < I1N ? std::sqrt(alpha / (ln_A_minus - std::log(I))) : upper.mu(I); }
  double dmu_dI(double I) const {
    if (I >= I1N) return upper.dmu_dI(I);
    return 0.5 * std::sqrt(alpha) * std::pow(ln_A_minus - std::log(I), -1.5) / I;
  }
};

// Non-local granular fluidity (NGF: Kamrin & Koval 2012; Henann & Kamrin 2013, 2014). The
// fluidity g = γ̇/μ spreads over the cooperativity length ξ(μ) = A d / sqrt|μ − μs|:
//   steady (2013):   A² d² ∇²g = |μ − μs| (g − g_loc(μ, p)),
//   dynamic (2014):  t₀ ∂g/∂t = A² d² ∇²g − (μs − μ) g − b μ sqrt(ρs d²/p) g²,  t₀ = d sqrt(ρs/p),
// and the stress follows from η = p/g (τ = μ p S, γ̇ = g μ). g_loc is the local law's fluidity:
// the Jop law linearised at μs, μ = μs + b I with b = (μ₂ − μs)/I₀, above μs, 0 below (as
// Henann & Kamrin calibrate it; the full Jop law has no inverse at μ ≥ μ₂). The two forms share
// g_loc as their homogeneous state and ξ for small departures from it; the dynamic one also has
// g = 0 as a solution, and a layer on a slope thinner than h_stop decays to it.
struct NonlocalFluidityLaw {
  double mu_s, mu2, I0, A;
  static const char* name() { return "nonlocalFluidity"; }
  static const std::size_t coefficients = 4;
  static const char* coefficient(std::size_t k) {
    static const char* const n[coefficients] = {"muS", "mu2", "I0", "A"};
    return n[k];
  }
  static NonlocalFluidityLaw from(const double* c) {
    NonlocalFluidityLaw l = {c[0], c[1], c[2], c[3]};
    return l;
  }
  static NonlocalFluidityLaw on(const JopLaw& j, double A) {  // μs = μ₁ of a Jop law
    NonlocalFluidityLaw l = {j.mu1, j.mu2, j.I0, A};
    return l;
  }
  static NonlocalFluidityLaw literature() {  // glass beads, Henann & Kamrin (2013)
    NonlocalFluidityLaw l = {0.3819, 0.6435, 0.278, 0.48};
    return l;
  }
  double b() const { return (mu2 - mu_s) / I0; }
  // The Jop law on the same coefficients (μ₁ = μs): the local law the OpenFOAM model's dynamic
  // form may use instead of the linearisation (localLaw Jop), as SPEC §5b allows.
  JopLaw jop() const {
    JopLaw j = {mu_s, mu2, I0};
    return j;
  }
  // The local law it reduces to where ξ is small against the flow's scale, and its inverse.
  double mu(double I) const { return mu_s + b() * I; }
  double dmu_dI(double) const { return b(); }
  double local_inertial_number(double mu_) const { return mu_ > mu_s ? (mu_ - mu_s) / b() : 0.0; }
  // g_loc = γ̇_loc / μ, γ̇_loc = I_loc sqrt(p/ρs) / d  [1/s].
  double local_fluidity(double mu_, double p, double rho_s, double d) const {
    return mu_ > mu_s ? local_inertial_number(mu_) * std::sqrt(p / rho_s) / (d * mu_) : 0.0;
  }
  // ξ(μ) = A d / sqrt|μ − μs|, infinite at μs.
  double cooperativity_length(double mu_, double d) const {
    const double dm = std::fabs(mu_ - mu_s);
    return dm > 0.0 ? A * d / std::sqrt(dm) : HUGE_VAL;
  }
  // The dynamic form's terms other than the diffusion, growth g − saturation g²: growth = μ − μs,
  // saturation = b μ sqrt(ρs d²/p).
  double dynamic_growth(double mu_) const { return mu_ - mu_s; }
  double dynamic_saturation(double mu_, double p, double rho_s, double d) const {
    return b() * mu_ * std::sqrt(rho_s * d * d / p);
  }
  double dynamic_source(double g, double mu_, double p, double rho_s, double d) const {
    return dynamic_growth(mu_) * g - dynamic_saturation(mu_, p, rho_s, d) * g * g;
  }
  double time_scale(double p, double rho_s, double d) const { return d * std::sqrt(rho_s / p); }
  // The thickness below which a layer on a rough slope (g = 0 at the base, no flux through the
  // free surface) stops, from the dynamic form linearised about g = 0: A² d² g'' + (μ − μs) g = 0
  // has a growing solution only for H > (π/2) ξ(tan θ). Infinite for tan θ ≤ μs.
  double stopping_height(double tan_theta, double d) const {
    return tan_theta > mu_s ? 0.5 * 3.14159265358979323846 * cooperativity_length(tan_theta, d) : HUGE_VAL;
  }
};

// NGF linearised about its homogeneous state g = g_loc(μ, p), μ = μs + b I (SPEC §6's frozen
// state, the fluidity following the flow at once: the steady form, or t₀ λ ≪ K; both forms of the
// fluidity equation linearise alike there). Perturbing τ = 2 (p/g) D and the fluidity equation:
//   δτ = 2η δD + S (μ δp − into_stress δg),
//   diffusion ∇²δg − uptake δg + from_strain S:δD + from_pressure δp = 0,
// with into_stress = μη, diffusion = A² d², uptake = μ, from_strain = μs/μ,
// from_pressure = (μ − μs) g/(2p). The base state (a = μ, b = 0) and this coupling are what the
// eigenproblem with the fluidity as an unknown assembles (compare/stability).
struct FluidityCoupling {
  double into_stress, diffusion, uptake, from_strain, from_pressure;
};
struct NonlocalFrozenState {
  FrozenState base;  // the stress without the fluidity's part
  FluidityCoupling fluidity;
};
inline NonlocalFrozenState nonlocal_linearisation(const NonlocalFluidityLaw& law, double I, double p, double rho,
                                                  double rho_s, double d) {
  const double m = law.mu(I);
  const double gamma_dot = I * std::sqrt(p / rho_s) / d;
  const double eta = m * p / gamma_dot, g = gamma_dot / m;
  NonlocalFrozenState s = {{rho, eta, m, 0.0},
                           {m * eta, law.A * law.A * d * d, m, law.mu_s / m, (m - law.mu_s) * g / (2.0 * p)}};
  return s;
}

// The same with δg eliminated for a wave of wavenumber k (δg = (from_strain S:δD + from_pressure
// δp)/K, K = diffusion k² + uptake): the local laws' form with
//   a = μ (1 − (μ − μs)/(2K)),  b = −η μs / K.
// At A = 0, K = μ: the linearised Jop law's a = μ(1 − ν/2), b = η(ν − 1), ν = (μ − μs)/μ. For
// A d k ≫ sqrt(μ), a → μ and b → 0: a Newtonian fluid with a pressure-dependent stress, whose
// short waves decay as −η k²/ρ.
inline FrozenState eliminate_fluidity(const NonlocalFrozenState& s, double k) {
  const FluidityCoupling& f = s.fluidity;
  const double K = f.diffusion * k * k + f.uptake;
  FrozenState out = s.base;
  out.a -= f.into_stress * f.from_pressure / K;
  out.b -= f.into_stress * f.from_strain / K;
  return out;
}
inline FrozenState nonlocal_frozen_state(const NonlocalFluidityLaw& law, double I, double p, double rho,
                                         double rho_s, double d, double k) {
  return eliminate_fluidity(nonlocal_linearisation(law, I, p, rho, rho_s, d), k);
}

}  // namespace muI
}  // namespace rheodrum

#endif
