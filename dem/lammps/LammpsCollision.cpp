#include "LammpsCollision.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "LammpsFiles.hpp"

namespace rheodrum {

namespace fs = std::filesystem;

CollisionMeasurement run_collision_lammps(const SystemParameters& base, const CollisionSetup& setup,
                                          const LammpsOptions& lo) {
  const std::string command = lammps_command(lo);
  const CollisionStart start = collision_start(base, setup);
  const SystemParameters& p = start.parameters;
  const System s(p);
  const LammpsContactLaw law = lammps_contact_law(s);

  std::string work = (fs::temp_directory_path() / "rheodrum-contact-XXXXXX").string();
  if (!mkdtemp(work.data())) throw LammpsError(work + ": cannot create a working directory");
  struct Cleanup {
    std::string dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{work};

  SnapshotData state;
  state.path = "the collision's start";
  for (std::size_t k = 0; k < start.beads; ++k) {
    const CollisionBodies& b = start.bodies;
    state.position.insert(state.position.end(), {b.position[k].x, b.position[k].y, b.position[k].z});
    state.velocity.insert(state.velocity.end(), {b.velocity[k].x, b.velocity[k].y, b.velocity[k].z});
    state.angular_velocity.insert(state.angular_velocity.end(), {0.0, 0.0, 0.0});
    state.id.push_back(static_cast<std::int64_t>(k));
  }
  write_lammps_data(work + "/start.data", state, p);
  {
    std::ostringstream f;
    f << "units si\natom_style sphere\natom_modify map array\nboundary f f p\nnewton off\ncomm_modify vel yes\n"
      << "read_data start.data\n" << law.pair_style << "\n"
      << "neighbor " << lammps_number(0.1 * p.bead_diameter) << " bin\nneigh_modify delay 0 every 1 check yes\n"
      << "timestep " << lammps_number(p.dt) << "\nfix integrate all nve/sphere\n"
      << "region drum cylinder z 0 0 " << lammps_number(p.drum_radius) << " INF INF side in\n"
      << "fix wall all wall/gran/region " << law.wall_model << " region drum contacts\n"
      << "dump path all custom 1 path.*.txt " << lammps_atom_columns << "\n"
      << "dump_modify path format float %.17g\n"
      << "thermo " << start.max_steps << "\nrun " << start.max_steps << "\n";
    LammpsSession lammps(command, work, "in.collision.lmp");
    lammps.send(f.str(), [](const std::string&) {});
    lammps.quit();
  }

  std::vector<CollisionBodies> path;
  for (std::int64_t k = 0; k <= start.max_steps; ++k) {
    const SnapshotData d = read_lammps_dumps(work + "/path." + std::to_string(k) + ".txt", "", p);
    CollisionBodies b{};
    for (std::size_t i = 0; i < d.particles(); ++i) {
      const auto at = static_cast<std::size_t>(d.id[i]);
      b.position[at] = {d.position[3 * i], d.position[3 * i + 1], d.position[3 * i + 2]};
      b.velocity[at] = {d.velocity[3 * i], d.velocity[3 * i + 1], d.velocity[3 * i + 2]};
      b.angular_velocity[at] = {d.angular_velocity[3 * i], d.angular_velocity[3 * i + 1], d.angular_velocity[3 * i + 2]};
    }
    path.push_back(b);
  }
  return measure_collision(start, setup, path);
}

}  // namespace rheodrum
