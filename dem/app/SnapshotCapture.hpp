#pragma once
// A snapshot of the running engine: what the snapshot files hold (SnapshotWriter) and what the
// in-situ homogeniser pools, taken from a System.
#include "SnapshotReader.hpp"
#include "System.hpp"

namespace rheodrum {

// `with_contacts`: also the contact network (ids, forces, branch vectors).
SnapshotData capture_snapshot(const System& s, double rpm, bool with_contacts = true);

}  // namespace rheodrum
