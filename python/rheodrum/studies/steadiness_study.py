"""Time to steady state of a continuum drum per mesh level and law: each (law, level) a copy of
the case run by its Allrun (stopWhenSteady), two at a time; a table of cells, steps, whether and
when the flow became steady (simulated time and solver wall time), the last change of kinetic
energy and centre over half a revolution, and `compare drum`'s measures (means over the last
--times writes). Then, per law, mesh convergence: the rms difference of the mean velocity between
successive levels on the homogeniser's bins (over the bed, and over the flowing layer), relative
to the wall speed, and the observed order log2(e_k/e_k+1) where three levels or more differ by 2x.

    continuum/studies/steadiness-study CASE_DIR OUT_DIR [--levels 0.25,0.5,1] [--laws JopMuI,BarkerGrayMuI]
        [--coefficients FILE|literature] [--set key=value ...] [--times 4] [--jobs 2]

--set edits constant/drumProperties entries (e.g. nuMax=0.1) or, as system/controlDict/KEY=VALUE,
controlDict entries (e.g. system/controlDict/maxCo=0.1). Results: OUT_DIR/steadiness.md and .json.
"""
import argparse
import concurrent.futures
import json
import os
import sys

from rheodrum.compare_codes import ILLPOSED, REGULARISED, WELLPOSED
from rheodrum.drumstudy import bed, bin_fields, l2_difference, prepare, run_one


