#include "System.hpp"

#include "Drift.hpp"
#include "VelocityVerlet.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace rheodrum {

double SystemParameters::bead_mass() const {
  return bead_density * std::numbers::pi / 6.0 * bead_diameter * bead_diameter * bead_diameter;
}

namespace {
PairParameters bead_bead_parameters(const SystemParameters& p) {
  const double m = p.bead_mass(), a = p.bead_radius(), I = p.bead_inertia();
  return make_pair_parameters(p.bead_material, 0.5 * m, 2.0 / m + 2.0 * a * a / I, p.tangential_model);
}
PairParameters bead_wall_parameters(const SystemParameters& p) {
  const double m = p.bead_mass(), a = p.bead_radius(), I = p.bead_inertia();
  return make_pair_parameters(p.wall_material, m, 1.0 / m + a * a / I, p.tangential_model);
}
}  // namespace

System::System(const SystemParameters& p)
    : p_(p),
      nl_(p.bead_diameter, p.skin, p.length_z),
      wall_(p.drum_radius, 0.0),
      bb_(bead_bead_parameters(p), p.clip_normal, p.dt),
      bw_(bead_wall_parameters(p), p.clip_normal, p.dt) {}

void System::initialise(bool rebuild_list) {
  wall_springs_.resize(pd_.size());
  if (rebuild_list || nl_.needs_rebuild(pd_.position)) build_list();
  prepare_ranges();  // step() prepares them too (a restored checkpoint skips this)
  compute_forces(AfterForces::store);
}

void System::prepare_ranges() {
  pair_ranges_.prepare(pd_.size());
  particle_ranges_.prepare(pd_.size());
}

void System::build_list() {
  if (!p_.sort_particles) return nl_.build(pd_.position);
  nl_.order_by_cells(pd_.position, order_);
  pd_.renumber_for_new_forces(order_, spare_particles_);  // compute_forces follows every build_list
  reorder(wall_springs_, order_, spring_scratch_);
  nl_.build(pd_.position, order_);
}

void System::prepare_forces() {
  if (p_.wall && near_wall_generation_ != nl_.generation()) {
    find_beads_near_wall(nl_.reference_positions(), wall_, p_.bead_radius(), nl_.skin(), near_wall_, wall_buf_);
    near_wall_generation_ = nl_.generation();
  }
  pair_buf_.prepare(nl_, pd_.size(), static_cast<std::size_t>(omp_get_max_threads()));
}

void System::forces_in_team(AfterForces after, Offence& worst) {
  // The pair loop (with the wall loop on the same ranges, so that the two are balanced
  // together), then, once every pair force is summed, the gather (unless the next drift
  // reads the sums).
  const double a = p_.bead_radius();
  const double limit = p_.overlap_limit_fraction * p_.bead_diameter;
  const auto wall_forces = [&](std::size_t begin, std::size_t end) {  // the first terms of the sums
    return p_.wall ? wall_forces_between(pd_, wall_, bw_, a, limit, wall_springs_, wall_buf_, near_wall_, begin, end,
                                         pair_buf_.particle_force.data(), pair_buf_.particle_torque.data())
                   : Offence{};
  };
  pair_forces_in_team(pd_, nl_, bb_, PairLoopInput{a, limit}, pair_buf_, pair_ranges_, worst, wall_forces);
  if (after == AfterForces::defer_kick) return;
  barrier_.wait();
  if (!worst.any()) gather(after == AfterForces::store_and_kick);
}

void System::finish_forces(const Offence& worst, AfterForces after) {
  if (worst.any()) report_blow_up(worst, "overlap");
  kick_pending_ = after == AfterForces::defer_kick;
  // Each set of ranges on the times of the loops that used it (pairs and wall; drift, gather).
  pair_ranges_.rebalance();
  particle_ranges_.rebalance();
}

void System::compute_forces(AfterForces after) {
  prepare_forces();
  Offence worst;
#pragma omp parallel
  forces_in_team(after, worst);
  finish_forces(worst, after);
}

void System::gather(bool kick) {
  // Per particle: weight and contacts (wall, then pairs: summed in a fixed order by the pair
  // loop). Run by each thread of the team on its range.
  const Vec3 weight = p_.bead_weight();
  const double half_dt_m = 0.5 * p_.dt / p_.bead_mass();
  const double half_dt_I = 0.5 * p_.dt / p_.bead_inertia();
  const Vec3* pf = pair_buf_.particle_force.data();
  const Vec3* pt = pair_buf_.particle_torque.data();
  const double started = omp_get_wtime();
  const auto [begin, end] = particle_ranges_.range();
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 f = weight + pf[i];
    const Vec3 t = pt[i];
    pd_.force.set(i, f);
    pd_.torque.set(i, t);
    if (kick) {  // stage 4 of velocity Verlet (VelocityVerlet.hpp), fused to save a pass
      using velocity_verlet::kick;
      const Vec3 v = pd_.velocity.get(i), w = pd_.angular_velocity.get(i);
      pd_.velocity.set(i, {kick(v.x, half_dt_m, f.x), kick(v.y, half_dt_m, f.y), kick(v.z, half_dt_m, f.z)});
      pd_.angular_velocity.set(i, {kick(w.x, half_dt_I, t.x), kick(w.y, half_dt_I, t.y), kick(w.z, half_dt_I, t.z)});
    }
  }
  particle_ranges_.record(omp_get_wtime() - started);
}

void System::advance(std::int64_t steps) {
  for (std::int64_t k = 1; k <= steps; ++k)
    step_once(k < steps ? AfterForces::defer_kick : AfterForces::store_and_kick);
}

