#include "ContactExperiment.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rheodrum {

NormalLawPrediction predict_normal_collision(double delta, double tc, bool clipped) {
  if (!clipped || delta >= 1.0) return {delta, tc};
  // ξ(t) = (v0/ω) e^{-βt} sin ωt with ω = π/t_c, β = -ln δ / t_c (v0 = 1 without loss).
  const double w = std::numbers::pi / tc, beta = -std::log(delta) / tc;
  const auto xi = [&](double t) { return std::exp(-beta * t) * std::sin(w * t) / w; };
  const auto rate = [&](double t) { return std::exp(-beta * t) * (std::cos(w * t) - beta / w * std::sin(w * t)); };
  // The force k ξ + c ξ̇ (per unit mass ω0² ξ + 2β ξ̇) first vanishes in (t_c/2, t_c).
  const auto force = [&](double t) { return (w * w + beta * beta) * xi(t) + 2.0 * beta * rate(t); };
  double lo = 0.5 * tc, hi = tc;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) > 0 ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  const double v_out = -rate(t);  // then force-free flight until the overlap closes
  return {v_out, t + xi(t) / v_out};
}

double predict_sticking_tangential_restitution(const PairParameters& p, double sigma, double duration) {
  const double w0sq = p.kt * sigma, beta = 0.5 * p.ct * sigma;
  const double wd = std::sqrt(w0sq - beta * beta);  // underdamped for every physical δ
  const double t = duration;
  return -std::exp(-beta * t) * (std::cos(wd * t) - beta / wd * std::sin(wd * t));
}

namespace {

struct Probe {
  double overlap;
  Vec3 normal;  // from the second body to the first
};

Probe probe(const CollisionStart& c, const CollisionBodies& b) {
  const SystemParameters& p = c.parameters;
  const double a = p.bead_radius();
  if (c.wall) {
    const Vec3 x = b.position[0];
    const double r = std::hypot(x.x, x.y);
    return {r + a - p.drum_radius, Vec3{-x.x / r, -x.y / r, 0}};
  }
  const Vec3 d = b.position[0] - b.position[1];
  const double r = norm(d);
  return {2 * a - r, (1.0 / r) * d};
}

// Velocity of bead 0's contact point relative to the other body's.
Vec3 contact_velocity(const CollisionStart& c, const CollisionBodies& b, const Vec3& n) {
  const double a = c.parameters.bead_radius();
  const Vec3 v0 = b.velocity[0] + cross(b.angular_velocity[0], -a * n);
  if (c.wall) return v0;  // the drum is at rest
  return v0 - (b.velocity[1] + cross(b.angular_velocity[1], a * n));
}

CollisionBodies bodies_of(const System& s, std::size_t beads) {
  CollisionBodies b{};
  const ParticleData& pd = s.particles();
  for (std::size_t k = 0; k < beads; ++k) {
    b.position[k] = pd.position.get(k);
    b.velocity[k] = pd.velocity.get(k);
    b.angular_velocity[k] = pd.angular_velocity.get(k);
  }
  return b;
}

}  // namespace

CollisionStart collision_start(const SystemParameters& base, const CollisionSetup& c) {
  if (!(c.speed > 0)) throw std::invalid_argument("--speed must be > 0 (m/s)");
  if (!(c.angle_deg >= 0 && c.angle_deg < 90)) throw std::invalid_argument("--angle must be in [0, 90) degrees");
  CollisionStart out;
  out.wall = c.pair == CollisionPair::BeadWall;
  SystemParameters& p = out.parameters;
  p = base;
  p.wall = out.wall;
  p.gravity = Vec3{};
  p.length_z = 20 * p.bead_diameter;
  const double a = p.bead_radius();
  const double th = c.angle_deg * std::numbers::pi / 180.0;
  // A gap closing in the same time at any angle, so the bodies meet close to where they start.
  const double gap = 0.01 * p.bead_diameter * std::cos(th);
  const double vn = c.speed * std::cos(th), vt = c.speed * std::sin(th);
  const double zmid = 0.5 * p.length_z;
  CollisionBodies& b = out.bodies;
  b = CollisionBodies{};
  if (out.wall) {
    // At the bottom of the drum, moving down (normal: +y) and along x.
    out.beads = 1;
    b.position[0] = {0, -(p.drum_radius - a - gap), zmid};
    b.velocity[0] = {vt, -vn, 0};
  } else {
    // Along x (normal from bead 1 to bead 0: -x), sliding past each other along y.
    out.beads = 2;
    b.position[0] = {-a - 0.5 * gap, 0, zmid};
    b.position[1] = {a + 0.5 * gap, 0, zmid};
    b.velocity[0] = {0.5 * vn, 0.5 * vt, 0};
    b.velocity[1] = {-0.5 * vn, -0.5 * vt, 0};
  }
  const Material& m = out.wall ? p.wall_material : p.bead_material;
  out.max_steps = static_cast<std::int64_t>(20.0 * (m.contact_duration + gap / vn) / p.dt) + 100;
  return out;
}

