#pragma once
// One DEM system: monodisperse beads in a rotating drum, periodic along z, under gravity.
// Owns the particle data, the neighbour list, the contact evaluators and the integrator step.
#include <cstdint>
#include <optional>
#include <vector>

#include "ContactLaw.hpp"
#include "DrumWall.hpp"
#include "NeighbourList.hpp"
#include "PairForce.hpp"
#include "ParticleData.hpp"
#include "TeamBarrier.hpp"
#include "WallForce.hpp"

namespace rheodrum {

struct SystemParameters {
  double bead_diameter = 3e-3;
  double bead_density = 2500;
  double drum_radius = 0.225;
  double length_z = 0.024;
  bool wall = true;                  // false: no drum (isolated collisions)
  Vec3 gravity{0, -9.81, 0};
  Material bead_material, wall_material;
  TangentialModel tangential_model = TangentialModel::Paper;
  bool clip_normal = true;
  double dt = 1.23e-6;
  double skin = 0.3e-3;              // Verlet skin [m]
  double overlap_limit_fraction = 0.05;  // of d: beyond it the run stops
  bool sort_particles = false;       // renumber the beads in space order at list rebuilds (NeighbourList::order_by_cells)

  double bead_radius() const { return 0.5 * bead_diameter; }
  double bead_mass() const;
  Vec3 bead_weight() const { return bead_mass() * gravity; }
  double bead_inertia() const { return 0.4 * bead_mass() * bead_radius() * bead_radius(); }
};

// A contact as written to snapshots: j = -1 for the wall; force on i; branch = x_i - x_j
// (for the wall, from the contact point to the bead centre).
struct ContactRecord {
  std::int64_t i, j;
  Vec3 force, branch;
};

struct Energies {
  double kinetic_translational = 0, kinetic_rotational = 0, elastic_normal = 0, gravitational = 0;
  double total() const { return kinetic_translational + kinetic_rotational + elastic_normal + gravitational; }
};

class System {
 public:
  explicit System(const SystemParameters& p);

  const SystemParameters& parameters() const { return p_; }
  ParticleData& particles() { return pd_; }
  const ParticleData& particles() const { return pd_; }
  NeighbourList& neighbours() { return nl_; }
  const NeighbourList& neighbours() const { return nl_; }
  std::vector<Vec3>& wall_springs() { return wall_springs_; }
  const std::vector<Vec3>& wall_springs() const { return wall_springs_; }
  const PairParameters& bead_bead() const { return bb_.parameters(); }
  const PairParameters& bead_wall() const { return bw_.parameters(); }

  void set_omega(double omega) { wall_.set_omega(omega); }
  double omega() const { return wall_.omega(); }
  double wall_angle() const { return wall_angle_; }
  std::int64_t step_count() const { return step_; }
  double time() const { return static_cast<double>(step_) * p_.dt; }
  void set_clock(std::int64_t step, double wall_angle) { step_ = step; wall_angle_ = wall_angle; }

  // After positions/velocities are set (or restored): (re)build the list if needed and
  // compute forces, so the next step can start with its half kick.
  void initialise(bool rebuild_list = true);
  // One velocity-Verlet step. Throws BlowUpError.
  void step() { advance(1); }
  // `steps` steps, the state complete at the end. Between two of them, the second half kick
  // waits for the next step's drift, which does it in the same pass over the beads (one gather
  // pass an advance, not one a step; bench/README.md). Throws BlowUpError, after which the state
  // is not one to continue from.
  void advance(std::int64_t steps);

  std::vector<ContactRecord> contacts() const;
  Energies energies() const;

 private:
  // What follows the forces of a step: stored in the particle data (as after initialise), also
  // the second half kick, or that kick left to the next step's drift (kick_pending_).
  enum class AfterForces { store, store_and_kick, defer_kick };
  // Forces and torques of the current state.
  void compute_forces(AfterForces after);
  // Its parts: before a parallel region; by each thread of the team; after it.
  void prepare_forces();
  void forces_in_team(AfterForces after, Offence& worst);
  void finish_forces(const Offence& worst, AfterForces after);
  void gather(bool kick);  // by each thread of a team
  void step_once(AfterForces after);
  void build_list();  // with the beads renumbered first, when sorting (forces then stale: compute_forces follows)
  void prepare_ranges();
  [[noreturn]] void report_blow_up(const Offence& o, const char* what) const;

  SystemParameters p_;
  ParticleData pd_;
  NeighbourList nl_;
  DrumWall wall_;
  ContactLaw bb_, bw_;
  std::vector<Vec3> wall_springs_;
  PairForceBuffers pair_buf_;
  WallForceBuffers wall_buf_;
  std::vector<std::uint32_t> near_wall_;  // the beads the wall loop looks at (WallForce.hpp)
  std::size_t near_wall_generation_ = static_cast<std::size_t>(-1);  // the list generation they are for
  // Scratch of the renumbering, kept between rebuilds.
  std::vector<std::uint32_t> order_;
  ParticleData spare_particles_;
  std::vector<Vec3> spring_scratch_;
  // The particles of each thread: one set balanced on the time of the pair loop, the wall loop
  // and the pushes of the chunks (their cost per bead follows its contacts: the flowing layer's
  // cost more), one on the time of the drift and the gather (the same for every bead). The
  // drift waits at a barrier of its own, so one split balanced on all of them would leave it
  // out of balance.
  ThreadRanges pair_ranges_, particle_ranges_;
  TeamBarrier barrier_;  // after the drift, and before a gather
  bool kick_pending_ = false;  // the last step's second half kick is the next drift's to do
  std::int64_t step_ = 0;
  double wall_angle_ = 0;
};

}  // namespace rheodrum
