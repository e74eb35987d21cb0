"""Growth rates measured in granularInterFoam against the linear theory (SPEC §6, §6b).

    growth-table OUT [--levels 16,32,64] [--modes 8:1,1:10] [--dt 1e-5,1e-6] [--stencil cell,face]
                 [--outer 1] [--I 0.005] [--p 1000] [--box 32] [--efolds 5] [--check TOL] [--jobs 2]

A periodic box of uniform simple shear (this folder's case: u = γ̇ (y − L/2) e_x, U jumping by
γ̇ L across the bottom–top cyclic pair), the Jop law with the literature constants, no
regularisation (or --law: Barker–Gray's, or the non-local fluidity in its steady form). For every level N × N, wave (m, n), time step, viscosity stencil and outer-corrector
count: twin runs from the same base state, one with a divergence-free wave k = 2π (m, n)/L of
amplitude --amplitude added; the rate fitted to the log of the rms difference of the twins' U
over the window after its first fifth. Beside it the theory of `stability shear` for the same
state, mesh and k: the semi-discrete rate of the stencil and what implicit Euler makes of it at
that step (muI::collocated_step_rate: implicit Euler, the viscosity from the latest outer
iterate, the pressure converged, the Rhie–Chow term of the fluxes; run with ddtCorr no).

Writes OUT/growth.json and OUT/growth.md (the table). --check TOL: exit 1 unless every row's
measured rate is within TOL (relative) of its step's predicted rate.
"""
import argparse
import concurrent.futures
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np

from rheodrum import ROOT
from rheodrum.foam_ascii import internal_field
from rheodrum.foam_case import time_dirs, write_atomic

HERE = os.path.join(ROOT, "continuum", "verification", "shear-growth")  # the case templates
LITERATURE = os.path.join(ROOT, "cases", "common", "continuum", "constant", "muILiterature")


def foam_header(cls, obj):
    return ("FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       %s;\n"
            "    object      %s;\n}\n" % (cls, obj))


def cell_centres(N, L):
    """blockMesh's order for one block: x fastest, then y."""
    h = L / N
    c = (np.arange(N) + 0.5) * h
    x, y = np.meshgrid(c, c, indexing="xy")
    return x.ravel(), y.ravel()


def initial_velocity(N, L, gamma_dot, wave, amplitude):
    """Base shear plus, if wave is given, amplitude * t sin(k.x), t normal to the cell gradient's
    k̂ (sin(k_j h)/h): divergence-free for the grid's own divergence of cell values."""
    x, y = cell_centres(N, L)
    U = np.zeros((N * N, 3))
    U[:, 0] = gamma_dot * (y - 0.5 * L)
    if wave is not None:
        h = L / N
        kx, ky = 2 * math.pi * wave[0] / L, 2 * math.pi * wave[1] / L
        khat = np.array([math.sin(kx * h), math.sin(ky * h)]) / h
        if np.linalg.norm(khat) == 0:
            khat = np.array([kx, ky])
        n = khat / np.linalg.norm(khat)
        s = amplitude * np.sin(kx * x + ky * y)
        U[:, 0] += -n[1] * s
        U[:, 1] += n[0] * s
    return U


def write_velocity(path, U, jump):
    rows = "\n".join("(%.17g %.17g %.17g)" % tuple(u) for u in U)
    text = foam_header("volVectorField", "U") + (
        "dimensions [0 1 -1 0 0 0 0];\n"
        "internalField nonuniform List<vector>\n%d\n(\n%s\n)\n;\n"
        "boundaryField\n{\n"
        "    left  { type cyclic; }\n    right { type cyclic; }\n"
        "    // The shear's velocity difference across the box: the neighbour of a bottom cell is the\n"
        "    // top cell less gammaDot L.\n"
        "    bottom { type fixedJump; patchType cyclic; jump uniform (%.17g 0 0); }\n"
        "    top    { type fixedJump; patchType cyclic; jump uniform (%.17g 0 0); }\n"
        "    frontAndBack { type empty; }\n}\n" % (len(U), rows, jump, -jump))
    write_atomic(path, text)


