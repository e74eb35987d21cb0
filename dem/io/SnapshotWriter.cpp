#include "SnapshotWriter.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "FileCommit.hpp"
#include "Hdf5File.hpp"

namespace rheodrum {

std::string SnapshotWriter::snapshot_name(std::int64_t index) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "snapshots/snapshot_%05lld.h5", static_cast<long long>(index));
  return buf;
}

std::string SnapshotWriter::write(const SnapshotData& s, const std::string& relative, std::int64_t index,
                                  const std::vector<std::pair<std::string, double>>& attributes) const {
  const std::string path = dir_ + "/" + relative;
  const std::string tmp = path + ".tmp";
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  const std::size_t n = s.particles();
  if (s.velocity.size() != 3 * n || s.angular_velocity.size() != 3 * n || s.id.size() != n)
    throw std::invalid_argument(path + ": the snapshot's particle arrays differ in length");
  {
    Hdf5File f = Hdf5File::create(tmp);
    f.attribute("/", "format", std::string("rheodrum-dem-snapshot"));
    f.attribute("/", "format_version", std::int64_t{1});
    f.attribute("/", "index", index);
    f.attribute("/", "step", s.step);
    f.attribute("/", "time", s.time);
    f.attribute("/", "rpm", info_.rpm);
    f.attribute("/", "omega", s.omega);
    f.attribute("/", "wall_angle", s.wall_angle);
    f.attribute("/", "bead_diameter", s.bead_diameter);
    f.attribute("/", "bead_density", s.bead_density);
    f.attribute("/", "drum_radius", s.drum_radius);
    f.attribute("/", "length_z", s.length_z);
    f.attribute("/", "gravity", s.gravity);
    f.attribute("/", "dt", s.dt);
    f.attribute("/", "case", info_.case_text);
    for (const auto& [name, value] : attributes) f.attribute("/", name, value);

    f.create_group("/particles");
    f.write("/particles/position", s.position, n, 3);
    f.write("/particles/velocity", s.velocity, n, 3);
    f.write("/particles/angular_velocity", s.angular_velocity, n, 3);
    f.write("/particles/id", s.id, n, 1);

    if (info_.contacts) {
      const std::size_t m = s.contacts();
      f.create_group("/contacts");
      f.write("/contacts/pair", s.pair, m, 2);
      f.write("/contacts/force", s.force, m, 3);
      f.write("/contacts/branch", s.branch, m, 3);
    }
    f.close();
  }
  commit_file(tmp, path);
  return path;
}

void SnapshotWriter::write_xdmf(std::int64_t count, std::size_t n, double t0, double dt_sample) const {
  const std::string path = dir_ + "/snapshots.xdmf";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream x(tmp);
    if (!x) throw std::runtime_error(tmp + ": cannot write");
    x.precision(12);
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
         "  <Grid Name=\"beads\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    const auto item = [&](const std::string& file, const std::string& set, int cols, const char* type) {
      x << "      <DataItem Dimensions=\"" << n;
      if (cols > 1) x << " " << cols;
      x << "\" NumberType=\"" << type << "\" Precision=\"8\" Format=\"HDF\">" << file << ":" << set
        << "</DataItem>\n";
    };
    for (std::int64_t k = 1; k <= count; ++k) {
      const std::string file = snapshot_name(k);
      x << "   <Grid Name=\"snapshot_" << k << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << t0 + static_cast<double>(k) * dt_sample << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">\n";
      item(file, "/particles/position", 3, "Float");
      x << "    </Geometry>\n";
      for (const char* name : {"velocity", "angular_velocity"}) {
        x << "    <Attribute Name=\"" << name << "\" AttributeType=\"Vector\" Center=\"Node\">\n";
        item(file, std::string("/particles/") + name, 3, "Float");
        x << "    </Attribute>\n";
      }
      x << "    <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      item(file, "/particles/id", 1, "Int");
      x << "    </Attribute>\n   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
    if (!x.flush()) throw std::runtime_error(tmp + ": write failed");
  }
  commit_file(tmp, path);
}

}  // namespace rheodrum
