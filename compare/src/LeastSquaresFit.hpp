#pragma once
// Nonlinear least squares of y ≈ f(x; p) with Eigen's Levenberg–Marquardt (MINPACK), parameter
// standard errors from the Jacobian at the optimum: cov = s² (JᵀJ)⁻¹, s² = RSS / (n − k).
#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rheodrum {

class FitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// Levenberg–Marquardt stopped before any of its convergence tests held (the evaluation budget
// ran out): the last iterate is no fit.
class FitNotConverged : public FitError {
 public:
  using FitError::FitError;
};

struct FitResult {
  std::vector<double> value, std_error;
  double rmse = 0;
  std::size_t points = 0;
  int iterations = 0;
  std::string stopped_by;  // the convergence test that ended Levenberg–Marquardt (Eigen's status)
};

struct FitModel {
  std::string name;
  std::vector<std::string> parameters;
  std::vector<double> start;
  // f(x, p) and its gradient with respect to p (size k).
  std::function<double(double, const double*)> value;
  std::function<void(double, const double*, double*)> gradient;
  // For a friction law: its coefficients for μ in a stress norm f times larger (empty otherwise).
  std::function<void(double, double*)> scale_stress = {};
};

// Weights w_i ≥ 0 multiply the squared residuals (empty: unweighted). Throws FitNotConverged when
// max_evaluations run out first, FitError when the data do not determine the parameters.
FitResult fit(const FitModel& m, const std::vector<double>& x, const std::vector<double>& y,
              const std::vector<double>& w = {}, int max_evaluations = 2000);
const char* levenberg_marquardt_status(int status);

}  // namespace rheodrum
