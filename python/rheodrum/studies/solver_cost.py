"""Where a drum run's time goes, from its solver log: per window of simulated time the steps, the
wall time per step (from foamRun's ExecutionTime) and each equation's linear-solver iterations
per step (summed over its solves within the step: the PISO correctors' p_rgh, U's components,
alpha, the non-local fluidity). Several logs side by side (the same windows of simulated time)
give the cost of one law against another on the same mesh.

    continuum/studies/solver-cost LOG.foamRun... [--windows 8] [--json OUT.json]
"""
import argparse
import json
import os
import sys

from rheodrum.foam_log import read_steps

def read_log(path):
    steps = read_steps(path)
    if not steps:
        sys.exit(f"solver-cost: {path}: no time step with an ExecutionTime line (a foamRun log?)")
    return steps


def windows(steps, edges):
    rows = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        inside = [s for s in steps if lo <= s[0] < hi]
        if not inside:
            rows.append({"from": lo, "to": hi, "steps": 0})
            continue
        eqs = sorted({e for s in inside for e in s[2]})
        rows.append({"from": lo, "to": hi, "steps": len(inside),
                     "wall_per_step_ms": 1000 * sum(s[1] for s in inside) / len(inside),
                     "iterations_per_step": {e: sum(s[2].get(e, 0) for s in inside) / len(inside) for e in eqs}})
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("logs", nargs="+")
    ap.add_argument("--windows", type=int, default=8)
    ap.add_argument("--json")
    a = ap.parse_args()
    if a.windows < 1:
        sys.exit("solver-cost: --windows must be >= 1")
    runs = {p: read_log(p) for p in a.logs}
    end = min(s[-1][0] for s in runs.values())  # the windows all runs reached
    edges = [end * k / a.windows for k in range(a.windows + 1)]
    edges[-1] = end * (1 + 1e-12)
    result = {p: {"steps": len(s), "end_time": s[-1][0], "wall_s": sum(x[1] for x in s), "windows": windows(s, edges)}
              for p, s in runs.items()}
    for p, r in result.items():
        print(f"{p}: {r['steps']} steps to t = {r['end_time']:.4g} s, {r['wall_s']:.1f} s of solver "
              f"({1000 * r['wall_s'] / r['steps']:.1f} ms a step)")
        eqs = sorted({e for w in r["windows"] for e in w.get("iterations_per_step", {})})
        print("  | t [s] | steps | ms/step | " + " | ".join(f"{e} it./step" for e in eqs) + " |")
        for w in r["windows"]:
            if not w["steps"]:
                print(f"  | {w['from']:.3g}–{w['to']:.3g} | 0 | | " + " | ".join("" for _ in eqs) + " |")
                continue
            its = w["iterations_per_step"]
            print(f"  | {w['from']:.3g}–{w['to']:.3g} | {w['steps']} | {w['wall_per_step_ms']:.1f} | "
                  + " | ".join(f"{its.get(e, 0):.1f}" for e in eqs) + " |")
    if len(result) > 1:
        base, *others = list(result)
        for p in others:
            ratios = [(w["wall_per_step_ms"] / b["wall_per_step_ms"]) if w["steps"] and b["steps"] else None
                      for w, b in zip(result[p]["windows"], result[base]["windows"])]
            print(f"{p} / {base}, wall per step by window: " + ", ".join("—" if r is None else f"{r:.2f}" for r in ratios))
    if a.json:
        with open(a.json + ".tmp", "w") as fh:
            json.dump(result, fh, indent=1)
        os.replace(a.json + ".tmp", a.json)


if __name__ == "__main__":
    main()
