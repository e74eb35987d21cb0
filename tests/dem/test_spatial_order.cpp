// Beads renumbered in space order at list rebuilds: storage changes, physics does not. The
// same settling drum with and without renumbering stays the same bead for bead (by id) to
// rounding, through many rebuilds; contact springs carried across renumbering included.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "Checkpoint.hpp"
#include "LatticeFill.hpp"
#include "System.hpp"
#include "TestSupport.hpp"

namespace rheodrum {
namespace {

// The tiny drum, filled and run for a while (beads settled, contacts with history).
System settled_drum() {
  const CaseConfig c = test::tiny_case();
  System s(c.system_parameters());
  const SystemParameters& p = s.parameters();
  lattice_fill({c.resolved_bead_count(), p.bead_diameter, p.drum_radius, p.length_z, c.initial_speed, c.seed},
               s.particles());
  s.set_omega(c.omega());
  s.initialise(true);
  for (int k = 0; k < 20000; ++k) s.step();
  return s;
}

// That state, restored into a System with or without renumbering, its list rebuilt (so the
// sorting one renumbers at once), then run on for `steps`.
System continued(const std::string& checkpoint, bool sort, int steps) {
  const CaseConfig c = test::tiny_case();
  SystemParameters p = c.system_parameters();
  p.sort_particles = sort;
  System s(p);
  read_checkpoint(checkpoint, s);
  s.set_omega(c.omega());
  s.initialise(true);
  for (int k = 0; k < steps; ++k) s.step();
  return s;
}

TEST(SpatialOrder, RenumberingTheBeadsChangesNoPhysics) {
  const std::string checkpoint = test::scratch_dir("spatial-order") + "/settled.bin";
  write_checkpoint(checkpoint, settled_drum(), 0);
  // Long enough for several rebuilds, short enough that rounding differences (the sums run in
  // another order) have not yet grown, as they do in any granular flow.
  const int steps = 400;
  const System plain = continued(checkpoint, false, steps), sorted = continued(checkpoint, true, steps);
  const ParticleData &a = plain.particles(), &b = sorted.particles();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(sorted.neighbours().rebuild_count(), 2u) << "the test needs rebuilds";
  std::size_t moved = 0;
  double worst = 0;
  const double d = plain.parameters().bead_diameter;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const auto id = static_cast<std::size_t>(b.id[k]);
    ASSERT_EQ(a.id[id], b.id[k]) << "the plain run keeps bead k at place k";
    moved += id != k;
    worst = std::max(worst, norm(a.position.get(id) - b.position.get(k)) / d);
    worst = std::max(worst, norm(a.angular_velocity.get(id) - b.angular_velocity.get(k)) * 1e-3);
  }
  EXPECT_GT(moved, b.size() / 2) << "the beads should have been renumbered";
  EXPECT_LT(worst, 1e-9) << "positions (in d) or spins differ beyond rounding";
  // The contact history went with the beads: each pair's spring, seen from its lower id.
  const auto springs_by_ids = [](const System& sys) {
    std::map<std::pair<std::int64_t, std::int64_t>, Vec3> out;
    const auto& nl = sys.neighbours();
    const auto& id = sys.particles().id;
    for (std::size_t k = 0; k < nl.pair_count(); ++k) {
      const std::int64_t i = id[nl.first()[k]], j = id[nl.partner()[k]];
      if (norm(nl.springs()[k]) > 0) out[{std::min(i, j), std::max(i, j)}] = i < j ? nl.springs()[k] : -nl.springs()[k];
    }
    return out;
  };
  const auto sa = springs_by_ids(plain), sb = springs_by_ids(sorted);
  EXPECT_GT(sa.size(), a.size() / 2) << "the test needs many contacts with history";
  ASSERT_EQ(sa.size(), sb.size());
  for (const auto& [pair, spring] : sa) {
    ASSERT_TRUE(sb.count(pair)) << "pair " << pair.first << "-" << pair.second;
    // Positions agree to ~1e-12 d (a few 1e-15 m): springs of a few nm can differ by as much.
    EXPECT_LT(norm(sb.at(pair) - spring), 1e-6 * norm(spring) + 1e-14) << "pair " << pair.first << "-" << pair.second;
  }
}

}  // namespace
}  // namespace rheodrum
