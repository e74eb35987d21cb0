#include "FieldsWriter.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "Hdf5File.hpp"
#include "FileCommit.hpp"

namespace rheodrum {

std::string run_group_name(double rpm) {
  char buf[32];
  if (rpm == std::round(rpm)) std::snprintf(buf, sizeof buf, "rpm%02d", static_cast<int>(rpm));
  else std::snprintf(buf, sizeof buf, "rpm%g", rpm);
  return buf;
}

namespace {
const char* kernel_name(KernelShape k) {
  return k == KernelShape::Box ? "box" : (k == KernelShape::Lucy ? "lucy" : "gauss");
}

void write_xdmf(const std::string& path, const std::string& h5name, const std::vector<HomogenisedRun>& runs,
                const Bins& bins) {
  std::ofstream x(path + ".tmp");
  x.precision(12);
  const std::size_t n = bins.nx();
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"runs\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
  for (const auto& r : runs) {
    const std::string g = run_group_name(r.rpm);
    x << "   <Grid Name=\"" << g << "\" GridType=\"Uniform\">\n"
      << "    <Topology TopologyType=\"2DCoRectMesh\" Dimensions=\"" << n + 1 << " " << n + 1 << "\"/>\n"
      << "    <Geometry GeometryType=\"ORIGIN_DXDY\">\n"
      << "     <DataItem Dimensions=\"2\" NumberType=\"Float\" Format=\"XML\">" << bins.origin() << " " << bins.origin()
      << "</DataItem>\n"
      << "     <DataItem Dimensions=\"2\" NumberType=\"Float\" Format=\"XML\">" << bins.width() << " " << bins.width()
      << "</DataItem>\n    </Geometry>\n";
    for (const auto& [name, f] : r.fields) {
      if (f.components == 9) continue;  // tensors: read them from the HDF5 file
      x << "    <Attribute Name=\"" << name << "\" AttributeType=\"" << (f.components == 3 ? "Vector" : "Scalar")
        << "\" Center=\"Cell\">\n     <DataItem Dimensions=\"" << n << " " << n;
      if (f.components == 3) x << " 3";
      x << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5name << ":/" << g << "/" << name
        << "</DataItem>\n    </Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  if (!x.flush()) throw std::runtime_error(path + ".tmp: write failed");
  x.close();
  commit_file(path + ".tmp", path);
}
// RUN/wall: the wall's measures per sector (WallContacts.hpp), the sectors' angles beside them.
void write_wall(Hdf5File& f, const std::string& grp, const WallProfile& w) {
  f.create_group(grp);
  f.attribute(grp, "sectors", static_cast<std::int64_t>(w.sectors));
  f.attribute(grp, "wall_friction", w.friction);
  f.attribute(grp, "error_blocks", w.error_blocks);
  f.attribute(grp, "angle_convention", std::string("psi from the bottom of the drum in the wall's direction of motion"));
  std::vector<double> centre(w.sectors);
  for (std::size_t k = 0; k < w.sectors; ++k) centre[k] = wall_sector_centre_deg(k, w.sectors);
  f.write(grp + "/angle", centre, w.sectors, 1);
  f.attribute(grp + "/angle", "unit", std::string("deg"));
  f.attribute(grp + "/angle", "description", std::string("sector centre psi (sector k: [k, k + 1) 360/sectors)"));
  for (const auto& [name, m] : w.measures) {
    f.write(grp + "/" + name, m.data, w.sectors, 1);
    f.attribute(grp + "/" + name, "unit", m.unit);
    f.attribute(grp + "/" + name, "description", m.description);
  }
}
}  // namespace

void write_fields(const std::string& path, const std::vector<HomogenisedRun>& runs, const HomogeniserOptions& o) {
  if (runs.empty()) throw std::invalid_argument("nothing to write");
  const DrumGeometry& g = runs.front().geometry;
  std::set<std::string> names;
  for (const auto& r : runs) {
    if (!(r.geometry == g))
      throw std::invalid_argument(r.source + ": is another drum than " + runs.front().source +
                                  "; one dem.h5 holds runs of one drum");
    if (!names.insert(run_group_name(r.rpm)).second)
      throw std::invalid_argument(r.source + ": a second run at " + std::to_string(r.rpm) + " rpm");
  }
  const Bins bins(o.bin_size * g.bead_diameter, g.drum_radius, g.length_z);
  const std::size_t n = bins.nx();
  const std::string tmp = path + ".tmp";
  {
    Hdf5File f = Hdf5File::create(tmp);
    f.attribute("/", "format", std::string("rheodrum-dem-fields"));
    f.attribute("/", "format_version", std::int64_t{1});
    f.attribute("/", "code_version", std::string("rheodrum " RHEODRUM_VERSION));
    f.attribute("/", "kernel", std::string(kernel_name(o.kernel)));
    f.attribute("/", "protocol", std::string(o.protocol == TimeProtocol::Stream ? "stream" : "groups"));
    f.attribute("/", "group_size", o.group_size);
    f.attribute("/", "regression", std::string(o.regression == Regression::PerComponent ? "per-component" : "least-squares"));
    f.attribute("/", "axial_gradient", std::string(o.axial_gradient == AxialGradient::Zero ? "zero" : "regressed"));
    f.attribute("/", "min_beads", o.min_beads);
    f.create_group("/grid");
    f.attribute("/grid", "bin_size", bins.width());
    f.attribute("/grid", "bin_size_in_d", o.bin_size);
    f.attribute("/grid", "bead_diameter", g.bead_diameter);
    f.attribute("/grid", "bead_density", g.bead_density);
    f.attribute("/grid", "drum_radius", g.drum_radius);
    f.attribute("/grid", "length_z", g.length_z);
    std::vector<double> centres(n), edges(n + 1);
    for (std::size_t i = 0; i < n; ++i) centres[i] = bins.centre(i);
    for (std::size_t i = 0; i <= n; ++i) edges[i] = bins.origin() + static_cast<double>(i) * bins.width();
    f.write("/grid/x", centres, n, 1);
    f.write("/grid/y", centres, n, 1);
    f.write("/grid/x_edges", edges, n + 1, 1);
    f.write("/grid/y_edges", edges, n + 1, 1);
    for (const char* a : {"/grid/x", "/grid/y", "/grid/x_edges", "/grid/y_edges"}) f.attribute(a, "unit", std::string("m"));
    for (const auto& r : runs) {
      const std::string grp = std::string("/").append(run_group_name(r.rpm));
      f.create_group(grp);
      f.attribute(grp, "rpm", r.rpm);
      f.attribute(grp, "omega", r.omega);
      f.attribute(grp, "snapshots", r.snapshots);
      f.attribute(grp, "groups", r.groups);
      f.attribute(grp, "contacts", r.contacts);
      f.attribute(grp, "steady_snapshots", r.steady_snapshots);
      f.attribute(grp, "first_snapshot_time", r.first_snapshot_time);
      f.attribute(grp, "error_blocks", r.errors.blocks);
      f.attribute(grp, "error_block_length", r.errors.block_length);
      f.attribute(grp, "autocorrelation_snapshots", r.errors.autocorrelation_snapshots);
      f.attribute(grp, "smallest_resolved_I", r.errors.smallest_resolved_I);
      f.attribute(grp, "source", r.source);
      f.attribute(grp, "case", r.case_text);
      for (const auto& [name, fld] : r.fields) {
        std::vector<std::size_t> dims{n, n};
        if (fld.components == 3) dims.push_back(3);
        if (fld.components == 9) {
          dims.push_back(3);
          dims.push_back(3);
        }
        const std::string ds = grp + "/" + name;
        f.write(ds, fld.data, dims);
        f.attribute(ds, "unit", fld.unit);
        f.attribute(ds, "description", fld.description);
      }
      if (r.wall.sectors > 0) write_wall(f, grp + "/wall", r.wall);
    }
    f.close();
  }
  commit_file(tmp, path);
  const std::filesystem::path p(path);
  write_xdmf(p.parent_path().empty() ? p.stem().string() + ".xdmf" : (p.parent_path() / p.stem()).string() + ".xdmf",
             p.filename().string(), runs, bins);
}

}  // namespace rheodrum
