#include "LinearisedMuI.hpp"

#include <slepceps.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

namespace rheodrum {

StabilityProblem::~StabilityProblem() {
  if (A) MatDestroy(&A);
  if (B) MatDestroy(&B);
}

namespace {
// Index maps on the periodic grid: u(i, j) at x-face (i h, (j + ½) h), v(i, j) at y-face
// ((i + ½) h, j h), p(i, j) at the centre ((i + ½) h, (j + ½) h).
struct Grid {
  PetscInt N;
  PetscInt wrap(PetscInt i) const { return ((i % N) + N) % N; }
  PetscInt u(PetscInt i, PetscInt j) const { return wrap(j) * N + wrap(i); }
  PetscInt v(PetscInt i, PetscInt j) const { return N * N + wrap(j) * N + wrap(i); }
  PetscInt p(PetscInt i, PetscInt j) const { return 2 * N * N + wrap(j) * N + wrap(i); }
  PetscInt g(PetscInt i, PetscInt j) const { return 3 * N * N + wrap(j) * N + wrap(i); }  // δg, with a fluidity
};

// A sparse row under construction: column → coefficient (duplicates add up).
using Row = std::map<PetscInt, double>;

void put(Mat M, PetscInt row, const Row& r) {
  for (const auto& [col, value] : r)
    if (value != 0.0) MatSetValue(M, row, col, value, ADD_VALUES);
}
}  // namespace

void assemble(const muI::FrozenState& s, PetscInt N, double L, StabilityProblem& out,
              const muI::FluidityCoupling* fluidity) {
  if (N < 4) throw std::invalid_argument("stability: the grid needs N >= 4");
  const Grid g{N};
  const double h = L / static_cast<double>(N), ih = 1.0 / h, ih2 = ih * ih;
  const PetscInt n = (fluidity ? 4 : 3) * N * N;
  const double into_stress = fluidity ? fluidity->into_stress : 0.0;
  out.N = N, out.L = L;
  MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 40, nullptr, &out.A);
  MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 1, nullptr, &out.B);
  const double eta = s.eta, a = s.a, b = s.b;
  for (PetscInt j = 0; j < N; ++j)
    for (PetscInt i = 0; i < N; ++i) {
      // Normal stresses at a centre (ci, cj): δτ11 = 2η ∂u/∂x + a p + b (∂u/∂x − ∂v/∂y),
      // δτ22 = 2η ∂v/∂y − a p − b (∂u/∂x − ∂v/∂y). Shear stress at a corner: η (∂u/∂y + ∂v/∂x).
      auto tau11 = [&](PetscInt ci, PetscInt cj, double w, Row& r) {
        const double dux = (2 * eta + b) * ih, dvy = -b * ih;
        r[g.u(ci + 1, cj)] += w * dux, r[g.u(ci, cj)] -= w * dux;
        r[g.v(ci, cj + 1)] += w * dvy, r[g.v(ci, cj)] -= w * dvy;
        r[g.p(ci, cj)] += w * a;
        if (fluidity) r[g.g(ci, cj)] -= w * into_stress;
      };
      auto tau22 = [&](PetscInt ci, PetscInt cj, double w, Row& r) {
        const double dvy = (2 * eta + b) * ih, dux = -b * ih;
        r[g.v(ci, cj + 1)] += w * dvy, r[g.v(ci, cj)] -= w * dvy;
        r[g.u(ci + 1, cj)] += w * dux, r[g.u(ci, cj)] -= w * dux;
        r[g.p(ci, cj)] -= w * a;
        if (fluidity) r[g.g(ci, cj)] += w * into_stress;
      };
      auto tau12 = [&](PetscInt ki, PetscInt kj, double w, Row& r) {  // corner (ki h, kj h)
        r[g.u(ki, kj)] += w * eta * ih, r[g.u(ki, kj - 1)] -= w * eta * ih;
        r[g.v(ki, kj)] += w * eta * ih, r[g.v(ki - 1, kj)] -= w * eta * ih;
      };
      // x-momentum at u(i, j): −∂p/∂x + ∂τ11/∂x + ∂τ12/∂y.
      Row ru;
      ru[g.p(i, j)] -= ih, ru[g.p(i - 1, j)] += ih;
      tau11(i, j, ih, ru), tau11(i - 1, j, -ih, ru);
      tau12(i, j + 1, ih, ru), tau12(i, j, -ih, ru);
      put(out.A, g.u(i, j), ru);
      MatSetValue(out.B, g.u(i, j), g.u(i, j), s.rho, INSERT_VALUES);
      // y-momentum at v(i, j): −∂p/∂y + ∂τ12/∂x + ∂τ22/∂y.
      Row rv;
      rv[g.p(i, j)] -= ih, rv[g.p(i, j - 1)] += ih;
      tau22(i, j, ih, rv), tau22(i, j - 1, -ih, rv);
      tau12(i + 1, j, ih, rv), tau12(i, j, -ih, rv);
      put(out.A, g.v(i, j), rv);
      MatSetValue(out.B, g.v(i, j), g.v(i, j), s.rho, INSERT_VALUES);
      // Continuity at p(i, j), or the pressure pin in cell (0, 0).
      Row rc;
      if (i == 0 && j == 0) {
        rc[g.p(0, 0)] = 1.0;
      } else {
        rc[g.u(i + 1, j)] += ih, rc[g.u(i, j)] -= ih, rc[g.v(i, j + 1)] += ih, rc[g.v(i, j)] -= ih;
      }
      put(out.A, g.p(i, j), rc);
      if (fluidity) {  // no time derivative: the fluidity follows the flow at once (no B entry)
        const muI::FluidityCoupling& f = *fluidity;
        Row rg;
        rg[g.g(i + 1, j)] += f.diffusion * ih2, rg[g.g(i - 1, j)] += f.diffusion * ih2;
        rg[g.g(i, j + 1)] += f.diffusion * ih2, rg[g.g(i, j - 1)] += f.diffusion * ih2;
        rg[g.g(i, j)] -= 4 * f.diffusion * ih2 + f.uptake;
        rg[g.u(i + 1, j)] += f.from_strain * ih, rg[g.u(i, j)] -= f.from_strain * ih;
        rg[g.v(i, j + 1)] -= f.from_strain * ih, rg[g.v(i, j)] += f.from_strain * ih;
        rg[g.p(i, j)] += f.from_pressure;
        put(out.A, g.g(i, j), rg);
      }
    }
  MatAssemblyBegin(out.A, MAT_FINAL_ASSEMBLY), MatAssemblyEnd(out.A, MAT_FINAL_ASSEMBLY);
  MatAssemblyBegin(out.B, MAT_FINAL_ASSEMBLY), MatAssemblyEnd(out.B, MAT_FINAL_ASSEMBLY);
}

