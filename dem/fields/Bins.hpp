#pragma once
// The homogenisation grid (SPEC §3): square bins over the drum's cross-section (x, y), each
// spanning the whole periodic length, in the laboratory frame; and the averaging kernels that
// spread a bead (a point) or a contact (a segment) over them, as weights per unit volume.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace rheodrum {

class Bins {
 public:
  // Covers the disc of radius R with nx = ny = ceil(2R / width) bins, centred on the axis.
  Bins(double width, double drum_radius, double length_z) : w_(width), lz_(length_z) {
    if (!(width > 0)) throw std::invalid_argument("bin size must be > 0");
    n_ = static_cast<std::size_t>(std::ceil(2.0 * drum_radius / width - 1e-9));
    origin_ = -0.5 * static_cast<double>(n_) * width;
  }
  std::size_t nx() const { return n_; }
  std::size_t ny() const { return n_; }
  std::size_t size() const { return n_ * n_; }
  double width() const { return w_; }
  double origin() const { return origin_; }  // lower-left corner, in x and in y
  double length_z() const { return lz_; }
  double volume() const { return w_ * w_ * lz_; }
  double centre(std::size_t i) const { return origin_ + (static_cast<double>(i) + 0.5) * w_; }
  std::size_t index(std::size_t ix, std::size_t iy) const { return iy * n_ + ix; }
  // Column (or row) of a coordinate; -1 when outside the grid.
  long cell(double c) const {
    const double u = (c - origin_) / w_;
    if (!(u >= 0) || u >= static_cast<double>(n_)) return -1;
    return static_cast<long>(u);
  }
  // Bin of a point, or -1 outside.
  long bin_of(double x, double y) const {
    const long ix = cell(x), iy = cell(y);
    return ix < 0 || iy < 0 ? -1 : static_cast<long>(index(static_cast<std::size_t>(ix), static_cast<std::size_t>(iy)));
  }

 private:
  double w_, lz_, origin_;
  std::size_t n_;
};

enum class KernelShape { Box, Lucy, Gauss };

inline KernelShape kernel_shape(const std::string& name) {
  if (name == "box") return KernelShape::Box;
  if (name == "lucy") return KernelShape::Lucy;
  if (name == "gauss") return KernelShape::Gauss;
  throw std::invalid_argument("--kernel '" + name + "' is not one of box, lucy, gauss");
}

// 𝒢 with ∫𝒢 dV = 1 and ∇𝒢(0) = 0, uniform along z (so 2-D in x, y, divided by L_z).
//  box:   1/V_bin inside the bin (the reference study's choice);
//  lucy:  Lucy's quartic, support radius one bin width;
//  gauss: Gaussian, standard deviation half a bin width, cut at 3σ.
// Smooth kernels are evaluated at bin centres.
class AveragingKernel {
 public:
  AveragingKernel(KernelShape shape, const Bins& bins) : shape_(shape), b_(bins) {
    const double w = bins.width();
    reach_ = shape == KernelShape::Lucy ? w : (shape == KernelShape::Gauss ? 1.5 * w : 0.0);
  }

  // f(bin, weight [1/m³]) for a point at (x, y).
  template <class F>
  void point(double x, double y, F&& f) const {
    if (shape_ == KernelShape::Box) {
      const long bin = b_.bin_of(x, y);
      if (bin >= 0) f(static_cast<std::size_t>(bin), 1.0 / b_.volume());
      return;
    }
    const long lo_x = std::max(0L, b_.cell(std::max(x - reach_, b_.origin())));
    const long lo_y = std::max(0L, b_.cell(std::max(y - reach_, b_.origin())));
    const double top = b_.origin() + static_cast<double>(b_.nx()) * b_.width() - 1e-12;
    const long hi_x = b_.cell(std::min(x + reach_, top)), hi_y = b_.cell(std::min(y + reach_, top));
    if (lo_x < 0 || lo_y < 0 || hi_x < 0 || hi_y < 0) return;
    for (long iy = lo_y; iy <= hi_y; ++iy)
      for (long ix = lo_x; ix <= hi_x; ++ix) {
        const double dx = x - b_.centre(static_cast<std::size_t>(ix)), dy = y - b_.centre(static_cast<std::size_t>(iy));
        const double wgt = planar(std::sqrt(dx * dx + dy * dy));
        if (wgt > 0) f(b_.index(static_cast<std::size_t>(ix), static_cast<std::size_t>(iy)), wgt / b_.length_z());
      }
  }

  // f(bin, ∫₀¹ 𝒢(c_bin − (a + s (b − a))) ds) for the segment from a to b (in x, y).
  // Box: the fraction of the segment inside each bin over V_bin, exactly; the fractions of a
  // segment that lies in the grid sum to 1.
  template <class F>
  void segment(double ax, double ay, double bx, double by, F&& f) const {
    if (shape_ != KernelShape::Box) {
      // 8-point Gauss–Legendre along the segment.
      static constexpr std::array<double, 4> node{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                                  0.9602898564975363};
      static constexpr std::array<double, 4> weight{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                                    0.1012285362903763};
      for (int k = 0; k < 8; ++k) {
        const double s = 0.5 * (1.0 + (k < 4 ? -node[3 - k] : node[k - 4]));
        const double wk = 0.5 * (k < 4 ? weight[3 - k] : weight[k - 4]);
        point(ax + s * (bx - ax), ay + s * (by - ay), [&](std::size_t bin, double g) { f(bin, wk * g); });
      }
      return;
    }
    // Parameters where the segment crosses grid lines, then each piece to the bin of its middle.
    std::array<double, 64> cuts;
    std::size_t n = 0;
    cuts[n++] = 0.0;
    const auto add_crossings = [&](double a, double b) {
      if (a == b) return;
      const double lo = std::min(a, b), hi = std::max(a, b);
      for (double g = b_.origin() + std::ceil((lo - b_.origin()) / b_.width()) * b_.width(); g < hi && n < 62;
           g += b_.width())
        if (g > lo) cuts[n++] = (g - a) / (b - a);
    };
    add_crossings(ax, bx);
    add_crossings(ay, by);
    cuts[n++] = 1.0;
    std::sort(cuts.begin(), cuts.begin() + static_cast<long>(n));
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double len = cuts[k + 1] - cuts[k];
      if (len <= 0) continue;
      const double s = 0.5 * (cuts[k] + cuts[k + 1]);
      const long bin = b_.bin_of(ax + s * (bx - ax), ay + s * (by - ay));
      if (bin >= 0) f(static_cast<std::size_t>(bin), len / b_.volume());
    }
  }

 private:
  double planar(double r) const {  // per unit area
    const double w = b_.width();
    if (shape_ == KernelShape::Lucy) {
      const double h = reach_;
      if (r >= h) return 0.0;
      const double q = r / h;
      return 5.0 / (std::numbers::pi * h * h) * (1 + 3 * q) * (1 - q) * (1 - q) * (1 - q);
    }
    const double sigma = 0.5 * w;
    if (r >= 3 * sigma) return 0.0;
    return std::exp(-0.5 * r * r / (sigma * sigma)) / (2 * std::numbers::pi * sigma * sigma);
  }

  KernelShape shape_;
  const Bins& b_;
  double reach_;
};

}  // namespace rheodrum
