#include "SnapshotWriter.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Hdf5File.hpp"

namespace rheodrum {

void commit_file(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot rename from " + tmp + ": " + ec.message());
}

std::string SnapshotWriter::snapshot_name(std::int64_t index) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "snapshots/snapshot_%05lld.h5", static_cast<long long>(index));
  return buf;
}

namespace {
std::vector<double> rows_of(const VecArray& a) {
  std::vector<double> out(3 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    out[3 * i] = a.x[i];
    out[3 * i + 1] = a.y[i];
    out[3 * i + 2] = a.z[i];
  }
  return out;
}
void put(std::vector<double>& out, std::size_t row, const Vec3& v) {
  out[3 * row] = v.x;
  out[3 * row + 1] = v.y;
  out[3 * row + 2] = v.z;
}
}  // namespace

std::string SnapshotWriter::write(const System& s, const std::string& relative, std::int64_t index,
                                  const std::vector<std::pair<std::string, double>>& attributes) const {
  const std::string path = dir_ + "/" + relative;
  const std::string tmp = path + ".tmp";
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  const ParticleData& pd = s.particles();
  const SystemParameters& p = s.parameters();
  const std::size_t n = pd.size();
  {
    Hdf5File f = Hdf5File::create(tmp);
    f.attribute("/", "format", std::string("rheodrum-dem-snapshot"));
    f.attribute("/", "format_version", std::int64_t{1});
    f.attribute("/", "index", index);
    f.attribute("/", "step", s.step_count());
    f.attribute("/", "time", s.time());
    f.attribute("/", "rpm", info_.rpm);
    f.attribute("/", "omega", s.omega());
    f.attribute("/", "wall_angle", s.wall_angle());
    f.attribute("/", "bead_diameter", p.bead_diameter);
    f.attribute("/", "bead_density", p.bead_density);
    f.attribute("/", "drum_radius", p.drum_radius);
    f.attribute("/", "length_z", p.length_z);
    f.attribute("/", "gravity", -p.gravity.y);
    f.attribute("/", "dt", p.dt);
    f.attribute("/", "case", info_.case_text);
    for (const auto& [name, value] : attributes) f.attribute("/", name, value);

    f.create_group("/particles");
    f.write("/particles/position", rows_of(pd.position), n, 3);
    f.write("/particles/velocity", rows_of(pd.velocity), n, 3);
    f.write("/particles/angular_velocity", rows_of(pd.angular_velocity), n, 3);
    f.write("/particles/id", pd.id, n, 1);

    if (info_.contacts) {
      const std::vector<ContactRecord> c = s.contacts();
      std::vector<std::int64_t> pair(2 * c.size());
      std::vector<double> force(3 * c.size()), branch(3 * c.size());
      for (std::size_t k = 0; k < c.size(); ++k) {
        pair[2 * k] = c[k].i;
        pair[2 * k + 1] = c[k].j;
        put(force, k, c[k].force);
        put(branch, k, c[k].branch);
      }
      f.create_group("/contacts");
      f.write("/contacts/pair", pair, c.size(), 2);
      f.write("/contacts/force", force, c.size(), 3);
      f.write("/contacts/branch", branch, c.size(), 3);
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
