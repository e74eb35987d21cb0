#!/usr/bin/python3
"""Draw a `stability map` file: the well-posedness coefficient C(I) of the DEM bins beside the
exponent e of the numerical growth rate (∝ k_max^e between the two grid levels; 0 where bounded).

    stability_map.py stability.h5 [more.h5 ...] -o stability_map.png
"""
import argparse

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("maps", nargs="+")
    ap.add_argument("-o", "--out", required=True)
    a = ap.parse_args()
    fig, axes = plt.subplots(len(a.maps), 2, figsize=(9, 4.4 * len(a.maps)), squeeze=False)
    for row, path in enumerate(a.maps):
        with h5py.File(path, "r") as f:
            xe, ye = f["x_edges"][:].ravel(), f["y_edges"][:].ravel()
            C, e = f["C"][:], f["exponent"][:]
            label = f"{f.attrs['law']} ({f.attrs['regularisation']}), levels {f.attrs['levels']}"
        lim = np.nanmax(np.abs(C))
        m0 = axes[row, 0].pcolormesh(xe, ye, C, cmap="RdBu_r", norm=TwoSlopeNorm(0, -lim, lim))
        m1 = axes[row, 1].pcolormesh(xe, ye, e, cmap="viridis", vmin=0, vmax=2.2)
        R = 0.5 * (xe[-1] - xe[0])
        for ax, m, t in ((axes[row, 0], m0, "C(I) on the DEM's I (> 0 ill-posed)"),
                         (axes[row, 1], m1, "numerical growth exponent e (rate ∝ k^e)")):
            th = np.linspace(0, 2 * np.pi, 200)
            ax.plot(R * np.cos(th), R * np.sin(th), "k-", lw=0.8)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(f"{label}\n{t}", fontsize=8)
            fig.colorbar(m, ax=ax, shrink=0.8)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(a.out, dpi=110)
    print(f"written: {a.out}")


if __name__ == "__main__":
    main()
