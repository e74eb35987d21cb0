"""The continuum drum, old solver against new, side by side: each case at its default mesh level
with the defaults before granularInterFoam (interFoam, viscosity cap nuMax 0.1 m2/s, the viscous
time-step limit maxViscousNumber 2, maxDeltaT 1 ms, pressure total) and with the case's own
settings (granularInterFoam), the two runs started together, one per core (this VM's speed
drifts: only runs made side by side compare; both on one rank, whatever the case's `ranks`).
Reports cells, steps per revolution, simulated time
to steady state and the solver's wall time to it, and the drum-scale measures.

    bench/continuum-drum [--case cases/drum-d60 ...] [--law JopMuI] [--old-revolutions R]
        [--out runs/bench/continuum]

--old-revolutions bounds the old run (default: the case's revolutions); where it ends before it
is steady, its wall time per revolution is reported and the time to steady state is a lower
bound. Both runs use the case's mesh. Results: OUT/continuum-drum.md and .json.
"""
import argparse
import concurrent.futures
import json
import os
import sys
import tomllib

from rheodrum.drumstudy import bin_fields, prepare, run_one
from rheodrum.foam_case import entry
from rheodrum import ROOT

OLD = ["system/controlDict/solver=interFoam", "system/controlDict/application=interFoam",
       "system/controlDict/maxDeltaT=1e-3", "nuMax=0.1", "maxViscousNumber=2", "pressure=total",
       "interfaceViscosity=mixture", "ranks=1"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", action="append", default=[])
    ap.add_argument("--law", default="JopMuI")
    ap.add_argument("--old-revolutions", type=float, default=None)
    ap.add_argument("--out", default=os.path.join(ROOT, "runs/bench/continuum"))
    a = ap.parse_args()
    cases = a.case or [os.path.join(ROOT, "cases/drum-d60")]
    os.makedirs(a.out, exist_ok=True)
    rows = ["| case | solver | cells | steps per revolution | steady at [s] | solver wall time [s] | wall per revolution [s] | "
            "angle [°] | u_surf/ΩR | layer [mm] |", "|---|---|---|---|---|---|---|---|---|---|"]
    results = []
    f = lambda v, s=".3g": "—" if v is None else format(v, s)  # noqa: E731
    for case in cases:
        props = os.path.join(case, "constant/drumProperties")
        if not os.path.isfile(props):
            sys.exit(f"continuum-drum: {case}: no constant/drumProperties (not a drum case)")
        level = entry(props, "cellsPerBead")
        with open(os.path.join(case, "dem.toml"), "rb") as fh:
            rpm = float(tomllib.load(fh)["drum"]["rpm"])
        name = os.path.basename(os.path.abspath(case))
        jobs = []
        for solver, sets in (("interFoam (old defaults)", OLD + ([f"revolutions={a.old_revolutions}"] if a.old_revolutions else [])),
                             ("granularInterFoam", ["ranks=1"])):
            work = os.path.abspath(os.path.join(a.out, f"{name}-{solver.split()[0]}"))
            prepare(case, work, a.law, level, "", sets)
            jobs.append(dict(case=name, solver=solver, law=a.law, cells_per_bead=float(level), dir=work))
        # Side by side, one core each.
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            list(pool.map(run_one, jobs))
        for j in jobs:
            period = 60.0 / rpm
            if j.get("end_time") and j.get("steps"):
                j["steps_per_revolution"] = j["steps"] / (j["end_time"] / period)
                j["wall_per_revolution_s"] = (j.get("solver_s") or 0) / (j["end_time"] / period)
            if j.get("rc") == 0:
                m = bin_fields(j["dir"], 4)
                j.update(angle_deg=m["angle_deg"], surface_velocity_over_wall=m["surface_velocity"] / m["wall_speed"],
                         layer_mm=1e3 * m["layer_thickness"])
            steady = f(j.get("steady_at"), ".2f") if j.get("steady_at") else f"not by {f(j.get('end_time'), '.2f')}"
            rows.append(f"| {name} (cellsPerBead {level}) | {j['solver']} | {f(j.get('cells'), 'd')} | "
                        f"{f(j.get('steps_per_revolution'), '.0f')} | {steady} | {f(j.get('solver_s'), '.0f')} | "
                        f"{f(j.get('wall_per_revolution_s'), '.0f')} | {f(j.get('angle_deg'), '.1f')} | "
                        f"{f(j.get('surface_velocity_over_wall'), '.3f')} | {f(j.get('layer_mm'), '.1f')} |")
            results.append(j)
    head = f"bench/continuum-drum ({a.law}; old and new run side by side, {os.cpu_count()} cores)\n\n"
    open(os.path.join(a.out, "continuum-drum.md"), "w", encoding="utf-8").write(head + "\n".join(rows) + "\n")
    json.dump(results, open(os.path.join(a.out, "continuum-drum.json"), "w"), indent=1)
    print(head + "\n".join(rows))


if __name__ == "__main__":
    main()
