#include "WallContacts.hpp"

#include "FieldErrors.hpp"

#include <limits>
#include <numbers>
#include <stdexcept>

#include <toml++/toml.h>

namespace rheodrum {

namespace {

constexpr double two_pi = 2 * std::numbers::pi;

struct Xyz {
  double x, y, z;
};
double dot(const Xyz& a, const Xyz& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Xyz cross(const Xyz& a, const Xyz& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Xyz row(const std::vector<double>& v, std::size_t i) { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

// The pooled measures of a span of snapshots' sums, one value per sector, in wall_measures() order.
std::vector<std::vector<double>> pooled(const std::vector<std::vector<WallSectorSums>>& snaps, std::size_t begin,
                                        std::size_t end, std::size_t sectors, double area) {
  std::vector<std::vector<double>> m(wall_measures().size(), std::vector<double>(sectors));
  const double n = static_cast<double>(end - begin);
  for (std::size_t k = 0; k < sectors; ++k) {
    WallSectorSums t;
    for (std::size_t s = begin; s < end; ++s) {
      const WallSectorSums& x = snaps[s][k];
      t.contacts += x.contacts;
      t.sliding += x.sliding;
      t.normal_force += x.normal_force;
      t.shear_force += x.shear_force;
      t.contact_slip += x.contact_slip;
      t.centre_slip += x.centre_slip;
    }
    const double per_contact = t.contacts > 0 ? 1.0 / t.contacts : NAN;
    const double values[] = {t.contacts / n,
                             t.sliding * per_contact,
                             t.normal_force / (n * area),
                             t.shear_force / (n * area),
                             t.normal_force > 0 ? t.shear_force / t.normal_force : NAN,
                             t.contact_slip * per_contact,
                             t.centre_slip * per_contact};
    for (std::size_t q = 0; q < m.size(); ++q) m[q][k] = values[q];
  }
  return m;
}

}  // namespace

double wall_friction_of(const std::string& case_text) {
  try {
    return toml::parse(case_text)["materials"]["drum"]["friction"].value_or(std::numeric_limits<double>::quiet_NaN());
  } catch (const toml::parse_error&) {
    return NAN;
  }
}

std::size_t wall_sector(double x, double y, std::size_t sectors) {
  double psi = std::atan2(x, -y);
  if (psi < 0) psi += two_pi;
  const auto k = static_cast<std::size_t>(psi / two_pi * static_cast<double>(sectors));
  return k < sectors ? k : sectors - 1;
}

double wall_sector_centre_deg(std::size_t k, std::size_t sectors) {
  return (static_cast<double>(k) + 0.5) * 360.0 / static_cast<double>(sectors);
}

const std::vector<WallMeasure>& wall_measures() {
  static const std::vector<WallMeasure> m{
      {"contacts", "1", "bead-wall contacts per snapshot"},
      {"sliding_fraction", "1", "fraction of the contacts at the Coulomb limit (|f_t| = mu_c f_n)"},
      {"normal_stress", "Pa", "wall normal stress sigma_w = sum f_n / (R dpsi L_z)"},
      {"shear_stress", "Pa", "wall shear stress tau_w = sum f.t / (R dpsi L_z), > 0 where the wall drags the beads forward"},
      {"friction", "1", "mobilised wall friction mu_w,eff = tau_w / sigma_w"},
      {"contact_slip", "m/s", "slip of the contact points, ((v + omega x (r_c - x)) - Omega e_z x r_c) . t, mean over contacts"},
      {"centre_slip", "m/s", "slip of the contacting beads' centres, v . t - Omega (R - a), mean over contacts"}};
  return m;
}

std::vector<WallSectorSums> wall_sector_sums(const SnapshotData& s, const WallOptions& o) {
  if (o.sectors < 1) throw std::invalid_argument("wall sectors: must be ≥ 1");
  if (s.angular_velocity.size() != s.position.size())
    throw std::invalid_argument(s.path + ": the wall's slip needs the beads' angular velocities");
  std::vector<WallSectorSums> out(o.sectors);
  const std::vector<std::int64_t> rows = rows_by_id(s);
  const double a = 0.5 * s.bead_diameter, R = s.drum_radius;
  for (std::size_t c = 0; c < s.contacts(); ++c) {
    if (s.pair[2 * c + 1] != -1) continue;
    const std::size_t i = contact_bead_row(s, rows, c);
    const Xyz x = row(s.position, i), v = row(s.velocity, i), w = row(s.angular_velocity, i);
    const Xyz f = row(s.force, c), b = row(s.branch, c);
    const Xyz rc{x.x - b.x, x.y - b.y, x.z - b.z};  // the contact point on the cylinder
    const double r = std::hypot(rc.x, rc.y);
    const Xyz out_n{rc.x / r, rc.y / r, 0.0}, t{-rc.y / r, rc.x / r, 0.0};
    const double fn = -dot(f, out_n), ft = dot(f, t);
    const Xyz f_tan{f.x + fn * out_n.x, f.y + fn * out_n.y, f.z};
    const Xyz arm{rc.x - x.x, rc.y - x.y, rc.z - x.z};
    const Xyz spin = cross(w, arm);
    const double contact_slip = dot(v, t) + dot(spin, t) - s.omega * r;
    WallSectorSums& k = out[wall_sector(rc.x, rc.y, o.sectors)];
    k.contacts += 1;
    k.sliding += fn > 0 && std::sqrt(dot(f_tan, f_tan)) >= (1 - 1e-6) * o.friction * fn ? 1 : 0;
    k.normal_force += fn;
    k.shear_force += ft;
    k.contact_slip += contact_slip;
    k.centre_slip += dot(v, t) - s.omega * (R - a);
  }
  return out;
}

WallProfile WallAccumulator::finish(std::int64_t block_length) const {
  WallProfile p;
  p.sectors = o_.sectors;
  p.friction = o_.friction;
  const std::size_t n = snapshots_.size();
  if (n == 0) return p;
  const double area = g_.drum_radius * two_pi / static_cast<double>(o_.sectors) * g_.length_z;
  const auto all = pooled(snapshots_, 0, n, o_.sectors, area);
  const std::size_t len = block_length > 0 ? static_cast<std::size_t>(block_length) : 0;
  const std::size_t blocks = len > 0 ? n / len : 0;
  std::vector<std::vector<std::vector<double>>> per_block;
  for (std::size_t b = 0; b < blocks; ++b) per_block.push_back(pooled(snapshots_, b * len, (b + 1) * len, o_.sectors, area));
  std::vector<double> block_values(blocks);
  for (std::size_t q = 0; q < wall_measures().size(); ++q) {
    const WallMeasure& m = wall_measures()[q];
    Field error{std::vector<double>(o_.sectors), 1, m.unit, "statistical error (batch means) of " + m.name};
    for (std::size_t k = 0; k < o_.sectors; ++k) {
      for (std::size_t b = 0; b < blocks; ++b) block_values[b] = per_block[b][q][k];
      error.data[k] = batch_means_error(block_values);
    }
    p.measures[m.name] = Field{all[q], 1, m.unit, m.description};
    p.measures[m.name + "_err"] = std::move(error);
  }
  p.error_blocks = blocks >= batch_means_min_blocks ? static_cast<std::int64_t>(blocks) : 0;
  return p;
}

}  // namespace rheodrum
