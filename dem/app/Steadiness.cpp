#include "Steadiness.hpp"

#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace rheodrum {

BedMeasures measure_bed(const System& s) {
  const ParticleData& pd = s.particles();
  const SystemParameters& p = s.parameters();
  const double m = p.bead_mass(), I = p.bead_inertia();
  double kinetic = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < pd.size(); ++i) {
    const Vec3 v = pd.velocity.get(i), w = pd.angular_velocity.get(i);
    kinetic += 0.5 * m * dot(v, v) + 0.5 * I * dot(w, w);
    sx += pd.position.x[i], sy += pd.position.y[i];
  }
  const double n = static_cast<double>(pd.size());
  return bed_measures(s.time(), kinetic, sx / n, sy / n);
}

BedMeasures bed_measures(double time, double kinetic, double com_x, double com_y) {
  BedMeasures b;
  b.time = time, b.kinetic = kinetic, b.com_x = com_x, b.com_y = com_y;
  b.angle_deg = std::abs(std::atan2(com_x, -com_y)) * 180.0 / std::numbers::pi;
  return b;
}

std::string SteadinessVerdict::text() const {
  if (!judged) return "not judged yet (less than half a revolution measured)";
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: drift over half a revolution: kinetic energy %.2f %%, centre %.2f %% R, angle %.2f deg (%.1f deg)",
                steady ? "steady" : "not steady", 100 * kinetic_drift, 100 * centre_drift, angle_drift_deg, angle_deg);
  return buf;
}

SteadinessJudge::SteadinessJudge(double period, double drum_radius, SteadinessTolerances tol)
    : period_(period), radius_(drum_radius), tol_(tol) {}

void SteadinessJudge::add(const BedMeasures& m) {
  window_.push_back(m);
  const double half = 0.5 * period_;
  while (window_.size() > 2 && m.time - window_[1].time >= half * (1 - 1e-9)) window_.pop_front();
  const bool was = verdict_.steady;
  judge();
  if (verdict_.steady && !was) steady_since_ = m.time;
  if (!verdict_.steady) steady_since_ = NAN;
}

void SteadinessJudge::judge() {
  verdict_ = {};
  const double half = 0.5 * period_;
  if (window_.size() < 3 || window_.back().time - window_.front().time < half * (1 - 1e-9)) return;
  // Least-squares slope of each measure against time, times the window's half period.
  const double n = static_cast<double>(window_.size());
  double t0 = 0;
  for (const auto& w : window_) t0 += w.time / n;
  const auto drift = [&](double BedMeasures::*q) {
    double mean = 0, stt = 0, sty = 0;
    for (const auto& w : window_) mean += w.*q / n;
    for (const auto& w : window_) stt += (w.time - t0) * (w.time - t0), sty += (w.time - t0) * (w.*q - mean);
    return std::pair{mean, sty / stt * half};
  };
  const auto [ke, dke] = drift(&BedMeasures::kinetic);
  const auto [angle, dangle] = drift(&BedMeasures::angle_deg);
  verdict_.judged = true;
  verdict_.kinetic_drift = std::abs(dke) / ke;
  verdict_.centre_drift = std::hypot(drift(&BedMeasures::com_x).second, drift(&BedMeasures::com_y).second) / radius_;
  verdict_.angle_drift_deg = std::abs(dangle);
  verdict_.angle_deg = angle;
  verdict_.steady = verdict_.kinetic_drift <= tol_.kinetic && verdict_.centre_drift <= tol_.centre &&
                    verdict_.angle_drift_deg <= tol_.angle_deg;
}

std::vector<char> SteadinessJudge::serialise() const {
  std::vector<double> v{static_cast<double>(window_.size()), steady_since_};
  for (const auto& w : window_) v.insert(v.end(), {w.time, w.kinetic, w.com_x, w.com_y, w.angle_deg});
  std::vector<char> out(v.size() * sizeof(double));
  std::memcpy(out.data(), v.data(), out.size());
  return out;
}

void SteadinessJudge::restore(const std::vector<char>& bytes) {
  std::vector<double> v(bytes.size() / sizeof(double));
  if (bytes.size() % sizeof(double) != 0 || v.size() < 2)
    throw std::invalid_argument("the checkpoint's steadiness state is damaged");
  std::memcpy(v.data(), bytes.data(), bytes.size());
  const auto count = static_cast<std::size_t>(v[0]);
  if (v.size() != 2 + 5 * count) throw std::invalid_argument("the checkpoint's steadiness state is damaged");
  window_.clear();
  for (std::size_t k = 0; k < count; ++k) {
    const double* w = &v[2 + 5 * k];
    window_.push_back({w[0], w[1], w[2], w[3], w[4]});
  }
  judge();
  steady_since_ = v[1];
}

std::int64_t steadiness_interval(double period, double dt) {
  return std::max<std::int64_t>(1, std::llround(period / 100.0 / dt));
}

}  // namespace rheodrum
