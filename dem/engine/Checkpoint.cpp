#include "Checkpoint.hpp"

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "FileCommit.hpp"

namespace rheodrum {

namespace {
constexpr char magic[8] = {'R', 'H', 'D', 'M', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t version = 2;

class Out {
 public:
  template <class T>
  void pod(const T& v) {
    bytes(&v, sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    bytes(v.data(), v.size() * sizeof(T));
  }
  void bytes(const void* p, std::size_t n) {
    const std::size_t at = buf.size();
    buf.resize(at + n);
    if (n) std::memcpy(buf.data() + at, p, n);
  }
  void arr(const VecArray& a) {
    vec(a.x);
    vec(a.y);
    vec(a.z);
  }
  std::vector<char> buf;
};

class In {
 public:
  In(const std::vector<char>& b, std::size_t end, std::string path) : buf_(b), end_(end), path_(std::move(path)) {}
  template <class T>
  T pod() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = pod<std::uint64_t>();
    if (n > (end_ - pos_) / sizeof(T)) fail("an array runs past the end of the file");
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T));
    return v;
  }
  VecArray arr() {
    VecArray a;
    a.x = vec<double>();
    a.y = vec<double>();
    a.z = vec<double>();
    if (a.y.size() != a.x.size() || a.z.size() != a.x.size()) fail("inconsistent array sizes");
    return a;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw CheckpointError(path_ + ": corrupt checkpoint (" + why + ")");
  }

 private:
  void take(void* dst, std::size_t n) {
    if (n > end_ - pos_) fail("truncated");
    std::memcpy(dst, buf_.data() + pos_, n);
    pos_ += n;
  }
  const std::vector<char>& buf_;
  std::size_t end_, pos_ = 0;
  std::string path_;
};

std::vector<Vec3> to_vec3(const std::vector<double>& flat) {
  std::vector<Vec3> v(flat.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return v;
}
std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> flat(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    flat[3 * i] = v[i].x;
    flat[3 * i + 1] = v[i].y;
    flat[3 * i + 2] = v[i].z;
  }
  return flat;
}
}  // namespace

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

void write_checkpoint(const std::string& path, const System& s, std::uint64_t fingerprint,
                      const std::vector<char>& extra) {
  const ParticleData& pd = s.particles();
  const NeighbourList& nl = s.neighbours();
  const SystemParameters& p = s.parameters();
  Out o;
  o.bytes(magic, 8);
  o.pod(version);
  o.pod(fingerprint);
  o.pod(static_cast<std::int64_t>(pd.size()));
  o.pod(s.step_count());
  o.pod(s.wall_angle());
  o.pod(p.bead_diameter);
  o.pod(p.drum_radius);
  o.pod(p.length_z);
  o.arr(pd.position);
  o.arr(pd.velocity);
  o.arr(pd.angular_velocity);
  o.arr(pd.force);
  o.arr(pd.torque);
  o.vec(pd.id);
  o.arr(nl.reference_positions());
  o.vec(nl.start());
  o.vec(nl.partner());
  o.vec(flatten(nl.springs()));
  o.vec(flatten(s.wall_springs()));
  o.vec(extra);
  o.pod(fnv1a(o.buf.data(), o.buf.size()));

  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw CheckpointError(tmp + ": cannot write checkpoint");
    f.write(o.buf.data(), static_cast<std::streamsize>(o.buf.size()));
    if (!f.flush()) throw CheckpointError(tmp + ": write failed (disk full?)");
  }
  commit_file(tmp, path);
}

CheckpointHeader read_checkpoint(const std::string& path, System& s) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CheckpointError(path + ": cannot open checkpoint");
  const std::vector<char> buf((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  constexpr std::size_t sum_size = sizeof(std::uint64_t);
  if (buf.size() < 8 + sum_size || std::memcmp(buf.data(), magic, 8) != 0)
    throw CheckpointError(path + ": not a rheodrum checkpoint (or truncated)");
  const std::size_t body = buf.size() - sum_size;
  std::uint64_t stored;
  std::memcpy(&stored, buf.data() + body, sum_size);
  if (stored != fnv1a(buf.data(), body))
    throw CheckpointError(path + ": corrupt checkpoint (checksum mismatch: truncated or damaged file)");

  In in(buf, body, path);
  in.pod<std::array<char, 8>>();
  const auto file_version = in.pod<std::uint32_t>();
  if (file_version < 1 || file_version > version) in.fail("unsupported version " + std::to_string(file_version));
  CheckpointHeader h;
  h.fingerprint = in.pod<std::uint64_t>();
  h.particles = in.pod<std::int64_t>();
  h.step = in.pod<std::int64_t>();
  const double wall_angle = in.pod<double>();
  h.bead_diameter = in.pod<double>();
  h.drum_radius = in.pod<double>();
  h.length_z = in.pod<double>();
  const SystemParameters& p = s.parameters();
  if (h.bead_diameter != p.bead_diameter || h.length_z != p.length_z || h.drum_radius != p.drum_radius)
    throw CheckpointError(path + ": checkpoint geometry (d = " + std::to_string(h.bead_diameter) + ", R = " +
                          std::to_string(h.drum_radius) + ", L_z = " + std::to_string(h.length_z) +
                          ") differs from the case's");

  ParticleData& pd = s.particles();
  pd.position = in.arr();
  pd.velocity = in.arr();
  pd.angular_velocity = in.arr();
  pd.force = in.arr();
  pd.torque = in.arr();
  pd.id = in.vec<std::int64_t>();
  const auto n = static_cast<std::size_t>(h.particles);
  if (pd.position.size() != n || pd.velocity.size() != n || pd.force.size() != n || pd.id.size() != n)
    in.fail("particle arrays of the wrong length");
  VecArray ref = in.arr();
  auto start = in.vec<std::uint32_t>();
  auto partner = in.vec<std::uint32_t>();
  auto springs = to_vec3(in.vec<double>());
  auto wall = to_vec3(in.vec<double>());
  if (file_version >= 2) h.extra = in.vec<char>();  // version 1 had no extra state
  if (start.size() != n + 1 || springs.size() != partner.size() || wall.size() != n || ref.size() != n ||
      start.back() != partner.size())
    in.fail("neighbour list of the wrong shape");
  s.neighbours().restore(std::move(ref), std::move(start), std::move(partner), std::move(springs));
  s.wall_springs() = std::move(wall);
  s.set_clock(h.step, wall_angle);
  return h;
}

}  // namespace rheodrum
