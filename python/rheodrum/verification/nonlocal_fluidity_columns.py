"""The nonlocalFluidity model on single columns of cells against the 1-D reference (see Allrun).

Each case is a periodic column (2 cells wide, cyclic) written here, run with granularInterFoam
and compared with `nonlocal-reference` on the same cells. Prints one line per check and a table;
exit status 1 if a check fails.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

from rheodrum import ROOT
from rheodrum.coefficients import coefficient_blocks
from rheodrum.foam_ascii import internal_field
from rheodrum.foam_case import written_times

LITERATURE = os.path.join(ROOT, "cases/common/continuum/constant/muILiterature")
D, RHO_S, PHI, G = 0.003, 2500.0, 0.6, 9.81
RHO = PHI * RHO_S


NGF = coefficient_blocks(LITERATURE)["nonlocalFluidity"]
B = (NGF["mu2"] - NGF["muS"]) / NGF["I0"]


def h_stop(tan_theta, A=NGF["A"]):
    return 0.5 * math.pi * A * D / math.sqrt(tan_theta - NGF["muS"])


def foam_file(cls, obj, body):
    return ("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
            f"    class {cls};\n    object {obj};\n}}\n\n{body}\n")


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def column_case(case, *, height, cells, gravity, layer, top_U, p_ref, form, A, base_fluidity, g0, end_time,
                nu_max, slope_force=0.0, max_dt=1e-3):
    """A column 0 <= y <= height, granular below `layer`, air above; `slope_force` (rho g sin theta)
    drives the layer along x where gravity is not periodic (as continuum/verification/inclined-plane)."""
    dy = height / cells
    w, dz = 2 * dy, dy
    write(f"{case}/system/blockMeshDict", foam_file("dictionary", "blockMeshDict", f"""scale 1;
vertices ((0 0 0) ({w} 0 0) ({w} {height} 0) (0 {height} 0) (0 0 {dz}) ({w} 0 {dz}) ({w} {height} {dz}) (0 {height} {dz}));
blocks (hex (0 1 2 3 4 5 6 7) (2 {cells} 1) simpleGrading (1 1 1));
boundary
(
    base {{ type wall; faces ((0 1 5 4)); }}
    top {{ type wall; faces ((3 7 6 2)); }}
    upstream {{ type cyclic; neighbourPatch downstream; faces ((0 4 7 3)); }}
    downstream {{ type cyclic; neighbourPatch upstream; faces ((1 2 6 5)); }}
    frontAndBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);"""))
    write(f"{case}/system/controlDict", foam_file("dictionary", "controlDict", f"""application granularInterFoam;
solver granularInterFoam;
libs ("libmuIViscosityModels.so");
startFrom startTime; startTime 0; stopAt endTime; endTime {end_time}; deltaT 1e-5;
writeControl adjustable; writeInterval {end_time / 2}; writeFormat ascii; writePrecision 12;
timeFormat general; timePrecision 8; runTimeModifiable no;
adjustTimeStep yes; maxCo 0.5; maxAlphaCo 0.5; maxDeltaT {max_dt};"""))
    write(f"{case}/system/fvSchemes", foam_file("dictionary", "fvSchemes",
                                                '#include "$RHEODRUM_ROOT/cases/common/continuum/system/fvSchemes"'))
    write(f"{case}/system/fvSolution", foam_file("dictionary", "fvSolution", f"""solvers
{{
    "alpha.granular.*"
    {{
        nAlphaCorr 2; nAlphaSubCycles 1; cAlpha 1; MULESCorr yes; nLimiterIter 5;
        solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0;
    }}
    "pcorr.*" {{ solver PCG; preconditioner DIC; tolerance 1e-5; relTol 0; }}
    p_rgh {{ solver PCG; preconditioner DIC; tolerance 1e-9; relTol 0.01; }}
    p_rghFinal {{ $p_rgh; relTol 0; }}
    "(U|UFinal)" {{ solver smoothSolver; smoother symGaussSeidel; tolerance 1e-12; relTol 0; }}
    "fluidity.*" {{ solver PCG; preconditioner DIC; tolerance 1e-14; relTol 0; }}
}}
PIMPLE
{{
    momentumPredictor yes; consistent yes; nOuterCorrectors 1; nCorrectors 3; nNonOrthogonalCorrectors 0;
    pRefPoint ({w / 2} {height - dy / 2} {dz / 2}); pRefValue {p_ref};
}}
relaxationFactors {{ equations {{ ".*" 1; }} }}"""))
    write(f"{case}/system/setFieldsDict", foam_file("dictionary", "setFieldsDict", f"""defaultFieldValues (volScalarFieldValue alpha.granular 0);
