"""The drum's growth map: a twin experiment from a steady continuum drum (SPEC §6b).

    growth-study STEADY_CASE OUT [--stencil face,cell] [--viscous-number 0.03] [--dt-factor 0.25]
                 [--efolds 8] [--noise 1e-10] [--box-cells 32] [--settle 0.5] [--dem DEM_H5] [--stability EXE]
                 [--analyse]

STEADY_CASE is a finished continuum drum (its Allrun run, at the Courant step). From its last
write, for each viscosity stencil, --settle revolutions of that stencil's mean flow at the
Courant step (ddtCorr off), then two short runs: one as it is, one with white noise of rms
--noise [m/s] per velocity component added in the bed cells (α > 0.9; the first pressure
projection keeps its divergence-free part), both at the step that resolves growth where the
law is ill-posed: fixed (one step sequence for both twins), --dt-factor times the step at which
the viscous number ν Δt/Δx² of the ill-posed, unregularised cells is --viscous-number at the
start (viscousTimeStep number illPosed reports the largest reached); ddtCorr off, tolerances far
below the noise. The window is --efolds e-folds of the fastest predicted cell-scale growth (at
most over --min-rate), the same for every stencil. Per 2.5 d bin of the cross-section: the growth rate of the twins'
difference, its cell-scale part (the difference less the mean of its face neighbours), fitted
to the log of its rms over the window after its first fifth; beside it the predicted rate of
the fastest wave of a periodic box in each cell's state (`stability cells`: the bin's median cell,
its I, p and size, the stencil, the run's step), for a box as wide as the ill-posed region (the
square root of its cell count: frozen coefficients hold no further) and for one of --box-cells
cells (an unbounded region) and the bin's class (ill-posed and unregularised, regularised,
well-posed: the majority of its cells by muIWellposedness and muIRegularised).

With --dem, the bins are the DEM's (dem.h5's grid; otherwise 2.5 d bins about the axis) and each
carries the DEM's own bin-scale velocity fluctuation at the drum's speed (v_fluct, its error and
v_fluct_noise, the level of beads moving independently): is the DEM's bed in coherent motion where
the continuum grows?

Writes OUT/growth.json, OUT/growth.md (per stencil: the bed's bins per class, the fraction
that grows, measured against predicted), OUT/growth_map.png.
"""
import argparse
import concurrent.futures
import json
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

from rheodrum.foam_ascii import internal_field
from rheodrum.foam_case import time_dirs, write_atomic
from rheodrum.foam_case import entries, set_entry
from rheodrum import ROOT


