"""Dynamic angle of repose of a drum run, from its HDF5 snapshots.

For each snapshot the free surface is found column by column (columns 2 d wide across the
central part of the drum): the highest 1 d slab whose solid fraction exceeds 0.25. A straight
line fitted through those heights gives the angle; the mean and standard deviation over the
snapshots are printed.

    scripts/repose-angle RUN_DIR [--span 0.6]
"""
import argparse
import glob
import math
import os
import sys

import h5py
import numpy as np


def surface_angle(path, span):
    with h5py.File(path, "r") as f:
        x = f["particles/position"][:]
        d = f.attrs["bead_diameter"]
        R = f.attrs["drum_radius"]
        L = f.attrs["length_z"]
    vbead = math.pi / 6 * d**3
    width = 2 * d
    xs, hs = [], []
    for x0 in np.arange(-span * R, span * R, width):
        col = x[(x[:, 0] >= x0) & (x[:, 0] < x0 + width)]
        if len(col) == 0:
            continue
        edges = np.arange(-R, R + d, d)
        counts, _ = np.histogram(col[:, 1], bins=edges)
        fraction = counts * vbead / (width * d * L)
        dense = np.nonzero(fraction > 0.25)[0]
        if len(dense) == 0:
            continue
        xs.append(x0 + 0.5 * width)
        hs.append(edges[dense[-1] + 1])
    slope, _ = np.polyfit(xs, hs, 1)
    return math.degrees(math.atan(slope))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--span", type=float, default=0.6, help="fit over |x| < span·R (default 0.6)")
    a = ap.parse_args()
    files = sorted(glob.glob(os.path.join(a.run_dir, "snapshots", "snapshot_*.h5")))
    if not files:
        sys.exit(f"repose-angle: no snapshots in {a.run_dir}/snapshots")
    angles = np.array([surface_angle(p, a.span) for p in files])
    print(f"{a.run_dir}: dynamic angle of repose {angles.mean():.1f} ± {angles.std():.1f} deg "
          f"over {len(files)} snapshots")


if __name__ == "__main__":
    main()
