"""Compare the inclined-plane case's velocity with the Bagnold profile (see Allrun)."""
import math
import os
import re
import sys

import numpy as np

from rheodrum import ROOT
from rheodrum.coefficients import coefficient_blocks
from rheodrum.foam_ascii import internal_field as field


def main():
    t = sys.argv[1]
    C, U, a = field(f"{t}/C", True), field(f"{t}/U", True), field(f"{t}/alpha.granular")
    theta, d, phi, g = math.radians(25), 0.003, 0.6, 9.81
    # The coefficients the case ran with (constant/transportProperties includes this file): the Jop
    # law's, or for nonlocalFluidity (its local limit, A -> 0) the linear law mu = muS + b I, or with
    # localLaw Jop the Jop law on muS, mu2, I0.
    blocks = coefficient_blocks(os.path.join(ROOT, "cases/common/continuum/constant/muILiterature"))
    transport = open("constant/transportProperties").read()
    model = re.search(r"transportModel\s+(\w+);", transport).group(1)
    coeffs = lambda law, keys: (blocks[law][k] for k in keys)  # noqa: E731
    if model == "nonlocalFluidity":
        muS, mu2, I0 = coeffs("nonlocalFluidity", ("muS", "mu2", "I0"))
        if re.search(r"\blocalLaw\s+Jop\s*;", transport):
            model += ", localLaw Jop"
            I_theta = I0 * (math.tan(theta) - muS) / (mu2 - math.tan(theta))
        else:
            I_theta = (math.tan(theta) - muS) / ((mu2 - muS) / I0)
    else:
        mu1, mu2, I0 = coeffs("JopMuI", ("mu1", "mu2", "I0"))
        I_theta = I0 * (math.tan(theta) - mu1) / (mu2 - math.tan(theta))
    column = C[:, 0] < 0.002  # one column of the (uniform in x) strip
    y, u, alpha = C[column, 1], U[column, 0], a[column]
    order = np.argsort(y)
    y, u, alpha = y[order], u[order], alpha[order]
    dy = y[1] - y[0]
    h = alpha.sum() * dy  # depth of the layer: its volume per unit area
    inside = y < h - 2 * dy  # below the interface cells
    ua = 2 / 3 * I_theta / d * math.sqrt(phi * g * math.cos(theta)) * (h ** 1.5 - (h - y[inside]) ** 1.5)
    err = math.sqrt(((u[inside] - ua) ** 2).sum() / (ua ** 2).sum())
    bagnold = lambda yy: 2 / 3 * I_theta / d * math.sqrt(phi * g * math.cos(theta)) * (h ** 1.5 - max(h - yy, 0) ** 1.5)  # noqa: E731
    top = np.nonzero(alpha >= 0.5)[0][-1]  # the highest cell that is mostly granular, at the free surface
    print(f"inclined plane at 25° ({model}): I_θ = {I_theta:.4f}, h = {h * 1000:.2f} mm, surface speed {u[inside][-1]:.4f} m/s "
          f"(Bagnold {ua[-1]:.4f}), L2 error over the depth {100 * err:.2f} % (t = {t} s); top granular cell "
          f"(alpha {alpha[top]:.2f}, y = {y[top] * 1000:.2f} mm): u = {u[top]:.4f} m/s, Bagnold {bagnold(y[top]):.4f} "
          f"({100 * (u[top] / bagnold(y[top]) - 1):+.2f} %)")
    for k in range(0, inside.sum(), 6):
        print(f"  y = {y[inside][k]*1000:5.1f} mm: u = {u[inside][k]:.4f}, Bagnold {ua[k]:.4f}")
    sys.exit(0 if err < 0.02 else 1)


if __name__ == "__main__":
    main()