CollisionMeasurement measure_collision(const CollisionStart& start, const CollisionSetup& c,
                                       const std::vector<CollisionBodies>& path) {
  const SystemParameters& p = start.parameters;
  const bool wall = start.wall;
  const Material& m = wall ? p.wall_material : p.bead_material;
  CollisionMeasurement out;
  out.material = m;
  out.dt = p.dt;
  out.predicted = predict_normal_collision(m.normal_restitution, m.contact_duration, p.clip_normal);
  {
    const System s(p);  // the pair parameters, from the engine's own code
    const double mass = p.bead_mass(), I = p.bead_inertia(), a = p.bead_radius();
    const double sigma = wall ? 1.0 / mass + a * a / I : 2.0 / mass + 2.0 * a * a / I;
    out.predicted_tangential_restitution =
        predict_sticking_tangential_restitution(wall ? s.bead_wall() : s.bead_bead(), sigma, out.predicted.duration);
  }
  if (path.empty()) throw std::runtime_error("the collision's trajectory is empty");
  Probe before = probe(start, path.front());
  const Vec3 n0 = before.normal;
  const Vec3 u_in = contact_velocity(start, path.front(), n0);
  const Vec3 v_cm_in = path.front().velocity[0];
  double t_start = -1, t_end = -1;
  std::size_t end = 0;
  for (std::size_t k = 1; k < path.size() && t_end < 0; ++k) {
    const double t_prev = static_cast<double>(k - 1) * p.dt;
    const Probe now = probe(start, path[k]);
    // Linear interpolation of the overlap's zero crossing within the step.
    const double frac = before.overlap / (before.overlap - now.overlap);
    if (t_start < 0 && now.overlap > 0) t_start = t_prev + frac * p.dt;
    else if (t_start >= 0 && now.overlap <= 0) t_end = t_prev + frac * p.dt, end = k;
    before = now;
  }
  if (t_end < 0) throw std::runtime_error("the collision did not end within 20 contact durations");

  const CollisionBodies& after = path[end];
  const Vec3 n1 = before.normal;
  const Vec3 u_out = contact_velocity(start, after, n1);
  out.duration = t_end - t_start;
  out.normal_restitution = -dot(u_out, n1) / dot(u_in, n0);
  // The normal turns a little while the bodies slide past each other: tangential quantities
  // are taken against the mean normal, the direction of a frictionless impulse.
  Vec3 nm = n0 + n1;
  nm *= 1.0 / norm(nm);
  const Vec3 ut_in = u_in - dot(u_in, nm) * nm;
  const Vec3 ut_out = u_out - dot(u_out, nm) * nm;
  const double ut_in_len = norm(ut_in);
  out.tangential_restitution = ut_in_len > 1e-9 * c.speed ? -dot(ut_out, ut_in) / (ut_in_len * ut_in_len) : 0.0;
  const Vec3 dv = after.velocity[0] - v_cm_in;
  const double dvn = dot(dv, nm);
  out.impulse_ratio = std::abs(dvn) > 0 ? norm(dv - dvn * nm) / std::abs(dvn) : 0.0;
  return out;
}

CollisionMeasurement run_collision(const SystemParameters& base, const CollisionSetup& c) {
  const CollisionStart start = collision_start(base, c);
  System s(start.parameters);
  ParticleData& pd = s.particles();
  pd.resize(start.beads);
  for (std::size_t k = 0; k < start.beads; ++k) {
    pd.position.set(k, start.bodies.position[k]);
    pd.velocity.set(k, start.bodies.velocity[k]);
  }
  s.initialise(true);
  std::vector<CollisionBodies> path{bodies_of(s, start.beads)};
  bool touched = false;
  for (std::int64_t k = 0; k < start.max_steps; ++k) {
    s.step();
    path.push_back(bodies_of(s, start.beads));
    const double overlap = probe(start, path.back()).overlap;
    if (overlap > 0) touched = true;
    else if (touched) break;  // the contact is over
  }
  return measure_collision(start, c, path);
}

}  // namespace rheodrum
