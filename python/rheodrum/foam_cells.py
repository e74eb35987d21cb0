#!/usr/bin/python3
"""Export a continuum drum case for `compare`: each cell's cross-section polygon and axial extent,
and the granular fields averaged over the last write times, into one HDF5 file.

    foam_cells.py CASE_DIR -o cells.h5 [--times N]

The OpenFOAM output is read by VTK's vtkPOpenFOAMReader (Debian's python3-vtk9): a maintained
reader of every OpenFOAM field format (ascii and binary, compressed, serial and decomposed
cases, polyhedral cells). Debian's C++ VTK (libvtk9-dev) would do the same but brings in 213
packages, among them a JDK, GDAL, Qt and an MPI build of HDF5 that would displace the serial
one the DEM links; the Python module needs 34.

Time averages are of α and of α·q for each granular quantity q (U, |U|², p, I, μ, C, regularised, |γ̇|), so
that `compare` can form granular-volume-weighted bin means Σ w α q / Σ w α.
"""
import argparse
import os
import sys

import h5py
import numpy as np

# Run as a script (compare runs it): the package is the directory above this file's.
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from rheodrum.coefficients import coefficient_blocks  # noqa: E402
from rheodrum.foam_case import entries  # noqa: E402

FIELDS = {  # OpenFOAM name → exported name; alpha.granular and U are required
    "U": "U", "p": "p", "I": "I", "muI": "mu", "muIWellposedness": "C", "muIRegularised": "regularised",
}


def fail(msg):
    sys.exit(f"compare: error: {msg}")


def cell_geometry(mesh):
    """Cross-section polygon (convex hull of the cell's points in x-y, anticlockwise) and the
    cell's axial extent, so that overlap area × extent is the cell's volume inside a bin column."""
    from vtk.util.numpy_support import vtk_to_numpy
    pts = vtk_to_numpy(mesh.GetPoints().GetData())
    n = mesh.GetNumberOfCells()
    polys, hz = [], np.empty(n)
    for c in range(n):
        ids = mesh.GetCell(c).GetPointIds()
        p = pts[[ids.GetId(i) for i in range(ids.GetNumberOfIds())]]
        hz[c] = p[:, 2].max() - p[:, 2].min()
        polys.append(convex_hull(p[:, :2]))
    width = max(len(q) for q in polys)
    out = np.full((n, width, 2), np.nan)
    for c, q in enumerate(polys):
        out[c, :len(q)] = q
    return out, hz, float(pts[:, 2].max() - pts[:, 2].min())


def convex_hull(p):
    q = np.unique(np.round(p, 12), axis=0)
    q = q[np.lexsort((q[:, 1], q[:, 0]))]

    def half(points):
        h = []
        for r in points:
            while len(h) >= 2 and np.cross(h[-1] - h[-2], r - h[-2]) <= 0:
                h.pop()
            h.append(r)
        return h
    lower, upper = half(q), half(q[::-1])
    return np.array(lower[:-1] + upper[:-1])


def internal_mesh(output):
    """The internalMesh leaf (or leaves, appended) of the reader's multiblock output."""
    import vtk
    leaves = []

    def walk(d):
        if d is None:
            return
        if d.IsA("vtkMultiBlockDataSet"):
            for i in range(d.GetNumberOfBlocks()):
                walk(d.GetBlock(i))
        elif d.IsA("vtkUnstructuredGrid"):
            leaves.append(d)
    walk(output)
    if len(leaves) == 1:
        return leaves[0]
    append = vtk.vtkAppendFilter()
    for leaf in leaves:
        append.AddInputData(leaf)
    append.Update()
    return append.GetOutput()


