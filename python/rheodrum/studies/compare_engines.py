"""The two-engine comparison of dem/studies/two-engines: its tables from what it wrote in OUT.

    dem/studies/compare-engines OUT [--blocks K] [--check]

Drum-scale measures (compare drum on dem.h5): the whole run's value of each engine, and its
run-to-run spread, the standard error of the mean of K consecutive blocks of snapshots; the
engines agree on a measure when they differ by at most 2 combined standard errors. Fields: φ, I,
μ bin by bin on the bins valid in both runs, in units of their combined statistical error
(dem.h5's *_err, batch means), beside the same comparison of each engine's two halves (one flow
against itself: were the errors exact, 95 % of the bins would be within 2 and the median 0.67;
the batch-means errors are somewhat optimistic, and the halves show by how much); the engines
agree on a field when 70 % of the bins are within 2 and the median is at most 1.5. Fits: each
coefficient of compare fit within 2 combined standard errors. Writes OUT/two-engines.md and
OUT/two-engines.json; --check: exit 1 when any of these fails.
"""
import argparse
import json
import math
import os
import sys

import h5py
import numpy as np

MEASURES = [("angle_of_repose_deg", "dynamic angle of repose [deg]", 1.0),
            ("surface_velocity_m_s", "surface velocity / wall speed", None),
            ("flowing_layer_thickness_m", "flowing-layer thickness [mm]", 1000.0)]
FIELDS = ["phi", "I", "mu"]
Z = 2.0
FIELD_FRACTION = 0.7
FIELD_MEDIAN = 1.5


def load(path):
    with open(path) as f:
        return json.load(f)


def drum_rows(out, blocks):
    rows = []
    for key, label, scale in MEASURES:
        row = {"measure": label, "key": key}
        for engine in ("native", "lammps"):
            full = load(os.path.join(out, "metrics", f"{engine}.json"))
            wall = full["wall_speed_m_s"]
            s = scale if scale is not None else 1.0 / wall
            vals = [load(os.path.join(out, "metrics", f"{engine}-{k}.json"))[key] * s for k in range(1, blocks + 1)]
            row[engine] = full[key] * s
            row[engine + "_blocks"] = vals
            row[engine + "_se"] = float(np.std(vals, ddof=1) / math.sqrt(len(vals)))
        row["difference"] = row["lammps"] - row["native"]
        se = math.hypot(row["native_se"], row["lammps_se"])
        row["z"] = row["difference"] / se if se > 0 else math.inf
        row["agree"] = abs(row["z"]) <= Z
        rows.append(row)
    return rows


def field_comparison(fa, fb):
    """φ, I, μ of two dem.h5 files bin by bin, in units of their combined statistical error."""
    rows = []
    with h5py.File(fa) as a, h5py.File(fb) as b:
        (ra,), (rb,) = [g for g in a if g != "grid"], [g for g in b if g != "grid"]
        valid = (a[ra]["valid"][:] == 1) & (b[rb]["valid"][:] == 1)
        for name in FIELDS:
            x, y = a[ra][name][:], b[rb][name][:]
            ex, ey = a[ra][name + "_err"][:], b[rb][name + "_err"][:]
            use = valid & np.isfinite(ex) & np.isfinite(ey) & (np.hypot(ex, ey) > 0)
            z = (y - x)[use] / np.hypot(ex, ey)[use]
            rel = np.abs(y - x)[use] / np.abs(x)[use]
            rows.append({"field": name, "bins": int(use.sum()), "within_2_sigma": float(np.mean(np.abs(z) <= Z)),
                         "median_abs_z": float(np.median(np.abs(z))), "mean_z": float(np.mean(z)),
                         "median_relative_difference": float(np.median(rel))})
    return rows


def field_rows(out):
    rows = field_comparison(os.path.join(out, "native.h5"), os.path.join(out, "lammps.h5"))
    for r in rows:
        r["pair"] = "native vs lammps"
        r["agree"] = bool(r["within_2_sigma"] >= FIELD_FRACTION and r["median_abs_z"] <= FIELD_MEDIAN)
    for engine in ("native", "lammps"):
        halves = [os.path.join(out, "blocks", f"{engine}-{h}-half.h5") for h in ("first", "second")]
        if all(os.path.exists(h) for h in halves):
            for r in field_comparison(*halves):
                r["pair"] = f"{engine}: first vs second half"
                rows.append(r)
    return rows


