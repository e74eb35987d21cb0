"""Plane shear of a mu(I) layer over a Coulomb wall (continuum/verification/coulomb-wall, SPEC §5c):
a plate at speed U0 drives a layer of depth h at uniform pressure p (no gravity) over a wall of
friction muW. Steady, the shear stress is uniform, so mu(I) is too:
  muW < mu1: the layer cannot shear; it slides as a plug, slip U0;
  mu(I(U0/h)) <= muW: no slip;
  otherwise mu(I*) = muW, I* = I0 (muW - mu1)/(mu2 - muW), and slip U0 - h I* sqrt(p/rhoP)/d.

    coulomb_wall TIME_DIR MU_W U0     exit 1 unless the wall's slip is within 1 % of U0 (plug,
                                      no slip) or of the expected slip (sliding)
"""
import math
import os
import re
import sys

import numpy as np

from rheodrum import ROOT
from rheodrum.coefficients import coefficient_blocks
from rheodrum.foam_ascii import internal_field, patch_values

def case_numbers():
    """The case's (in the current directory) depth h, pressure p (pRefValue: no gravity), bead
    diameter d, particle density, and cells per row of the column."""
    mesh = open("system/blockMeshDict").read()
    vertices = re.search(r"vertices\s*\((.*?)\);", mesh, flags=re.S).group(1)
    ys = [float(v.split()[1]) for v in re.findall(r"\(([^()]*)\)", vertices)]
    cells_x = int(re.search(r"hex\s*\([^)]*\)\s*\((\d+)", mesh).group(1))
    p = float(re.search(r"\bpRefValue\s+([^;\s]+)\s*;", open("system/fvSolution").read()).group(1))
    transport = open("constant/transportProperties").read()
    d, rho_p = (float(re.search(rf"\b{k}\s+([^;\s]+)\s*;", transport).group(1)) for k in ("particleDiameter", "particleDensity"))
    return max(ys) - min(ys), p, d, rho_p, cells_x



def expected(mu_w, u0, H, P, D, RHO_P):
    """(regime, slip) of the analytic answer for a layer of depth H at pressure P, beads of diameter
    D and density RHO_P."""
    mu1, mu2, I0 = (coefficient_blocks(os.path.join(ROOT, "cases/common/continuum/constant/muILiterature"))["JopMuI"][k]
                    for k in ("mu1", "mu2", "I0"))
    if mu_w < mu1:
        return "plug", u0
    I = u0 / H * D * math.sqrt(RHO_P / P)
    if mu1 + (mu2 - mu1) / (I0 / I + 1) <= mu_w:
        return "no slip", 0.0
    I_star = I0 * (mu_w - mu1) / (mu2 - mu_w)
    return "sliding", u0 - H * I_star * math.sqrt(P / RHO_P) / D


def main():
    t, mu_w, u0 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    H, P, D, RHO_P, CELLS_X = case_numbers()
    regime, slip = expected(mu_w, u0, H, P, D, RHO_P)
    # The slip is the jump between the wall (at rest) and the layer: the layer's velocity profile,
    # fitted over its interior rows (4 rows from each wall left out: the rows at the wall take the
    # jump into their strain rate), extrapolated to the wall.
    u = internal_field(f"{t}/U", vector=True)[:, 0].reshape(-1, CELLS_X).mean(axis=1)  # rows, bottom first
    y = (np.arange(u.size) + 0.5) * H / u.size
    inner = slice(4, u.size - 4)
    slope, intercept = np.polyfit(y[inner], u[inner], 1)
    measured = float(intercept) - float(np.mean(patch_values(f"{t}/U", "wall", vector=True)[:, 0]))
    mu = internal_field(f"{t}/muI")
    scale = slip if regime == "sliding" else u0
    error = abs(measured - slip) / scale
    inside = mu.reshape(-1, CELLS_X).mean(axis=1)[inner]
    print(f"coulomb wall: muW {mu_w:g}, plate {u0:g} m/s: {regime}, slip {measured:.5f} m/s against {slip:.5f} "
          f"({100 * error:.2f} % of {'the slip' if regime == 'sliding' else 'U0'}); mu in the layer's interior "
          f"{inside.min():.4f}-{inside.max():.4f}, shear rate {slope:.3f} 1/s (t = {t} s)")
    return 0 if error < 0.01 else 1


if __name__ == "__main__":
    sys.exit(main())
