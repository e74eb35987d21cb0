#pragma once
// The run stops with this when the dynamics has gone wrong: an overlap beyond the limit or a
// non-finite value. The message names the step, the particle and the likely cause.
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace rheodrum {

class BlowUpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The worst offence seen in a loop; merged so that the reported particle does not depend on
// the thread schedule (largest value, then lowest index).
struct Offence {
  double value = 0;  // overlap/d, or +inf for a non-finite value
  std::int64_t particle = std::numeric_limits<std::int64_t>::max();
  std::int64_t other = -2;  // partner particle, -1 for the wall, -2 for none

  void consider(double v, std::int64_t p, std::int64_t o) {
    if (v > value || (v == value && v > 0 && p < particle)) { value = v; particle = p; other = o; }
  }
  void merge(const Offence& b) {
    if (b.value > 0) consider(b.value, b.particle, b.other);
  }
  bool any() const { return value > 0; }
};

}  // namespace rheodrum
