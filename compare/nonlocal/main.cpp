// `nonlocal-reference`: the 1-D non-local fluidity solutions (continuum/muI/NonlocalFluidity1D.hpp)
// that the OpenFOAM model is verified against, as a table on the same cells as the case.
//   nonlocal-reference planar-shear   --coefficients FILE --H 0.09 --cells 60 --p-top 500 --V 0.1 [--A 0.48]
//   nonlocal-reference inclined-layer --coefficients FILE --H 0.01 --cells 20 --tan-theta 0.45 [--A 0.48] [--p-top 0]
// planar-shear: the steady form (2013), no flux of fluidity at both walls; inclined-layer: the
// dynamic form's steady state (2014) from a uniform fluidity, g = 0 at the base and no flux at
// the free surface. Common: --d, --rho-s (particle density), --rho-bulk-g (ρ_b |g|) in SI units.
// Output: '#' lines with the law and the solution's scalars (τ, h_stop), then y u g mu p per cell.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "LawCoefficients.hpp"
#include "MuILaws.hpp"
#include "NonlocalFluidity1D.hpp"

using namespace rheodrum;

namespace {

muI::NonlocalFluidityLaw read_law(const std::string& file, double A) {
  const auto laws = read_coefficient_file(file);
  const std::string name = muI::NonlocalFluidityLaw::name();
  const auto it = laws.find(name);
  if (it == laws.end()) throw std::runtime_error(file + ": no " + name + "Coeffs");
  muI::NonlocalFluidityLaw law = muI::NonlocalFluidityLaw::from(coefficient_values(name, it->second).data());
  if (A >= 0) law.A = A;
  return law;
}

void print_table(const muI::Layer1D& layer, const std::vector<double>& g, const std::vector<double>& u) {
  std::printf("# y u g mu p\n");
  for (std::size_t i = 0; i < layer.cells(); ++i)
    std::printf("%.10g %.10g %.10g %.10g %.10g\n", layer.y(i), u[i], g[i], layer.mu[i], layer.p[i]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The 1-D non-local fluidity reference solutions (planar shear, inclined layer)"};
  app.require_subcommand(1);
  std::string file;
  double A = -1, d = 0.003, rho_s = 2500, rho_bulk_g = 1500 * 9.81, H = 0, p_top = 0, V = 0, tan_theta = 0, g0 = 10;
  std::size_t cells = 0;
  const auto common = [&](CLI::App* c) {
    c->add_option("--coefficients", file, "OpenFOAM coefficient file with nonlocalFluidityCoeffs")->required()->check(CLI::ExistingFile);
    c->add_option("--A", A, "non-local amplitude (default: the file's)")->check(CLI::NonNegativeNumber);
    c->add_option("--d", d, "particle diameter [m]")->check(CLI::PositiveNumber);
    c->add_option("--rho-s", rho_s, "particle density [kg/m3]")->check(CLI::PositiveNumber);
    c->add_option("--rho-bulk-g", rho_bulk_g, "bulk density times |g| [N/m3]")->check(CLI::PositiveNumber);
    c->add_option("--H", H, "layer thickness [m]")->required()->check(CLI::PositiveNumber);
    c->add_option("--cells", cells, "cells across the layer")->required()->check(CLI::Range(2, 1000000));
  };
  CLI::App* shear = app.add_subcommand("planar-shear", "Steady form between a fixed wall and a plate at V");
  common(shear);
  shear->add_option("--p-top", p_top, "the plate's pressure [Pa]")->required()->check(CLI::PositiveNumber);
  shear->add_option("--V", V, "the plate's velocity [m/s]")->required()->check(CLI::PositiveNumber);
  CLI::App* slope = app.add_subcommand("inclined-layer", "Dynamic form's steady state on a rough slope");
  common(slope);
  slope->add_option("--tan-theta", tan_theta, "slope tan(theta)")->required()->check(CLI::PositiveNumber);
  slope->add_option("--p-top", p_top, "pressure on the layer's top (material above it) [Pa]")->check(CLI::NonNegativeNumber);
  slope->add_option("--g0", g0, "the uniform fluidity it starts from [1/s]")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    const muI::NonlocalFluidityLaw law = read_law(file, A);
    std::printf("# nonlocalFluidity muS %.6g mu2 %.6g I0 %.6g A %.6g (b = %.6g)\n", law.mu_s, law.mu2, law.I0, law.A,
                law.b());
    if (shear->parsed()) {
      const muI::PlanarShearResult r =
          muI::planar_shear(law, H, cells, p_top, rho_bulk_g, V, rho_s, d, muI::FluidityBoundary::no_flux(),
                            muI::FluidityBoundary::no_flux());
      std::printf("# planar shear: tau %.10g Pa, plate velocity %.10g m/s\n", r.tau, r.plate_velocity);
      print_table(r.layer, r.g, r.u);
    } else {
      const muI::Layer1D layer = muI::inclined_layer(tan_theta, H, cells, rho_bulk_g, rho_s, d, p_top);
      const std::vector<double> g = muI::dynamic_steady_fluidity(
          law, layer, muI::FluidityBoundary::fixed(0.0), muI::FluidityBoundary::no_flux(), std::vector<double>(cells, g0));
      std::printf("# inclined layer: h_stop %.10g m (H/h_stop %.6g)\n", law.stopping_height(tan_theta, d),
                  H / law.stopping_height(tan_theta, d));
      print_table(layer, g, muI::velocity_from_fluidity(layer, g));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nonlocal-reference: %s\n", e.what());
    return 1;
  }
  return 0;
}