def mesh_geometry(case, t0):
    """Cell centres (x, y), sizes h = sqrt(area) and the face-neighbour pairs."""
    subprocess.check_call(["postProcess", "-case", case, "-func", "writeCellCentres", "-time", t0],
                          stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    subprocess.check_call(["postProcess", "-case", case, "-func", "writeCellVolumes", "-time", t0],
                          stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    C = internal_field(os.path.join(case, t0, "C"), vector=True)
    V = internal_field(os.path.join(case, t0, "V"), cells=len(C))
    poly = os.path.join(case, "constant", "polyMesh")
    nei = read_labels(os.path.join(poly, "neighbour"))
    own = read_labels(os.path.join(poly, "owner"))[:len(nei)]  # internal faces first
    h = np.sqrt(V / thickness(os.path.join(poly, "points")))  # the 2-D drum's cell size
    return C[:, :2], h, own, nei


def read_labels(path):
    text = open(path).read()
    m = re.search(r"\n(\d+)\s*\n\(", text)
    n = int(m.group(1))
    end = text.index(")", m.end())
    return np.array(text[m.end():end].split(), dtype=int)[:n]


def thickness(points_path):
    text = open(points_path).read()
    m = re.search(r"\n(\d+)\s*\n\(", text)
    end = text.rindex(")")
    pts = np.array(text[m.end():end].replace("(", " ").replace(")", " ").split(), dtype=float).reshape(-1, 3)
    return float(pts[:, 2].max() - pts[:, 2].min())


def high_pass(d, own, nei):
    """The difference less the mean of each cell's face neighbours (per component)."""
    n = len(d)
    s = np.zeros_like(d)
    cnt = np.zeros(n)
    np.add.at(s, own, d[nei])
    np.add.at(s, nei, d[own])
    np.add.at(cnt, own, 1)
    np.add.at(cnt, nei, 1)
    return d - s / np.maximum(cnt, 1)[:, None]


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("steady")
    ap.add_argument("out")
    ap.add_argument("--stencil", default="face,cell")
    ap.add_argument("--viscous-number", type=float, default=0.03)
    ap.add_argument("--efolds", type=float, default=8.0)
    ap.add_argument("--noise", type=float, default=1e-10)
    ap.add_argument("--max-steps", type=int, default=100000)
    ap.add_argument("--box-cells", type=int, default=32, help="the unbounded prediction's box, in cells")
    ap.add_argument("--dt-factor", type=float, default=0.25,
                    help="the fixed step: this fraction of the limiter's step at the start")
    ap.add_argument("--window", type=float, default=None, help="[s] default: --efolds of the fastest predicted")
    ap.add_argument("--min-rate", type=float, default=1000.0,
                    help="[1/s] the window is at most --efolds over this rate")
    ap.add_argument("--writes", type=int, default=20)
    ap.add_argument("--settle", type=float, default=0.5, help="revolutions of each stencil's mean flow first")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--dem", default=None, help="dem.h5 of the DEM drum at this speed: its bins and velocity fluctuation")
    ap.add_argument("--analyse", action="store_true", help="analyse the runs already in OUT again (no run)")
    ap.add_argument("--stability", default=os.path.join(ROOT, "build", "compare", "stability"))
    a = ap.parse_args()
    a.stencil = a.stencil.split(",")
    for s in a.stencil:
        if s not in ("face", "cell"):
            ap.error("--stencil: '%s' is not face or cell" % s)
    if not (a.viscous_number > 0 and a.efolds > 0 and a.noise > 0 and a.max_steps > 0):
        ap.error("--viscous-number, --efolds, --noise and --max-steps must be > 0")
    if not os.path.isfile(os.path.join(a.steady, "constant", "drumProperties")):
        ap.error("%s is not a continuum drum case (no constant/drumProperties)" % a.steady)
    if not time_dirs(a.steady) or time_dirs(a.steady)[-1][0] <= 0:
        ap.error("%s has not run (no time directory after 0): run its Allrun first" % a.steady)
    if not os.path.isfile(a.stability):
        ap.error("no %s: build the project first" % a.stability)
    if a.dem is not None and not os.path.isfile(a.dem):
        ap.error("--dem: no file %s" % a.dem)
    return a


def start_state(case, t0, geometry):
    """The fields of the start, the bed, each cell's (I, p) and class."""
    xy, h, _, _ = geometry
    n = len(h)
    props = entries(os.path.join(case, "constant", "drumProperties"))
    derived = entries(os.path.join(case, "constant", "drumDerived"))
    f = lambda name: internal_field(os.path.join(case, t0, name), cells=n)  # noqa: E731
    alpha, I, mu, nu, C, reg = f("alpha.granular"), f("I"), f("muI"), f("nu1"), f("muIWellposedness"), f("muIRegularised")
    d, rho_p = float(derived["particleDiameter"]), float(derived["particleDensity"])
    eta = float(derived["rhoBulk"]) * nu
    # The model's own pressure of I: eta = mu p/|gammaDot|, I = |gammaDot| d sqrt(rho_p/p).
    p = (eta * I / (mu * d)) ** 2 / rho_p
    cls = np.where(reg > 0.5, "regularised", np.where(C > 0, "ill-posed", "well-posed"))
    return dict(alpha=alpha, I=I, p=p, nu=nu, C=C, regularised=reg, cls=cls, h=h, xy=xy, props=props, derived=derived)


def predicted(args, case, state, stencil, dt, out, box_cells):
    """Per bed cell: the fastest wave of a periodic box of box_cells cells in its state, semi-discrete
    and through the step dt."""
    rows = os.path.join(out, "cells-%s-box%d.txt" % (stencil, box_cells))
    bed = state["alpha"] > 0.9
    with open(rows, "w") as f:
        for i in np.flatnonzero(bed):
            f.write("%.9g %.9g %.9g\n" % (max(state["I"][i], 1e-9), max(state["p"][i], 1e-6), state["h"][i]))
    coeff = os.path.join(case, "constant", "muICoefficients")
    reg = state["props"]["regularisation"]
    cmd = [args.stability, "cells", rows, "--law", state["props"]["law"], "--coefficients", coeff,
           "--stencil", stencil, "--dt", "%.9g" % dt, "--box-cells", str(box_cells), "-o", rows + ".tsv"]
    if reg in ("viscosityCap", "minStrainRate"):
        cmd += ["--regularisation", reg, "--nuMax", state["props"]["nuMax"],
                "--gammaDotMin", state["props"].get("gammaDotMin", "1e-3")]
    subprocess.check_call(cmd, stdout=subprocess.DEVNULL)
    table = np.genfromtxt(rows + ".tsv", names=True, delimiter="\t")
    semi = np.full(len(bed), np.nan)
    step = np.full(len(bed), np.nan)
    semi[bed] = table["semi_discrete"]
    step[bed] = table["step"]
    return semi, step


def make_twin(steady, t0, root, props, tolerances, U0=None):
    """A copy of a drum case from its write t0, its drumProperties and dictionaries amended."""
    if os.path.isdir(root):
        shutil.rmtree(root)
    os.makedirs(root)
    for d in ("constant", "system", t0):
        shutil.copytree(os.path.join(steady, d), os.path.join(root, d))
    shutil.copy(os.path.join(steady, "dem.toml"), os.path.join(root, "dem.toml"))
    # A restart takes the step of its time's uniform/time, which would end a window shorter
    # than half the Courant step at once: the controlDict's deltaT instead.
    stale = os.path.join(root, t0, "uniform", "time")
    if os.path.isfile(stale):
        os.remove(stale)
    for key, value in props.items():
        set_entry(os.path.join(root, "constant", "drumProperties"), key, value)
    with open(os.path.join(root, "system", "controlDict"), "a") as f:
        f.write("\n// growth-study: the twin's window and step\n" + tolerances["controlDict"])
    with open(os.path.join(root, "system", "fvSolution"), "a") as f:
        f.write("\n// growth-study: tolerances far below the noise\n" + tolerances["fvSolution"])
    if U0 is not None:
        path = os.path.join(root, t0, "U")
        text = open(path).read()
        m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", text)
        end = text.index("\n)", m.end())
        rows = "\n".join("(%.17g %.17g %.17g)" % tuple(u) for u in U0)
        write_atomic(path, text[:m.end()] + "\n" + rows + text[end:])


def run(case):
    with open(os.path.join(case, "log.foamRun"), "w") as out:
        rc = subprocess.call(["foamRun", "-case", case], stdout=out, stderr=subprocess.STDOUT)
    if rc != 0:
        raise RuntimeError("foamRun failed in %s:\n%s" % (case, open(os.path.join(case, "log.foamRun")).read()[-2000:]))


def bins_of(xy, d, edges=None):
    """The cells of each bin {(ix, iy): cells} and the bins' centres: the DEM's grid (edges) or
    2.5 d bins about the axis."""
    if edges is None:
        size = 2.5 * d
        n = int(math.ceil(2 * np.abs(xy).max() / size)) + 2
        n += n % 2  # edges at whole multiples of the bin size
        e = (np.arange(n + 1) - 0.5 * n) * size
        edges = (e, e)
    ij = np.stack([np.searchsorted(edges[k], xy[:, k], side="right") - 1 for k in (0, 1)], axis=1)
    keys = {}
    for c, key in enumerate(map(tuple, ij)):
        if 0 <= key[0] < len(edges[0]) - 1 and 0 <= key[1] < len(edges[1]) - 1:
            keys.setdefault(key, []).append(c)
    centre = lambda key: (0.5 * (edges[0][key[0]] + edges[0][key[0] + 1]), 0.5 * (edges[1][key[1]] + edges[1][key[1] + 1]))  # noqa: E731
    return keys, centre


def dem_fluctuation(path, rpm):
    """The DEM run nearest in speed: grid edges and per bin (ix, iy) its velocity fluctuation."""
    import h5py
    with h5py.File(path, "r") as f:
        runs = [k for k in f if k.startswith("rpm")]
        if not runs:
            raise SystemExit("growth-study: %s has no run (rpm*) group" % path)
        name = min(runs, key=lambda k: abs(float(f[k].attrs["rpm"]) - rpm))
        if abs(float(f[name].attrs["rpm"]) / rpm - 1) > 0.01:
            raise SystemExit("growth-study: %s has no run at the drum's %.4g rpm (nearest: %s)" % (path, rpm, name))
        g = f[name]
        if "v_fluct" not in g:
            raise SystemExit("growth-study: %s/%s has no v_fluct: homogenise again (dem homogenise)" % (path, name))
        edges = (f["grid/x_edges"][:].ravel(), f["grid/y_edges"][:].ravel())
        fields = {k: g[k][:] for k in ("v_fluct", "v_fluct_err", "v_fluct_noise", "valid")}  # [iy, ix]
    return edges, fields, name


def main():
    args = parse_args()
    os.makedirs(args.out, exist_ok=True)
    t0 = time_dirs(args.steady)[-1][1]
    geometry = mesh_geometry(args.steady, t0)
    xy, h, own, nei = geometry
    derived = entries(os.path.join(args.steady, "constant", "drumDerived"))
    d, omega, radius = (float(derived[k]) for k in ("particleDiameter", "omega", "drumRadius"))
    dem = None
    if args.dem:
        edges, dem_fields, dem_run = dem_fluctuation(args.dem, omega * 60 / (2 * math.pi))
        dem = dict(fields=dem_fields, run=dem_run)
        bins, centre = bins_of(xy, d, edges)
    else:
        bins, centre = bins_of(xy, d)
    results = {}
    window = args.window
    for stencil in args.stencil:
        # The mean flow of this stencil first, at the Courant step (ddtCorr off as in the twins).
        settled = os.path.join(args.out, stencil, "settled")
        period = 2 * math.pi / omega
        settle = {"controlDict": "endTime %.12g;\n" % (float(t0) + args.settle * period), "fvSolution": ""}
        if not args.analyse:
            make_twin(args.steady, t0, settled, {"viscosityStencil": stencil, "ddtCorr": "no", "stopWhenSteady": "no",
                                                 "ranks": 1}, settle)
            print("growth-study: %s stencil: settling %.2f revolutions at the Courant step" % (stencil, args.settle),
                  flush=True)
            run(settled)
        t1 = time_dirs(settled)[-1][1]
        state = start_state(settled, t1, geometry)
        bed = state["alpha"] > 0.9
        grows = bed & (state["cls"] == "ill-posed")
        # The limiter's cells (granular, alpha >= 0.5, ill-posed and unregularised) set the step.
        # As viscousTimeStep computes it: nu_c |d_f|^-2 over the faces f of those cells, d_f the
        # distance of the cell centres.
        limited = (state["alpha"] >= 0.5) & (state["cls"] == "ill-posed")
        if not limited.any():  # a law regularised or well-posed throughout: the step of the bed's viscous decay
            limited = state["alpha"] >= 0.5
        inv_d2 = 1.0 / np.sum((xy[nei] - xy[own]) ** 2, axis=1)
        rates = np.concatenate([np.where(limited[own], state["nu"][own] * inv_d2, 0.0),
                                np.where(limited[nei], state["nu"][nei] * inv_d2, 0.0)])
        nu_max = float(rates.max()) if rates.size else 0.0
        dt = args.viscous_number / nu_max if nu_max > 0 else 1e-5
        U = internal_field(os.path.join(settled, t1, "U"), vector=True)
        # Twin runs need one step sequence: fixed, a fraction of the limiter's at the start.
        dt *= args.dt_factor
        # Frozen coefficients hold over the ill-posed region, not beyond: waves of a box as wide as
        # it (its cells' square root, in cells); beside it a box of --box-cells (an unbounded region).
        region = max(4, 2 * int(round(0.5 * math.sqrt(max(int(grows.sum()), 1)))))
        semi_unbounded, step_unbounded = predicted(args, settled, state, stencil, dt, args.out, args.box_cells)
        fastest = float(np.nanmax(step_unbounded[grows])) if grows.any() else float("nan")
        if window is None:
            window = args.efolds / max(fastest, args.min_rate) if np.isfinite(fastest) else args.efolds / args.min_rate
        steps = int(min(args.max_steps, max(50, math.ceil(window / dt))))
        if steps == args.max_steps and window > steps * dt:
            window = steps * dt  # no more steps: a shorter window, not a longer step
        if abs(window / steps / dt - 1) > 0.01:  # the step that fits the window: the prediction at it
            dt = window / steps
            semi_unbounded, step_unbounded = predicted(args, settled, state, stencil, dt, args.out, args.box_cells)
        semi, step = predicted(args, settled, state, stencil, dt, args.out, region)
        t_start = float(t1)
        rng = np.random.default_rng(args.seed)
        noise = np.zeros_like(U)
        noise[bed, :2] = args.noise * rng.standard_normal((int(bed.sum()), 2))
        props = {"viscosityStencil": stencil, "ddtCorr": "no", "viscousNumber": "illPosed",
                 "maxViscousNumber": "0", "stopWhenSteady": "no", "ranks": 1}
        every = max(1, steps // args.writes)
        tol = {"controlDict": "endTime %.14g;\ndeltaT %.14g;\nadjustTimeStep no;\nwriteControl timeStep;\n"
                              "writeInterval %d;\nwritePrecision 17;\ntimePrecision 16;\n"
                              % (t_start + steps * dt, dt, every),
               "fvSolution": "solvers\n{\n    \"(U|UFinal)\" { tolerance 1e-16; relTol 0; maxIter 1000; }\n"
                             "    p_rgh { tolerance 1e-13; relTol 0; maxIter 2000; }\n"
                             "    p_rghFinal { tolerance 1e-13; relTol 0; maxIter 2000; }\n}\n"}
        base, pert = os.path.join(args.out, stencil, "base"), os.path.join(args.out, stencil, "perturbed")
        if not args.analyse:
            make_twin(settled, t1, base, props, tol)
            make_twin(settled, t1, pert, props, tol, U + noise)
        print("growth-study: %s stencil: %d fixed steps of %.3g s (window %.3g s, %.1f e-folds of the fastest "
              "predicted %.4g 1/s)" % (stencil, steps, dt, steps * dt, steps * dt * fastest, fastest), flush=True)
        if not args.analyse:
            with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, min(2, args.jobs))) as pool:
                list(pool.map(run, (base, pert)))
        times, amp = [], []
        for t, name in time_dirs(pert):
            if t <= t_start:
                continue
            try:
                D = internal_field(os.path.join(pert, name, "U"), vector=True) - \
                    internal_field(os.path.join(base, name, "U"), vector=True)
            except (OSError, ValueError):
                # With --analyse of runs stopped early: a write that one twin has not (wholly) made.
                if not args.analyse:
                    raise
                continue
            hp = high_pass(D[:, :2], own, nei)
            times.append(t - t_start)
            amp.append(np.sum(hp * hp, axis=1))
        times, amp = np.array(times), np.array(amp)  # amp: [time, cell] squared magnitudes
        # Where the difference lives at the end: its share in the ill-posed bed, the rest of the bed, the air.
        share = {k: float(amp[-1, m].sum() / amp[-1].sum()) for k, m in
                 (("ill-posed bed", grows), ("other bed", bed & ~grows), ("air and interface", ~bed))}
        growth_factor = {k: float(np.sqrt(amp[-1, m].sum() / amp[0, m].sum())) for k, m in
                         (("ill-posed bed", grows), ("other bed", bed & ~grows)) if m.any()}
        keep = times >= 0.2 * times[-1]
        rows = []
        for key, cells in sorted(bins.items()):
            cells = np.array(cells)
            if bed[cells].mean() < 0.5:
                continue
            a = np.sqrt(amp[:, cells].mean(axis=1))
            ok = keep & (a > 0)
            rate = float(np.polyfit(times[ok], np.log(a[ok]), 1)[0]) if ok.sum() >= 3 else float("nan")
            classes, counts = np.unique(state["cls"][cells], return_counts=True)
            extra = {}
            if dem is not None:
                f = dem["fields"]
                ok_dem = f["valid"][key[1], key[0]] == 1
                extra = {k: float(f[k][key[1], key[0]]) if ok_dem else float("nan")
                         for k in ("v_fluct", "v_fluct_err", "v_fluct_noise")}
            rows.append(dict(extra, x=centre(key)[0], y=centre(key)[1], cls=str(classes[np.argmax(counts)]),
                             measured=rate, predicted=float(np.nanmedian(step[cells])),
                             predicted_unbounded=float(np.nanmedian(step_unbounded[cells])),
                             semi_discrete=float(np.nanmedian(semi[cells])), I=float(np.median(state["I"][cells])),
                             cells=int(len(cells))))
        results[stencil] = dict(dt=dt, steps=steps, window=steps * dt, fastest_predicted=fastest,
                                region_cells=region, box_cells=args.box_cells,
                                viscous_number=args.viscous_number * args.dt_factor, final_share=share, growth_factor=growth_factor,
                                bins=rows)
        print("growth-study: %s: rms growth factor over the window %s; the difference's share at the end %s"
              % (stencil, {k: "%.3g" % v for k, v in growth_factor.items()}, {k: "%.2f" % v for k, v in share.items()}),
              flush=True)
        summarise(stencil, results[stencil])
    level = state["props"]["cellsPerBead"]
    doc = dict(case=os.path.abspath(args.steady), start=t0, cellsPerBead=level, law=state["props"]["law"],
               coefficients=state["props"]["coefficients"], noise=args.noise, viscous_number=args.viscous_number,
               wall_speed=omega * radius, box_cells=args.box_cells, stencils=results,
               dem=dict(file=os.path.abspath(args.dem), run=dem["run"]) if dem else None)
    write_atomic(os.path.join(args.out, "growth.json"), json.dumps(doc, indent=1))
    write_atomic(os.path.join(args.out, "growth.md"), report(doc))
    figure(doc, os.path.join(args.out, "growth_map.png"))
    print(report(doc))
    return 0


def table_of(res):
    out = {}
    for cls in ("ill-posed", "well-posed", "regularised"):
        b = [r for r in res["bins"] if r["cls"] == cls and np.isfinite(r["measured"])]
        if not b:
            continue
        m = np.array([r["measured"] for r in b])
        p = np.array([r["predicted"] for r in b])
        grow_m, grow_p = m > 0, p > 0
        pu = np.array([r["predicted_unbounded"] for r in b])
        out[cls] = dict(bins=len(b), grew=int(grow_m.sum()), predicted_to_grow=int(grow_p.sum()),
                        predicted_to_grow_unbounded=int((pu > 0).sum()), median_predicted_unbounded=float(np.median(pu)),
                        agree=int((grow_m == grow_p).sum()), median_measured=float(np.median(m)),
                        median_predicted=float(np.median(p)),
                        median_ratio=float(np.median(m[grow_p] / p[grow_p])) if grow_p.any() else float("nan"))
        if "v_fluct" in b[0]:
            # The DEM's bin in coherent motion: its fluctuation above the independent beads' level by
            # more than twice its error.
            v, e, n = (np.array([r[k] for r in b]) for k in ("v_fluct", "v_fluct_err", "v_fluct_noise"))
            seen = np.isfinite(v) & np.isfinite(n) & np.isfinite(e)
            coherent = seen & (v - n > 2 * e)
            out[cls].update(dem_bins=int(seen.sum()), dem_coherent=int(coherent.sum()),
                            dem_coherent_where_grew=int((coherent & grow_m).sum()), dem_seen_where_grew=int((seen & grow_m).sum()),
                            dem_median_ratio=float(np.median(v[seen] / n[seen])) if seen.any() else float("nan"),
                            dem_median_ratio_where_grew=float(np.median(v[seen & grow_m] / n[seen & grow_m]))
                            if (seen & grow_m).any() else float("nan"))
    return out


def summarise(stencil, res):
    res["classes"] = table_of(res)
    for cls, t in res["classes"].items():
        print("growth-study: %s, %s bins: %d, grew %d, predicted to grow %d, agree %d; median rate measured %+.4g, "
              "predicted %+.4g 1/s" % (stencil, cls, t["bins"], t["grew"], t["predicted_to_grow"], t["agree"],
                                       t["median_measured"], t["median_predicted"]), flush=True)


def report(doc):
    lines = ["# Growth map: %s (%s coefficients), cellsPerBead %s, from t = %s s" % (
        doc["law"], doc["coefficients"], doc["cellsPerBead"], doc["start"]), "",
        "| stencil | Δt [s] | steps | class | bed bins | grew | predicted to grow (region box; %s-cell box) | agree | "
        "median measured [1/s] | median predicted (region; %s-cell box) [1/s] |" % (
            doc["box_cells"], doc["box_cells"]),
        "|" + "---|" * 10]
    for stencil, res in doc["stencils"].items():
        for cls, t in res["classes"].items():
            lines.append("| %s | %.3g | %d | %s | %d | %d (%.0f %%) | %d; %d | %d | %+.4g | %+.4g; %+.4g |" % (
                stencil, res["dt"], res["steps"], cls, t["bins"], t["grew"], 100.0 * t["grew"] / t["bins"],
                t["predicted_to_grow"], t["predicted_to_grow_unbounded"], t["agree"], t["median_measured"],
                t["median_predicted"], t["median_predicted_unbounded"]))
    if doc.get("dem"):
        lines += ["", "The DEM on the same bins (%s, %s): v_fluct, the rms in time of a bin's velocity, against "
                  "v_fluct_noise, what its beads moving independently give; coherent: v_fluct − v_fluct_noise > 2 "
                  "v_fluct_err." % (doc["dem"]["file"], doc["dem"]["run"]), "",
                  "| stencil | class | bins with DEM data | DEM coherent | median v_fluct / noise | continuum grew (with DEM "
                  "data) | of them DEM coherent | median v_fluct / noise there |", "|" + "---|" * 8]
        for stencil, res in doc["stencils"].items():
            for cls, t in res["classes"].items():
                if "dem_bins" in t:
                    lines.append("| %s | %s | %d | %d | %.3g | %d | %d | %.3g |" % (
                        stencil, cls, t["dem_bins"], t["dem_coherent"], t["dem_median_ratio"], t["dem_seen_where_grew"],
                        t["dem_coherent_where_grew"], t["dem_median_ratio_where_grew"]))
    for stencil, res in doc["stencils"].items():
        lines.append("")
        lines.append("%s: fixed Δt %.3g s (viscous number %.3g in the ill-posed cells at the start), window %.3g s, "
                     "the ill-posed region %d cells across; rms growth factor of the difference's cell-scale part over "
                     "the window: %s; its share of the difference at the end: %s" % (
                         stencil, res["dt"], res["viscous_number"], res["window"], res["region_cells"],
                                  ", ".join("%s %.3g" % kv for kv in res["growth_factor"].items()),
                                  ", ".join("%s %.2f" % kv for kv in res["final_share"].items())))
    return "\n".join(lines) + "\n"


def figure(doc, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.colors as mcolors
    import matplotlib.pyplot as plt
    stencils = list(doc["stencils"])
    with_dem = bool(doc.get("dem"))
    fig, axes = plt.subplots(len(stencils), 5 if with_dem else 4, figsize=(22.5 if with_dem else 18, 4 * len(stencils)),
                             squeeze=False)
    colours = {"ill-posed": "tab:red", "well-posed": "tab:blue", "regularised": "tab:grey"}
    for row, stencil in zip(axes, stencils):
        res = doc["stencils"][stencil]
        b = res["bins"]
        x, y = np.array([r["x"] for r in b]), np.array([r["y"] for r in b])
        m, p = np.array([r["measured"] for r in b]), np.array([r["predicted"] for r in b])
        pu = np.array([r["predicted_unbounded"] for r in b])
        lim = max(np.nanmax(np.abs(m)), np.nanmax(np.abs(pu)), 10.0)
        norm = mcolors.SymLogNorm(linthresh=10.0, vmin=-lim, vmax=lim, base=10)
        for ax, v, title in ((row[0], m, "measured"), (row[1], p, "predicted, region-wide box (%d cells)" % res["region_cells"]),
                             (row[2], pu, "predicted, %d-cell box" % doc["box_cells"])):
            sc = ax.scatter(x * 1e3, y * 1e3, c=v, cmap="coolwarm", norm=norm, s=30, marker="s")
            ill = np.array([r["cls"] == "ill-posed" for r in b])
            ax.scatter(x[ill] * 1e3, y[ill] * 1e3, s=30, marker="s", facecolors="none", edgecolors="k", linewidths=0.4)
            ax.set_aspect("equal")
            ax.set_title("%s: %s [1/s]" % (stencil, title), fontsize=9)
            ax.set_xlabel("x [mm]")
            ax.set_ylabel("y [mm]")
            fig.colorbar(sc, ax=ax, shrink=0.8)
        for cls, col in colours.items():
            sel = np.array([r["cls"] == cls for r in b])
            if sel.any():
                row[3].scatter(p[sel], m[sel], s=12, c=col, label=cls)
        row[3].plot([-lim, lim], [-lim, lim], "k:", lw=0.8)
        decades = int(math.ceil(math.log10(lim)))
        ticks = [-(10.0 ** e) for e in range(decades, 0, -2)] + [0.0] + [10.0 ** e for e in range(2 - decades % 2, decades + 1, 2)]
        for axis in ("x", "y"):
            getattr(row[3], "set_%sscale" % axis)("symlog", linthresh=10)
            getattr(row[3], "set_%sticks" % axis)(ticks)
        row[3].set_xlabel("predicted, region-wide box [1/s]")
        row[3].set_ylabel("measured [1/s]")
        row[3].set_title("%s stencil, per bin (outlined on the maps: ill-posed)" % stencil, fontsize=9)
        row[3].legend(fontsize=8)
        if with_dem:
            ratio = np.array([r["v_fluct"] / r["v_fluct_noise"] for r in b])
            sc = row[4].scatter(x * 1e3, y * 1e3, c=ratio, cmap="viridis", s=30, marker="s",
                                norm=mcolors.LogNorm(vmin=0.5, vmax=max(2.0, float(np.nanmax(ratio)))))
            row[4].scatter(x[ill] * 1e3, y[ill] * 1e3, s=30, marker="s", facecolors="none", edgecolors="k", linewidths=0.4)
            row[4].set_aspect("equal")
            row[4].set_title("DEM: v_fluct / v_fluct_noise (bins' rms in time\nover independent beads')", fontsize=9)
            row[4].set_xlabel("x [mm]")
            row[4].set_ylabel("y [mm]")
            fig.colorbar(sc, ax=row[4], shrink=0.8)
    fig.suptitle("Growth of the twins' cell-scale difference: %s, cellsPerBead %s" % (doc["law"], doc["cellsPerBead"]))
    fig.tight_layout()
    fig.savefig(path + ".tmp.png", dpi=100)
    plt.close(fig)
    os.replace(path + ".tmp.png", path)


if __name__ == "__main__":
    sys.exit(main())
