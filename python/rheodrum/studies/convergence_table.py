"""At which mesh level is a drum's answer the rheology's? Each drum at successive levels (each
2× finer), compared on the DEM's bins by `compare` (the levels of one drum make a mesh series:
its GCI, SPEC §7); per drum and level the angle of repose, surface velocity and flowing layer,
their change to the next finer level, and whether that change is within the tolerances
(default 0.5°, 3 %, 5 %: issue 29's); the coarsest level that meets them is the drum's converged
level. Also each run's cells, steps, solver time and steadiness.

    continuum/studies/convergence-table CASE_DIR DEM_H5 OUT_DIR --coefficients FILE
        [--levels 0.5,1,2] [--drums NAME:LAW[:literature][@LEVELS] ...] [--run RUN] [--jobs 2]
        [--tolerances 0.5,3,5] [--set key=value ...]

The default drums are ./Allrun's quick study's: Jop, da Cruz and log-linear with the coefficient
file, Jop with the literature's, the non-local fluidity with the coefficient file. A drum's own
levels follow '@' (e.g. nonlocalFluidity-fitted:nonlocalFluidity@0.5,1). Re-running keeps the
finished runs (a run directory with its result.json). Results: OUT_DIR/convergence.md and
convergence.json, and continuum-levels.json (the case's measured levels, as ./Allrun and its report
read them from CASE_DIR/continuum-levels.json: copy it there); compare's outputs per drum in
OUT_DIR/NAME/compare.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import time

from rheodrum import ROOT
from rheodrum.drumstudy import prepare, run_one
from rheodrum.continuum_levels import summary
from rheodrum.foam_case import write_atomic

QUICK_DRUMS = ("JopMuI-fitted:JopMuI", "daCruzMuI-fitted:daCruzMuI", "logLinearMuI-fitted:logLinearMuI",
               "JopMuI-literature:JopMuI:literature", "nonlocalFluidity-fitted:nonlocalFluidity")
MEASURES = (("angle_of_repose_deg", "angle [°]", "abs"), ("surface_velocity_m_s", "surface v / ΩR", "rel"),
            ("flowing_layer_thickness_m", "layer [mm]", "rel"))


def parse_drum(spec, levels):
    head, _, own = spec.partition("@")
    parts = head.split(":")
    if len(parts) not in (2, 3) or (len(parts) == 3 and parts[2] != "literature"):
        sys.exit(f"convergence-table: --drums {spec!r}: NAME:LAW[:literature][@LEVELS]")
    return {"name": parts[0], "law": parts[1], "literature": len(parts) == 3,
            "levels": [float(x) for x in own.split(",")] if own else levels}


def run_cached(job):
    """run_one, unless this run finished before (its result.json)."""
    result = os.path.join(job["dir"], "result.json")
    if os.path.exists(result):
        return json.load(open(result))
    prepare(job["case"], job["dir"], job["law"], job["level"], job["coefficients"], job["sets"])
    job = run_one(job)
    write_atomic(result, json.dumps(job, indent=1))
    return job


def change(fine, coarse, kind):
    if fine is None or coarse is None:
        return None
    return abs(fine - coarse) if kind == "abs" else (abs(fine - coarse) / abs(fine) * 100 if fine else None)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("dem_h5")
    ap.add_argument("out")
    ap.add_argument("--coefficients", required=True, help="compare fit's muIFits (the fitted drums' coefficients)")
    ap.add_argument("--levels", default="0.5,1,2")
    ap.add_argument("--drums", nargs="+", default=list(QUICK_DRUMS))
    ap.add_argument("--run", help="the DEM run (group of dem.h5); default: the one at the case's speed")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--tolerances", default="0.5,3,5", help="angle [°], surface velocity [%%], layer [%%]")
    ap.add_argument("--set", dest="sets", action="append", default=[], help="drumProperties key=value for every run")
    a = ap.parse_args()
    a.out = os.path.abspath(a.out)
    levels = [float(x) for x in a.levels.split(",")]
    tol = [float(x) for x in a.tolerances.split(",")]
    if len(tol) != 3 or min(tol) <= 0:
        sys.exit(f"convergence-table: --tolerances {a.tolerances!r}: three positive numbers (°, %, %)")
    if not os.path.exists(a.coefficients):
        sys.exit(f"convergence-table: --coefficients {a.coefficients}: no such file")
    drums = [parse_drum(s, levels) for s in a.drums]
    os.makedirs(a.out, exist_ok=True)
    jobs = []
    for d in drums:
        d["dirs"] = []
        for level in sorted(d["levels"]):
            work = os.path.join(a.out, d["name"], f"level-{level:g}")
            d["dirs"].append(work)
            jobs.append(dict(case=os.path.abspath(a.case), dir=work, law=d["law"], level=f"{level:g}",
                             coefficients="literature" if d["literature"] else os.path.abspath(a.coefficients),
                             sets=a.sets, cells_per_bead=level))
    # Finest first: the longest runs start first, the short ones fill in beside them.
    jobs.sort(key=lambda j: -j["cells_per_bead"])
    done = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for job in pool.map(run_cached, jobs):
            done[job["dir"]] = job
            print(f"{job['dir']}: {job.get('cells')} cells, {job.get('steps')} steps, solver {job.get('solver_s')} s, "
                  f"wall {job.get('wall_s')} s, " + (f"steady at {job['steady_at']:.2f} s" if job.get("steady_at")
                                                      else f"not steady by {job.get('end_time')} s"), flush=True)
    compare = os.path.join(ROOT, "build/compare/compare")
    rows, table = [], []
    for d in drums:
        cmp_dir = os.path.join(a.out, d["name"], "compare")
        ran = [w for w in d["dirs"] if done[w].get("rc") == 0]
        args = [compare, a.dem_h5, *ran, "-o", cmp_dir, "--no-figures"] + (["--run", a.run] if a.run else [])
        subprocess.run(args, check=True, capture_output=True)
        m = json.load(open(os.path.join(cmp_dir, "metrics.json")))
        wall = m["dem"]["wall_speed_m_s"]
        by_dir = {os.path.abspath(c["case"]): c for c in m["cases"]}
        levels_out = []
        for w in ran:
            c = by_dir[os.path.abspath(w)]
            job = done[w]
            levels_out.append({"level": job["cells_per_bead"], "cells": job.get("cells"), "steps": job.get("steps"),
                               "solver_s": job.get("solver_s"), "wall_s": job.get("wall_s"),
                               "steady_at": job.get("steady_at"), "end_time": job.get("end_time"),
                               **{k: c["drum"][k] for k, _, _ in MEASURES},
                               "error_bed_median": c["velocity_error"]["bed"]["median"]})
        levels_out.sort(key=lambda x: x["level"])
        for i, lv in enumerate(levels_out):
            finer = levels_out[i + 1] if i + 1 < len(levels_out) else None
            lv["change_to_finer"] = {k: change(finer[k], lv[k], kind) if finer else None for k, _, kind in MEASURES}
            ch = lv["change_to_finer"]
            lv["converged"] = (None if finer is None else
                               all(v is not None and v < t for v, t in zip((ch[k] for k, _, _ in MEASURES), tol)))
        converged = next((lv["level"] for lv in levels_out if lv["converged"]), None)
        series = next((s for s in m.get("mesh_series", [])), None)
        rows.append({"name": d["name"], "law": d["law"], "levels": levels_out, "converged_level": converged,
                     "mesh_series": series, "dem": m["dem"]["drum"], "wall_speed_m_s": wall})
        for lv in levels_out:
            ch = lv["change_to_finer"]

            def f(v, spec):
                return "—" if v is None else format(v, spec)
            table.append([d["name"], f"{lv['level']:g}", str(lv["cells"]), str(lv["steps"]), f(lv["solver_s"], ".0f"),
                          f"steady at {lv['steady_at']:.2f} s" if lv["steady_at"] else f"not steady by {f(lv['end_time'], '.2f')} s",
                          f(lv["angle_of_repose_deg"], ".2f"),
                          f(lv["surface_velocity_m_s"] and lv["surface_velocity_m_s"] / wall, ".3f"),
                          f(lv["flowing_layer_thickness_m"] and 1000 * lv["flowing_layer_thickness_m"], ".1f"),
                          f"{f(ch['angle_of_repose_deg'], '.2f')}°, {f(ch['surface_velocity_m_s'], '.1f')} %, "
                          f"{f(ch['flowing_layer_thickness_m'], '.1f')} %",
                          "—" if lv["converged"] is None else ("yes" if lv["converged"] else "no"),
                          f(lv["error_bed_median"], ".3f")])
    header = ["drum", "cellsPerBead", "cells", "steps", "solver [s]", "steadiness", "angle [°]", "surface v / ΩR",
              "layer [mm]", "change to the next finer level", f"within {tol[0]:g}°, {tol[1]:g} %, {tol[2]:g} %",
              "median error (bed) / ΩR"]
    md = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + ["| " + " | ".join(r) + " |" for r in table]
    md.append("")
    md += [f"- {r['name']}: converged at cellsPerBead {r['converged_level']:g}" if r["converged_level"] is not None
           else f"- {r['name']}: no level within the tolerances of its next finer one" for r in rows]
    write_atomic(os.path.join(a.out, "convergence.md"), "\n".join(md) + "\n")
    write_atomic(os.path.join(a.out, "convergence.json"), json.dumps({"tolerances": tol, "drums": rows}, indent=1))
    made_by = "continuum/studies/convergence-table " + " ".join(sys.argv[1:]) + time.strftime(" (%Y-%m-%d)", time.gmtime())
    write_atomic(os.path.join(a.out, "continuum-levels.json"), json.dumps(summary(rows, tol, made_by), indent=1))
    print("\n".join(md))


if __name__ == "__main__":
    main()
