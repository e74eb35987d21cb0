#pragma once
// Reads a snapshot (or final.h5) written by SnapshotWriter. Errors name the file.
#include <cstdint>
#include <string>
#include <vector>

namespace rheodrum {

struct SnapshotData {
  std::string path;
  std::int64_t step = 0;
  double time = 0, rpm = 0, omega = 0, wall_angle = 0, dt = 0;
  double bead_diameter = 0, bead_density = 0, drum_radius = 0, length_z = 0, gravity = 0;
  std::string case_text;
  int steady = -1;  // the run's steadiness verdict when it was written: 1, 0, or -1 not judged
  std::vector<double> position, velocity;  // N × 3, row-major
  std::vector<double> angular_velocity;    // N × 3 (the reader reads it only when asked)
  std::vector<std::int64_t> id;            // N: bead id of each row
  std::vector<std::int64_t> pair;          // M × 2 (j = -1: wall)
  std::vector<double> force, branch;       // M × 3
  std::size_t particles() const { return position.size() / 3; }
  std::size_t contacts() const { return pair.size() / 2; }
};

// `with_contacts`: also read the contact network (an error if the snapshot has none);
// `with_angular_velocity`: also the beads' spins (to start a run from the state).
SnapshotData read_snapshot(const std::string& path, bool with_contacts = true, bool with_angular_velocity = false);

// Contacts name beads by id: the row of each id in the snapshot (−1 where absent), and the row of
// contact k's bead i (an error naming the snapshot, the contact and the bead if it is absent).
std::vector<std::int64_t> rows_by_id(const SnapshotData& s);
std::size_t contact_bead_row(const SnapshotData& s, const std::vector<std::int64_t>& rows, std::size_t k);

// The snapshots of a run directory, in order (snapshots/snapshot_*.h5); an error if none.
std::vector<std::string> run_snapshots(const std::string& run_dir);

}  // namespace rheodrum
