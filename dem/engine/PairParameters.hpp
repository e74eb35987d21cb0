#pragma once
// Pournin et al. (2001) spring-dashpot coefficients from a material's restitution and contact
// duration (SPEC §2). Damping coefficients are stored as positive magnitudes: the force law
// applies them against the relative velocity, which is what the SPEC's sign convention means.
#include <cmath>
#include <numbers>
#include <string>

namespace rheodrum {

struct Material {
  double friction = 0;                // Coulomb coefficient μ_c
  double normal_restitution = 1;      // δ_n
  double tangential_restitution = 1;  // δ_t
  double contact_duration = 1e-4;     // t_c [s]
};

// "paper": k_t, c_t exactly as the reference study printed them (k_t from δ_n, c_t without the
// factor 2). "yade": Yade's ViscElMat (k_t from δ_t, c_t doubled), the peer code's choice.
enum class TangentialModel { Paper, Yade };

inline std::string to_string(TangentialModel m) { return m == TangentialModel::Paper ? "paper" : "yade"; }

struct PairParameters {
  double kn = 0;  // normal stiffness [N/m]
  double cn = 0;  // normal damping magnitude [N s/m]
  double kt = 0;  // tangential stiffness [N/m]
  double ct = 0;  // tangential damping magnitude [N s/m]
  double mu = 0;  // Coulomb friction
};

// m_eff = (1/m1 + 1/m2)^-1; sigma = 1/m_eff + R1²/I1 + R2²/I2 (a wall contributes no R²/I term).
inline PairParameters make_pair_parameters(const Material& mat, double m_eff, double sigma,
                                           TangentialModel model) {
  constexpr double pi2 = std::numbers::pi * std::numbers::pi;
  const double tc = mat.contact_duration;
  const double ln_n = std::log(mat.normal_restitution);
  const double ln_t = std::log(mat.tangential_restitution);
  PairParameters p;
  p.kn = m_eff / (tc * tc) * (pi2 + ln_n * ln_n);
  p.cn = -2.0 * m_eff / tc * ln_n;
  if (model == TangentialModel::Paper) {
    p.kt = (pi2 + ln_n * ln_n) / (tc * tc * sigma);
    p.ct = -ln_t / (tc * sigma);
  } else {
    p.kt = (pi2 + ln_t * ln_t) / (tc * tc * sigma);
    p.ct = -2.0 * ln_t / (tc * sigma);
  }
  p.mu = mat.friction;
  return p;
}

}  // namespace rheodrum
