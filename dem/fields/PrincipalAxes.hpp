#pragma once
// Coaxiality and collinearity of two symmetric tensors in the drum's cross-section (SPEC §3):
// the principal direction of each nearest the drum axis (z) is dropped, the two in-plane ones
// compared.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace rheodrum {

struct InPlanePrincipal {
  double value[2];         // in-plane principal values, value[0] >= value[1]
  Eigen::Vector3d dir[2];  // their directions
};

inline InPlanePrincipal in_plane_principal(const Eigen::Matrix3d& a) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a);
  int axial = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(es.eigenvectors()(2, k)) > std::abs(es.eigenvectors()(2, axial))) axial = k;
  InPlanePrincipal p;
  int m = 0;
  for (int k = 2; k >= 0; --k)  // descending eigenvalues
    if (k != axial) {
      p.value[m] = es.eigenvalues()(k);
      p.dir[m] = es.eigenvectors().col(k);
      ++m;
    }
  return p;
}

// |λ1 − λ2| / (|λ1| + |λ2|): 0 when the in-plane directions are undefined (isotropic in plane).
inline double uniqueness(const InPlanePrincipal& p) {
  const double s = std::abs(p.value[0]) + std::abs(p.value[1]);
  return s > 0 ? std::abs(p.value[0] - p.value[1]) / s : 0.0;
}

struct Coaxiality {
  double theta_deg = std::numeric_limits<double>::quiet_NaN();  // 0..45, NaN if undefined
  double xi_delta = 0, delta_delta = 0;  // uniqueness of τ's and D's in-plane principal values
  double ratio1 = std::numeric_limits<double>::quiet_NaN(), ratio2 = ratio1;  // ξ1/δ1, ξ2/δ2
  bool defined = false;
};

// Directions count as undefined when a tensor's in-plane uniqueness is below `tolerance`.
inline Coaxiality coaxiality(const Eigen::Matrix3d& tau, const Eigen::Matrix3d& d, double tolerance = 1e-9) {
  Coaxiality c;
  const InPlanePrincipal t = in_plane_principal(tau), s = in_plane_principal(d);
  c.xi_delta = uniqueness(t);
  c.delta_delta = uniqueness(s);
  c.ratio1 = t.value[0] / s.value[0];
  c.ratio2 = t.value[1] / s.value[1];
  if (!(c.xi_delta > tolerance && c.delta_delta > tolerance)) return c;
  double best = 90;
  for (const auto& a : t.dir)
    for (const auto& b : s.dir) {
      const double cosang = std::min(1.0, std::abs(a.dot(b)) / (a.norm() * b.norm()));
      best = std::min(best, std::acos(cosang) * 180.0 / std::numbers::pi);
    }
  c.theta_deg = best;
  c.defined = true;
  return c;
}

}  // namespace rheodrum