def fit_rows(out):
    rows = []
    paths = {e: os.path.join(out, f"fits-{e}", "fits.json") for e in ("native", "lammps")}
    missing = [e for e, p in paths.items() if not os.path.exists(p)]
    if missing:  # compare fit found nothing to fit (its output is in OUT/fits-ENGINE.txt)
        return [{"law": "all", "parameter": "-", "agree": False, "note": f"no fits of {', '.join(missing)}"}]
    fits = {e: load(p) for e, p in paths.items()}
    for law, a in fits["native"]["laws"].items():
        b = fits["lammps"]["laws"].get(law)
        if not b or "parameters" not in a or "parameters" not in b:
            rows.append({"law": law, "parameter": "-", "agree": False, "note": "not fitted on both"})
            continue
        for p, va in a["parameters"].items():
            vb = b["parameters"][p]
            se = math.hypot(va["std_error"], vb["std_error"])
            z = (vb["value"] - va["value"]) / se if se > 0 else math.inf
            rows.append({"law": law, "parameter": p, "native": va["value"], "native_se": va["std_error"],
                         "lammps": vb["value"], "lammps_se": vb["std_error"], "z": z, "agree": abs(z) <= Z})
    return rows


def collision_rows(out):
    rows = {}
    path = os.path.join(out, "collisions.txt")
    if not os.path.exists(path):
        return []
    for line in open(path):
        pair, angle, engine, *vals = line.split()
        rows.setdefault((pair, angle), {})[engine] = [float(v) for v in vals]
    return [{"pair": p, "angle_deg": float(a), "native": r.get("native"), "lammps": r.get("lammps")}
            for (p, a), r in rows.items()]


def fmt(v, spec=".4g"):
    return "—" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--blocks", type=int, default=4)
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    drum, fields, fits, coll = drum_rows(a.out, a.blocks), field_rows(a.out), fit_rows(a.out), collision_rows(a.out)
    lines = ["# Same drum, two engines", "",
             f"From one settled state (`{a.out}/settled`), our engine (`native`) and LAMMPS (`lammps`) each spin "
             f"the drum up and sample it; spread: standard error of the mean of {a.blocks} consecutive blocks of "
             "snapshots; agreement: within 2 combined standard errors.", "",
             "| drum-scale measure | native | lammps | difference | difference / combined s.e. | agree |",
             "|---|---|---|---|---|---|"]
    for r in drum:
        lines.append(f"| {r['measure']} | {fmt(r['native'])} ± {fmt(r['native_se'], '.2g')} | {fmt(r['lammps'])} ± "
                     f"{fmt(r['lammps_se'], '.2g')} | {fmt(r['difference'], '+.3g')} | {fmt(r['z'], '+.2f')} | "
                     f"{'yes' if r['agree'] else 'NO'} |")
    lines += ["", "| field | compared | bins valid in both | within 2 σ | median \\|Δ\\|/σ | mean Δ/σ | median \\|Δ\\|/first | agree |",
              "|---|---|---|---|---|---|---|---|"]
    for r in fields:
        agree = ("yes" if r["agree"] else "NO") if "agree" in r else "(reference)"
        lines.append(f"| {r['field']} | {r['pair']} | {r['bins']} | {100 * r['within_2_sigma']:.0f} % | {r['median_abs_z']:.2f} | "
                     f"{r['mean_z']:+.2f} | {100 * r['median_relative_difference']:.1f} % | {agree} |")
    lines += ["", "| law | coefficient | native | lammps | difference / combined s.e. | agree |", "|---|---|---|---|---|---|"]
    for r in fits:
        if "native" not in r:
            lines.append(f"| {r['law']} | — | — | — | — | NO ({r['note']}) |")
            continue
        lines.append(f"| {r['law']} | {r['parameter']} | {fmt(r['native'])} ± {fmt(r['native_se'], '.2g')} | "
                     f"{fmt(r['lammps'])} ± {fmt(r['lammps_se'], '.2g')} | {fmt(r['z'], '+.2f')} | "
                     f"{'yes' if r['agree'] else 'NO'} |")
    if coll:
        lines += ["", "Single collisions (`dem contact --engine native|lammps`, the case's materials):", "",
                  "| pair | angle [deg] | normal restitution native / lammps | duration [s] | tangential restitution | impulse ratio |",
                  "|---|---|---|---|---|---|"]
        for r in coll:
            n, l = r["native"], r["lammps"]
            lines.append(f"| {r['pair']} | {r['angle_deg']:g} | " +
                         " | ".join(f"{n[k]:.5g} / {l[k]:.5g}" for k in range(4)) + " |")
    text = "\n".join(lines) + "\n"
    ok = all(r["agree"] for r in drum + fits) and all(r["agree"] for r in fields if "agree" in r)
    for name, content in (("two-engines.md", text),
                          ("two-engines.json", json.dumps({"drum": drum, "fields": fields, "fits": fits,
                                                           "collisions": coll, "agree": ok}, indent=1) + "\n")):
        tmp = os.path.join(a.out, name + ".tmp")
        with open(tmp, "w") as f:
            f.write(content)
        os.replace(tmp, os.path.join(a.out, name))
    sys.stdout.write(text)
    print(f"engines {'agree' if ok else 'DISAGREE'} ({a.out}/two-engines.md)")
    if a.check and not ok:
        sys.exit(1)


if __name__ == "__main__":
    main()