regions (boxToCell {{ box (-1 -1 -1) (1 {layer} 1); fieldValues (volScalarFieldValue alpha.granular 1); }});"""))
    options = ""
    if slope_force:
        write(f"{case}/system/topoSetDict", foam_file("dictionary", "topoSetDict", f"""actions
({{ name granularLayer; type cellSet; action new; source boxToCell; box (-1 -1 -1) (1 {layer} 1); }});"""))
        options = f"""alongSlopeGravity
{{
    type vectorSemiImplicitSource; active yes; selectionMode cellSet; cellSet granularLayer; volumeMode specific;
    injectionRateSuSp {{ U (({slope_force} 0 0) 0); }}
}}"""
    write(f"{case}/system/fvOptions", foam_file("dictionary", "fvOptions", options))
    write(f"{case}/constant/g", foam_file("uniformDimensionedVectorField", "g",
                                          f"dimensions [0 1 -2 0 0 0 0];\nvalue (0 {-gravity} 0);"))
    write(f"{case}/constant/turbulenceProperties", foam_file("dictionary", "turbulenceProperties",
                                                             "simulationType laminar;"))
    write(f"{case}/constant/transportProperties", foam_file("dictionary", "transportProperties", f"""phases (granular air);
granular
{{
    transportModel nonlocalFluidity;
    fluidityForm {form};
    rho {RHO}; particleDiameter {D}; particleDensity {RHO_S};
    pMin 0.1; regularisation viscosityCap; nuMax {nu_max};
    nonlocalFluidityCoeffs {{ muS {NGF["muS"]}; mu2 {NGF["mu2"]}; I0 {NGF["I0"]}; A {A}; }}
}}
air {{ transportModel Newtonian; nu 1.48e-05; rho 1.2; }}
sigma 0;"""))
    patches = lambda base, top: f"""boundaryField
{{
    base {{ {base} }}
    top {{ {top} }}
    "(upstream|downstream)" {{ type cyclic; }}
    frontAndBack {{ type empty; }}
}}"""  # noqa: E731
    write(f"{case}/0/U", foam_file("volVectorField", "U", "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
                                   + patches("type noSlip;", top_U)))
    write(f"{case}/0/p_rgh", foam_file("volScalarField", "p_rgh", "dimensions [1 -1 -2 0 0 0 0];\ninternalField uniform 0;\n"
                                       + patches("type fixedFluxPressure; value uniform 0;",
                                                 "type fixedFluxPressure; value uniform 0;")))
    write(f"{case}/0/alpha.granular", foam_file("volScalarField", "alpha.granular",
                                                "dimensions [0 0 0 0 0 0 0];\ninternalField uniform 0;\n"
                                                + patches("type zeroGradient;", "type zeroGradient;")))
    write(f"{case}/0/fluidity", foam_file("volScalarField", "fluidity",
                                          f"dimensions [0 0 -1 0 0 0 0];\ninternalField uniform {g0};\n"
                                          + patches(base_fluidity, "type zeroGradient;")))
    run(case, ["blockMesh"], ["setFields"], *([["topoSet"]] if slope_force else []))
    return dy


def run(case, *commands):
    for command in commands:
        log = os.path.join(case, f"log.{command[0]}")
        with open(log, "w") as f:
            if subprocess.call(command + ["-case", case], stdout=f, stderr=subprocess.STDOUT) != 0:
                sys.stderr.write(open(log).read()[-3000:])
                raise SystemExit(f"run-columns: {' '.join(command)} failed in {case} (log above)")


def solver_times(case):
    """The names of the solver's writes (t > 0), in time order."""
    return [name for t, name in written_times(case) if t > 0]


