#pragma once
// Where an error starts to rise as I falls: a hinge fit e = a + b·max(0, log10 I* − log10 I),
// b > 0 and I* chosen by least squares, its uncertainty by bootstrap over the bins; and binned medians.
#include <cstddef>
#include <cmath>
#include <vector>

namespace rheodrum {

struct ChangePoint {
  std::size_t n = 0;
  double I_star = NAN;                      // best fit
  double I_star_lo = NAN, I_star_hi = NAN;  // 16th and 84th percentiles over bootstrap resamples
  double log10_sd = NAN;                    // bootstrap standard deviation of log10 I*
  double plateau = NAN, rise_per_decade = NAN;  // a, b > 0 of the best fit (NaN: the error does not rise)
  double rise_fraction = NAN;                   // of the bootstrap resamples that show a rise
};

ChangePoint hinge_change_point(const std::vector<double>& I, const std::vector<double>& e, int resamples = 200,
                               unsigned seed = 12345);

struct BinnedMedian {
  double I_lo, I_hi, I_median, e_median, e_q25, e_q75;
  std::size_t n;
};
// Quantile bins of I with about the same number of points in each.
std::vector<BinnedMedian> binned_medians(const std::vector<double>& I, const std::vector<double>& e,
                                         std::size_t bins = 8);

double quantile(std::vector<double> v, double q);  // linear interpolation; NaN for empty v

}  // namespace rheodrum
