"""Largest deviation of the spin-up case from solid-body rotation, relative to the wall speed.

    check-rotation TIME RADIUS      (run in the case; Ω is read from 0/U's drumWall)
"""
import re
import sys

import numpy as np

from rheodrum.foam_ascii import internal_field as field


def main():
    t = sys.argv[1]
    C, U = field(f"{t}/C", True), field(f"{t}/U", True)
    R = float(sys.argv[2])
    omega = float(re.search(r"drumWall\s*\{[^}]*omega\s+([^;]+);", open("0/U").read()).group(1))
    exact = np.stack([-omega * C[:, 1], omega * C[:, 0]], axis=1)
    dev = np.linalg.norm(U[:, :2] - exact, axis=1).max() / (omega * R)
    print(f"spin-up: largest |u - Ω×r| / ΩR = {100 * dev:.3f} % at t = {t} s over {len(C)} cells")
    sys.exit(0 if dev < 0.01 else 1)


if __name__ == "__main__":
    main()
