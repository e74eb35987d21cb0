// The wall's measures (WallContacts.hpp, SPEC §5c) against answers known in closed form: a bead
// sliding on the tilted wall, one rolling on it, a bed in solid rotation; the sector each lands
// in; batch-means errors; and dem.h5's wall group from `dem homogenise`.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "Hdf5File.hpp"
#include "TestSupport.hpp"
#include "WallContacts.hpp"

using namespace rheodrum;

namespace {
constexpr double d = 3e-3, a = 0.5 * d, R = 0.045, Lz = 0.012, mu = 0.95, Omega = 2.0;
constexpr std::size_t sectors = 12;
const double pi = std::numbers::pi, area = R * 2 * pi / sectors * Lz;

SnapshotData empty_snapshot() {
  SnapshotData s = test::drum_snapshot("synthetic", d, R, Lz);
  s.omega = Omega;
  return s;
}

// A bead touching the wall at ψ (from the bottom, in the wall's direction of motion), its centre
// moving at u along the wall's direction t, spinning at spin_z about the axis; the wall's force
// on it: fn along the inward normal, ft along t.
void add_wall_bead(SnapshotData& s, double psi, double u, double spin_z, double fn, double ft) {
  const double nx = std::sin(psi), ny = -std::cos(psi);  // outward normal at the contact
  const double tx = -ny, ty = nx;                        // e_z × n
  const auto id = static_cast<std::int64_t>(s.id.size());
  s.position.insert(s.position.end(), {(R - a) * nx, (R - a) * ny, 0.5 * Lz});
  s.velocity.insert(s.velocity.end(), {u * tx, u * ty, 0.0});
  s.angular_velocity.insert(s.angular_velocity.end(), {0.0, 0.0, spin_z});
  s.id.push_back(id);
  s.pair.insert(s.pair.end(), {id, -1});
  s.force.insert(s.force.end(), {-fn * nx + ft * tx, -fn * ny + ft * ty, 0.0});
  s.branch.insert(s.branch.end(), {-a * nx, -a * ny, 0.0});
}

WallProfile profile_of(const std::vector<SnapshotData>& snaps, std::int64_t block_length = 0) {
  WallAccumulator acc(DrumGeometry::of(snaps.front()), {sectors, mu});
  for (const auto& s : snaps) acc.add(s);
  return acc.finish(block_length);
}
double value(const WallProfile& p, const std::string& name, std::size_t k) { return p.measures.at(name).data[k]; }
}  // namespace

TEST(Wall, SectorsCountFromTheBottomInTheWallsDirectionOfMotion) {
  EXPECT_EQ(wall_sector(0.01, -R, sectors), 0u);     // just past the bottom, towards +x
  EXPECT_EQ(wall_sector(R, -0.001, sectors), 2u);    // the rising side, just below the axis's height
  EXPECT_EQ(wall_sector(R, 0.001, sectors), 3u);
  EXPECT_EQ(wall_sector(0.001, R, sectors), 5u);     // just before the top
  EXPECT_EQ(wall_sector(-0.001, R, sectors), 6u);    // just past it
  EXPECT_EQ(wall_sector(-0.01, -R, sectors), 11u);   // just before the bottom, from −x
}

TEST(Wall, BeadSlidingOnTheTiltedWall) {
  // At ψ = 100° (sector 3) the bead outruns the wall and slides: friction at the Coulomb limit
  // opposes its slip, so τ_w = −μ σ_w.
  SnapshotData s = empty_snapshot();
  const double psi = 100 * pi / 180, u = 0.5, fn = 0.02;
  add_wall_bead(s, psi, u, 0.0, fn, -mu * fn);
  const WallProfile p = profile_of({s});
  for (std::size_t k = 0; k < sectors; ++k) EXPECT_EQ(value(p, "contacts", k), k == 3 ? 1.0 : 0.0) << k;
  EXPECT_DOUBLE_EQ(value(p, "sliding_fraction", 3), 1.0);
  EXPECT_NEAR(value(p, "normal_stress", 3), fn / area, 1e-12 * fn / area);
  EXPECT_NEAR(value(p, "shear_stress", 3), -mu * fn / area, 1e-12 * fn / area);
  EXPECT_NEAR(value(p, "friction", 3), -mu, 1e-12);
  EXPECT_NEAR(value(p, "contact_slip", 3), u - Omega * R, 1e-12);
  EXPECT_NEAR(value(p, "centre_slip", 3), u - Omega * (R - a), 1e-12);
  EXPECT_TRUE(std::isnan(value(p, "contact_slip", 4)));  // no contact there
}

TEST(Wall, BeadRollingOnTheWall) {
  // At ψ = 40° (sector 1) the bead rolls: its contact point moves with the wall (no slip there),
  // its centre lags the wall's rotation, and its friction is inside the cone.
  SnapshotData s = empty_snapshot();
  const double psi = 40 * pi / 180, u = 0.03, fn = 0.02;
  add_wall_bead(s, psi, u, (Omega * R - u) / a, fn, 0.3 * mu * fn);
  const WallProfile p = profile_of({s});
  EXPECT_EQ(value(p, "contacts", 1), 1.0);
  EXPECT_DOUBLE_EQ(value(p, "sliding_fraction", 1), 0.0);
  EXPECT_NEAR(value(p, "contact_slip", 1), 0.0, 1e-14);
  EXPECT_NEAR(value(p, "centre_slip", 1), u - Omega * (R - a), 1e-14);
  EXPECT_NEAR(value(p, "friction", 1), 0.3 * mu, 1e-12);
}

