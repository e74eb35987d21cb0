#pragma once
// The order in which beads are stored: by cells of the neighbour search, x slowest, then y, then
// z (periodic). Neighbours then sit near each other in memory, and the two threads' halves of
// the beads are the drum's left and right halves, sharing one face. (Cells along z first would
// give each half two periodic faces to share: measured -11 % at 2 threads, against +15 % for
// this order; +4 % at 1 thread.) Beads are renumbered at each list rebuild: only their storage
// order changes, never their ids.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ParticleData.hpp"

namespace rheodrum {

// order[k] = the bead that goes to place k. A stable counting sort: beads of one cell keep
// their relative order, so the result depends on the positions alone.
inline void spatial_order(const VecArray& x, double cell, double length_z, std::vector<std::uint32_t>& order,
                          std::vector<std::uint32_t>& count) {
  const std::size_t n = x.size();
  order.resize(n);
  if (n == 0) return;
  const double xmin = *std::min_element(x.x.begin(), x.x.end());
  const double ymin = *std::min_element(x.y.begin(), x.y.end());
  const double xmax = *std::max_element(x.x.begin(), x.x.end());
  const double ymax = *std::max_element(x.y.begin(), x.y.end());
  const auto cells = [cell](double extent) { return static_cast<std::size_t>(extent / cell) + 1; };
  const std::size_t nx = cells(xmax - xmin), ny = cells(ymax - ymin), nz = cells(length_z);
  const auto key = [&](std::size_t i) {
    const auto ix = std::min(static_cast<std::size_t>((x.x[i] - xmin) / cell), nx - 1);
    const auto iy = std::min(static_cast<std::size_t>((x.y[i] - ymin) / cell), ny - 1);
    const auto iz = std::min(static_cast<std::size_t>(std::max(x.z[i], 0.0) / cell), nz - 1);
    return (ix * ny + iy) * nz + iz;
  };
  count.assign(nx * ny * nz + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++count[key(i) + 1];
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  for (std::size_t i = 0; i < n; ++i) order[count[key(i)]++] = static_cast<std::uint32_t>(i);
}

}  // namespace rheodrum
