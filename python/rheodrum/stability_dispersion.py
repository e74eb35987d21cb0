#!/usr/bin/python3
"""Draw `stability dispersion` tables: the largest growth rate over orientations against k d, of
the Jop law and of the non-local fluidity on it, one panel per state.

    stability_dispersion.py table.tsv [more.tsv ...] --labels "I = 1e-3" ... -o dispersion.png
"""
import argparse

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tables", nargs="+")
    ap.add_argument("--labels", nargs="*", default=[])
    ap.add_argument("-o", "--out", required=True)
    a = ap.parse_args()
    if a.labels and len(a.labels) != len(a.tables):
        ap.error(f"--labels: {len(a.labels)} given for {len(a.tables)} tables")
    fig, axes = plt.subplots(1, len(a.tables), figsize=(4.6 * len(a.tables), 4.0), squeeze=False)
    for ax, path, label in zip(axes[0], a.tables, a.labels or a.tables):
        t = np.genfromtxt(path, names=True, delimiter="\t")
        for name, style, text in (("growth_JopMuI", "-", "Jop (local)"),
                                  ("growth_nonlocalFluidity", "--", "non-local fluidity")):
            g = t[name]
            ax.plot(t["k_d"], np.where(g > 0, g, np.nan), style, color="C3", label=f"{text}: growing")
            ax.plot(t["k_d"], np.where(g <= 0, -g, np.nan), style, color="C0", label=f"{text}: decaying (−λ)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("k d")
        ax.set_ylabel("|largest growth rate| [1/s]")
        ax.set_title(label)
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


if __name__ == "__main__":
    main()
