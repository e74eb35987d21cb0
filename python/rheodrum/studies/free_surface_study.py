"""What the free-surface treatment does (issue "a continuum drum whose answer is the rheology's"):
the pressure of I (total, or granular: less the air's hydrostatic part) and the viscosity of cells
that are part granular (mixture: alpha-weighted, or granular: the bed's), each combination on
  - the inclined plane (continuum/verification/inclined-plane), whose Bagnold profile is exact with
    a free surface: the control, where any surface error is the numerics';
  - a drum case (its Allrun, stopWhenSteady): angle, surface velocity and flowing layer.

    continuum/studies/free-surface-study OUT_DIR [--case cases/drum-d60] [--set key=value ...] [--jobs 2]

Results: OUT_DIR/free-surface.md and .json.
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess

from rheodrum import ROOT
from rheodrum.drumstudy import prepare, run_one
from rheodrum.foam_case import entry

VARIANTS = [(p, i) for p in ("total", "granular") for i in ("mixture", "granular")]
PLANE = os.path.join(ROOT, "continuum/verification/inclined-plane")


def run_plane(job):
    """The inclined plane with the job's pressure and interface choices; check-bagnold's numbers."""
    work = job["dir"]
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    for d in ("0", "constant", "system"):
        shutil.copytree(os.path.join(PLANE, d), os.path.join(work, d))
    with open(os.path.join(work, "constant/transportProperties"), "a") as f:
        f.write(f"\ngranular {{ pressure {job['pressure']}; rhoAmbient 1.2; interfaceViscosity {job['interface']}; }}\n")
    # The air's hydrostatic pressure is zero at the pressure reference point (PIMPLE pRefPoint).
    y_ref = entry(os.path.join(work, "system/fvSolution"), "pRefPoint").strip("()").split()[1]
    open(os.path.join(work, "constant/hRef"), "w").write(
        "FoamFile { version 2.0; format ascii; class uniformDimensionedScalarField; object hRef; }\n"
        f"dimensions [0 1 0 0 0 0 0];\nvalue {y_ref};\n")
    script = ("set -e; . {root}/scripts/openfoam-env; blockMesh > log.blockMesh 2>&1; setFields > log.setFields 2>&1; "
              "topoSet > log.topoSet 2>&1; foamRun > log.foamRun 2>&1; "
              "postProcess -func writeCellCentres -latestTime > log.cc 2>&1; "
              "{plane}/check-bagnold $(ls -d [0-9]* | sort -g | tail -1)").format(root=ROOT, plane=PLANE)
    r = subprocess.run(["bash", "-c", script], cwd=work, capture_output=True, text=True)
    out = r.stdout + r.stderr
    job["output"] = out.strip().splitlines()[0] if out.strip() else ""
    m = re.search(r"L2 error over the depth ([0-9.]+) %.*top granular cell \(alpha ([0-9.]+), y = ([0-9.]+) mm\): "
                  r"u = ([0-9.]+) m/s, Bagnold ([0-9.]+) \(([-+0-9.]+) %\)", out)
    if m:
        job.update(l2_pct=float(m.group(1)), top_alpha=float(m.group(2)), top_u=float(m.group(4)),
                   top_bagnold=float(m.group(5)), top_error_pct=float(m.group(6)))
    return job


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--case", default=os.path.join(ROOT, "cases/drum-d60"))
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    planes, drums = [], []
    for pressure, interface in VARIANTS:
        tag = f"{pressure}-{interface}"
        planes.append(dict(pressure=pressure, interface=interface, dir=os.path.abspath(os.path.join(a.out, "plane-" + tag))))
        work = os.path.abspath(os.path.join(a.out, "drum-" + tag))
        props = os.path.join(a.case, "constant/drumProperties")
        law, level = entry(props, "law"), entry(props, "cellsPerBead")
        prepare(a.case, work, law, level, "", a.set + [f"pressure={pressure}", f"interfaceViscosity={interface}"])
        drums.append(dict(pressure=pressure, interface=interface, law=law, cells_per_bead=float(level), dir=work))
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        list(pool.map(run_plane, planes))
        list(pool.map(run_one, drums))
    f = lambda v, s=".3g": "—" if v is None else format(v, s)  # noqa: E731
    rows = ["| pressure | interface cells | plane: L2 error [%] | plane: top cell u / Bagnold − 1 [%] | drum: angle [°] | "
            "drum: u_surf/ΩR | drum: layer [mm] | drum steady at [s] |", "|---|---|---|---|---|---|---|---|"]
    for p, d in zip(planes, drums):
        rows.append(f"| {p['pressure']} | {p['interface']} | {f(p.get('l2_pct'), '.2f')} | {f(p.get('top_error_pct'), '+.2f')} | "
                    f"{f(d.get('angle_deg'), '.1f')} | {f(d.get('surface_velocity_over_wall'), '.3f')} | "
                    f"{f(d.get('layer_mm'), '.1f')} | {f(d.get('steady_at'), '.2f') if d.get('steady_at') else 'not steady'} |")
    head = f"Free-surface treatment: inclined plane and {a.case} ({', '.join(a.set) or 'case settings'})\n\n"
    open(os.path.join(a.out, "free-surface.md"), "w", encoding="utf-8").write(head + "\n".join(rows) + "\n")
    json.dump(dict(planes=planes, drums=drums), open(os.path.join(a.out, "free-surface.json"), "w"), indent=1)
    print(head + "\n".join(rows))


if __name__ == "__main__":
    main()
