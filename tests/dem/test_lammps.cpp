// The case on LAMMPS (dem/lammps): its contact law against ours in single collisions, its dumps
// read into our snapshot layout, a missing LAMMPS named, and a run that stops, resumes and starts
// from a run of our engine.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ContactExperiment.hpp"
#include "Hdf5File.hpp"
#include "LammpsCollision.hpp"
#include "LammpsFiles.hpp"
#include "LammpsRun.hpp"
#include "SnapshotReader.hpp"
#include "TestSupport.hpp"

using namespace rheodrum;
namespace fs = std::filesystem;

namespace {

SystemParameters quick_parameters(bool clip) {
  std::vector<std::string> o;
  if (!clip) o.push_back("contact.clip_normal_force=false");
  return load_case(test::quick_case_path(), o).system_parameters();
}

CollisionSetup setup(CollisionPair pair, double angle) {
  CollisionSetup s;
  s.pair = pair;
  s.angle_deg = angle;
  return s;
}

}  // namespace

// With the normal force clipped (the drum's law), pair granular and the wall fix's granular model
// are our law: the same restitution and duration; the tangential outcome differs only by LAMMPS's
// lever arm (the distance to the contact point, not the radius) between beads.
TEST(Lammps, CollisionsAreOurLawWithTheNormalForceClipped) {
  const SystemParameters p = quick_parameters(true);
  for (const CollisionPair pair : {CollisionPair::BeadBead, CollisionPair::BeadWall})
    for (const double angle : {0.0, 30.0, 80.0}) {
      const CollisionMeasurement ours = run_collision(p, setup(pair, angle));
      const CollisionMeasurement theirs = run_collision_lammps(p, setup(pair, angle), {});
      const std::string what = (pair == CollisionPair::BeadWall ? "bead-wall at " : "bead-bead at ") + std::to_string(angle);
      EXPECT_NEAR(theirs.normal_restitution, ours.normal_restitution, 2e-5) << what;
      EXPECT_NEAR(theirs.duration, ours.duration, 1e-4 * ours.duration) << what;
      EXPECT_NEAR(theirs.tangential_restitution, ours.tangential_restitution, 1e-3) << what;
      EXPECT_NEAR(theirs.impulse_ratio, ours.impulse_ratio, 1e-3) << what;
    }
}

// Without the clip the normal law is still ours, but LAMMPS bounds friction by |F_n| while the
// normal force pulls, where ours allows none: the tangential restitution at the wall differs.
TEST(Lammps, UnclippedFrictionIsBoundedByTheMagnitudeOfThePull) {
  const SystemParameters p = quick_parameters(false);
  const CollisionMeasurement ours = run_collision(p, setup(CollisionPair::BeadWall, 30));
  const CollisionMeasurement theirs = run_collision_lammps(p, setup(CollisionPair::BeadWall, 30), {});
  EXPECT_NEAR(theirs.normal_restitution, ours.normal_restitution, 2e-5);
  EXPECT_LT(theirs.tangential_restitution, ours.tangential_restitution - 0.03);
}