def solve(case):
    run(case, ["foamRun"])
    run(case, ["postProcess", "-func", "writeCellCentres", "-latestTime"])
    before, last = solver_times(case)[-2:]
    C = internal_field(f"{case}/{last}/C", True)
    column = C[:, 0] < C[:, 0].mean()
    order = np.argsort(C[column, 1])
    pick = lambda t, name, vector=False: internal_field(f"{case}/{t}/{name}", vector)[column][order]  # noqa: E731
    return {"y": C[column, 1][order], "u": pick(last, "U", True)[:, 0], "u_before": pick(before, "U", True)[:, 0],
            "g": pick(last, "fluidity"), "alpha": pick(last, "alpha.granular"), "p": pick(last, "p"),
            "t": float(last)}


def reference(args, *options):
    """The 1-D solution on the case's cells: y, u, g and the '#' lines."""
    out = subprocess.run([args.reference, *options, "--coefficients", LITERATURE, "--d", str(D), "--rho-s", str(RHO_S),
                          "--rho-bulk-g", str(RHO * G)], check=True, capture_output=True, text=True).stdout
    rows = np.array([[float(x) for x in line.split()] for line in out.splitlines() if not line.startswith("#")])
    return {"y": rows[:, 0], "u": rows[:, 1], "g": rows[:, 2], "head": [x for x in out.splitlines() if x.startswith("#")]}


def planar_shear(args):
    """(a) Steady form, both walls no flux of fluidity, the plate at V pressing with p_top."""
    H, cells, p_top, V = 0.09, 60, 500.0, 0.1
    case = os.path.join(args.work, "planar-shear")
    dy = column_case(case, height=H, cells=cells, gravity=G, layer=1.0, top_U=f"type fixedValue; value uniform ({V} 0 0);",
                     p_ref=p_top + RHO * G * H / cells / 2, form="steady", A=NGF["A"], base_fluidity="type zeroGradient;",
                     g0=0, end_time=4, nu_max=100)
    f = solve(case)
    r = reference(args, "planar-shear", "--H", str(H), "--cells", str(cells), "--p-top", str(p_top), "--V", str(V))
    err = math.sqrt(((f["u"] - r["u"]) ** 2).sum() / (r["u"] ** 2).sum())
    worst = np.abs(f["u"] - r["u"]).max() / V
    steady = np.abs(f["u"] - f["u_before"]).max() / V
    p_ref = p_top + RHO * G * (H - r["y"])
    creep = f["y"] < f["y"][np.nonzero(r["u"] > 0.01 * V)[0][0]]
    print(f"(a) planar shear (H {H * 1e3:.0f} mm = {H / D:.0f} d, {cells} cells of {dy * 1e3:.2f} mm, p_top {p_top:.0f} Pa, "
          f"V {V} m/s, steady form): velocity L2 error {100 * err:.3f} %, largest {100 * worst:.3f} % of V; "
          f"pressure within {100 * np.abs(f['p'] / p_ref - 1).max():.3f} %; change over the last {f['t'] / 2:g} s "
          f"{100 * steady:.3f} % of V; {r['head'][1][2:]}")
    print(f"    creep below the yield (u < 1 % of V, {creep.sum()} cells): OpenFOAM u from {f['u'][creep].min():.3e} to "
          f"{f['u'][creep].max():.3e} m/s, reference {r['u'][creep].min():.3e} to {r['u'][creep].max():.3e}")
    for k in range(0, cells, 6):
        print(f"    y = {f['y'][k] * 1e3:5.1f} mm: u = {f['u'][k]:.4e} (ref {r['u'][k]:.4e}), g = {f['g'][k]:.4e} "
              f"(ref {r['g'][k]:.4e}) 1/s")
    return err < 0.01


