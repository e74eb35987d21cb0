"""Shared by the drum studies: copy a continuum drum case with changed settings, run it by its
Allrun, and read what its logs say (cells, steps, steadiness, solver time, compare drum's measures)."""
import os
import re
import shutil
import subprocess
import time

from rheodrum.compare_codes import REGIONS, masks
from rheodrum.foam_case import entry, set_entry
from rheodrum import ROOT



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
    drum = read_drum_json(os.path.join(work, "drum.json"))
    if drum:
        layer, surface = drum["flowing_layer_thickness_m"], drum["surface_velocity_m_s"]
        job.update(angle_deg=drum["angle_of_repose_deg"], layer_mm=1e3 * layer if layer is not None else None,
                   surface_velocity_over_wall=surface / drum["wall_speed_m_s"] if surface is not None else None,
                   fastest_over_wall=drum["fastest_granular_over_wall"])
    return job


def read_drum_json(path):
    """`compare drum CASE --json`'s measures (null where a measure is undefined), or None."""
    import json
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as fh:
        return json.load(fh)




def bin_fields(work, times=4, name="fields.h5"):
    """The run's last `times` writes averaged on the homogeniser's 2.5 d bins (compare drum --fields):
    a dict of arrays (alpha, U, I, regularised, posedness, region, x, y), the regions' masks by
    compare's names ("regions"), the bed's occupancy threshold and the drum-scale measures."""
    import h5py
    import numpy as np
    path = os.path.join(work, name)
    subprocess.run([os.path.join(ROOT, "build/compare/compare"), "drum", work, "--times", str(times), "--fields", path],
                   check=True, capture_output=True)
    with h5py.File(path, "r") as f:
        out = {k: f[k][:] for k in ("alpha", "U", "I", "regularised", "posedness", "region")}
        out["regions"] = masks(f["region"], REGIONS)
        out["posedness_masks"] = masks(f["posedness"])
        out.update({k: float(v) for k, v in f.attrs.items() if k not in ("format", "case", "law")})
        xe, ye = f["grid/x_edges"][:].ravel(), f["grid/y_edges"][:].ravel()
    out["x"], out["y"] = np.meshgrid(0.5 * (xe[1:] + xe[:-1]), 0.5 * (ye[1:] + ye[:-1]))
    return out


def drum_omega(work):
    """The case's angular speed [rad/s], from constant/drumDerived."""
    return float(entry(os.path.join(work, "constant/drumDerived"), "omega"))


def bed(fields):
    """The bins that are bed by compare's rule (α at least its bed occupancy)."""
    return fields["alpha"] >= fields["bed_occupancy"]


def l2_difference(a, b):
    """rms difference of the mean velocity between two runs on the same bins, over the bins that
    are bed in both, relative to the wall speed."""
    import numpy as np
    both = bed(a) & bed(b)
    d2 = ((a["U"][..., :2] - b["U"][..., :2]) ** 2).sum(-1)
    return float(np.sqrt(d2[both].mean()) / a["wall_speed"]) if both.any() else None
