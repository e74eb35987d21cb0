#pragma once
// Particle state as structure-of-arrays: each component in its own contiguous array.
#include <cstddef>
#include <cstdint>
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

// a[k] = old a[order[k]], through scratch (kept by the caller: no allocation per call).
template <class T>
void reorder(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = a[order[k]];
  a.swap(scratch);
}
inline void reorder(VecArray& a, const std::vector<std::uint32_t>& order, std::vector<double>& scratch) {
  reorder(a.x, order, scratch);
  reorder(a.y, order, scratch);
  reorder(a.z, order, scratch);
}

struct ParticleData {
  VecArray position;          // z wrapped into [0, L_z)
  VecArray velocity;
  VecArray angular_velocity;
  VecArray force;             // from the last force evaluation (needed by the first half kick)
  VecArray torque;
  std::vector<std::int64_t> id;

  std::size_t size() const { return position.size(); }
  // Bead k takes the state of bead order[k] (ids travel with their beads).
  void reorder(const std::vector<std::uint32_t>& order, std::vector<double>& scratch,
               std::vector<std::int64_t>& id_scratch) {
    for (VecArray* a : {&position, &velocity, &angular_velocity, &force, &torque}) rheodrum::reorder(*a, order, scratch);
    rheodrum::reorder(id, order, id_scratch);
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
};

}  // namespace rheodrum
