#pragma once
// The mesh uncertainty of a continuum quantity (SPEC §7): Richardson extrapolation and Roache's
// grid convergence index from two or three meshes refined by one ratio r,
//   GCI = F_s |f₁ − f₂| / (r^p − 1)   (f₁ the finest),
// with the observed order p from three levels (F_s = 1.25) or an assumed one from two (F_s = 3).
// The observed order is p = ln|(f₃ − f₂)/(f₂ − f₁)| / ln r; the GCI takes min(p, formal order)
// (a larger observed order would shrink the band on luck). Three levels that do not converge
// monotonically fall back to the two finest with the assumed order, and say which.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace rheodrum {

struct MeshUncertainty {
  int levels = 0;
  std::string convergence;  // monotone | oscillatory | divergent | unchanged | two levels
  double observed_order = NAN;  // from three levels (NaN with two)
  double order = NAN;           // the order the GCI used
  double safety = NAN;          // F_s
  double extrapolated = NAN;    // Richardson's estimate of the mesh-independent value
  double gci = NAN;             // the band's half-width, in the quantity's units, on the finest mesh
};

struct GciOptions {
  double assumed_order = 1.0;  // with two levels (and as the fallback); see docs/continuum.md
  double formal_order = 2.0;   // the largest order the GCI uses
};

// f: the quantity on each mesh, finest first (2 or 3 values); r > 1 the refinement ratio.
inline MeshUncertainty mesh_uncertainty(const std::vector<double>& f, double r, const GciOptions& o = {}) {
  MeshUncertainty u;
  u.levels = static_cast<int>(f.size());
  if (!(r > 1) || f.size() < 2 || f.size() > 3) return u;
  for (double v : f)
    if (!std::isfinite(v)) return u;
  const double e21 = f[1] - f[0];
  const double e32 = f.size() == 3 ? f[2] - f[1] : NAN;
  if (f.size() == 3 && e21 == 0 && e32 == 0) {
    u.convergence = "unchanged", u.order = o.formal_order, u.safety = 1.25, u.extrapolated = f[0], u.gci = 0;
    return u;
  }
  if (f.size() == 3) {
    u.observed_order = std::log(std::fabs(e32 / e21)) / std::log(r);
    const double ratio = e21 / e32;  // in (0, 1): monotone convergence
    const bool monotone = ratio > 0 && ratio < 1 && std::isfinite(u.observed_order);
    u.convergence = monotone ? "monotone" : ratio < 0 ? "oscillatory" : "divergent";
  } else {
    u.convergence = "two levels";
  }
  const bool observed = u.convergence == "monotone";
  u.order = observed ? std::min(u.observed_order, o.formal_order) : o.assumed_order;
  u.safety = observed ? 1.25 : 3.0;
  const double rp = std::pow(r, u.order);
  u.extrapolated = f[0] + (f[0] - f[1]) / (rp - 1);
  u.gci = u.safety * std::fabs(e21) / (rp - 1);
  return u;
}

}  // namespace rheodrum
