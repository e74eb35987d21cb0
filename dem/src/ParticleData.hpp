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

struct ParticleData {
  VecArray position;          // z wrapped into [0, L_z)
  VecArray velocity;
  VecArray angular_velocity;
  VecArray force;             // from the last force evaluation (needed by the first half kick)
  VecArray torque;
  std::vector<std::int64_t> id;

  std::size_t size() const { return position.size(); }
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
