#include "CaseConfig.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include <toml++/toml.h>

namespace rheodrum {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// An allowed interval for a number, and how to say it.
struct Range {
  double lo = -INFINITY, hi = INFINITY;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    if (std::isinf(hi)) return std::string(lo_open ? "> " : ">= ") + fmt(lo);
    return std::string(lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + (hi_open ? ")" : "]");
  }
};
constexpr Range positive{0, INFINITY, true, false};
constexpr Range non_negative{0, INFINITY, false, false};
constexpr Range unit_open{0, 1, true, true};
constexpr Range restitution{0, 1, true, false};

// Reads keys from a TOML table, remembering which were read so unknown keys can be reported.
class Reader {
 public:
  Reader(const toml::table& t, std::string origin) : t_(t), origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(origin_ + ": key '" + key + "' " + what);
  }

  double number(const std::string& key, Range r, std::optional<double> fallback = std::nullopt) {
    const toml::node* n = find(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "is missing (a number " + r.text() + ")");
    }
    if (!n->is_number()) fail(key, "must be a number " + r.text());
    const double v = n->value<double>().value();
    if (!std::isfinite(v) || !r.contains(v)) fail(key, "= " + fmt(v) + " is out of range: must be " + r.text());
    return v;
  }

  std::int64_t integer(const std::string& key, std::int64_t lo, std::optional<std::int64_t> fallback = std::nullopt) {
    const toml::node* n = find(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "is missing (an integer >= " + std::to_string(lo) + ")");
    }
    if (!n->is_integer()) fail(key, "must be an integer >= " + std::to_string(lo));
    const std::int64_t v = n->value<std::int64_t>().value();
    if (v < lo) fail(key, "= " + std::to_string(v) + " is out of range: must be >= " + std::to_string(lo));
    return v;
  }

  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt) {
    const toml::node* n = find(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "is missing (true or false)");
    }
    if (!n->is_boolean()) fail(key, "must be true or false");
    return n->value<bool>().value();
  }

  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     std::optional<std::string> fallback = std::nullopt) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
    const toml::node* n = find(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "is missing (one of " + list + ")");
    }
    if (!n->is_string()) fail(key, "must be one of " + list);
    const std::string v = n->value<std::string>().value();
    for (const auto& a : allowed)
      if (a == v) return v;
    fail(key, "= \"" + v + "\" is not allowed: must be one of " + list);
  }

  std::vector<double> numbers(const std::string& key, Range r, std::vector<double> fallback) {
    const toml::node* n = find(key);
    if (!n) return fallback;
    const toml::array* a = n->as_array();
    if (!a || a->empty()) fail(key, "must be a non-empty array of numbers " + r.text());
    std::vector<double> out;
    for (const auto& e : *a) {
      if (!e.is_number()) fail(key, "must be an array of numbers " + r.text());
      const double v = e.value<double>().value();
      if (!r.contains(v)) fail(key, "holds " + fmt(v) + ", out of range: each must be " + r.text());
      out.push_back(v);
    }
    return out;
  }

  // Every leaf that was not read is a mistake (a typo, or a key of another version).
  void reject_unknown() const { walk(t_, ""); }

  bool has(const std::string& key) const { return t_.at_path(key).node() != nullptr; }

 private:
  const toml::node* find(const std::string& key) {
    known_.insert(key);
    return t_.at_path(key).node();
  }
  void walk(const toml::table& t, const std::string& prefix) const {
    for (const auto& [k, v] : t) {
      const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (const toml::table* sub = v.as_table()) {
        walk(*sub, path);
      } else if (!known_.count(path)) {
        throw ConfigError(origin_ + ": unknown key '" + path + "' (see docs/dem-case-file.md for the keys)");
      }
    }
  }

  const toml::table& t_;
  std::string origin_;
  std::set<std::string> known_;
};

Material read_material(Reader& r, const std::string& section) {
  Material m;
  m.friction = r.number(section + ".friction", non_negative);
  m.normal_restitution = r.number(section + ".normal_restitution", restitution);
  m.tangential_restitution = r.number(section + ".tangential_restitution", restitution);
  m.contact_duration = r.number(section + ".contact_duration", positive);
  return m;
}

