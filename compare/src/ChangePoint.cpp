#include "ChangePoint.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace rheodrum {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double k = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(k));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (k - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

namespace {
struct Hinge {
  double x_star, a, b, sse;
};

// Best hinge over candidate breaks at the 10th–90th percentiles of x, kept only if it explains
// the data significantly better than a constant: F = (SSE₀ − SSE) / (SSE / (n − 3)) > 9 (a
// searched break point inflates F; 9 keeps flat noise from showing a rise in most resamples).
Hinge fit_hinge(const std::vector<double>& x, const std::vector<double>& e) {
  Hinge best{NAN, NAN, NAN, INFINITY};
  const std::size_t n = x.size();
  const double mean = std::accumulate(e.begin(), e.end(), 0.0) / static_cast<double>(n);
  double sse0 = 0;
  for (double v : e) sse0 += (v - mean) * (v - mean);
  for (int c = 0; c <= 40; ++c) {
    const double xs = quantile(x, 0.1 + 0.8 * c / 40.0);
    // Linear least squares in (a, b) with regressor h = max(0, xs − x).
    double sh = 0, shh = 0, se = 0, she = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double h = std::max(0.0, xs - x[k]);
      sh += h, shh += h * h, se += e[k], she += h * e[k];
    }
    const double det = static_cast<double>(n) * shh - sh * sh;
    if (det <= 1e-12 * static_cast<double>(n) * std::max(shh, 1e-300)) continue;
    const double b = (static_cast<double>(n) * she - sh * se) / det, a = (se - b * sh) / static_cast<double>(n);
    double sse = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double r = e[k] - a - b * std::max(0.0, xs - x[k]);
      sse += r * r;
    }
    if (b > 0 && sse < best.sse) best = {xs, a, b, sse};  // only a rise as I falls is a change point
  }
  if (!(best.sse < INFINITY) || (sse0 - best.sse) / (best.sse / static_cast<double>(n - 3)) <= 9.0)
    return {NAN, NAN, NAN, INFINITY};
  return best;
}
}  // namespace

ChangePoint hinge_change_point(const std::vector<double>& I, const std::vector<double>& e, int resamples,
                               unsigned seed) {
  std::vector<double> x, y;
  for (std::size_t k = 0; k < I.size(); ++k)
    if (I[k] > 0 && std::isfinite(I[k]) && std::isfinite(e[k])) x.push_back(std::log10(I[k])), y.push_back(e[k]);
  ChangePoint c;
  c.n = x.size();
  if (c.n < 8) return c;
  const Hinge h = fit_hinge(x, y);
  if (std::isfinite(h.x_star)) {
    c.I_star = std::pow(10.0, h.x_star);
    c.plateau = h.a;
    c.rise_per_decade = h.b;
  }
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, c.n - 1);
  std::vector<double> stars, bx(c.n), by(c.n);
  for (int r = 0; r < resamples; ++r) {
    for (std::size_t k = 0; k < c.n; ++k) {
      const std::size_t j = pick(rng);
      bx[k] = x[j], by[k] = y[j];
    }
    const Hinge b = fit_hinge(bx, by);
    if (std::isfinite(b.x_star)) stars.push_back(b.x_star);
  }
  c.rise_fraction = static_cast<double>(stars.size()) / resamples;
  if (stars.size() > 1) {
    const double mean = std::accumulate(stars.begin(), stars.end(), 0.0) / static_cast<double>(stars.size());
    double v = 0;
    for (double s : stars) v += (s - mean) * (s - mean);
    c.log10_sd = std::sqrt(v / static_cast<double>(stars.size() - 1));
    c.I_star_lo = std::pow(10.0, quantile(stars, 0.16));
    c.I_star_hi = std::pow(10.0, quantile(stars, 0.84));
  }
  return c;
}

std::vector<BinnedMedian> binned_medians(const std::vector<double>& I, const std::vector<double>& e,
                                         std::size_t bins) {
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < I.size(); ++k)
    if (I[k] > 0 && std::isfinite(I[k]) && std::isfinite(e[k])) idx.push_back(k);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return I[a] < I[b]; });
  std::vector<BinnedMedian> out;
  if (idx.empty()) return out;
  bins = std::min(bins, idx.size());
  for (std::size_t b = 0; b < bins; ++b) {
    const std::size_t lo = b * idx.size() / bins, hi = (b + 1) * idx.size() / bins;
    std::vector<double> Is, es;
    for (std::size_t k = lo; k < hi; ++k) Is.push_back(I[idx[k]]), es.push_back(e[idx[k]]);
    out.push_back({Is.front(), Is.back(), quantile(Is, 0.5), quantile(es, 0.5), quantile(es, 0.25),
                   quantile(es, 0.75), Is.size()});
  }
  return out;
}

}  // namespace rheodrum
