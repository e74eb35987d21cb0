"""Shared by the drum studies: copy a continuum drum case with changed settings, run it by its
Allrun, and read what its logs say (cells, steps, steadiness, solver time, compare drum's measures)."""
import os
import re
import shutil
import subprocess
import time

from rheodrum.foam_case import write_atomic

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))


def set_entry(path, key, value):
    """Set `key value;` in a dictionary we generate (drumProperties), appending it if absent."""
    text = open(path, encoding="utf-8").read()
    new, n = re.subn(rf"^(\s*{re.escape(key)}\s+)[^;]*;", rf"\g<1>{value};", text, flags=re.M)
    if n == 0:
        new = text.rstrip("\n") + f"\n{key} {value};\n"
    write_atomic(path, new)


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




def bin_fields(work, times=4, name="fields.h5"):
    """The run's last `times` writes averaged on the homogeniser's 2.5 d bins (compare drum --fields):
    a dict of arrays (alpha, U, I, regularised, x, y) and the drum-scale measures."""
    import h5py
    import numpy as np
    path = os.path.join(work, name)
    subprocess.run([os.path.join(ROOT, "build/compare/compare"), "drum", work, "--times", str(times), "--fields", path],
                   check=True, capture_output=True)
    with h5py.File(path, "r") as f:
        out = {k: f[k][:] for k in ("alpha", "U", "I", "regularised", "posedness")}
        out.update({k: float(v) for k, v in f.attrs.items() if k not in ("format", "case", "law")})
        xe, ye = f["grid/x_edges"][:].ravel(), f["grid/y_edges"][:].ravel()
    out["x"], out["y"] = np.meshgrid(0.5 * (xe[1:] + xe[:-1]), 0.5 * (ye[1:] + ye[:-1]))
    return out


def drum_omega(work):
    """The case's angular speed [rad/s], from constant/drumDerived."""
    text = open(os.path.join(work, "constant/drumDerived"), encoding="utf-8").read()
    return float(re.search(r"^omega\s+([^;]+);", text, flags=re.M).group(1))


def zones(fields, omega, rigid_tol=0.1):
    """Bins of the bed (alpha >= 0.9) by what they do: rigid (drum-frame speed < rigid_tol ΩR, as
    compare's equilibrium surface), flowing (moving down the slope, against the drum, in the lab
    frame) and creeping (the rest: below the layer, slipping back relative to the drum)."""
    import numpy as np
    x, y, U = fields["x"], fields["y"], fields["U"]
    bed = fields["alpha"] >= 0.9
    wall = np.hypot(x, y).max() * omega
    drum = np.stack([-omega * y, omega * x], axis=-1)
    slip = np.linalg.norm(U[..., :2] - drum, axis=-1) / max(wall, 1e-30)
    # Down the slope is against the drum's motion at the surface: u . (Ω × x) < 0 there.
    against = (U[..., 0] * drum[..., 0] + U[..., 1] * drum[..., 1]) < 0
    rigid = bed & (slip < rigid_tol)
    flowing = bed & against & ~rigid
    return {"rigid": rigid, "flowing": flowing, "creeping": bed & ~rigid & ~flowing}


def l2_difference(a, b):
    """rms difference of the mean velocity between two runs on the same bins, over the bins that
    are bed (alpha >= 0.9) in both, relative to the wall speed."""
    import numpy as np
    both = (a["alpha"] >= 0.9) & (b["alpha"] >= 0.9)
    d2 = ((a["U"][..., :2] - b["U"][..., :2]) ** 2).sum(-1)
    return float(np.sqrt(d2[both].mean()) / a["wall_speed"]) if both.any() else None