void System::step_once(AfterForces after) {
  const double dt = p_.dt, lz = p_.length_z;
  const double half_dt_m = 0.5 * dt / p_.bead_mass();
  const double half_dt_I = 0.5 * dt / p_.bead_inertia();
  const auto& x = pd_.position;
  const auto& v = pd_.velocity;
  const auto& w = pd_.angular_velocity;
  const VecArray& ref = nl_.reference_positions();
  const std::size_t n = pd_.size();
  if (ref.size() != n) throw std::logic_error("System::advance before System::initialise");

  // First half kick and drift; on the way, whether a particle moved beyond half the skin since
  // the list was built and whether anything became non-finite (caught before it reaches the
  // neighbour list). Most steps keep the list: their forces follow in the same parallel region
  // (one region a step, not two: its start-up cost is measured in bench/README.md).
  DriftInput in{dt, half_dt_m, half_dt_I, lz, nl_.half_skin2()};
  if (kick_pending_) {
    in.pending_force = pair_buf_.particle_force.data();
    in.pending_torque = pair_buf_.particle_torque.data();
    in.weight = p_.bead_weight();
  }
  std::int64_t beyond = 0, non_finite = 0;
  prepare_ranges();
  prepare_forces();
  Offence worst;
#pragma omp parallel
  {
    const double started = omp_get_wtime();
    const auto [begin, end] = particle_ranges_.range();
    const DriftCounts c = kick_and_drift(pd_, ref, in, begin, end);
    particle_ranges_.record(omp_get_wtime() - started);
#pragma omp atomic
    beyond += c.beyond_half_skin;
#pragma omp atomic
    non_finite += c.non_finite;
    barrier_.wait();
    if (beyond == 0 && non_finite == 0) forces_in_team(after, worst);
  }
  kick_pending_ = false;  // done by the drift
  if (non_finite > 0) {
    Offence bad;
    for (std::size_t i = 0; i < n && !bad.any(); ++i)
      if (!std::isfinite(x.x[i] + x.y[i] + x.z[i] + v.x[i] + v.y[i] + v.z[i] + w.x[i] + w.y[i] + w.z[i]))
        bad.consider(std::numeric_limits<double>::infinity(), static_cast<std::int64_t>(i), -2);
    report_blow_up(bad, "non-finite");
  }
  wall_angle_ += wall_.omega() * dt;  // (the forces do not depend on the clock)
  ++step_;
  if (beyond == 0) return finish_forces(worst, after);
  build_list();
  compute_forces(after);
}

void System::report_blow_up(const Offence& o, const char* what) const {
  std::ostringstream msg;
  const double tc = std::min(p_.bead_material.contact_duration, p_.wall_material.contact_duration);
  msg << "blow-up at step " << step_ << " (t = " << time() << " s): ";
  if (std::string(what) == "overlap") {
    msg << "particle " << pd_.id[static_cast<std::size_t>(o.particle)] << " overlaps "
        << (o.other == -1 ? std::string("the drum wall")
                          : "particle " + std::to_string(pd_.id[static_cast<std::size_t>(o.other)]))
        << " by " << 100.0 * o.value / p_.bead_diameter << " % of d (limit "
        << 100.0 * p_.overlap_limit_fraction << " %)";
  } else {
    msg << "particle " << pd_.id[static_cast<std::size_t>(o.particle)] << " has a non-finite position or velocity";
  }
  msg << ". Likely cause: time step too large (integration.dt = " << p_.dt << " s, t_c/dt = " << tc / p_.dt
      << "; stable down to about t_c/20), or beads started overlapping.";
  throw BlowUpError(msg.str());
}

std::vector<ContactRecord> System::contacts() const {
  // The pair loop's contacts, chunk by chunk: in pair order.
  std::vector<ContactRecord> out;
  const ParticleArrays p(pd_);
  for (std::size_t c = 0; c < nl_.chunk_count(); ++c)
    pair_buf_.for_contacts_of(c, [&](std::uint32_t m) {
      const std::uint32_t k = pair_buf_.pair[m], i = nl_.first()[k], j = nl_.partner()[k];
      out.push_back({pd_.id[i], pd_.id[j], pair_buf_.force[m], pair_separation(p, nl_.length_z(), i, j)});
    });
  for (const std::uint32_t i : near_wall_)  // the only beads the wall loop writes (WallForce.hpp)
    if (wall_buf_.touching[i]) out.push_back({pd_.id[i], -1, wall_buf_.force[i], pd_.position.get(i) - wall_buf_.contact_point[i]});
  return out;
}

Energies System::energies() const {
  Energies e;
  const double m = p_.bead_mass(), I = p_.bead_inertia();
  for (std::size_t i = 0; i < pd_.size(); ++i) {
    const Vec3 v = pd_.velocity.get(i), w = pd_.angular_velocity.get(i);
    e.kinetic_translational += 0.5 * m * dot(v, v);
    e.kinetic_rotational += 0.5 * I * dot(w, w);
    e.gravitational -= m * dot(p_.gravity, pd_.position.get(i));
  }
  const double a = p_.bead_radius();
  const auto& start = nl_.start();
  const auto& partner = nl_.partner();
  const auto& x = pd_.position;
  for (std::size_t i = 0; i + 1 < start.size(); ++i)
    for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const Vec3 d{x.x[i] - x.x[j], x.y[i] - x.y[j], nl_.min_image_z(x.z[i] - x.z[j])};
      const double ov = 2 * a - norm(d);
      if (ov > 0) e.elastic_normal += 0.5 * bb_.parameters().kn * ov * ov;
    }
  if (p_.wall)
    for (std::size_t i = 0; i < pd_.size(); ++i) {
      const double r = std::hypot(x.x[i], x.y[i]);
      const double ov = r + a - p_.drum_radius;
      if (ov > 0) e.elastic_normal += 0.5 * bw_.parameters().kn * ov * ov;
    }
  return e;
}

}  // namespace rheodrum
