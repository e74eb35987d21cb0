#ifndef RHEODRUM_MUI_LAWS_HPP
#define RHEODRUM_MUI_LAWS_HPP
// The friction laws μ(I) of SPEC §4, their derivatives and ν = I μ'(I) / μ(I). Header-only and
// OpenFOAM-free: the one place this mathematics lives, for the fits (compare/) and the OpenFOAM
// viscosity models (continuum/). C++11, because OpenFOAM v1912's wmake rules compile with it.
#include <cmath>

namespace rheodrum {
namespace muI {

// Jop et al. (2006): μ = μ₁ + (μ₂ − μ₁) / (I₀/I + 1).
struct JopLaw {
  double mu1, mu2, I0;
  double mu(double I) const { return mu1 + (mu2 - mu1) / (I0 / I + 1.0); }
  double dmu_dI(double I) const { return (mu2 - mu1) * I0 / ((I0 + I) * (I0 + I)); }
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

}  // namespace muI
}  // namespace rheodrum

#endif