def read_case(case, n_times, d, rho_p, p_min):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    decomposed = os.path.isdir(os.path.join(case, "processor0"))
    r = vtk.vtkPOpenFOAMReader()  # the parallel variant also reads decomposed cases (serially here)
    r.SetFileName(os.path.join(case, "case.foam"))  # the reader needs a name in the case; no file is made
    r.SetCaseType(0 if decomposed else 1)
    r.SetController(vtk.vtkDummyController())  # one process reads every processor directory
    r.SetCreateCellToPoint(0)
    r.UpdateInformation()
    tv = r.GetTimeValues()
    times = [tv.GetValue(i) for i in range(tv.GetNumberOfTuples())] if tv else []
    times = [t for t in times if t > 0]
    if not times:
        fail(f"{case}: no written time (run the case first: ./Allrun or foamRun)")
    arrays = [r.GetCellArrayName(i) for i in range(r.GetNumberOfCellArrays())]
    if "alpha.granular" not in arrays:
        fail(f"{case}: no granular phase field alpha.granular in its written times (has: {', '.join(arrays)})")
    missing = [f for f in FIELDS if f not in arrays]
    if missing:
        fail(f"{case}: the written times lack {', '.join(missing)} (a run with a rheodrum mu(I) model writes them)")
    r.DisableAllPatchArrays()
    r.SetPatchArrayStatus("internalMesh", 1)
    used = times[-n_times:]
    sums, geometry = {}, None
    for t in used:
        r.UpdateTimeStep(t)
        r.Update()
        mesh = internal_mesh(r.GetOutput())
        cd = mesh.GetCellData()
        if cd.GetArray("alpha.granular") is None:
            fail(f"{case}: no granular phase field alpha.granular at t = {t:g} s")
        lacking = [f for f in FIELDS if cd.GetArray(f) is None]
        if lacking:
            fail(f"{case}: t = {t:g} s lacks {', '.join(lacking)} (a run with a rheodrum mu(I) model writes them)")
        alpha = np.clip(vtk_to_numpy(cd.GetArray("alpha.granular")).astype(float), 0, 1)
        if geometry is None:
            geometry = cell_geometry(mesh)
        sums["alpha"] = sums.get("alpha", 0) + alpha
        values = {name: vtk_to_numpy(cd.GetArray(foam)).astype(float) for foam, name in FIELDS.items()}
        # |γ̇| as the model had it: I = |γ̇| d sqrt(ρ_p / max(p, p_min))
        values["gamma_dot"] = values["I"] * np.sqrt(np.maximum(values["p"], p_min) / rho_p) / d
        values["U2"] = (values["U"] ** 2).sum(axis=1)  # for the velocity fluctuation over the times
        for name, q in values.items():
            aq = alpha[:, None] * q if q.ndim == 2 else alpha * q
            sums["alpha_" + name] = sums.get("alpha_" + name, 0) + aq
    means = {k: v / len(used) for k, v in sums.items()}
    return geometry, means, used, decomposed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--times", type=int, default=4, help="average over the last N write times (default 4)")
    a = ap.parse_args()
    case = a.case.rstrip("/")
    if a.times < 1:
        fail(f"--times = {a.times}: must be at least 1")
    for f in ("constant/drumDerived", "constant/drumProperties", "constant/muICoefficients"):
        if not os.path.isfile(os.path.join(case, f)):
            fail(f"{case}: no {f} (not a rheodrum continuum drum case, or not yet set up by its Allrun)")
    derived = entries(os.path.join(case, "constant/drumDerived"))
    props = entries(os.path.join(case, "constant/drumProperties"))
    for k in ("drumRadius", "particleDiameter", "particleDensity", "omega", "fill", "rpm"):
        if k not in derived:
            fail(f"{case}/constant/drumDerived: no entry '{k}' (regenerate it: the case's ./Allrun)")
    (poly, hz, thickness), means, used, decomposed = read_case(case, a.times, float(derived["particleDiameter"]),
                                                       float(derived["particleDensity"]), float(props.get("pMin", 0)))
    tmp = a.out + ".tmp"
    with h5py.File(tmp, "w") as f:
        f.attrs["format"] = "rheodrum-foam-cells"
        f.attrs["case"] = os.path.abspath(case)
        f.attrs["name"] = os.path.basename(os.path.abspath(case))
        f.attrs["decomposed"] = int(decomposed)
        f["times"] = np.array(used, dtype=float)
        f.attrs["law"] = props.get("law", "")
        f.attrs["regularisation"] = props.get("regularisation", "")
        f.attrs["wall"] = props.get("wall", "noSlip")  # and its friction, with wall coulomb
        if f.attrs["wall"] == "coulomb":
            f.attrs["wallFriction"] = float(props["wallFriction"])
        f.create_group("coefficients")
        for law, values in coefficient_blocks(os.path.join(case, "constant/muICoefficients")).items():
            g = f.create_group(f"coefficients/{law}")
            for k, v in values.items():
                g.attrs[k] = v
        for k in ("drumRadius", "particleDiameter", "particleDensity", "omega", "fill", "rpm", "rhoBulk", "pMin",
                  "cellsPerBead"):
            v = derived.get(k, props.get(k))
            if v is not None:
                f.attrs[k] = float(v)
        f.attrs["thickness"] = thickness
        f["polygon"] = poly
        f["hz"] = hz
        for k, v in means.items():
            f[k] = v
    os.replace(tmp, a.out)
    print(f"{case}: {len(hz)} cells, averaged over t = {', '.join(f'{t:g}' for t in used)} s"
          f"{' (decomposed)' if decomposed else ''}", file=sys.stderr)


if __name__ == "__main__":
    main()
