"""What each regularisation buys under mesh refinement (SPEC §6; issue "stability studies"):
for each law × regularisation, the drum at successive mesh levels (each 2× finer), then on the
DEM's bins (via `compare`), split into compare's three classes (ill-posed and unregularised:
C(I_DEM) > 0; well-posed; regularised at any level):
  - the L2 difference of the time-averaged velocity between successive levels (does it shrink?),
  - the rms velocity fluctuation over the averaged write times (does it grow ~4× per refinement
    in the ill-posed region?).

    continuum/studies/refinement-study CASE_DIR DEM_H5 OUT_DIR [--levels 0.25,0.5,1]
        [--laws JopMuI] [--regularisations cap:1,cap:0.1,minStrainRate:1e-3,BarkerGray]
        [--coefficients FILE|literature] [--set key=value ...] [--times 4] [--jobs 2]

A regularisation: cap:NUMAX (viscosityCap, ν ≤ NUMAX m²/s), minStrainRate:GMIN (|γ̇| ≥ GMIN 1/s;
the unavoidable cap at the case's nuMax), none (only the case's cap), BarkerGray (the
Barker–Gray law in place of the law, with the case's cap). Results: OUT_DIR/refinement.md,
refinement.json and refinement.png.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys

import h5py
import numpy as np

from rheodrum import ROOT
from rheodrum.drumstudy import prepare, run_one


def settings(reg):
    kind, _, value = reg.partition(":")
    if kind == "cap":
        return None, [f"regularisation=viscosityCap", f"nuMax={value}"]
    if kind == "minStrainRate":
        return None, ["regularisation=minStrainRate", f"gammaDotMin={value}"]
    if kind == "none":
        return None, ["regularisation=none"]
    if kind == "BarkerGray":
        return "BarkerGrayMuI", ["regularisation=viscosityCap"]
    sys.exit(f"refinement-study: --regularisations: '{reg}' (allowed: cap:NUMAX, minStrainRate:GMIN, none, BarkerGray)")


def level_stats(compare_h5, names):
    """Per level: rms fluctuation in ill/well bins; between levels: L2 of the mean velocity."""
    with h5py.File(compare_h5, "r") as f:
        vw = f.attrs["wall_speed"]
        U = [f[f"cases/{n}/U"][:][..., :2] for n in names]
        var = [f[f"cases/{n}/velocity_variance"][:] for n in names]
        cmp = np.logical_and.reduce([f[f"cases/{n}/compared"][:] == 1 for n in names])
        C = f[f"cases/{names[0]}/C_dem"][:]
        reg = np.logical_or.reduce([f[f"cases/{n}/posedness_dem"][:] == 2 for n in names])
    # compare's three classes on the DEM's I; regularised at any level is regularised.
    classes = (("illposed", cmp & (C > 0) & ~reg), ("wellposed", cmp & (C <= 0) & ~reg), ("regularised", cmp & reg))
    out = {"bins": {k: int(sel.sum()) for k, sel in classes}, "fluctuation": [], "l2_difference": []}
    for v in var:
        out["fluctuation"].append({k: float(np.sqrt(np.mean(v[sel])) / vw) if sel.any() else None for k, sel in classes})
    for a, b in zip(U, U[1:]):
        d2 = ((b - a) ** 2).sum(-1)
        out["l2_difference"].append({k: float(np.sqrt(np.mean(d2[sel])) / vw) if sel.any() else None for k, sel in classes})
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("dem_h5")
    ap.add_argument("out")
    ap.add_argument("--levels", default="0.25,0.5,1")
    ap.add_argument("--laws", default="JopMuI")
    ap.add_argument("--regularisations", default="cap:1,cap:0.1,minStrainRate:1e-3,BarkerGray")
    ap.add_argument("--coefficients", default="literature")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--times", type=int, default=4)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    levels = a.levels.split(",")
    if len(levels) < 2:
        sys.exit("refinement-study: --levels needs at least two mesh levels")
    os.makedirs(a.out, exist_ok=True)
    groups, jobs = [], []
    for law in a.laws.split(","):
        for reg in a.regularisations.split(","):
            run_law, extra = settings(reg)
            name = f"{law}-{reg.replace(':', '')}" if not run_law else f"{run_law}"
            dirs = []
            for level in levels:
                work = os.path.abspath(os.path.join(a.out, name, f"cpb{level}"))
                prepare(a.case, work, run_law or law, level, a.coefficients, extra + a.set + ["stopWhenSteady=no"])
                jobs.append(dict(law=run_law or law, cells_per_bead=float(level), dir=work, settings=extra))
                dirs.append(work)
            groups.append(dict(name=name, law=run_law or law, regularisation=reg, dirs=dirs))
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for job in pool.map(run_one, jobs):
            print(f"refinement-study: {job['dir']}: {job.get('cells')} cells, solver {job.get('solver_s')} s, "
                  f"rc {job['rc']}", file=sys.stderr)
    compare = os.path.join(ROOT, "build/compare/compare")
    results = []
    for g in groups:
        cmp_dir = os.path.join(a.out, g["name"], "compare")
        subprocess.run([compare, a.dem_h5, *g["dirs"], "-o", cmp_dir, "--no-figures", "--times", str(a.times)],
                       check=True, stdout=subprocess.DEVNULL)
        names = [os.path.basename(d) for d in g["dirs"]]
        g.update(level_stats(os.path.join(cmp_dir, "compare.h5"), names))
        g["cells"] = [next(j.get("cells") for j in jobs if j["dir"] == d) for d in g["dirs"]]
        results.append(g)
    f = lambda v: "—" if v is None else f"{v:.4f}"  # noqa: E731
    rows = ["| law / regularisation | cells | bins: ill-posed, unregularised / well-posed / regularised | "
            "rms fluctuation / ΩR, ill-posed | well-posed | regularised | "
            "L2 change of the mean velocity / ΩR to the next level, ill-posed | well-posed | regularised |",
            "|---|---|---|---|---|---|---|---|---|"]
    classes = ("illposed", "wellposed", "regularised")
    for g in results:
        for k, cells in enumerate(g["cells"]):
            l2 = g["l2_difference"][k] if k < len(g["l2_difference"]) else {c: None for c in classes}
            rows.append(f"| {g['name']} | {cells} | {' / '.join(str(g['bins'][c]) for c in classes)} | "
                        + " | ".join(f(g["fluctuation"][k][c]) for c in classes) + " | "
                        + " | ".join(f(l2[c]) for c in classes) + " |")
    head = (f"Refinement study of {a.case} against {a.dem_h5}: levels {a.levels} cells per bead, "
            f"coefficients {a.coefficients}, {', '.join(a.set) or 'case settings'}; classes by C of the law on "
            "the DEM's I, regularised where any level's continuum has regularised material in the bin\n\n")
    open(os.path.join(a.out, "refinement.md"), "w", encoding="utf-8").write(head + "\n".join(rows) + "\n")
    json.dump(results, open(os.path.join(a.out, "refinement.json"), "w"), indent=1)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for g in results:
        for sel, style in (("illposed", "-o"), ("wellposed", "--s")):
            axes[0].plot(g["cells"], [x[sel] for x in g["fluctuation"]], style, label=f"{g['name']} ({sel})")
            axes[1].plot(g["cells"][1:], [x[sel] for x in g["l2_difference"]], style, label=f"{g['name']} ({sel})")
    for ax, t in zip(axes, ("rms velocity fluctuation / ΩR", "L2 change of the mean velocity from the previous level / ΩR")):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("cells")
        ax.set_title(t, fontsize=9)
    axes[0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "refinement.png"), dpi=110)
    print(head + "\n".join(rows))


if __name__ == "__main__":
    main()