TEST(Wall, BedInSolidRotationDoesNotSlip) {
  // Beads all round the wall turning with the drum (v = Ω e_z × x, ω = Ω e_z), a bead–bead
  // contact among them (ignored): no slip anywhere, three contacts per sector.
  SnapshotData s = empty_snapshot();
  for (int j = 0; j < 36; ++j) add_wall_bead(s, (j + 0.5) * 10 * pi / 180, Omega * (R - a), Omega, 0.01, 0.002);
  s.pair.insert(s.pair.end(), {0, 1});
  s.force.insert(s.force.end(), {1.0, 1.0, 0.0});
  s.branch.insert(s.branch.end(), {a, 0.0, 0.0});
  const WallProfile p = profile_of({s});
  for (std::size_t k = 0; k < sectors; ++k) {
    EXPECT_EQ(value(p, "contacts", k), 3.0) << k;
    EXPECT_NEAR(value(p, "contact_slip", k), 0.0, 1e-14) << k;
    EXPECT_NEAR(value(p, "centre_slip", k), 0.0, 1e-14) << k;
    EXPECT_NEAR(value(p, "friction", k), 0.2, 1e-12) << k;
    EXPECT_DOUBLE_EQ(value(p, "sliding_fraction", k), 0.0) << k;
  }
}

TEST(Wall, BatchMeansErrorsOfTheSlip) {
  // Eight snapshots of one sliding bead at speeds u_s: one snapshot per block gives the standard
  // error of the eight; two per block, that of the four pair means; fewer than 4 blocks, none.
  std::vector<SnapshotData> snaps;
  const std::vector<double> u{0.10, 0.30, 0.20, 0.60, 0.50, 0.40, 0.90, 0.70};
  for (double ui : u) {
    snaps.push_back(empty_snapshot());
    add_wall_bead(snaps.back(), pi / 2 + 0.1, ui, 0.0, 0.01, -mu * 0.01);
  }
  const auto stderr_of = [](const std::vector<double>& x) {
    double m = 0, v = 0;
    for (double xi : x) m += xi / static_cast<double>(x.size());
    for (double xi : x) v += (xi - m) * (xi - m) / static_cast<double>(x.size() - 1);
    return std::sqrt(v / static_cast<double>(x.size()));
  };
  const std::size_t k = 3;
  EXPECT_NEAR(profile_of(snaps, 1).measures.at("contact_slip_err").data[k], stderr_of(u), 1e-12);
  EXPECT_NEAR(profile_of(snaps, 2).measures.at("contact_slip_err").data[k],
              stderr_of({0.2, 0.4, 0.45, 0.8}), 1e-12);
  EXPECT_TRUE(std::isnan(profile_of(snaps, 3).measures.at("contact_slip_err").data[k]));
  EXPECT_TRUE(std::isnan(profile_of(snaps, 0).measures.at("contact_slip_err").data[k]));
  EXPECT_EQ(profile_of(snaps, 2).error_blocks, 4);
}

TEST(Wall, FrictionOfTheCaseFile) {
  EXPECT_DOUBLE_EQ(wall_friction_of(test::read_file(test::quick_case_path())), 0.95);
  EXPECT_TRUE(std::isnan(wall_friction_of("[drum]\nrpm = 3\n")));
}

TEST(Wall, HomogeniseWritesTheWallGroup) {
  const std::string base = test::scratch_dir("wall-group");
  const auto run = test::run_dem("run " + test::quick_case_path() + " --out " + base + "/run --quiet --threads 1" +
                                 test::tiny_set_flags({"initial.settle_time=0.15"}));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto hom = test::run_dem("homogenise " + base + "/run -o " + base + "/dem.h5 --wall-sectors 6");
  ASSERT_EQ(hom.exit_code, 0) << hom.output;
  Hdf5File f = Hdf5File::open_read(base + "/dem.h5");
  EXPECT_DOUBLE_EQ(f.read_double_attribute("/rpm30/wall", "sectors"), 6.0);
  EXPECT_DOUBLE_EQ(f.read_double_attribute("/rpm30/wall", "wall_friction"), 0.95);
  std::size_t r = 0, c = 0;
  const auto contacts = f.read_doubles("/rpm30/wall/contacts", r, c);
  ASSERT_EQ(r, 6u);
  double total = 0;
  for (double x : contacts) total += x;
  EXPECT_GT(total, 10.0) << "a settled bed touches the wall";
  const auto angle = f.read_doubles("/rpm30/wall/angle", r, c);
  EXPECT_DOUBLE_EQ(angle[0], 30.0);
  for (const auto& m : wall_measures()) EXPECT_NO_THROW(f.read_doubles("/rpm30/wall/" + m.name + "_err", r, c)) << m.name;
  const auto none = test::run_dem("homogenise " + base + "/run -o " + base + "/none.h5 --wall-sectors 0");
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_FALSE(Hdf5File::open_read(base + "/none.h5").exists("/rpm30/wall"));
}