// --set section.key=value: the value is TOML (a number, true, "text", [1, 2]); a bare word
// that is not valid TOML is taken as a string.
void apply_override(toml::table& t, const std::string& assignment, const std::string& origin) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(origin + ": --set '" + assignment + "' must look like section.key=value");
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};
  }
  toml::table* cur = &t;
  std::size_t pos = 0;
  for (std::size_t dot; (dot = key.find('.', pos)) != std::string::npos; pos = dot + 1) {
    const std::string part = key.substr(pos, dot - pos);
    toml::node* sub = cur->get(part);
    if (!sub) sub = &cur->insert_or_assign(part, toml::table{}).first->second;
    if (!sub->is_table()) throw ConfigError(origin + ": --set '" + key + "': '" + part + "' is not a section");
    cur = sub->as_table();
  }
  cur->insert_or_assign(key.substr(pos), *parsed.get("v"));
}

}  // namespace

double CaseConfig::omega() const { return 2.0 * std::numbers::pi * rpm / 60.0; }

std::int64_t CaseConfig::resolved_bead_count() const {
  if (bead_count > 0) return bead_count;
  const double R = 0.5 * drum_diameter;
  const double bead_volume = std::numbers::pi / 6.0 * bead_diameter * bead_diameter * bead_diameter;
  return std::llround(fill * std::numbers::pi * R * R * length * bed_packing / bead_volume);
}

SystemParameters CaseConfig::system_parameters() const {
  SystemParameters p;
  p.bead_diameter = bead_diameter;
  p.bead_density = bead_density;
  p.drum_radius = 0.5 * drum_diameter;
  p.length_z = length;
  p.wall = true;
  p.gravity = Vec3{0, -g, 0};
  p.bead_material = bead_material;
  p.wall_material = wall_material;
  p.tangential_model = tangential_model;
  p.clip_normal = clip_normal;
  p.dt = dt;
  p.skin = skin * bead_diameter;
  p.overlap_limit_fraction = overlap_limit;
  return p;
}

