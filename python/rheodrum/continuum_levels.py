#!/usr/bin/python3
"""A case's measured mesh levels (CASE/continuum-levels.json): what continuum/studies/convergence-table
found per drum — each level's cells, steps, solver time, steadiness, measures, change to the next
finer level and whether it is within the tolerances — and the two things read from it: the level
./Allrun runs a quick drum at, and what the report says of a drum's level.

    continuum_levels.py level FILE NAME DEFAULT   prints the level ./Allrun runs NAME at
"""
import json
import os
import sys

# The solver time a quick drum may take at its level: what keeps ./Allrun within 10 minutes from a
# fresh clone on 2 cores (docs/continuum.md, "The quick study's level").
DRUM_BUDGET_S = 150.0

KEPT = ("level", "cells", "steps", "solver_s", "steady_at", "end_time", "angle_of_repose_deg",
        "surface_velocity_m_s", "flowing_layer_thickness_m", "change_to_finer", "converged")


def summary(rows, tolerances, made_by):
    """The file's contents from convergence-table's rows."""
    return {"made_by": made_by, "tolerances": tolerances,
            "drums": [{"name": r["name"], "law": r["law"], "converged_level": r["converged_level"],
                       "levels": [{k: lv[k] for k in KEPT} for lv in r["levels"]]} for r in rows]}


def drum(levels, name):
    return next((d for d in levels.get("drums", []) if d["name"] == name), None)


def run_level(levels, name, default, budget=DRUM_BUDGET_S):
    """The level ./Allrun runs a drum at: its converged level if that run's measured solver time is
    within `budget` seconds, else the finest level within it; `default` where not measured."""
    d = drum(levels, name)
    if not d:
        return default
    target = d["converged_level"] or default
    within = [x["level"] for x in d["levels"]
              if x["solver_s"] is not None and x["solver_s"] <= budget and x["level"] <= target]
    return max(within) if within else default


def describe(levels, name, level, budget=DRUM_BUDGET_S):
    """What the measured table says of drum `name` at `level`: converged or not, that level's
    change to the next finer one, and why a drum runs below its converged level (that run's
    measured solver time beyond `budget`)."""
    d = drum(levels, name)
    if not d:
        return "not measured"
    finest = max(x["level"] for x in d["levels"])
    here = next((x for x in d["levels"] if x["level"] == level), None)
    change = here and here.get("change_to_finer") or {}

    def fmt(v, spec):
        return "—" if v is None else format(v, spec)
    step = (f"; {level:g} → {2 * level:g}: {fmt(change.get('angle_of_repose_deg'), '.2f')}°, "
            f"{fmt(change.get('surface_velocity_m_s'), '.1f')} %, {fmt(change.get('flowing_layer_thickness_m'), '.1f')} %") \
        if change.get("angle_of_repose_deg") is not None else ""
    conv = d.get("converged_level")
    if conv is None:
        return f"no level up to {finest:g}{step}"
    if conv <= level:
        return f"yes (converged at {conv:g}){step}"
    there = next((x for x in d["levels"] if x["level"] == conv), {})
    cost = there.get("solver_s")
    why = f" (its run there took {cost:.0f} s of solver, beyond ./Allrun's {budget:.0f} s a drum)" \
        if cost is not None and cost > budget else ""
    return f"no: converged at {conv:g}{why}{step}"


def read(path):
    if not os.path.exists(path):
        return {}
    with open(path, encoding="utf-8") as fh:
        return json.load(fh)


if __name__ == "__main__":
    if len(sys.argv) != 5 or sys.argv[1] != "level":
        sys.exit(__doc__)
    print(f"{run_level(read(sys.argv[2]), sys.argv[3], float(sys.argv[4])):g}")