def make_case(case, shear_box, U):
    if os.path.isdir(case):
        shutil.rmtree(case)
    os.makedirs(case)
    for d in ("system", "constant", "0"):
        shutil.copytree(os.path.join(HERE, d), os.path.join(case, d))
    write_atomic(os.path.join(case, "system", "shearBox"), shear_box_text(shear_box))
    write_velocity(os.path.join(case, "0", "U"), U, float(shear_box["gammaDot"]) * float(shear_box["side"]))


def run_case(case):
    env = dict(os.environ)
    for tool, log in (("blockMesh", "log.blockMesh"), ("foamRun", "log.foamRun")):
        with open(os.path.join(case, log), "w") as out:
            rc = subprocess.call([tool, "-case", case], stdout=out, stderr=subprocess.STDOUT, env=env)
        if rc != 0:
            with open(os.path.join(case, log)) as f:
                tail = f.read()[-2000:]
            raise RuntimeError("%s failed in %s:\n%s" % (tool, case, tail))


def measure(base, perturbed):
    """Times and rms twin differences (from the start's); the fitted rate over the window after its first fifth."""
    times, amps = [], []
    for t, name in time_dirs(perturbed):
        d = internal_field(os.path.join(perturbed, name, "U"), vector=True) - \
            internal_field(os.path.join(base, name, "U"), vector=True)
        times.append(t)
        amps.append(float(np.sqrt(np.mean(np.sum(d * d, axis=1)))))
    t, a = np.array(times), np.array(amps)
    keep = (t >= 0.2 * t[-1]) & (a > 0)
    slope, _ = np.polyfit(t[keep], np.log(a[keep]), 1)
    # Straightness: the rate over the window's two halves.
    tw = t[keep]
    mid = 0.5 * (tw[0] + tw[-1])
    first, second = keep & (t <= mid), keep & (t >= mid)
    halves = [float(np.polyfit(t[m], np.log(a[m]), 1)[0]) if m.sum() >= 2 else float("nan") for m in (first, second)]
    return float(slope), halves, t.tolist(), a.tolist()


def shear_box_text(shear_box):
    return foam_header("dictionary", "shearBox") + "".join("%-16s %s;\n" % kv for kv in shear_box.items())


def finished_row(root, job, shear_box):
    """A row measured before with the same settings (its row.json, or twins that both reached their
    end time with this shearBox), so that a stopped table resumes."""
    path = os.path.join(root, "row.json")
    if os.path.isfile(path):
        with open(path) as f:
            row = json.load(f)
        if row.get("shear_box") == shear_box and all(row.get(k) == v for k, v in job.items()):
            return row
        return None
    twins = [os.path.join(root, t) for t in ("base", "perturbed")]
    for case in twins:
        box = os.path.join(case, "system", "shearBox")
        if not os.path.isfile(box) or open(box).read() != shear_box_text(shear_box):
            return None
        times = time_dirs(case)
        if not times or abs(times[-1][0] - float(shear_box["endTime"])) > 0.5 * job["dt"]:
            return None
    return measured_row(root, job, shear_box)


def measured_row(root, job, shear_box):
    rate, halves, t, a = measure(os.path.join(root, "base"), os.path.join(root, "perturbed"))
    row = dict(job, measured=rate, halves=halves, times=t, amplitudes=a,
               ratio=rate / job["predicted"] if job["predicted"] else float("nan"), shear_box=shear_box)
    write_atomic(os.path.join(root, "row.json"), json.dumps(row, indent=1))
    return row