def bagnold(args):
    """(b) The local limit: the inclined-plane case with nonlocalFluidity at A = 1e-3, with the
    linear local law and with localLaw Jop."""
    ok = True
    for local_law in ("linear", "Jop"):
        case = os.path.join(args.work, f"local-limit-{local_law}")
        shutil.copytree(os.path.join(ROOT, "continuum/verification/inclined-plane"), case)
        tp = f"{case}/constant/transportProperties"
        text = open(tp).read().replace("transportModel  JopMuI;", f"transportModel  nonlocalFluidity;\n    localLaw {local_law};")
        text = text.replace('muILiterature"\n', 'muILiterature"\n    nonlocalFluidityCoeffs { muS %g; mu2 %g; I0 %g; A 1e-3; }\n'
                            % (NGF["muS"], NGF["mu2"], NGF["I0"]))
        write(tp, text)
        fs = f"{case}/system/fvSolution"
        write(fs, re.sub(r"solvers\s*\{", 'solvers\n{\n    "fluidity.*" { solver PCG; preconditioner DIC; tolerance 1e-14; relTol 0; }',
                         open(fs).read(), count=1))
        run(case, ["blockMesh"], ["setFields"], ["topoSet"], ["foamRun"], ["postProcess", "-func", "writeCellCentres", "-latestTime"])
        last = solver_times(case)[-1]
        check = subprocess.run([os.path.join(case, "check-bagnold"), last], cwd=case, capture_output=True, text=True)
        print(f"(b) local limit, A = 1e-3, localLaw {local_law}: " + (check.stdout.splitlines()[0] if check.stdout else check.stderr))
        ok = ok and check.returncode == 0
    return ok


def layer(args, tan_theta, ratio, dy, height=0.024, nu_max=10.0):
    """One layer of about `ratio` h_stop on the slope, dynamic form, g = 0 at the base, run to
    args.end_time, with its 1-D references: the model's cooperative layer is the bed's interior
    (cells whose neighbours are all at least half granular; the surface cell above takes their
    fluidity), so the reference is the layer of those cells under the weight of the cells above."""
    theta = math.atan(tan_theta)
    cells = int(round(ratio * h_stop(tan_theta) / dy))
    H = cells * dy
    case = os.path.join(args.work, f"layer-{tan_theta}-{ratio}-{dy}")
    column_case(case, height=height, cells=int(round(height / dy)), gravity=G * math.cos(theta), layer=H,
                top_U="type slip;", p_ref=0, form="dynamic", A=NGF["A"], base_fluidity="type fixedValue; value uniform 0;",
                g0=1, end_time=args.end_time, nu_max=nu_max, slope_force=RHO * G * math.sin(theta), max_dt=2e-3)
    f = solve(case)
    a = np.concatenate(([f["alpha"][0]], f["alpha"], [0.0]))
    n = int(np.nonzero(np.minimum(np.minimum(a[:-2], a[1:-1]), a[2:]) < 0.5)[0][0])
    r = reference(args, "inclined-layer", "--H", str(n * dy), "--cells", str(n), "--tan-theta", str(tan_theta),
                  "--p-top", str(RHO * G * math.cos(theta) * (H - n * dy)))
    whole = reference(args, "inclined-layer", "--H", str(H), "--cells", str(cells), "--tan-theta", str(tan_theta))
    top = np.nonzero(f["alpha"] >= 0.5)[0][-1]
    flowing = r["u"][-1] > 0
    return {"H": H, "cells": cells, "interior": n, "t": f["t"], "u_surface": f["u"][top],
            "u_surface_before": f["u_before"][top], "u_cap": G * math.sin(theta) * H ** 2 / (2 * nu_max),
            "error": math.sqrt(((f["u"][:n] - r["u"]) ** 2).sum() / (r["u"] ** 2).sum()) if flowing else math.nan,
            "reference_g": max(r["g"].max(), whole["g"].max()), "whole_u": whole["u"][-1], "reference_u": r["u"][-1],
            "title": (f"tan theta {tan_theta} ({math.degrees(theta):.2f} deg), h_stop {h_stop(tan_theta) * 1e3:.2f} mm, layer "
                      f"{H * 1e3:.2f} mm ({H / h_stop(tan_theta):.3f} h_stop, {cells} cells of {dy * 1e3:.3f} mm)")}


