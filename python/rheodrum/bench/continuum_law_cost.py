"""What a law costs per revolution of the continuum drum: the case with a baseline law and with
another, the two runs started together, one per core (this VM's speed drifts: only runs made side
by side compare), for a fixed number of revolutions (not until steady), repeated. Reports cells,
steps per revolution, the solver's wall time per revolution and the ratio against the baseline.
With --baseline-solvers FILE the baseline runs with FILE's `solvers` entries in place of the
template's (e.g. cases/common/continuum/system/solvers-single-level, the single-level preconditioners the drums used
before), so one law against itself measures what the linear solvers cost.

    bench/continuum-law-cost [--case cases/drum-d60] [--baseline JopMuI] [--law nonlocalFluidity]
        [--baseline-solvers FILE] [--coefficients FILE|literature] [--level 1] [--revolutions 1]
        [--repeats 2] [--out runs/bench/law-cost]

Results: OUT/law-cost.md and .json.
"""
import argparse
import concurrent.futures
import json
import math
import os
import statistics
import sys

from rheodrum.drumstudy import drum_omega, prepare, run_one


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="cases/drum-d60")
    ap.add_argument("--baseline", default="JopMuI")
    ap.add_argument("--law", default="nonlocalFluidity")
    ap.add_argument("--baseline-solvers", help="a dictionary of `solvers` entries for the baseline run")
    ap.add_argument("--coefficients", default="literature")
    ap.add_argument("--level", default="1", help="cellsPerBead")
    ap.add_argument("--revolutions", type=float, default=1.0)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--out", default="runs/bench/law-cost")
    a = ap.parse_args()
    if a.revolutions <= 0 or a.repeats < 1:
        sys.exit("continuum-law-cost: --revolutions must be > 0 and --repeats >= 1")
    if a.baseline_solvers and not os.path.isfile(a.baseline_solvers):
        sys.exit(f"continuum-law-cost: --baseline-solvers {a.baseline_solvers}: no such file")
    if a.baseline == a.law and not a.baseline_solvers:
        sys.exit("continuum-law-cost: --baseline and --law are the same law: give --baseline-solvers")
    variants = [("baseline", a.baseline), ("other", a.law)]
    name = {"baseline": a.baseline + (f" ({os.path.basename(a.baseline_solvers)})" if a.baseline_solvers else ""),
            "other": a.law + (" (the template's solvers)" if a.baseline_solvers else "")}
    out = os.path.abspath(a.out)
    rows = []
    for rep in range(a.repeats):
        jobs = []
        for variant, law in variants:
            work = os.path.join(out, f"{variant}-{rep}")
            prepare(a.case, work, law, a.level, a.coefficients,
                    [f"revolutions={a.revolutions}", "stopWhenSteady=no", "ranks=1"])
            if variant == "baseline" and a.baseline_solvers:
                with open(os.path.join(work, "system/fvSolution"), "a") as f:
                    f.write(f'\n#include "{os.path.abspath(a.baseline_solvers)}"\n')
            jobs.append(dict(variant=variant, law=name[variant], repeat=rep, dir=work))
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            done = list(pool.map(run_one, jobs))
        for j in done:
            if j["rc"] != 0 or not j.get("solver_s"):
                sys.exit(f"continuum-law-cost: {j['law']} failed (see {j['dir']}/allrun.out)")
            revs = j["end_time"] * drum_omega(j["dir"]) / (2 * math.pi)
            j.update(revolutions=revs, steps_per_revolution=j["steps"] / revs, wall_per_revolution=j["solver_s"] / revs)
            rows.append(j)
            print(f"  repeat {rep}: {j['law']}: {j['cells']} cells, {j['steps_per_revolution']:.0f} steps/rev, "
                  f"{j['wall_per_revolution']:.1f} s/rev", flush=True)
    ratios = []
    for rep in range(a.repeats):
        base, other = (next(r for r in rows if r["repeat"] == rep and r["variant"] == v) for v in ("baseline", "other"))
        ratios.append(other["wall_per_revolution"] / base["wall_per_revolution"])
    lines = [f"# Solver wall time per revolution: {name['other']} against {name['baseline']} ({a.case}, cellsPerBead {a.level}, "
             f"{a.revolutions:g} revolutions, side by side)", "",
             "| repeat | law | cells | steps per revolution | wall per revolution [s] |", "|---|---|---|---|---|"]
    lines += [f"| {r['repeat']} | {r['law']} | {r['cells']} | {r['steps_per_revolution']:.0f} | {r['wall_per_revolution']:.1f} |"
              for r in rows]
    lines += ["", f"{name['other']} / {name['baseline']}: " + ", ".join(f"{x:.2f}" for x in ratios)
              + f" (median {statistics.median(ratios):.2f})"]
    os.makedirs(out, exist_ok=True)
    open(os.path.join(out, "law-cost.md"), "w").write("\n".join(lines) + "\n")
    json.dump(dict(rows=rows, ratios=ratios), open(os.path.join(out, "law-cost.json"), "w"), indent=1)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