def theory(args):
    out = os.path.join(args.out, "theory.json")
    cmd = [args.stability, "shear", "--law", args.law, "--coefficients", LITERATURE, "--I", str(args.I), "--p", str(args.p),
           "--box", str(args.box), "--levels", ",".join(map(str, args.levels)),
           "--modes", ",".join("%d:%d" % m for m in args.modes), "--dt", ",".join(map(str, args.dt)),
           "--outer", ",".join(map(str, args.outer)), "-o", out]
    subprocess.check_call(cmd, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return json.load(f)


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--levels", default="16,32,64")
    ap.add_argument("--modes", default="8:1")
    ap.add_argument("--dt", default="1e-5")
    ap.add_argument("--stencil", default="cell")
    ap.add_argument("--outer", default="1")
    ap.add_argument("--ddtCorr", default="no", help="yes|no: granularInterFoam's flux time correction")
    ap.add_argument("--I", type=float, default=0.005)
    ap.add_argument("--p", type=float, default=1000.0)
    ap.add_argument("--box", type=float, default=32.0)
    ap.add_argument("--efolds", type=float, default=5.0, help="window length in e-folds of the predicted rate")
    ap.add_argument("--max-steps", type=int, default=2000)
    ap.add_argument("--amplitude", type=float, default=1e-7, help="[m/s] the wave's initial amplitude")
    ap.add_argument("--check", type=float, default=None,
                    help="exit 1 unless every measured rate is within this fraction of its step's prediction")
    ap.add_argument("--check-semidiscrete", type=float, default=None,
                    help="exit 1 unless every measured rate is within this fraction of the semi-discrete rate")
    ap.add_argument("--law", default="JopMuI", choices=("JopMuI", "BarkerGrayMuI", "nonlocalFluidity"),
                    help="literature coefficients; nonlocalFluidity in its steady form, on cells")
    ap.add_argument("--freeze-viscosity", action="store_true",
                    help="cap the viscosity just below the state's: its perturbation frozen (the material Newtonian)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--stability", default=os.path.join(ROOT, "build", "compare", "stability"))
    a = ap.parse_args()
    try:
        a.levels = [int(v) for v in a.levels.split(",")]
        a.modes = [tuple(int(x) for x in m.split(":")) for m in a.modes.split(",")]
        a.dt = [float(v) for v in a.dt.split(",")]
        a.stencil = a.stencil.split(",")
        a.outer = [int(v) for v in a.outer.split(",")]
    except ValueError as e:
        ap.error("--levels, --modes (M:N), --dt, --outer: %s" % e)
    if a.ddtCorr not in ("yes", "no"):
        ap.error("--ddtCorr: yes or no")
    for s in a.stencil:
        if s not in ("cell", "face"):
            ap.error("--stencil: '%s' is not cell or face" % s)
    if any(n < 4 for n in a.levels) or any(d <= 0 for d in a.dt) or any(o < 1 for o in a.outer):
        ap.error("--levels >= 4, --dt > 0, --outer >= 1")
    if not os.path.isfile(a.stability):
        ap.error("no %s: build the project first (cmake --build build)" % a.stability)
    return a


def main():
    args = parse_args()
    os.makedirs(args.out, exist_ok=True)
    th = theory(args)
    gamma_dot, L = th["gamma_dot"], th["side"]
    jobs = []
    for level in th["levels"]:
        N = level["N"]
        for wave in level["modes"]:
            for stencil in args.stencil:
                for dt in args.dt:
                    for outer in args.outer:
                        predicted = next(e["rate"] for e in wave[stencil + "_steps"]
                                         if e["outer"] == outer and abs(e["dt"] - dt) <= 1e-9 * dt)
                        rate = max(abs(predicted), abs(wave[stencil]), 1.0)
                        steps = int(min(args.max_steps, max(20, math.ceil(args.efolds / rate / dt))))
                        every = max(1, steps // 25)
                        steps = every * math.ceil(steps / every)
                        name = "N%d-m%d_%d-%s-dt%g-outer%d" % (N, wave["m"], wave["n"], stencil, dt, outer)
                        jobs.append(dict(name=name, N=N, m=wave["m"], n=wave["n"], stencil=stencil, dt=dt, outer=outer,
                                         steps=steps, every=every, semi_discrete=wave[stencil],
                                         continuous=wave["continuous"], predicted=predicted, amplitude=args.amplitude))
    rows = []
    total = len(jobs)
    for i, job in enumerate(jobs):
        shear_box = {"side": "%.17g" % L, "cells": job["N"], "depth": "%.17g" % (L / job["N"]), "gammaDot": "%.17g" % gamma_dot,
                     "pressure": args.p, "deltaT": "%.17g" % job["dt"], "endTime": "%.17g" % (job["steps"] * job["dt"]),
                     "writeEvery": job["every"], "nOuterCorrectors": job["outer"],
                     "viscosityStencil": job["stencil"], "law": args.law, "fluidityForm": "steady",
                     "ddtCorr": args.ddtCorr, "regularisation": "none", "nuMax": 1e6}
        if args.freeze_viscosity:
            shear_box.update(regularisation="viscosityCap", nuMax="%.17g" % (0.999 * th["eta"] / th["rho"]))
        root = os.path.join(args.out, job["name"])
        row = finished_row(root, job, shear_box)
        if row is None:
            base, pert = os.path.join(root, "base"), os.path.join(root, "perturbed")
            make_case(base, shear_box, initial_velocity(job["N"], L, gamma_dot, None, 0))
            make_case(pert, shear_box, initial_velocity(job["N"], L, gamma_dot, (job["m"], job["n"]), args.amplitude))
            with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, min(2, args.jobs))) as pool:
                list(pool.map(run_case, (base, pert)))
            row = measured_row(root, job, shear_box)
        rows.append(row)
        print("[%d/%d] N %d wave (%d, %d) %s dt %g outer %d: measured %+.5g 1/s, predicted %+.5g (semi-discrete "
              "%+.5g, continuous %+.5g), ratio %.3f" % (i + 1, total, job["N"], job["m"], job["n"], job["stencil"],
                                                         job["dt"], job["outer"], row["measured"], job["predicted"],
                                                         job["semi_discrete"], job["continuous"], row["ratio"]),
              flush=True)
    result = dict(state={k: th[k] for k in ("law", "I", "p", "gamma_dot", "eta", "C", "box", "side")}, rows=rows)
    write_atomic(os.path.join(args.out, "growth.json"), json.dumps(result, indent=1))
    lines = ["# Growth rates in granularInterFoam, uniform shear at I = %g, p = %g Pa (C = %.3f), box %g d"
             % (args.I, args.p, th["C"], args.box), "",
             "| N | wave (m, n) | cells per wavelength | stencil | Δt [s] | outer | measured [1/s] | predicted at Δt "
             "| semi-discrete | continuous | measured/predicted |", "|" + "---|" * 11]
    for r in rows:
        lines.append("| %d | (%d, %d) | %.2f | %s | %g | %d | %+.5g | %+.5g | %+.5g | %+.5g | %.3f |" % (
            r["N"], r["m"], r["n"], r["N"] / math.hypot(r["m"], r["n"]), r["stencil"], r["dt"], r["outer"],
            r["measured"], r["predicted"], r["semi_discrete"], r["continuous"], r["ratio"]))
    write_atomic(os.path.join(args.out, "growth.md"), "\n".join(lines) + "\n")
    print("\n".join(lines))
    bad = []
    for key, tol, what in (("predicted", args.check, "its step's prediction"),
                           ("semi_discrete", args.check_semidiscrete, "the semi-discrete rate")):
        if tol is None:
            continue
        for r in rows:
            if not abs(r["measured"] / r[key] - 1) <= tol:
                bad.append(r)
                print("growth-table: %s: measured %+.5g 1/s against %s %+.5g (tolerance %g)"
                      % (r["name"], r["measured"], what, r[key], tol), file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
