#include "WallFilm.hpp"

#include <algorithm>

#include "BinSampling.hpp"

namespace rheodrum {

WallFilm wall_film(const ContinuumCells& c, const DrumMetrics& m, double min_depth) {
  auto radius = [&](std::size_t k, std::size_t v) {
    return std::hypot(c.polygon[(k * c.width + v) * 2], c.polygon[(k * c.width + v) * 2 + 1]);
  };
  double outer = 0;
  for (std::size_t k = 0; k < c.n; ++k)
    for (std::size_t v = 0; v < vertex_count(c, k); ++v) outer = std::max(outer, radius(k, v));
  const double on_wall = outer * (1 - 1e-6), cos_beta = std::cos(std::atan(m.slope));
  WallFilm f;
  double volume = 0, granular = 0, along = 0, wall = 0;
  for (std::size_t k = 0; k < c.n; ++k) {
    const std::size_t nv = vertex_count(c, k);
    std::size_t on = 0;
    double x = 0, y = 0;
    for (std::size_t v = 0; v < nv; ++v) {
      on += radius(k, v) >= on_wall;
      x += c.polygon[(k * c.width + v) * 2] / static_cast<double>(nv);
      y += c.polygon[(k * c.width + v) * 2 + 1] / static_cast<double>(nv);
    }
    if (on < 2 || (m.intercept + m.slope * x - y) * cos_beta < min_depth) continue;
    const double V = cell_volume(c, k), r = std::hypot(x, y);
    ++f.cells;
    volume += V, granular += V * c.alpha[k];
    along += V * (c.alpha_U[3 * k] * -y + c.alpha_U[3 * k + 1] * x) / r;  // α u·t, t the wall's direction
    wall += V * c.alpha[k] * c.omega * r;
  }
  if (f.cells > 0) f.granular_fraction = granular / volume, f.speed_over_wall = along / wall;
  return f;
}

}  // namespace rheodrum
