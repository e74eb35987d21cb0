"""Where a continuum drum's unsteadiness lives: over its last N write times, the fluctuation of
each cell's velocity about its time mean, and how the fluctuation energy Σ α ρ |U'|² V splits
between the bed (α ≥ 0.95), the interface band (0.05 < α < 0.95) and, within the bed, the cells
where the law is ill-posed (C > 0, no regularisation active) or not; plus the granular kinetic
energy at each write.

    continuum/studies/fluctuations CASE_DIR [--times 8]

Reads the case with VTK's OpenFOAM reader (as compare does).
"""
import argparse
import os

import numpy as np

from rheodrum.foam_cells import cell_geometry, internal_mesh


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--times", type=int, default=8)
    a = ap.parse_args()
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkPOpenFOAMReader()
    r.SetFileName(os.path.join(a.case, "case.foam"))
    r.SetController(vtk.vtkDummyController())
    r.SetCreateCellToPoint(0)
    r.UpdateInformation()
    tv = r.GetTimeValues()
    times = [t for t in (tv.GetValue(i) for i in range(tv.GetNumberOfTuples())) if t > 0][-a.times:]
    r.DisableAllPatchArrays()
    r.SetPatchArrayStatus("internalMesh", 1)
    alphas, Us, Cs, regs = [], [], [], []
    vol = None
    for t in times:
        r.UpdateTimeStep(t)
        r.Update()
        m = internal_mesh(r.GetOutput())
        cd = m.GetCellData()
        if vol is None:
            poly, hz, _ = cell_geometry(m)
            x, y = poly[..., 0], poly[..., 1]
            area = 0.5 * np.abs(np.nansum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))
            vol = area * hz
        alphas.append(vtk_to_numpy(cd.GetArray("alpha.granular")).astype(float))
        Us.append(vtk_to_numpy(cd.GetArray("U"))[:, :2].astype(float))
        Cs.append(vtk_to_numpy(cd.GetArray("muIWellposedness")).astype(float))
        regs.append(vtk_to_numpy(cd.GetArray("muIRegularised")).astype(float))
    alpha, U = np.array(alphas), np.array(Us)
    mean_alpha, mean_U = alpha.mean(0), U.mean(0)
    fl = ((U - mean_U) ** 2).sum(-1)  # |U'|² per time and cell
    energy = (alpha * fl * vol).mean(0)  # time-mean α |U'|² V per cell (ρ cancels in the split)
    ke = 0.5 * (alpha * (U ** 2).sum(-1) * vol).sum(1)
    bed, band = mean_alpha >= 0.95, (mean_alpha > 0.05) & (mean_alpha < 0.95)
    ill = bed & (np.mean(np.array(Cs), 0) > 0) & (np.mean(np.array(regs), 0) < 0.5)
    total = energy.sum()
    print(f"{a.case}: {len(vol)} cells, times {times[0]:g}..{times[-1]:g} s ({len(times)} writes)")
    print("granular kinetic energy / (its mean) at each write: " + " ".join(f"{k / ke.mean():.2f}" for k in ke))
    rms = np.sqrt((alpha * fl * vol).sum(1).mean() / (alpha * vol).sum(1).mean())
    print(f"rms velocity fluctuation over the granular phase: {rms:.4f} m/s")
    for name, sel in (("bed (alpha >= 0.95)", bed), ("  of which ill-posed, unregularised", ill),
                      ("interface band (0.05 < alpha < 0.95)", band), ("elsewhere (alpha <= 0.05)", ~(bed | band))):
        print(f"  {name:38s} {100 * sel.mean():5.1f} % of cells, {100 * energy[sel].sum() / total:5.1f} % of the fluctuation energy")


if __name__ == "__main__":
    main()
