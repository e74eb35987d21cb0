"""Shared by the drum studies: copy a continuum drum case with changed settings, run it by its
Allrun, and read what its logs say (cells, steps, steadiness, solver time, compare drum's measures)."""
import os
import re
import shutil
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))


def set_entry(path, key, value):
    text = open(path, encoding="utf-8").read()
    new, n = re.subn(rf"^(\s*{re.escape(key)}\s+)[^;]*;", rf"\g<1>{value};", text, flags=re.M)
    if n == 0:
        new = text.rstrip("\n") + f"\n{key} {value};\n"
    open(path, "w", encoding="utf-8").write(new)


def prepare(case, work, law, level, coefficients, sets):
    if os.path.exists(work):
        shutil.rmtree(work)
    shutil.copytree(case, work, ignore=shutil.ignore_patterns("processor*", "log.*", "polyMesh"))
    for d in os.listdir(work):
        if re.fullmatch(r"[0-9.eE+-]+", d):
            shutil.rmtree(os.path.join(work, d))
    props = os.path.join(work, "constant/drumProperties")
    set_entry(props, "law", law)
    set_entry(props, "cellsPerBead", level)
    set_entry(props, "stopWhenSteady", "yes")
    if coefficients:
        set_entry(props, "coefficients", coefficients if coefficients == "literature" else f'"{os.path.abspath(coefficients)}"')
    for s in sets:
        key, value = s.split("=", 1)
        if key.startswith("system/controlDict/"):
            set_entry(os.path.join(work, "system/controlDict"), key.split("/")[-1], value)
        else:
            set_entry(props, key, value)


def run_one(job):
    work = job["dir"]
    start = time.time()
    with open(os.path.join(work, "allrun.out"), "w") as log:
        rc = subprocess.call([os.path.join(work, "Allrun")], cwd=work, stdout=log, stderr=subprocess.STDOUT,
                             env=dict(os.environ, RHEODRUM_ROOT=ROOT))
    job["wall_s"] = round(time.time() - start, 1)
    job["rc"] = rc
    text = open(os.path.join(work, "log.foamRun"), encoding="utf-8", errors="replace").read() \
        if os.path.exists(os.path.join(work, "log.foamRun")) else ""
    steps = re.findall(r"^Time = ([0-9.eE+-]+)", text, flags=re.M)
    clock = re.findall(r"^ExecutionTime = ([0-9.]+) s", text, flags=re.M)
    steady = re.search(r"granularSteadiness: steady at t = ([0-9.eE+-]+)", text)
    changes = re.findall(r"change over [0-9.eE+-]+ s: ([0-9.eE+-]+) % \(energy\), ([0-9.eE+-]+) % \(centre\)", text)
    cells = re.search(r"(\d+) cells", open(os.path.join(work, "allrun.out"), encoding="utf-8").read())
    job.update(cells=int(cells.group(1)) if cells else None, steps=len(steps),
               end_time=float(steps[-1]) if steps else None, solver_s=float(clock[-1]) if clock else None,
               steady_at=float(steady.group(1)) if steady else None,
               last_energy_change_pct=float(changes[-1][0]) if changes else None,
               last_centre_change_pct=float(changes[-1][1]) if changes else None)
    drum = re.search(r"angle of repose ([0-9.]+) deg, surface velocity ([-0-9.]+) m/s down-slope \(([-0-9.]+) x.*"
                     r"flowing layer ([0-9.na]+) mm.*fastest granular cell ([0-9.]+) x",
                     open(os.path.join(work, "allrun.out"), encoding="utf-8").read())
    if drum:
        job.update(angle_deg=float(drum.group(1)), surface_velocity_over_wall=float(drum.group(3)),
                   layer_mm=float(drum.group(4)) if drum.group(4) != "nan" else None,
                   fastest_over_wall=float(drum.group(5)))
    return job