def stopping(args):
    """(c) Layers of 0.8 and 1.25 h_stop at two slopes: the thin ones stop, the thick ones flow, and
    the model converges to the 1-D dynamic solution on a layer of 2 h_stop."""
    ok, brackets = True, {}
    for tan_theta in args.slopes:
        brackets[tan_theta] = []
        for ratio in args.ratios:
            L = layer(args, tan_theta, ratio, args.cell)
            brackets[tan_theta].append(L["H"])
            if ratio < 1:
                passed = L["u_surface"] < 3 * L["u_cap"] and L["reference_g"] < 1e-30
                verdict = f"stops: surface {L['u_surface']:.2e} m/s, the cap's creep {L['u_cap']:.2e}"
            else:
                passed = L["u_surface"] > 30 * L["u_cap"]
                verdict = (f"flows: surface {L['u_surface']:.3e} m/s ({L['u_surface'] / L['u_cap']:.0f} x the cap's creep; "
                           f"at t/2 {L['u_surface_before']:.3e}); 1-D: {L['reference_u']:.3e} on the interior's "
                           f"{L['interior']} cells (L2 {100 * L['error']:.1f} %), {L['whole_u']:.3e} on all {L['cells']}")
            print(f"(c) {L['title']}, t = {L['t']:g} s: {verdict}{'' if passed else '  FAILED'}")
            ok = ok and passed
    if len(args.slopes) == 2 and len(args.ratios) == 2:
        lo, hi = brackets[args.slopes[0]], brackets[args.slopes[1]]
        grows = hi[0] > lo[1]
        print(f"    h_stop bracketed in [{lo[0] * 1e3:.2f}, {lo[1] * 1e3:.2f}] mm at tan theta {args.slopes[0]} and "
              f"[{hi[0] * 1e3:.2f}, {hi[1] * 1e3:.2f}] mm at {args.slopes[1]}: "
              f"{'grows' if grows else 'NOT shown to grow'} towards atan(muS) = {math.degrees(math.atan(NGF['muS'])):.2f} deg")
        ok = ok and grows
    coarse, fine = (layer(args, args.slopes[0], 2.0, dy) for dy in (args.cell, args.cell / 2))
    converges = fine["error"] < 0.05 and coarse["error"] / fine["error"] > 1.5
    print(f"(c) {coarse['title']} and {fine['cells']} cells: velocity on the interior against its 1-D reference, L2 "
          f"{100 * coarse['error']:.2f} % and {100 * fine['error']:.2f} % (ratio {coarse['error'] / fine['error']:.2f}); "
          f"surface {coarse['u_surface']:.4e} and {fine['u_surface']:.4e} m/s{'' if converges else '  FAILED'}")
    return ok and converges


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--reference", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--only", choices=["a", "b", "c"], action="append")
    ap.add_argument("--slopes", type=float, nargs="+", default=[0.50, 0.42], help="(c): tan theta, steeper first")
    ap.add_argument("--ratios", type=float, nargs="+", default=[0.8, 1.25], help="(c): layers in h_stop")
    ap.add_argument("--cell", type=float, default=0.00075, help="(c): cell size [m]")
    ap.add_argument("--end-time", type=float, default=10, help="(c): simulated seconds")
    args = ap.parse_args()
    checks = {"a": planar_shear, "b": bagnold, "c": stopping}
    failed = [k for k in (args.only or "abc") if not checks[k](args)]
    if failed:
        print(f"run-columns: checks {', '.join(failed)} FAILED")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
