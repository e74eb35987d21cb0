#pragma once
// Continuum cells onto the DEM's 2.5-d bins: each cell's cross-section polygon is clipped exactly
// against each bin square, and the overlap area × the cell's axial extent is its weight w there.
#include <cstddef>
#include <vector>

#include "ContinuumCells.hpp"

namespace rheodrum {

struct BinGrid {
  std::vector<double> x_edges, y_edges;  // nx + 1, ny + 1, increasing
  std::size_t nx() const { return x_edges.size() - 1; }
  std::size_t ny() const { return y_edges.size() - 1; }
  std::size_t size() const { return nx() * ny(); }
  double x(std::size_t i) const { return 0.5 * (x_edges[i] + x_edges[i + 1]); }
  double y(std::size_t j) const { return 0.5 * (y_edges[j] + y_edges[j + 1]); }
  double area(std::size_t i, std::size_t j) const {
    return (x_edges[i + 1] - x_edges[i]) * (y_edges[j + 1] - y_edges[j]);
  }
};

// Area of the part of a convex polygon (anticlockwise, n vertices) inside [x0,x1]×[y0,y1].
double clipped_area(const double* xy, std::size_t n, double x0, double x1, double y0, double y1);

// Granular fields per bin (index j·nx + i, row = y); granular means where granular_volume > 0.
struct SampledContinuum {
  std::vector<double> alpha;            // granular volume fraction of the bin (Σ w α / V_bin)
  std::vector<double> granular_volume;  // Σ w α [m³]
  std::vector<double> U;                // 3 per bin
  std::vector<double> p, I, mu, C, regularised, gamma_dot;
  std::vector<double> velocity_variance;  // granular mean of the cells' velocity variance in time [m²/s²]
};

SampledContinuum sample_onto_bins(const ContinuumCells& c, const BinGrid& g);

// A cell's vertices (its polygon is NaN-padded to c.width) and its volume (area × axial extent).
std::size_t vertex_count(const ContinuumCells& c, std::size_t cell);
double cell_volume(const ContinuumCells& c, std::size_t cell);

// Σ over cells of α × cell volume (the volume the sampling must conserve).
double granular_volume(const ContinuumCells& c);

}  // namespace rheodrum