TEST(Lammps, DumpsBecomeSnapshotsOfOurLayout) {
  const std::string dir = test::scratch_dir("lammps-dumps");
  SystemParameters p = quick_parameters(true);
  p.length_z = 0.024;
  const std::string cols = lammps_atom_columns;
  // Beads 1 and 2 touch across the periodic boundary (z 0.0005 and 0.0235); bead 3 the wall.
  std::ofstream(dir + "/atoms.txt") << "ITEM: TIMESTEP\n700\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff pp\n"
                                       "-0.1 0.1\n-0.1 0.1\n0 0.024\nITEM: ATOMS " << cols << "\n"
                                       "2 0.01 0.02 0.0235 1 2 3 4 5 6 0 0 0 0 0 0 0\n"
                                       "1 0.01 0.02 0.0005 -1 -2 -3 -4 -5 -6 0 0 0 0 0 0 0\n"
                                       "3 0 -0.0885 0.012 0 0 0 0 0 0 1 0.1 2.5 0.3 0 -0.09 0.012\n";
  // LAMMPS lists the periodic pair twice with newton off: as (1, 2) and as (2, 1).
  std::ofstream(dir + "/contacts.txt") << "ITEM: TIMESTEP\n700\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS ff ff pp\n"
                                          "-0.1 0.1\n-0.1 0.1\n0 0.024\nITEM: ENTRIES " << lammps_contact_columns << "\n"
                                          "1 2 0 0 0.5 0.01 0.02 0\n2 1 0 0 -0.5 -0.01 -0.02 0\n";
  const SnapshotData s = read_lammps_dumps(dir + "/atoms.txt", dir + "/contacts.txt", p);
  EXPECT_EQ(s.step, 700);
  ASSERT_EQ(s.particles(), 3u);
  EXPECT_EQ(s.id, (std::vector<std::int64_t>{1, 0, 2}));
  EXPECT_EQ(s.angular_velocity[3], -4);
  ASSERT_EQ(s.contacts(), 2u);
  EXPECT_EQ(s.pair[0], 0);  // bead ids: LAMMPS's atom ids less one
  EXPECT_EQ(s.pair[1], 1);
  EXPECT_DOUBLE_EQ(s.force[0], 0.01);  // the central part and the tangential part
  EXPECT_DOUBLE_EQ(s.force[2], 0.5);
  EXPECT_NEAR(s.branch[2], 0.001, 1e-15);  // x_1 − x_2 through the boundary, not 0.023 across the box
  EXPECT_EQ(s.pair[2], 2);
  EXPECT_EQ(s.pair[3], -1);
  EXPECT_DOUBLE_EQ(s.force[4], 2.5);
  EXPECT_NEAR(s.branch[4], 0.0015, 1e-15);  // from the contact point on the wall to the centre

  std::ofstream(dir + "/short.txt") << "ITEM: TIMESTEP\n700\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff pp\n"
                                       "-0.1 0.1\n-0.1 0.1\n0 0.024\nITEM: ATOMS " << cols << "\n"
                                       "2 0.01 0.02 0.0235 1 2 3 4 5 6 0 0 0 0 0 0 0\n";
  try {
    read_lammps_dumps(dir + "/short.txt", "", p);
    FAIL() << "a dump cut short was read";
  } catch (const LammpsError& e) {
    EXPECT_NE(std::string(e.what()).find("short.txt: holds 1 of its 3 rows"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/other.txt") << "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n0\nITEM: BOX BOUNDS ff ff pp\n"
                                       "0 1\n0 1\n0 1\nITEM: ATOMS id x y z\n";
  EXPECT_THROW(read_lammps_dumps(dir + "/other.txt", "", p), LammpsError);
}

TEST(Lammps, AMissingLammpsIsNamed) {
  try {
    lammps_command({"/nonexistent/lmp", "", 0});
    FAIL() << "no error for a missing executable";
  } catch (const LammpsError& e) {
    EXPECT_NE(std::string(e.what()).find("LAMMPS not found: no executable '/nonexistent/lmp'"), std::string::npos)
        << e.what();
  }
  try {
    lammps_command({"", "no-such-launcher -n 4", 0});
    FAIL() << "no error for a missing launcher";
  } catch (const LammpsError& e) {
    EXPECT_NE(std::string(e.what()).find("'no-such-launcher' not found"), std::string::npos) << e.what();
  }
  const auto r = test::run_dem("run " + test::quick_case_path() + " --out " + test::scratch_dir("lammps-missing") +
                               "/run --engine lammps --lammps /nonexistent/lmp --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("LAMMPS not found"), std::string::npos) << r.output;
}

// A run stopped in its sampling and resumed has every snapshot of an uninterrupted one, at the
// same steps, in our layout; a run starts from a finished run of our engine.
TEST(Lammps, RunStopsResumesAndStartsFromOurEngine) {
  const std::string base = test::scratch_dir("lammps-run");
  const CaseConfig c = test::tiny_case({"initial.settle_time=0.08"});  // settled: a bed on the wall
  RunOptions whole;
  whole.out_dir = base + "/whole", whole.quiet = true;
  ASSERT_TRUE(run_case_lammps(c, whole, {}).complete);
  RunOptions split;
  split.out_dir = base + "/split", split.quiet = true;
  split.stop_at = 17800;  // in the sampling (16260 + 1016 + 4 x 250 steps)
  EXPECT_FALSE(run_case_lammps(c, split, {}).complete);
  EXPECT_FALSE(fs::exists(split.out_dir + "/final.h5"));
  EXPECT_THROW(run_case_lammps(c, split, {}), RunError);  // holds a run: --resume or another directory
  split.resume = true, split.stop_at = -1;
  ASSERT_TRUE(run_case_lammps(c, split, {}).complete);
  EXPECT_NE(test::read_file(split.out_dir + "/log.txt").find("resuming at step 17800"), std::string::npos);
  for (int k = 1; k <= 4; ++k) {
    const std::string name = "/snapshots/snapshot_0000" + std::to_string(k) + ".h5";
    const SnapshotData a = read_snapshot(whole.out_dir + name), b = read_snapshot(split.out_dir + name);
    EXPECT_EQ(Hdf5File::open_read(whole.out_dir + name).read_double_attribute("/", "step"),
              Hdf5File::open_read(split.out_dir + name).read_double_attribute("/", "step"));
    EXPECT_EQ(a.particles(), static_cast<std::size_t>(c.resolved_bead_count()));
    EXPECT_EQ(b.particles(), a.particles());
    EXPECT_GT(b.contacts(), a.particles() / 2) << name;
  }
  const SnapshotData last = read_snapshot(split.out_dir + "/final.h5");
  std::size_t wall = 0;
  for (std::size_t k = 0; k < last.contacts(); ++k) wall += last.pair[2 * k + 1] == -1;
  EXPECT_GT(wall, 10u) << "the bed rests on the wall";

  // From our engine's finished run (its final.h5: positions, velocities, spins).
  RunOptions ours;
  ours.out_dir = base + "/ours", ours.quiet = true;
  ASSERT_TRUE(run_case(c, ours).complete);
  RunOptions chained;
  chained.out_dir = base + "/chained", chained.quiet = true, chained.init_from = ours.out_dir;
  ASSERT_TRUE(run_case_lammps(c, chained, {}).complete);
  EXPECT_NE(test::read_file(chained.out_dir + "/log.txt").find("chained run"), std::string::npos);
  EXPECT_TRUE(fs::exists(chained.out_dir + "/snapshots/snapshot_00004.h5"));
  // And a LAMMPS run from a finished LAMMPS run: its last restart file.
  RunOptions again;
  again.out_dir = base + "/again", again.quiet = true, again.init_from = chained.out_dir;
  ASSERT_TRUE(run_case_lammps(c, again, {}).complete);
  const std::string first_script = test::read_file(again.out_dir + "/lammps/in.session_from_0.lmp");
  EXPECT_NE(first_script.find("read_restart " + fs::absolute(chained.out_dir).string() + "/lammps/restart_"),
            std::string::npos) << first_script;
}
