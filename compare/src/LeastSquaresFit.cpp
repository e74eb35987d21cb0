#include "LeastSquaresFit.hpp"

namespace rheodrum {

namespace {
struct Residuals : Eigen::DenseFunctor<double> {
  Residuals(const FitModel& m, const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& sw)
      : Eigen::DenseFunctor<double>(static_cast<int>(m.parameters.size()), static_cast<int>(x.size())),
        m_(m), x_(x), y_(y), sw_(sw) {}
  int operator()(const InputType& p, ValueType& r) const {
    for (std::size_t i = 0; i < x_.size(); ++i) r(static_cast<Eigen::Index>(i)) = sw_[i] * (m_.value(x_[i], p.data()) - y_[i]);
    return 0;
  }
  int df(const InputType& p, JacobianType& j) const {
    std::vector<double> g(m_.parameters.size());
    for (std::size_t i = 0; i < x_.size(); ++i) {
      m_.gradient(x_[i], p.data(), g.data());
      for (std::size_t k = 0; k < g.size(); ++k)
        j(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = sw_[i] * g[k];
    }
    return 0;
  }
  const FitModel& m_;
  const std::vector<double>&x_, &y_, &sw_;
};
}  // namespace

const char* levenberg_marquardt_status(int status) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (status) {
    case ImproperInputParameters: return "improper input parameters";
    case RelativeReductionTooSmall: return "relative reduction of the sum of squares below ftol";
    case RelativeErrorTooSmall: return "relative change of the parameters below xtol";
    case RelativeErrorAndReductionTooSmall: return "relative reduction below ftol and change below xtol";
    case CosinusTooSmall: return "residuals orthogonal to the Jacobian (gtol)";
    case TooManyFunctionEvaluation: return "too many function evaluations";
    case FtolTooSmall: return "no further reduction possible (machine precision)";
    case XtolTooSmall: return "no further improvement of the parameters possible (machine precision)";
    case GtolTooSmall: return "residuals orthogonal to the Jacobian to machine precision";
    default: return "unknown status";
  }
}

FitResult fit(const FitModel& m, const std::vector<double>& x, const std::vector<double>& y,
              const std::vector<double>& w, int max_evaluations) {
  const std::size_t n = x.size(), k = m.parameters.size();
  if (y.size() != n || (!w.empty() && w.size() != n)) throw FitError(m.name + ": data of different lengths");
  if (n <= k)
    throw FitError(m.name + ": " + std::to_string(n) + " points for " + std::to_string(k) +
                   " parameters; need more valid bins than parameters");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || (!w.empty() && !std::isfinite(w[i])))
      throw FitError(m.name + ": point " + std::to_string(i) + " is not finite (NaN in the input)");
  std::vector<double> sw(n, 1.0);
  for (std::size_t i = 0; i < w.size(); ++i) sw[i] = std::sqrt(std::max(0.0, w[i]));

  Residuals f(m, x, y, sw);
  Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(m.start.data(), static_cast<Eigen::Index>(k));
  Eigen::LevenbergMarquardt<Residuals> lm(f);
  lm.setMaxfev(max_evaluations);
  const auto status = lm.minimize(p);
  if (status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters || !p.allFinite())
    throw FitError(m.name + ": the solver failed (status " + std::to_string(static_cast<int>(status)) + ")");
  if (status == Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation)
    throw FitNotConverged(m.name + ": not converged: Levenberg-Marquardt stopped after " + std::to_string(lm.nfev()) +
                          " function evaluations (" + levenberg_marquardt_status(status) + ")");

  Eigen::VectorXd r(n);
  f(p, r);
  Eigen::MatrixXd j(n, k);
  f.df(p, j);
  const double rss = r.squaredNorm();
  const Eigen::MatrixXd jtj = j.transpose() * j;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(jtj);
  if (lu.rank() < static_cast<Eigen::Index>(k) || lu.rcond() < 1e-14)
    throw FitError(m.name + ": the parameters are not determined by the data (e.g. all I equal)");
  const Eigen::MatrixXd cov = rss / static_cast<double>(n - k) * lu.inverse();

  FitResult out;
  out.points = n;
  out.iterations = static_cast<int>(lm.iterations());
  out.stopped_by = levenberg_marquardt_status(status);
  double wsum = 0;
  for (const double s : sw) wsum += s * s;
  out.rmse = std::sqrt(rss / wsum);
  for (std::size_t q = 0; q < k; ++q) {
    out.value.push_back(p(static_cast<Eigen::Index>(q)));
    out.std_error.push_back(std::sqrt(cov(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(q))));
  }
  return out;
}

}  // namespace rheodrum
