#include "LammpsFiles.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_set>
#include <vector>

#include "FileCommit.hpp"
#include "LammpsEngine.hpp"

namespace rheodrum {

const char* const lammps_atom_columns =
    "id x y z vx vy vz omegax omegay omegaz f_wall[1] f_wall[2] f_wall[3] f_wall[4] f_wall[5] f_wall[6] f_wall[7]";
const char* const lammps_contact_columns =
    "c_contact_ids[1] c_contact_ids[2] c_contact[1] c_contact[2] c_contact[3] c_contact[4] c_contact[5] c_contact[6]";

void write_lammps_data(const std::string& path, const SnapshotData& s, const SystemParameters& p) {
  const std::size_t n = s.particles();
  if (s.angular_velocity.size() != 3 * n || s.velocity.size() != 3 * n || s.id.size() != n)
    throw std::invalid_argument(path + ": the state's arrays differ in length");
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw LammpsError(tmp + ": cannot write");
    const double box = 1.05 * p.drum_radius;
    const auto num = lammps_number;
    f << "LAMMPS data file of a rheodrum drum (" << s.path << ")\n\n" << n << " atoms\n1 atom types\n\n"
      << num(-box) << " " << num(box) << " xlo xhi\n" << num(-box) << " " << num(box) << " ylo yhi\n0 "
      << num(p.length_z) << " zlo zhi\n\nAtoms # sphere\n\n";
    for (std::size_t i = 0; i < n; ++i)
      f << s.id[i] + 1 << " 1 " << num(p.bead_diameter) << " " << num(p.bead_density) << " " << num(s.position[3 * i])
        << " " << num(s.position[3 * i + 1]) << " " << num(s.position[3 * i + 2]) << "\n";
    f << "\nVelocities\n\n";
    for (std::size_t i = 0; i < n; ++i) {
      f << s.id[i] + 1;
      for (int k = 0; k < 3; ++k) f << " " << num(s.velocity[3 * i + k]);
      for (int k = 0; k < 3; ++k) f << " " << num(s.angular_velocity[3 * i + k]);
      f << "\n";
    }
    if (!f.flush()) throw LammpsError(tmp + ": write failed");
  }
  commit_file(tmp, path);
}

namespace {

// A text dump of one step: its step, the names of its columns and its rows.
struct DumpTable {
  std::int64_t step = -1;
  std::vector<std::string> columns;
  std::vector<double> values;  // rows × columns
  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
};

DumpTable read_dump(const std::string& path, const char* expected_columns) {
  std::ifstream f(path);
  if (!f) throw LammpsError(path + ": LAMMPS dump is missing");
  DumpTable t;
  std::string line;
  std::size_t count = 0;
  bool header = false;
  while (!header && std::getline(f, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0 && std::getline(f, line)) t.step = std::atoll(line.c_str());
    else if ((line.rfind("ITEM: NUMBER OF", 0) == 0) && std::getline(f, line)) count = std::strtoull(line.c_str(), nullptr, 10);
    else if (line.rfind("ITEM: ATOMS", 0) == 0 || line.rfind("ITEM: ENTRIES", 0) == 0) {
      std::istringstream in(line.substr(line.find(':') + 1));
      std::string w;
      in >> w;  // ATOMS / ENTRIES
      while (in >> w) t.columns.push_back(w);
      header = true;
    }
  }
  std::string expected;
  for (const auto& c : t.columns) expected += (expected.empty() ? "" : " ") + c;
  if (!header || t.step < 0 || expected != expected_columns)
    throw LammpsError(path + ": not a dump with the columns '" + std::string(expected_columns) + "'");
  t.values.resize(count * t.columns.size());
  std::size_t k = 0;
  while (k < t.values.size() && std::getline(f, line)) {
    const char* c = line.c_str();
    for (std::size_t col = 0; col < t.columns.size(); ++col) {
      char* end = nullptr;
      t.values[k++] = std::strtod(c, &end);
      if (end == c) throw LammpsError(path + ": a row has fewer than " + std::to_string(t.columns.size()) + " numbers");
      c = end;
    }
  }
  if (k != t.values.size())
    throw LammpsError(path + ": holds " + std::to_string(k / t.columns.size()) + " of its " + std::to_string(count) +
                      " rows (a dump cut short)");
  return t;
}

}  // namespace

SnapshotData read_lammps_dumps(const std::string& atoms_path, const std::string& contacts_path,
                               const SystemParameters& p) {
  const DumpTable a = read_dump(atoms_path, lammps_atom_columns);
  const std::size_t n = a.rows(), cols = a.columns.size();
  SnapshotData s;
  s.path = atoms_path;
  s.step = a.step;
  s.position.resize(3 * n), s.velocity.resize(3 * n), s.angular_velocity.resize(3 * n), s.id.resize(n);
  std::vector<std::size_t> row_of;  // by LAMMPS atom id
  for (std::size_t i = 0; i < n; ++i) {
    const double* r = &a.values[i * cols];
    s.id[i] = static_cast<std::int64_t>(r[0]) - 1;
    for (int k = 0; k < 3; ++k) {
      s.position[3 * i + k] = r[1 + k];
      s.velocity[3 * i + k] = r[4 + k];
      s.angular_velocity[3 * i + k] = r[7 + k];
    }
    const auto tag = static_cast<std::size_t>(r[0]);
    if (row_of.size() <= tag) row_of.resize(tag + 1, n);
    row_of[tag] = i;
  }
  if (contacts_path.empty()) return s;

  const DumpTable c = read_dump(contacts_path, lammps_contact_columns);
  if (c.step != a.step)
    throw LammpsError(contacts_path + ": is of step " + std::to_string(c.step) + ", " + atoms_path + " of step " +
                      std::to_string(a.step));
  const double L = p.length_z;
  std::unordered_set<std::uint64_t> seen;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    const double* r = &c.values[k * c.columns.size()];
    const auto ti = static_cast<std::size_t>(r[0]), tj = static_cast<std::size_t>(r[1]);
    if (ti >= row_of.size() || tj >= row_of.size() || row_of[ti] == n || row_of[tj] == n)
      throw LammpsError(contacts_path + ": names atom " + std::to_string(ti) + " or " + std::to_string(tj) +
                        ", which " + atoms_path + " has not");
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(ti, tj)) << 32) | std::max(ti, tj);
    if (!seen.insert(key).second) continue;
    const std::size_t i = row_of[ti], j = row_of[tj];
    double branch[3];
    for (int q = 0; q < 3; ++q) branch[q] = s.position[3 * i + q] - s.position[3 * j + q];
    branch[2] -= L * std::nearbyint(branch[2] / L);
    s.pair.insert(s.pair.end(), {s.id[i], s.id[j]});
    s.force.insert(s.force.end(), {r[2] + r[5], r[3] + r[6], r[4] + r[7]});
    s.branch.insert(s.branch.end(), {branch[0], branch[1], branch[2]});
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double* r = &a.values[i * cols];
    if (r[10] < 0.5) continue;  // not touching the wall
    s.pair.insert(s.pair.end(), {s.id[i], -1});
    s.force.insert(s.force.end(), {r[11], r[12], r[13]});
    s.branch.insert(s.branch.end(), {r[1] - r[14], r[2] - r[15], r[3] - r[16]});
  }
  return s;
}

}  // namespace rheodrum
