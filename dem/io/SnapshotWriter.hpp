#pragma once
// Snapshots as HDF5 (layout in docs/dem-output.md) with an XDMF sidecar for ParaView.
// Every file is written under a temporary name and renamed, so nothing partial looks complete.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "SnapshotReader.hpp"

namespace rheodrum {

struct SnapshotInfo {
  double rpm = 0;
  std::string case_text;   // the resolved case file, stored with every snapshot
  bool contacts = true;    // write the contact network
};

class SnapshotWriter {
 public:
  SnapshotWriter(std::string out_dir, SnapshotInfo info) : dir_(std::move(out_dir)), info_(std::move(info)) {}

  static std::string snapshot_name(std::int64_t index);  // snapshots/snapshot_00001.h5

  // Writes DIR/<relative> atomically and returns its path; `attributes` go on the root too. The
  // contacts are written if the info asks for them (the snapshot must then hold them).
  std::string write(const SnapshotData& s, const std::string& relative, std::int64_t index,
                    const std::vector<std::pair<std::string, double>>& attributes = {}) const;
  // DIR/snapshots.xdmf for snapshots 1..count, snapshot k at time t0 + k·dt_sample.
  void write_xdmf(std::int64_t count, std::size_t particles, double t0, double dt_sample) const;

 private:
  std::string dir_;
  SnapshotInfo info_;
};

}  // namespace rheodrum
