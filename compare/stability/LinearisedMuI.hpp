#pragma once
// The linearised incompressible μ(I) equations about a frozen uniform state (MuILaws.hpp's
// FrozenState, in the principal frame of its strain rate), on a periodic square box of side L
// with an N × N staggered (MAC) grid, as a generalised eigenproblem A x = λ B x for PETSc/SLEPc:
//   ρ λ u = −∇p + ∇·δτ,  0 = ∇·u,  δτ = 2η δD + S (a p + b S:δD),  S = diag(1, −1).
// Unknowns: u on x-faces, v on y-faces, p at cell centres (3N²). One continuity row is replaced
// by p = 0 in that cell: the continuity rows sum to zero on a periodic box, and the pin removes
// the constant-pressure null vector that A and B would otherwise share. With a fluidity coupling
// (the non-local fluidity, MuILaws.hpp's NonlocalFrozenState), δg at the cell centres too (4N²):
//   δτ = 2η δD + S (a p + b S:δD − into_stress δg),
//   0 = diffusion ∇²δg − uptake δg + from_strain S:δD + from_pressure δp.
#include <petscmat.h>

#include "MuILaws.hpp"

namespace rheodrum {

struct StabilityProblem {
  Mat A = nullptr, B = nullptr;
  PetscInt N = 0;
  double L = 0;
  ~StabilityProblem();
};

void assemble(const muI::FrozenState& s, PetscInt N, double L, StabilityProblem& out,
              const muI::FluidityCoupling* fluidity = nullptr);

// The largest growth rate of the assembled problem, by SLEPc (shift-and-invert about a target
// above every physical rate, LU by UMFPACK), leaving out the neutral uniform-flow modes.
// Needs SlepcInitialize.
double numerical_max_growth_rate(const muI::FrozenState& s, PetscInt N, double L,
                                 const muI::FluidityCoupling* fluidity = nullptr);

// The discrete growth rates of the MAC grid are the short-wave ones at the modified wave vector
// k̃ = (2/h) sin(k h/2) per component (the fluidity's 5-point Laplacian too: −|k̃|²): the largest
// over the resolved k ≠ 0 modes.
double discrete_max_growth_rate(const muI::FrozenState& s, PetscInt N, double L,
                                const muI::FluidityCoupling* fluidity = nullptr);

}  // namespace rheodrum
