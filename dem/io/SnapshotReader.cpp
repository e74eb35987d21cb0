#include "SnapshotReader.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "Hdf5File.hpp"

namespace rheodrum {

SnapshotData read_snapshot(const std::string& path, bool with_contacts, bool with_angular_velocity) {
  if (!std::filesystem::exists(path)) throw Hdf5Error(path + ": snapshot file is missing");
  Hdf5File f = Hdf5File::open_read(path);  // a truncated file fails here, naming the path
  SnapshotData s;
  s.path = path;
  s.time = f.read_double_attribute("/", "time");
  s.rpm = f.read_double_attribute("/", "rpm");
  s.omega = f.read_double_attribute("/", "omega");
  s.bead_diameter = f.read_double_attribute("/", "bead_diameter");
  s.bead_density = f.read_double_attribute("/", "bead_density");
  s.drum_radius = f.read_double_attribute("/", "drum_radius");
  s.length_z = f.read_double_attribute("/", "length_z");
  s.gravity = f.read_double_attribute("/", "gravity");
  s.case_text = f.read_string_attribute("/", "case");
  if (f.has_attribute("/", "steady")) s.steady = static_cast<int>(f.read_double_attribute("/", "steady"));
  std::size_t rows = 0, cols = 0;
  s.position = f.read_doubles("/particles/position", rows, cols);
  const std::size_t n = rows;
  if (cols != 3) throw Hdf5Error(path + ": /particles/position is not N × 3");
  s.velocity = f.read_doubles("/particles/velocity", rows, cols);
  if (rows != n || cols != 3) throw Hdf5Error(path + ": /particles/velocity does not match /particles/position");
  s.id = f.read_int64("/particles/id", rows, cols);
  if (rows != n) throw Hdf5Error(path + ": /particles/id does not match /particles/position");
  if (with_angular_velocity) {
    s.angular_velocity = f.read_doubles("/particles/angular_velocity", rows, cols);
    if (rows != n || cols != 3)
      throw Hdf5Error(path + ": /particles/angular_velocity does not match /particles/position");
  }
  if (with_contacts) {
    if (!f.exists("/contacts")) throw Hdf5Error(path + ": has no /contacts (written with output.contacts = false?)");
    s.pair = f.read_int64("/contacts/pair", rows, cols);
    const std::size_t m = rows;
    s.force = f.read_doubles("/contacts/force", rows, cols);
    if (rows != m) throw Hdf5Error(path + ": /contacts/force does not match /contacts/pair");
    s.branch = f.read_doubles("/contacts/branch", rows, cols);
    if (rows != m) throw Hdf5Error(path + ": /contacts/branch does not match /contacts/pair");
  }
  return s;
}

std::vector<std::int64_t> rows_by_id(const SnapshotData& s) {
  std::int64_t max_id = -1;
  for (const auto id : s.id) max_id = std::max(max_id, id);
  std::vector<std::int64_t> rows(static_cast<std::size_t>(max_id + 1), -1);
  for (std::size_t i = 0; i < s.particles(); ++i) rows[static_cast<std::size_t>(s.id[i])] = static_cast<std::int64_t>(i);
  return rows;
}

std::size_t contact_bead_row(const SnapshotData& s, const std::vector<std::int64_t>& rows, std::size_t k) {
  const std::int64_t id = s.pair[2 * k];
  if (id < 0 || id >= static_cast<std::int64_t>(rows.size()) || rows[static_cast<std::size_t>(id)] < 0)
    throw std::invalid_argument(s.path + ": contact " + std::to_string(k) + " names bead " + std::to_string(id) +
                                ", which is not in the snapshot");
  return static_cast<std::size_t>(rows[static_cast<std::size_t>(id)]);
}

std::vector<std::string> run_snapshots(const std::string& run_dir) {
  const std::filesystem::path dir = std::filesystem::path(run_dir) / "snapshots";
  std::vector<std::string> out;
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("snapshot_", 0) == 0 && e.path().extension() == ".h5") out.push_back(e.path().string());
    }
  if (out.empty()) throw Hdf5Error(run_dir + ": no snapshots (expected " + dir.string() + "/snapshot_*.h5)");
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace rheodrum