def convergence(jobs, times):
    """Per law, the rms difference of the mean velocity between successive levels, and the order."""
    import math
    import numpy as np
    rows = []
    for law in dict.fromkeys(j["law"] for j in jobs):
        levels = sorted((j for j in jobs if j["law"] == law and j.get("rc") == 0), key=lambda j: j["cells_per_bead"])
        fields = [bin_fields(j["dir"], times) for j in levels]
        errors = []
        for k in range(1, len(levels)):
            a, b = fields[k - 1], fields[k]
            both = bed(a) & bed(b)
            d2 = ((a["U"][..., :2] - b["U"][..., :2]) ** 2).sum(-1)

            def rms(sel):
                return float(np.sqrt(d2[sel].mean()) / a["wall_speed"]) if sel.any() else None
            # compare's three classes on the finer level's I and its regions (`compare drum --fields`).
            cls = {name: both & b["posedness_masks"][code] for name, code in (("wellposed", WELLPOSED), ("illposed", ILLPOSED),
                                                                              ("regularised", REGULARISED))}
            errors.append(dict(law=law, coarse=levels[k - 1]["cells_per_bead"], fine=levels[k]["cells_per_bead"],
                               l2_bed=l2_difference(a, b), l2_flowing=rms(both & b["regions"]["flowing layer"]),
                               **{f"l2_{name}": rms(sel) for name, sel in cls.items()},
                               bins=dict(bed=int(both.sum()), **{name: int(sel.sum()) for name, sel in cls.items()})))
        for k in range(1, len(errors)):
            e0, e1 = errors[k - 1], errors[k]
            if e1["fine"] / e1["coarse"] == 2 and e0["fine"] / e0["coarse"] == 2 and e0["l2_bed"] and e1["l2_bed"]:
                for key in ("bed", "flowing", "wellposed", "illposed"):
                    if e0[f"l2_{key}"] and e1[f"l2_{key}"]:
                        e1[f"order_{key}"] = math.log2(e0[f"l2_{key}"] / e1[f"l2_{key}"])
        rows += errors
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--levels", default="0.25,0.5,1")
    ap.add_argument("--laws", default="JopMuI,BarkerGrayMuI")
    ap.add_argument("--coefficients", default="")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--times", type=int, default=4)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--analyse", action="store_true", help="only analyse the runs already in OUT_DIR (steadiness.json)")
    a = ap.parse_args()
    if not os.path.isfile(os.path.join(a.case, "constant/drumProperties")):
        sys.exit(f"steadiness-study: {a.case}: no constant/drumProperties (not a drum case)")
    os.makedirs(a.out, exist_ok=True)
    jobs = []
    if a.analyse:
        jobs = json.load(open(os.path.join(a.out, "steadiness.json")))["runs"]
    else:
        for law in a.laws.split(","):
            for level in a.levels.split(","):
                work = os.path.abspath(os.path.join(a.out, f"{law}-cpb{level}"))
                prepare(a.case, work, law, level, a.coefficients, a.set)
                jobs.append(dict(law=law, cells_per_bead=float(level), dir=work, settings=a.set))
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for job in pool.map(lambda j: j if a.analyse else run_one(j), jobs):
            print(f"{job['law']:>14} d/{job['cells_per_bead']:g}: {job.get('cells')} cells, "
                  f"{'steady at t = %.2f s' % job['steady_at'] if job.get('steady_at') else 'not steady'}, "
                  f"solver {job.get('solver_s')} s", file=sys.stderr)
    for j in jobs:  # the drum-scale measures as means over the last writes
        if j.get("rc") == 0:
            m = bin_fields(j["dir"], a.times)
            j.update(angle_deg=m["angle_deg"], surface_velocity_over_wall=m["surface_velocity"] / m["wall_speed"],
                     layer_mm=1e3 * m["layer_thickness"], wall_granular_fraction=m["wall_granular_fraction"],
                     wall_speed_over_wall=m["wall_speed_over_wall"])
    rows = ["| law | cells/bead | cells | steps | steady at [s] | solver wall time [s] | last ΔKE [%] | last Δcentre [%] | angle [°] | u_surf/ΩR | layer [mm] | fastest/ΩR | wall cells: α | wall cells: u/u_wall |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    f = lambda v, s=".3g": "—" if v is None else format(v, s)  # noqa: E731
    for j in jobs:
        rows.append(f"| {j['law']} | {j['cells_per_bead']:g} | {f(j.get('cells'), 'd')} | {j.get('steps')} | "
                    f"{f(j.get('steady_at'), '.2f') if j.get('steady_at') else 'not steady by %s' % f(j.get('end_time'), '.2f')} | "
                    f"{f(j.get('solver_s'), '.0f')} | {f(j.get('last_energy_change_pct'))} | {f(j.get('last_centre_change_pct'))} | "
                    f"{f(j.get('angle_deg'), '.1f')} | {f(j.get('surface_velocity_over_wall'), '.3f')} | "
                    f"{f(j.get('layer_mm'), '.1f')} | {f(j.get('fastest_over_wall'), '.2f')} | "
                    f"{f(j.get('wall_granular_fraction'), '.2f')} | {f(j.get('wall_speed_over_wall'), '.3f')} |")
    conv = convergence(jobs, a.times)
    crow = ["| law | levels | rms Δu/ΩR: bed | flowing layer | well-posed | ill-posed, unregularised (bins) | regularised (bins) | "
            "observed order: bed | flowing | well-posed | ill-posed |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in conv:
        n = c["bins"]
        crow.append(f"| {c['law']} | {c['coarse']:g} → {c['fine']:g} | {f(c['l2_bed'], '.4f')} | {f(c['l2_flowing'], '.4f')} | "
                    f"{f(c['l2_wellposed'], '.4f')} | {f(c['l2_illposed'], '.4f')} ({n['illposed']}) | "
                    f"{f(c['l2_regularised'], '.4f')} ({n['regularised']}) | {f(c.get('order_bed'), '.2f')} | "
                    f"{f(c.get('order_flowing'), '.2f')} | {f(c.get('order_wellposed'), '.2f')} | {f(c.get('order_illposed'), '.2f')} |")
    head = (f"Steadiness study of {a.case} ({', '.join(a.set) or 'case settings'}; coefficients {a.coefficients or 'as in the case'}); "
            f"angle, surface velocity and layer: means over the last {a.times} writes\n\n")
    text = head + "\n".join(rows) + "\n\nMesh convergence of the mean flow (successive levels, on the 2.5 d bins)\n\n" + "\n".join(crow) + "\n"
    open(os.path.join(a.out, "steadiness.md"), "w", encoding="utf-8").write(text)
    json.dump(dict(runs=jobs, convergence=conv), open(os.path.join(a.out, "steadiness.json"), "w"), indent=1)
    print(text)


if __name__ == "__main__":
    main()
