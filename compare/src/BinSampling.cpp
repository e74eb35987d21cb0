#include "BinSampling.hpp"

#include <algorithm>
#include <cmath>

namespace rheodrum {

namespace {
// One Sutherland–Hodgman pass: keep the part of the polygon where s·(coordinate k) ≤ s·limit.
std::vector<double> clip_half_plane(const std::vector<double>& in, int k, double limit, double s) {
  std::vector<double> out;
  const std::size_t n = in.size() / 2;
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t b = (a + 1) % n;
    const double* P = &in[2 * a];
    const double* Q = &in[2 * b];
    const bool p_in = s * (P[k] - limit) <= 0, q_in = s * (Q[k] - limit) <= 0;
    if (p_in) out.insert(out.end(), {P[0], P[1]});
    if (p_in != q_in) {
      const double t = (limit - P[k]) / (Q[k] - P[k]);
      out.insert(out.end(), {P[0] + t * (Q[0] - P[0]), P[1] + t * (Q[1] - P[1])});
    }
  }
  return out;
}

double shoelace(const std::vector<double>& p) {
  const std::size_t n = p.size() / 2;
  double a = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    a += p[2 * i] * p[2 * j + 1] - p[2 * j] * p[2 * i + 1];
  }
  return 0.5 * a;
}

}  // namespace

std::size_t vertex_count(const ContinuumCells& c, std::size_t cell) {
  std::size_t n = 0;
  while (n < c.width && !std::isnan(c.polygon[(cell * c.width + n) * 2])) ++n;
  return n;
}

double cell_volume(const ContinuumCells& c, std::size_t cell) {
  const double* xy = &c.polygon[cell * c.width * 2];
  return std::abs(shoelace(std::vector<double>(xy, xy + 2 * vertex_count(c, cell)))) * c.hz[cell];
}

double clipped_area(const double* xy, std::size_t n, double x0, double x1, double y0, double y1) {
  std::vector<double> p(xy, xy + 2 * n);
  p = clip_half_plane(p, 0, x1, 1);
  if (!p.empty()) p = clip_half_plane(p, 0, x0, -1);
  if (!p.empty()) p = clip_half_plane(p, 1, y1, 1);
  if (!p.empty()) p = clip_half_plane(p, 1, y0, -1);
  return p.size() < 6 ? 0.0 : std::abs(shoelace(p));
}

double granular_volume(const ContinuumCells& c) {
  double v = 0;
  for (std::size_t k = 0; k < c.n; ++k) v += c.alpha[k] * cell_volume(c, k);
  return v;
}

SampledContinuum sample_onto_bins(const ContinuumCells& c, const BinGrid& g) {
  const std::size_t nb = g.size(), nx = g.nx();
  SampledContinuum s;
  std::vector<double>* scalars[] = {&s.p, &s.I, &s.mu, &s.C, &s.regularised, &s.gamma_dot, &s.velocity_variance};
  const std::vector<double>* sources[] = {&c.alpha_p, &c.alpha_I, &c.alpha_mu, &c.alpha_C, &c.alpha_regularised,
                                          &c.alpha_gamma_dot, &c.alpha_velocity_variance};
  s.alpha.assign(nb, 0);
  s.granular_volume.assign(nb, 0);
  s.U.assign(3 * nb, 0);
  for (auto* v : scalars) v->assign(nb, 0);
  for (std::size_t k = 0; k < c.n; ++k) {
    const std::size_t m = vertex_count(c, k);
    const double* xy = &c.polygon[k * c.width * 2];
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (std::size_t v = 0; v < m; ++v)
      for (int d = 0; d < 2; ++d) lo[d] = std::min(lo[d], xy[2 * v + d]), hi[d] = std::max(hi[d], xy[2 * v + d]);
    const auto first = [](const std::vector<double>& e, double x) {
      return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, std::upper_bound(e.begin(), e.end(), x) - e.begin() - 1));
    };
    const std::size_t i0 = first(g.x_edges, lo[0]), j0 = first(g.y_edges, lo[1]);
    for (std::size_t j = j0; j < g.ny() && g.y_edges[j] < hi[1]; ++j)
      for (std::size_t i = i0; i < nx && g.x_edges[i] < hi[0]; ++i) {
        const double a = clipped_area(xy, m, g.x_edges[i], g.x_edges[i + 1], g.y_edges[j], g.y_edges[j + 1]);
        if (a <= 0) continue;
        const double w = a * c.hz[k];
        const std::size_t b = j * nx + i;
        s.granular_volume[b] += w * c.alpha[k];
        for (int d = 0; d < 3; ++d) s.U[3 * b + d] += w * c.alpha_U[3 * k + d];
        for (std::size_t q = 0; q < std::size(scalars); ++q) (*scalars[q])[b] += w * (*sources[q])[k];
      }
  }
  for (std::size_t j = 0; j < g.ny(); ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t b = j * nx + i;
      const double V = s.granular_volume[b];
      s.alpha[b] = V / (g.area(i, j) * c.thickness);
      const double inv = V > 0 ? 1.0 / V : NAN;
      for (int d = 0; d < 3; ++d) s.U[3 * b + d] *= inv;
      for (auto* v : scalars) (*v)[b] *= inv;
    }
  return s;
}

}  // namespace rheodrum
