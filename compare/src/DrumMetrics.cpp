#include "DrumMetrics.hpp"

#include <cmath>

namespace rheodrum {

namespace {
// Bilinear interpolation between bin centres, ignoring neighbours without a value.
double interpolate(const BinGrid& g, const std::vector<double>& q, std::size_t stride, std::size_t comp, double x,
                   double y) {
  const double hx = g.x_edges[1] - g.x_edges[0], hy = g.y_edges[1] - g.y_edges[0];
  const double fx = (x - g.x(0)) / hx, fy = (y - g.y(0)) / hy;
  const auto i0 = static_cast<long>(std::floor(fx)), j0 = static_cast<long>(std::floor(fy));
  double sum = 0, wsum = 0;
  for (long dj = 0; dj < 2; ++dj)
    for (long di = 0; di < 2; ++di) {
      const long i = i0 + di, j = j0 + dj;
      if (i < 0 || j < 0 || i >= static_cast<long>(g.nx()) || j >= static_cast<long>(g.ny())) continue;
      const double ax = fx - static_cast<double>(i0), ay = fy - static_cast<double>(j0);
      const double w = (di ? ax : 1 - ax) * (dj ? ay : 1 - ay);
      const double v = q[(static_cast<std::size_t>(j) * g.nx() + static_cast<std::size_t>(i)) * stride + comp];
      if (std::isnan(v) || w <= 0) continue;
      sum += w * v;
      wsum += w;
    }
  return wsum > 0 ? sum / wsum : NAN;
}

// Where a profile quantity crosses zero going down from the top (linear between points).
double first_sign_change(const std::vector<ProfilePoint>& p, double ProfilePoint::*q, std::size_t from) {
  for (std::size_t k = from + 1; k < p.size(); ++k) {
    const double a = p[k - 1].*q, b = p[k].*q;
    if (std::isnan(a) || std::isnan(b)) continue;
    if ((a > 0) != (b > 0)) return p[k - 1].depth + (p[k].depth - p[k - 1].depth) * a / (a - b);
  }
  return NAN;
}
}  // namespace

DrumMetrics drum_metrics(const BinnedFlow& f, double span, double rigid_tol) {
  const BinGrid& g = *f.grid;
  const std::size_t nx = g.nx(), ny = g.ny();
  DrumMetrics m;
  // Free surface per column: scanning down, where the occupancy first reaches 1/2.
  for (std::size_t i = 0; i < nx; ++i) {
    if (std::abs(g.x(i)) > span * f.drum_radius) continue;
    for (std::size_t j = ny; j-- > 0;) {
      const double o = f.occupancy[j * nx + i];
      if (o < kBedOccupancy) continue;
      if (j + 1 < ny) {
        const double above = f.occupancy[(j + 1) * nx + i];
        m.surface_y.push_back(g.y(j) + (g.y(j + 1) - g.y(j)) * (o - kBedOccupancy) / (o - above));
        m.surface_x.push_back(g.x(i));
      }
      break;
    }
  }
  const std::size_t count = m.surface_x.size();
  if (count < 3) return m;
  const double n = static_cast<double>(count);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < count; ++k) {
    sx += m.surface_x[k], sy += m.surface_y[k];
    sxx += m.surface_x[k] * m.surface_x[k], sxy += m.surface_x[k] * m.surface_y[k];
  }
  m.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  m.intercept = (sy - m.slope * sx) / n;
  const double beta = std::atan(m.slope);
  m.angle_deg = std::abs(beta) * 180.0 / M_PI;
  // For omega > 0 the bed rises on the right (x > 0), so down-slope is towards −x.
  const double sign = f.omega >= 0 ? 1.0 : -1.0;
  m.t_down[0] = -sign * std::cos(beta), m.t_down[1] = -sign * std::sin(beta);
  m.n[0] = -std::sin(beta), m.n[1] = std::cos(beta);
  // The centre line, sampled every quarter bin from the wall above to the wall below.
  const double h = 0.25 * (g.x_edges[1] - g.x_edges[0]);
  for (double s = f.drum_radius; s >= -f.drum_radius; s -= h) {
    const double x = s * m.n[0], y = s * m.n[1];
    ProfilePoint p{s, NAN, interpolate(g, f.occupancy, 1, 0, x, y), NAN, NAN, NAN};
    const double vx = interpolate(g, f.v, 3, 0, x, y), vy = interpolate(g, f.v, 3, 1, x, y);
    p.u_down = vx * m.t_down[0] + vy * m.t_down[1];
    // Drum-frame: subtract the wall's rigid rotation Ω e_z × x.
    p.u_down_drum = (vx + f.omega * y) * m.t_down[0] + (vy - f.omega * x) * m.t_down[1];
    if (!f.v_err.empty())  // the components' errors taken as independent
      p.u_down_err = std::hypot(interpolate(g, f.v_err, 3, 0, x, y) * m.t_down[0],
                                interpolate(g, f.v_err, 3, 1, x, y) * m.t_down[1]);
    m.profile.push_back(p);
  }
  std::size_t top = m.profile.size();
  for (std::size_t k = 1; k < m.profile.size(); ++k) {
    const double a = m.profile[k - 1].occupancy, b = m.profile[k].occupancy;
    if (!std::isnan(a) && !std::isnan(b) && a < kBedOccupancy && b >= kBedOccupancy) {
      m.surface_s = m.profile[k - 1].s + (m.profile[k].s - m.profile[k - 1].s) * (kBedOccupancy - a) / (b - a);
      top = k;
      break;
    }
  }
  if (top == m.profile.size()) return m;
  for (auto& p : m.profile) p.depth = m.surface_s - p.s;
  m.surface_velocity = m.profile[top].u_down;
  m.layer_thickness = first_sign_change(m.profile, &ProfilePoint::u_down, top);
  const double tol = rigid_tol * std::abs(f.omega) * f.drum_radius;
  for (std::size_t k = top; k < m.profile.size(); ++k) {
    bool rigid_below = true;
    for (std::size_t q = k; q < m.profile.size() && rigid_below; ++q)
      if (m.profile[q].occupancy >= kBedOccupancy && std::abs(m.profile[q].u_down_drum) > tol) rigid_below = false;
    if (rigid_below) {
      m.equilibrium_depth = m.profile[k].depth;
      break;
    }
  }
  return m;
}

const char* region_name(int r) {
  switch (r) {
    case kFlowing: return "flowing";
    case kRising: return "rising";
    case kCreeping: return "creeping";
    default: return "outside";
  }
}

const char* const kRegionCodes = "-1 outside the valid bed, 0 flowing layer, 1 rising bed, 2 creeping zone";

std::vector<int> classify_regions(const BinnedFlow& f, const DrumMetrics& m, const std::vector<char>& in_bed,
                                  double rigid_tol) {
  const BinGrid& g = *f.grid;
  std::vector<int> r(g.size(), kOutside);
  const double vw = std::abs(f.omega) * f.drum_radius;
  for (std::size_t j = 0; j < g.ny(); ++j)
    for (std::size_t i = 0; i < g.nx(); ++i) {
      const std::size_t b = j * g.nx() + i;
      const double* v = &f.v[3 * b];
      if (!in_bed[b] || !std::isfinite(v[0]) || !std::isfinite(v[1])) continue;
      const double x = g.x(i), y = g.y(j);
      const double s = std::hypot(v[0] + f.omega * y, v[1] - f.omega * x) / vw;
      const double down = v[0] * m.t_down[0] + v[1] * m.t_down[1];
      r[b] = s < rigid_tol ? kRising : (down > 0 ? kFlowing : kCreeping);
    }
  return r;
}

}  // namespace rheodrum
