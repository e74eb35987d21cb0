"""How the continuum drum's cost grows with the mesh: the quick drum at each level for the local
Jop law and the non-local fluidity, the two laws side by side (one per core) over the same window
of simulated time from the bed at rest, and OpenFOAM's own damBreak tutorial (interFoam, laminar)
run twice side by side before and after them as this machine's anchor in the same invocation.
Per run: cells, steps, linear-solver iterations per step (per equation and in all), and the wall
time per cell-step [µs] — the solver's own, from its log's ExecutionTime, without meshing — with
its ratio to damBreak's and to the same law's at the coarsest level.

    bench/continuum-scaling [--case cases/drum-d60] [--levels 0.5,1,2,4] [--window 0.3]
        [--coefficients FILE|literature] [--dambreak-end 0.3] [--out runs/bench/continuum-scaling]

Results: OUT/scaling.md and scaling.json. Needs `. scripts/openfoam-env` (blockMesh, setFields).
"""
import argparse
import concurrent.futures
import json
import os
import shutil
import statistics
import re
import subprocess
import sys
import tomllib

from rheodrum.drumstudy import prepare, run_one
from rheodrum.foam_case import write_atomic
from rheodrum.foam_log import read_steps
from rheodrum import ROOT

LAWS = ("JopMuI", "nonlocalFluidity")
DAMBREAK = "build/openfoam/OpenFOAM-v1912/tutorials/multiphase/interFoam/laminar/damBreak/damBreak"


def cost(log, cells):
    """Steps, iterations per step and µs per cell-step of a solver log."""
    steps = read_steps(log)
    if not steps:
        sys.exit(f"continuum-scaling: {log}: no time step logged")
    wall = sum(s[1] for s in steps)
    eqs = sorted({e for s in steps for e in s[2]})
    its = {e: sum(s[2].get(e, 0) for s in steps) / len(steps) for e in eqs}
    return {"cells": cells, "steps": len(steps), "end_time": steps[-1][0], "solver_s": wall,
            "iterations_per_step": its, "iterations_per_step_all": sum(its.values()),
            "us_per_cell_step": 1e6 * wall / (cells * len(steps))}


