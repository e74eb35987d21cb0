#include "ContinuumCells.hpp"

#include <algorithm>
#include <stdexcept>

#include "Hdf5File.hpp"
#include "LawCoefficients.hpp"

namespace rheodrum {

ContinuumCells read_continuum_cells(const std::string& path) {
  const Hdf5File f = Hdf5File::open_read(path);
  if (f.read_string_attribute("/", "format") != "rheodrum-foam-cells")
    throw std::runtime_error(path + ": not a continuum export (format attribute)");
  ContinuumCells c;
  c.name = f.read_string_attribute("/", "name");
  c.case_dir = f.read_string_attribute("/", "case");
  c.law = f.read_string_attribute("/", "law");
  c.regularisation = f.read_string_attribute("/", "regularisation");
  if (f.has_attribute("/", "wall")) c.wall = f.read_string_attribute("/", "wall");
  if (f.has_attribute("/", "wallFriction")) c.wall_friction = f.read_double_attribute("/", "wallFriction");
  for (const std::string& law : f.group_names("/coefficients"))
    for (const std::string& k : coefficient_names(law))
      c.coefficients[law][k] = f.read_double_attribute("/coefficients/" + law, k);
  c.drum_radius = f.read_double_attribute("/", "drumRadius");
  c.particle_diameter = f.read_double_attribute("/", "particleDiameter");
  c.particle_density = f.read_double_attribute("/", "particleDensity");
  c.omega = f.read_double_attribute("/", "omega");
  c.fill = f.read_double_attribute("/", "fill");
  c.rpm = f.read_double_attribute("/", "rpm");
  c.thickness = f.read_double_attribute("/", "thickness");
  if (f.has_attribute("/", "cellsPerBead")) c.cells_per_bead = f.read_double_attribute("/", "cellsPerBead");
  std::size_t rows = 0, cols = 0;
  c.times = f.read_doubles("times", rows, cols);
  c.polygon = f.read_doubles("polygon", rows, cols);
  c.n = rows;
  c.width = cols / 2;
  auto column = [&](const char* name, std::size_t per_cell) {
    std::size_t r = 0, k = 0;
    std::vector<double> v = f.read_doubles(name, r, k);
    if (r != c.n || k != per_cell) throw std::runtime_error(path + ": " + name + " has the wrong shape");
    return v;
  };
  c.hz = column("hz", 1);
  c.alpha = column("alpha", 1);
  c.alpha_U = column("alpha_U", 3);
  c.alpha_p = column("alpha_p", 1);
  c.alpha_I = column("alpha_I", 1);
  c.alpha_mu = column("alpha_mu", 1);
  c.alpha_C = column("alpha_C", 1);
  c.alpha_regularised = column("alpha_regularised", 1);
  c.alpha_gamma_dot = column("alpha_gamma_dot", 1);
  const std::vector<double> aU2 = column("alpha_U2", 1);
  c.alpha_velocity_variance.resize(c.n);
  for (std::size_t k = 0; k < c.n; ++k) {
    const double a = c.alpha[k];
    double mean2 = 0;
    for (int d = 0; d < 3; ++d) mean2 += c.alpha_U[3 * k + d] * c.alpha_U[3 * k + d];
    c.alpha_velocity_variance[k] = a > 0 ? std::max(0.0, aU2[k] - mean2 / a) : 0.0;
  }
  return c;
}

}  // namespace rheodrum
