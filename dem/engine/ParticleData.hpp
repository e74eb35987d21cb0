#pragma once
// Particle state as structure-of-arrays: each component in its own contiguous array.
#include <cstddef>
#include <cstdint>
#include <array>
#include <vector>

#include "Vec3.hpp"

namespace rheodrum {

struct VecArray {
  std::vector<double> x, y, z;

  void resize(std::size_t n, double value = 0.0) {
    x.assign(n, value);
    y.assign(n, value);
    z.assign(n, value);
  }
  std::size_t size() const { return x.size(); }
  Vec3 get(std::size_t i) const { return {x[i], y[i], z[i]}; }
  void set(std::size_t i, const Vec3& v) {
    x[i] = v.x;
    y[i] = v.y;
    z[i] = v.z;
  }
  bool operator==(const VecArray&) const = default;
};

// a[k] = old a[order[k]], through scratch (kept by the caller: no allocation per call; it
// then holds the old a). Parallel over k.
template <class T>
void reorder(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  const std::size_t n = order.size();
  scratch.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) scratch[k] = a[order[k]];
  a.swap(scratch);
}

struct ParticleData {
  VecArray position;          // z wrapped into [0, L_z)
  VecArray velocity;
  VecArray angular_velocity;
  VecArray force;             // from the last force evaluation (needed by the first half kick)
  VecArray torque;
  std::vector<std::int64_t> id;

  std::size_t size() const { return position.size(); }
  // Bead k takes the position, velocity, spin and id of bead order[k], written into spare,
  // whose arrays are then swapped in (spare keeps the old ones: no allocation per call), in one
  // parallel loop over k (bench/README.md). Force and torque are left as they were, no longer
  // any bead's: for a renumbering that a force computation follows, which overwrites them.
  void renumber_for_new_forces(const std::vector<std::uint32_t>& order, ParticleData& spare) {
    const std::size_t n = order.size();
    const auto from = state(), to = spare.state();
    constexpr std::size_t arrays = std::tuple_size_v<decltype(from)>;
    double* dst[arrays];
    const double* src[arrays];
    for (std::size_t a = 0; a < arrays; ++a) {
      to[a]->resize(n);
      dst[a] = to[a]->data();
      src[a] = from[a]->data();
    }
    spare.id.resize(n);
    std::int64_t* id_dst = spare.id.data();
    const std::int64_t* id_src = id.data();
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t o = order[k];
      for (std::size_t a = 0; a < arrays; ++a) dst[a][k] = src[a][o];
      id_dst[k] = id_src[o];
    }
    for (std::size_t a = 0; a < arrays; ++a) from[a]->swap(*to[a]);
    id.swap(spare.id);
  }

  void resize(std::size_t n) {
    position.resize(n);
    velocity.resize(n);
    angular_velocity.resize(n);
    force.resize(n);
    torque.resize(n);
    id.resize(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i);
  }

 private:
  std::array<std::vector<double>*, 9> state() {  // the double arrays that renumbering carries
    std::array<std::vector<double>*, 9> c;
    std::size_t k = 0;
    for (VecArray* a : {&position, &velocity, &angular_velocity})
      for (std::vector<double>* v : {&a->x, &a->y, &a->z}) c[k++] = v;
    return c;
  }
};

}  // namespace rheodrum
