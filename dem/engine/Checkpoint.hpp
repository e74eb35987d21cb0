#pragma once
// Binary checkpoints: the complete dynamic state (particles, last forces, neighbour list with
// its tangential springs, wall springs, clock), so a resumed run continues bit for bit.
// A trailing FNV-1a checksum catches truncated or corrupt files.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "System.hpp"

namespace rheodrum {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h = 1469598103934665603ULL);

// `fingerprint` identifies the case (resume refuses a checkpoint of another case). `extra`:
// further state saved atomically with the engine's (the in-situ homogeniser's sums).
void write_checkpoint(const std::string& path, const System& s, std::uint64_t fingerprint,
                      const std::vector<char>& extra = {});

struct CheckpointHeader {
  std::vector<char> extra;
  std::uint64_t fingerprint = 0;
  std::int64_t particles = 0, step = 0;
  double bead_diameter = 0, drum_radius = 0, length_z = 0;
};

// Restores into `s` (which must have been constructed with matching parameters) and returns
// the header. Throws CheckpointError naming the file on any mismatch or damage.
CheckpointHeader read_checkpoint(const std::string& path, System& s);

}  // namespace rheodrum
