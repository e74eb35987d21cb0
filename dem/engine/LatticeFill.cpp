#include "LatticeFill.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace rheodrum {

void lattice_fill(const FillParameters& p, ParticleData& pd) {
  const double d = p.bead_diameter;
  const double a = 1.1 * d;  // lattice spacing: a clear gap between neighbours
  const auto layers = static_cast<std::int64_t>(std::floor(p.length_z / a));
  const double az = p.length_z / static_cast<double>(layers);
  const double reach = p.drum_radius - 0.55 * d;  // keep clear of the wall
  const auto m = static_cast<std::int64_t>(reach / a);

  std::vector<std::tuple<double, double, double>> sites;  // (y, z, x): lowest first
  for (std::int64_t iy = -m; iy <= m; ++iy)
    for (std::int64_t ix = -m; ix <= m; ++ix) {
      const double x = static_cast<double>(ix) * a, y = static_cast<double>(iy) * a;
      if (x * x + y * y > reach * reach) continue;
      for (std::int64_t iz = 0; iz < layers; ++iz) sites.emplace_back(y, (static_cast<double>(iz) + 0.5) * az, x);
    }
  if (static_cast<std::int64_t>(sites.size()) < p.count)
    throw std::invalid_argument("the fill lattice holds only " + std::to_string(sites.size()) + " beads, " +
                                std::to_string(p.count) + " asked for: lower drum.fill or drum.bed_packing_fraction");
  std::sort(sites.begin(), sites.end());

  pd.resize(static_cast<std::size_t>(p.count));
  SplitMix64 rng(p.seed);
  for (std::size_t i = 0; i < pd.size(); ++i) {
    const auto& [y, z, x] = sites[i];
    pd.position.set(i, {x, y, z});
    const double vx = (2 * rng.uniform() - 1) * p.speed;
    const double vy = (2 * rng.uniform() - 1) * p.speed;
    const double vz = (2 * rng.uniform() - 1) * p.speed;
    pd.velocity.set(i, {vx, vy, vz});
  }
}

}  // namespace rheodrum