// The largest real part among the eigenvalues of A x = λ B x nearest a target beyond the
// short-wave bound, leaving out the neutral uniform-flow modes (λ = 0).
double numerical_max_growth_rate(const muI::FrozenState& s, PetscInt N, double L, const muI::FluidityCoupling* fluidity) {
  StabilityProblem prob;
  assemble(s, N, L, prob, fluidity);
  const double kmax = M_PI * static_cast<double>(N) / L;
  const double scale = s.eta * kmax * kmax / s.rho;
  EPS eps;
  EPSCreate(PETSC_COMM_SELF, &eps);
  EPSSetOperators(eps, prob.A, prob.B);
  EPSSetProblemType(eps, EPS_GNHEP);
  ST st;
  EPSGetST(eps, &st);
  STSetType(st, STSINVERT);
  KSP ksp;
  STGetKSP(st, &ksp);
  KSPSetType(ksp, KSPPREONLY);
  PC pc;
  KSPGetPC(ksp, &pc);
  PCSetType(pc, PCLU);
  PCFactorSetMatSolverType(pc, MATSOLVERUMFPACK);  // pivots: the continuity rows have no diagonal
  EPSSetTarget(eps, 0.5 * scale);  // above every physical rate, far below the spurious ones
  EPSSetWhichEigenpairs(eps, EPS_TARGET_REAL);
  EPSSetDimensions(eps, 12, PETSC_DEFAULT, PETSC_DEFAULT);
  EPSSetTolerances(eps, 1e-10, 1000);
  if (EPSSolve(eps)) throw std::runtime_error("SLEPc: the eigen solve failed");
  PetscInt nconv = 0;
  EPSGetConverged(eps, &nconv);
  double best = -INFINITY;
  for (PetscInt k = 0; k < nconv; ++k) {
    PetscScalar re, im;
    EPSGetEigenvalue(eps, k, &re, &im);
    PetscReal err = 0;
    EPSComputeError(eps, k, EPS_ERROR_BACKWARD, &err);
    if (std::getenv("STABILITY_DEBUG")) std::fprintf(stderr, "  lambda %g %+gi backward error %g\n", double(re), double(im), double(err));
    // B is singular (no time derivative in the continuity rows): its infinite eigenvalues come
    // back as |λ| ≫ the viscous rate η k²/ρ; the physical ones are within ten times it.
    const double magnitude = std::hypot(double(PetscRealPart(re)), double(PetscRealPart(im)));
    if (magnitude > 50 * scale || err > 1e-6) continue;
    if (std::abs(PetscRealPart(re)) > 1e-8 * scale) best = std::max(best, static_cast<double>(PetscRealPart(re)));
  }
  EPSDestroy(&eps);
  if (nconv == 0) throw std::runtime_error("SLEPc: no eigenvalue converged");
  return best;
}


double discrete_max_growth_rate(const muI::FrozenState& s, PetscInt N, double L, const muI::FluidityCoupling* fluidity) {
  const double h = L / static_cast<double>(N);
  double best = -INFINITY;
  for (PetscInt my = -N / 2 + 1; my <= N / 2; ++my)
    for (PetscInt mx = -N / 2 + 1; mx <= N / 2; ++mx) {
      if (mx == 0 && my == 0) continue;
      const double kx = 2 * M_PI * static_cast<double>(mx) / L, ky = 2 * M_PI * static_cast<double>(my) / L;
      const double qx = 2 / h * std::sin(0.5 * kx * h), qy = 2 / h * std::sin(0.5 * ky * h);
      const muI::FrozenState at = fluidity ? muI::eliminate_fluidity({s, *fluidity}, std::hypot(qx, qy)) : s;
      best = std::max(best, muI::growth_rate(at, qx, qy));
    }
  return best;
}

}  // namespace rheodrum