def dambreak(work, end_time):
    """The tutorial copied, its end time set, meshed and run by our interFoam."""
    if os.path.exists(work):
        shutil.rmtree(work)
    shutil.copytree(os.path.join(ROOT, DAMBREAK), work)
    shutil.copy(os.path.join(work, "0/alpha.water.orig"), os.path.join(work, "0/alpha.water"))
    subprocess.run(["foamDictionary", "system/controlDict", "-entry", "endTime", "-set", str(end_time)],
                   cwd=work, check=True, capture_output=True)
    mesh = subprocess.run(["blockMesh"], cwd=work, check=True, capture_output=True, text=True).stdout
    subprocess.run(["setFields"], cwd=work, check=True, capture_output=True)
    with open(os.path.join(work, "log.foamRun"), "w") as log:
        subprocess.run([os.path.join(ROOT, "build/openfoam/bin/interFoam")], cwd=work, check=True, stdout=log,
                       stderr=subprocess.STDOUT)
    cells = re.search(r"nCells: (\d+)", mesh)
    if not cells:
        sys.exit(f"continuum-scaling: {work}: blockMesh reported no cell count")
    return cost(os.path.join(work, "log.foamRun"), int(cells.group(1)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="cases/drum-d60")
    ap.add_argument("--levels", default="0.5,1,2,4")
    ap.add_argument("--window", type=float, default=0.3, help="simulated time of each drum run [s]")
    ap.add_argument("--coefficients", default="literature")
    ap.add_argument("--dambreak-end", type=float, default=0.3, help="damBreak's simulated time [s]")
    ap.add_argument("--out", default="runs/bench/continuum-scaling")
    a = ap.parse_args()
    levels = [float(x) for x in a.levels.split(",")]
    if not levels or min(levels) <= 0 or a.window <= 0 or a.dambreak_end <= 0:
        sys.exit("continuum-scaling: --levels, --window and --dambreak-end must be positive")
    if not shutil.which("blockMesh"):
        sys.exit("continuum-scaling: blockMesh not on PATH: run `. scripts/openfoam-env` first")
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    anchors = []

    def anchor(tag):
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            anchors.extend(pool.map(lambda k: dambreak(os.path.join(out, f"damBreak-{tag}{k}"), a.dambreak_end), (0, 1)))

    anchor("before")
    with open(os.path.join(ROOT, a.case, "dem.toml"), "rb") as fh:
        rpm = tomllib.load(fh)["drum"]["rpm"]
    # The window as a fraction of a revolution, one write at its end (the case's Allrun reads it);
    # the run ends there, steady or not.
    revolutions = a.window * rpm / 60
    runs = []
    for level in levels:
        jobs = []
        for law in LAWS:
            work = os.path.join(out, f"{law}-level{level:g}")
            prepare(os.path.join(ROOT, a.case), work, law, f"{level:g}", a.coefficients,
                    [f"revolutions={revolutions:.6g}", f"writesPerRevolution={1 / revolutions:.6g}",
                     "stopWhenSteady=no", "ranks=1"])
            jobs.append(dict(law=law, level=level, dir=work))
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            for j in pool.map(run_one, jobs):
                if j["rc"] != 0:
                    sys.exit(f"continuum-scaling: {j['dir']} failed (its allrun.out)")
                r = cost(os.path.join(j["dir"], "log.foamRun"), j["cells"])
                r.update(law=j["law"], level=j["level"])
                runs.append(r)
                print(f"{j['law']} level {j['level']:g}: {r['cells']} cells, {r['steps']} steps, "
                      f"{r['iterations_per_step_all']:.0f} iterations a step, {r['us_per_cell_step']:.2f} µs per cell-step",
                      flush=True)
    anchor("after")
    ref = statistics.median(x["us_per_cell_step"] for x in anchors)
    coarsest = {law: next(r for r in runs if r["law"] == law and r["level"] == min(levels))["us_per_cell_step"] for law in LAWS}
    for r in runs:
        r["over_dambreak"] = r["us_per_cell_step"] / ref
        r["over_coarsest"] = r["us_per_cell_step"] / coarsest[r["law"]]
    eqs = sorted({e for r in runs for e in r["iterations_per_step"]})
    header = (["law", "cellsPerBead", "cells", "steps", "µs per cell-step", "/ damBreak", "/ coarsest level",
               "iterations per step"] + [f"{e}" for e in eqs])
    rows = [[r["law"], f"{r['level']:g}", str(r["cells"]), str(r["steps"]), f"{r['us_per_cell_step']:.2f}",
             f"{r['over_dambreak']:.2f}", f"{r['over_coarsest']:.2f}", f"{r['iterations_per_step_all']:.0f}"]
            + [f"{r['iterations_per_step'].get(e, 0):.1f}" for e in eqs] for r in runs]
    md = [f"# Continuum drum cost against mesh level ({a.case}, {a.window:g} s from rest, two laws side by side)", "",
          "| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + ["| " + " | ".join(x) + " |" for x in rows]
    md += ["", "damBreak (interFoam, " + f"{anchors[0]['cells']} cells, {a.dambreak_end:g} s, two side by side, before and after): "
           + ", ".join(f"{x['us_per_cell_step']:.2f}" for x in anchors) + f" µs per cell-step (median {ref:.2f})."]
    write_atomic(os.path.join(out, "scaling.md"), "\n".join(md) + "\n")
    write_atomic(os.path.join(out, "scaling.json"), json.dumps({"runs": runs, "dambreak": anchors}, indent=1))
    print("\n".join(md))


if __name__ == "__main__":
    main()
