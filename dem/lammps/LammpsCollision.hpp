#pragma once
// `dem contact --engine lammps`: the collision of ContactExperiment.hpp (same start, same
// measurement) stepped by LAMMPS with the contact law of lammps_contact_law, to compare the two
// engines' laws where LAMMPS cannot write ours exactly (docs/dem-lammps.md).
#include "ContactExperiment.hpp"
#include "LammpsEngine.hpp"

namespace rheodrum {

CollisionMeasurement run_collision_lammps(const SystemParameters& base, const CollisionSetup& setup,
                                          const LammpsOptions& lo);

}  // namespace rheodrum
