#pragma once
// A continuum drum case as `compare` sees it: each cell's cross-section polygon and axial extent,
// and its time-averaged granular fields, as exported by python/rheodrum/foam_cells.py.
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace rheodrum {

struct ContinuumCells {
  std::string name, case_dir, law, regularisation;
  std::string wall = "noSlip";  // the drum wall: noSlip, or coulomb with wall_friction
  double wall_friction = NAN;
  std::map<std::string, std::map<std::string, double>> coefficients;  // law → coefficient → value
  double drum_radius = 0, particle_diameter = 0, particle_density = 0, omega = 0, fill = 0, rpm = 0;
  double thickness = 0;      // axial extent of the mesh [m]
  double cells_per_bead = NAN;  // the mesh level (drumProperties cellsPerBead)
  std::vector<double> times; // the write times averaged
  std::size_t n = 0, width = 0;
  std::vector<double> polygon;  // n × width × 2, anticlockwise, NaN-padded
  std::vector<double> hz;       // axial extent of each cell
  // Time means of α and of α·q, so that bin means are Σ w α q / Σ w α.
  std::vector<double> alpha, alpha_U /* n × 3 */, alpha_p, alpha_I, alpha_mu, alpha_C, alpha_regularised,
      alpha_gamma_dot;
  // α × the variance of the cell's velocity over the times averaged (from the means of α|U|² and αU).
  std::vector<double> alpha_velocity_variance;
};

ContinuumCells read_continuum_cells(const std::string& path);

}  // namespace rheodrum