namespace {

// The drum, the beads, gravity, the materials, the contact law, the integration and the start.
void read_physics(Reader& r, CaseConfig& c) {
  c.drum_diameter = r.number("drum.diameter", positive);
  c.length = r.number("drum.length", positive);
  c.rpm = r.number("drum.rpm", non_negative);
  c.fill = r.number("drum.fill", unit_open);
  c.bed_packing = r.number("drum.bed_packing_fraction", Range{0, 0.74048, true, false});
  c.bead_diameter = r.number("beads.diameter", positive);
  c.bead_density = r.number("beads.density", positive);
  c.bead_count = r.integer("beads.count", 0, 0);
  c.g = r.number("gravity.g", non_negative);
  c.bead_material = read_material(r, "materials.beads");
  c.wall_material = read_material(r, "materials.drum");
  c.tangential_model =
      r.choice("contact.tangential_model", {"paper", "yade"}, "paper") == "paper" ? TangentialModel::Paper : TangentialModel::Yade;
  c.clip_normal = r.boolean("contact.clip_normal_force", true);
  c.overlap_limit = r.number("contact.overlap_limit", Range{0, 0.5, true, false}, 0.05);
  const double tc = std::min(c.bead_material.contact_duration, c.wall_material.contact_duration);
  c.dt = r.number("integration.dt", Range{0, tc / 10.0, true, false});
  c.skin = r.number("neighbour.skin", Range{0, 1, true, false}, 0.1);
  c.seed = static_cast<std::uint64_t>(r.integer("initial.seed", 0));
  c.initial_speed = r.number("initial.velocity", non_negative);
  c.settle_time = r.number("initial.settle_time", non_negative);
}

// The run's phases (spin-up and sampling in seconds and steps, or in revolutions of the case's
// speed: the longer spin-up of the two holds), resolved here, so that the rest of the code sees
// seconds and steps; the steadiness tolerances; the checkpoints.
void read_phases(Reader& r, CaseConfig& c) {
  const double period = c.rpm > 0 ? 60.0 / c.rpm : INFINITY;
  const bool spin_revs = r.has("run.spinup_revolutions");
  c.spinup_time = r.number("run.spinup_time", non_negative, spin_revs ? std::optional<double>(0.0) : std::nullopt);
  if (spin_revs) {
    const double revs = r.number("run.spinup_revolutions", non_negative);
    if (revs > 0 && !(c.rpm > 0)) r.fail("run.spinup_revolutions", "needs drum.rpm > 0");
    if (revs > 0) c.spinup_time = std::max(c.spinup_time, revs * period);
  }
  c.spinup_until_steady = r.boolean("run.spinup_until_steady", false);
  const double max_revs = r.number("run.spinup_max_revolutions", positive, 3.0);
  if (c.spinup_until_steady) {
    if (!(c.rpm > 0)) r.fail("run.spinup_until_steady", "needs drum.rpm > 0 (a turning drum)");
    if (max_revs * period < c.spinup_time)
      r.fail("run.spinup_max_revolutions", "= " + fmt(max_revs) + " is shorter than the spin-up itself (" +
                                               fmt(c.spinup_time / period) + " revolutions)");
    c.spinup_max_time = max_revs * period;
  } else {
    c.spinup_max_time = c.spinup_time;
  }
  const SteadinessTolerances tol;
  c.steady_tolerance.kinetic = r.number("run.steady_tolerance_kinetic", positive, tol.kinetic);
  c.steady_tolerance.centre = r.number("run.steady_tolerance_centre", positive, tol.centre);
  c.steady_tolerance.angle_deg = r.number("run.steady_tolerance_angle", positive, tol.angle_deg);
  c.snapshots = r.integer("run.snapshots", 0);
  const double sample_revs = r.number("run.sample_revolutions", non_negative, 0.0);  // 0: sample_interval instead
  if (sample_revs > 0) {
    if (r.has("run.sample_interval"))
      r.fail("run.sample_revolutions", "and run.sample_interval both given: give one (the interval follows from the "
                                       "other; run.sample_revolutions = 0 turns it off)");
    if (!(c.rpm > 0)) r.fail("run.sample_revolutions", "needs drum.rpm > 0");
    if (c.snapshots < 1) r.fail("run.snapshots", "must be >= 1 with run.sample_revolutions");
    c.sample_interval = std::max<std::int64_t>(1, std::llround(sample_revs * period / static_cast<double>(c.snapshots) / c.dt));
  } else {
    c.sample_interval = r.integer("run.sample_interval", 1);
  }
  c.checkpoint_interval = r.integer("run.checkpoint_interval", 1, 100000);
}

// What the run writes and homogenises, and the speeds of a sweep.
void read_outputs(Reader& r, CaseConfig& c) {
  c.write_contacts = r.boolean("output.contacts", true);
  c.write_snapshots = r.boolean("output.snapshots", true);
  c.homogenise_in_situ = r.boolean("homogenise.in_situ", false);
  c.homogenise_bin = r.number("homogenise.bin", positive, 2.5);
  c.homogenise_kernel = r.choice("homogenise.kernel", {"box", "lucy", "gauss"}, "box");
  c.homogenise_regression = r.choice("homogenise.regression", {"per-component", "least-squares"}, "per-component");
  c.homogenise_axial_gradient = r.choice("homogenise.axial_gradient", {"zero", "regressed"}, "zero");
  c.homogenise_min_beads = r.number("homogenise.min_beads", non_negative, 10.0);
  c.sweep_rpm = r.numbers("sweep.rpm", non_negative, {c.rpm});
}

// Relations between keys.
void check_relations(Reader& r, const CaseConfig& c) {
  if (c.drum_diameter < 4 * c.bead_diameter)
    r.fail("drum.diameter", "= " + fmt(c.drum_diameter) + " must be at least 4 bead diameters (" +
                                fmt(4 * c.bead_diameter) + " m)");
  const double min_length = 3.0 * (1.0 + c.skin) * c.bead_diameter;
  if (c.length < min_length)
    r.fail("drum.length", "= " + fmt(c.length) + " must be at least 3 (1 + neighbour.skin) d = " + fmt(min_length) + " m");
  if (c.resolved_bead_count() < 1) r.fail("drum.fill", "gives no beads at all");

}

}  // namespace

CaseConfig parse_case(const std::string& text, const std::string& origin, const std::vector<std::string>& overrides) {
  toml::table t;
  try {
    t = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << origin << ":" << e.source().begin.line << ":" << e.source().begin.column
        << ": malformed TOML: " << e.description();
    throw ConfigError(msg.str());
  }
  for (const auto& o : overrides) apply_override(t, o, origin);

  Reader r(t, origin);
  CaseConfig c;
  read_physics(r, c);
  read_phases(r, c);
  read_outputs(r, c);
  r.reject_unknown();
  check_relations(r, c);

  std::ostringstream resolved;
  resolved << toml::toml_formatter{t};
  c.source = resolved.str();
  return c;
}

CaseConfig load_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open case file");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_case(buf.str(), path, overrides);
}

HomogeniserOptions homogeniser_options(const CaseConfig& c) {
  HomogeniserOptions o;
  o.bin_size = c.homogenise_bin;
  o.kernel = kernel_shape(c.homogenise_kernel);
  o.regression = c.homogenise_regression == "least-squares" ? Regression::LeastSquares : Regression::PerComponent;
  o.axial_gradient = c.homogenise_axial_gradient == "regressed" ? AxialGradient::Regressed : AxialGradient::Zero;
  o.min_beads = c.homogenise_min_beads;
  return o;
}

}  // namespace rheodrum
