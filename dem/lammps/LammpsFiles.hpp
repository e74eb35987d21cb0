#pragma once
// LAMMPS's files in our terms: a state as a data file (atom_style sphere) to start from, and
// the text dumps of one step (beads with their wall contacts, and the pair contacts) as a
// snapshot of our layout (docs/dem-output.md). LAMMPS numbers atoms from 1: atom k is bead k − 1.
#include <string>

#include "SnapshotReader.hpp"
#include "System.hpp"

namespace rheodrum {

// Positions, velocities, spins and ids of `state` into a data file for drum `p` (write-then-rename).
void write_lammps_data(const std::string& path, const SnapshotData& state, const SystemParameters& p);

// The columns the dumps must hold, in this order (LammpsRun writes them).
extern const char* const lammps_atom_columns;     // id x y z vx vy vz omegax omegay omegaz + the wall fix's contacts
extern const char* const lammps_contact_columns;  // the pair's atom ids, its force along the centres and tangential

// One step's dumps as a snapshot of drum `p`: the beads; the contacts when `contacts_path` is
// not empty: each bead pair once (LAMMPS lists a pair across a periodic or processor boundary
// twice when newton is off), force on i = the central part plus the tangential part, branch
// x_i − x_j (nearest image), and the wall contacts of the wall fix (force on the bead, branch
// from its contact point). The clock and drum attributes are the caller's.
SnapshotData read_lammps_dumps(const std::string& atoms_path, const std::string& contacts_path,
                               const SystemParameters& p);

}  // namespace rheodrum
