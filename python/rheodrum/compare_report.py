#!/usr/bin/python3
"""Figures and compare.html for a `compare dem.h5 CASE...` report directory (reads its compare.h5
and metrics.json; writes the PNGs and compare.html there).

    compare_report.py REPORT_DIR
"""
import html
import json
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from rheodrum.compare_codes import ILLPOSED, REGIONS, REGULARISED, masks  # noqa: E402
from rheodrum.report_tables import fmt  # noqa: E402


def panel_grid(n, width, height, cols=3, **kw):
    """A figure of n panels, at most `cols` to a row (the unused ones hidden): (figure, axes grid,
    the n panels in order)."""
    cols = max(1, min(cols, n))
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, height * rows), squeeze=False, **kw)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, axes, list(axes.flat[:n])


def drum_axes(ax, R):
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(R * np.cos(t), R * np.sin(t), "k-", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlim(-1.02 * R, 1.02 * R)
    ax.set_ylim(-1.02 * R, 1.02 * R)
    ax.set_xticks([])
    ax.set_yticks([])


def speed_maps(f, cases, vw, R, xe, ye, out):
    n = len(cases)
    fig, axes = plt.subplots(n, 3, figsize=(11, 3.6 * n), squeeze=False)
    xc, yc = 0.5 * (xe[1:] + xe[:-1]), 0.5 * (ye[1:] + ye[:-1])
    X, Y = np.meshgrid(xc, yc)
    v = f["dem/v"][:]
    dem_bed = f["dem/valid"][:] == 1
    for row, name in enumerate(cases):
        g = f[f"cases/{name}"]
        U = g["U"][:]
        bed = g["alpha"][:] >= f.attrs["bed_occupancy"]
        err = g["error"][:]
        panels = [(np.where(dem_bed, np.hypot(v[..., 0], v[..., 1]) / vw, np.nan), v, "DEM |v| / ΩR", "viridis", None),
                  (np.where(bed, np.hypot(U[..., 0], U[..., 1]) / vw, np.nan), U, f"{name}: |U| / ΩR", "viridis", None),
                  (err, None, f"{name}: |U − v| / ΩR", "magma", None)]
        vmax = np.nanmax([np.nanmax(panels[0][0]), np.nanmax(panels[1][0])])
        for col, (q, vec, title, cmap, _) in enumerate(panels):
            ax = axes[row, col]
            m = ax.pcolormesh(xe, ye, q, cmap=cmap, vmin=0, vmax=vmax if col < 2 else None, shading="flat")
            if vec is not None:
                ok = np.isfinite(q)
                ax.quiver(X[ok], Y[ok], vec[..., 0][ok], vec[..., 1][ok], color="w", scale=12 * vw, width=0.003)
            else:
                du, dv = g["du"][:], g["dv"][:]
                ok = np.isfinite(du)
                ax.quiver(X[ok], Y[ok], du[ok], dv[ok], color="c", scale=3, width=0.003)
            drum_axes(ax, R)
            ax.set_title(title, fontsize=9)
            fig.colorbar(m, ax=ax, shrink=0.8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "velocity_maps.png"), dpi=110)
    plt.close(fig)


def wellposedness_maps(f, cases, R, xe, ye, out):
    n = len(cases)
    fig, axes = plt.subplots(n, 3, figsize=(11, 3.6 * n), squeeze=False)
    # The regions and classes are compare's (their codes read by name): ill-posed outlined where
    # compare calls the bin ill-posed (unregularised or regularised, by the law's own rule: the
    # non-local law is well-posed where its local limit is not), regularised hatched.
    colours = {"flowing layer": "orange", "rising bed": "blue", "creeping zone": "green"}
    region = np.full(f["dem/region"].shape, np.nan)
    for k, (name, inside) in enumerate(masks(f["dem/region"], REGIONS).items()):
        region[inside] = k
    xc, yc = 0.5 * (xe[1:] + xe[:-1]), 0.5 * (ye[1:] + ye[:-1])
    for row, name in enumerate(cases):
        g = f[f"cases/{name}"]
        law = g.attrs["law"]
        for col, (q, on) in enumerate([(g["C_dem"][:], "the DEM's I"), (g["C_continuum"][:], f"{name}'s I")]):
            ax = axes[row, col]
            lim = np.nanmax(np.abs(q)) if np.isfinite(q).any() else 1
            m = ax.pcolormesh(xe, ye, q, cmap="RdBu_r", norm=TwoSlopeNorm(0, -lim, lim), shading="flat")
            cls = masks(g["posedness_dem" if col == 0 else "posedness_continuum"], (ILLPOSED, REGULARISED))
            ill = cls[ILLPOSED] | cls[REGULARISED]
            if ill.any():
                ax.contour(xc, yc, ill.astype(float), levels=[0.5], colors="k", linewidths=1.2)
            if cls[REGULARISED].any():
                ax.contourf(xc, yc, cls[REGULARISED].astype(float), levels=[0.5, 1.5], colors="none", hatches=["////"])
            drum_axes(ax, R)
            ax.set_title(f"C(I) of {law} on {on}\n(ill-posed outlined, regularised hatched)", fontsize=8)
            fig.colorbar(m, ax=ax, shrink=0.8)
        ax = axes[row, 2]
        ax.pcolormesh(xe, ye, region, cmap=matplotlib.colors.ListedColormap([f"tab:{colours[r]}" for r in REGIONS]),
                      vmin=-0.5, vmax=len(REGIONS) - 0.5, shading="flat")
        drum_axes(ax, R)
        ax.set_title("regions (DEM):\n" + ", ".join(f"{colours[r]} {r}" for r in REGIONS), fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "wellposedness_maps.png"), dpi=110)
    plt.close(fig)


def error_against_I(f, cases, metrics, out):
    fig, _, panels = panel_grid(len(cases), 5.2, 4)
    I = f["dem/I"][:]
    for k, name in enumerate(cases):
        g = f[f"cases/{name}"]
        e, C, reg = g["error"][:], g["C_dem"][:], masks(g["posedness_dem"], (REGULARISED,))[REGULARISED]
        ok = np.isfinite(e) & (I > 0)
        ax = panels[k]
        lim = np.nanmax(np.abs(C[ok])) if ok.any() else 1
        s = ax.scatter(I[ok & ~reg], e[ok & ~reg], c=C[ok & ~reg], cmap="RdBu_r", norm=TwoSlopeNorm(0, -lim, lim), s=14,
                       edgecolors="k", linewidths=0.3)
        if (ok & reg).any():
            ax.scatter(I[ok & reg], e[ok & reg], marker="x", color="0.5", s=14, lw=0.8, label="regularised (not in the fit)")
        cp = metrics["cases"][k]["error_rise_below_I"]
        med = cp["binned_medians"]
        ax.plot([m["I_median"] for m in med], [m["error_median"] for m in med], "k-o", ms=3, label="binned median (unregularised)")
        if cp["I_star"]:
            ax.axvline(cp["I_star"], color="k", ls="--", label=f"I* = {cp['I_star']:.3g}")
            if cp["I_star_16"]:
                ax.axvspan(cp["I_star_16"], cp["I_star_84"], color="0.85", zorder=0)
        ax.set_xscale("log")
        ax.set_xlabel("I (DEM)")
        ax.set_ylabel("|U − v| / ΩR")
        ax.set_title(f"{name} ({g.attrs['law']})", fontsize=9)
        ax.legend(fontsize=7)
        fig.colorbar(s, ax=ax, label="C(I_DEM)  (> 0 ill-posed)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "error_vs_I.png"), dpi=110)
    plt.close(fig)


def centre_line(f, cases, metrics, vw, out):
    """The velocity along the line through the drum centre, a panel per drum: the DEM with its
    statistical error (the bins' v_err along the line, ± 1 standard error) in every panel; a drum
    given on several meshes with its finest mesh's band (± the GCI at each depth) and its coarser
    meshes dashed; a drum on one mesh alone."""
    series = {s["cases"][0]: s["cases"] for s in metrics.get("mesh_series", [])}
    in_series = {n for members in series.values() for n in members}
    panels = [series.get(n, [n]) for n in cases if n in series or n not in in_series]
    fig, axes, drum_axes_ = panel_grid(len(panels), 4.6, 4.2, sharex=True, sharey=True)
    cols = axes.shape[1]

    def profile(group):
        p = f[f"{group}/centre_line"][:]
        ok = np.isfinite(p[:, 1]) & np.isfinite(p[:, 3]) & (p[:, 2] >= f.attrs["bed_occupancy"])
        return p, ok
    dem, dem_ok = profile("dem")
    dem_err = dem[:, 5] / vw if dem.shape[1] > 5 else np.full(len(dem), np.nan)
    for ax, members in zip(drum_axes_, panels):
        b = dem_ok & np.isfinite(dem_err)
        ax.fill_betweenx(1000 * dem[b, 1], dem[b, 3] / vw - dem_err[b], dem[b, 3] / vw + dem_err[b], color="0.6",
                         alpha=0.5, lw=0, label="DEM ± statistical error")
        ax.plot(dem[dem_ok, 3] / vw, 1000 * dem[dem_ok, 1], "k-", lw=2, label="DEM")
        for k, name in enumerate(members):
            p, ok = profile(f"cases/{name}")
            (line,) = ax.plot(p[ok, 3] / vw, 1000 * p[ok, 1], "-" if k == 0 else "--", color="tab:blue" if k == 0 else "tab:orange",
                              lw=1.4, label=name)
            if k == 0 and f"mesh_series/{name}/centre_line_gci" in f:
                band = f[f"mesh_series/{name}/centre_line_gci"][:].ravel()
                m = ok & np.isfinite(band)
                ax.fill_betweenx(1000 * p[m, 1], p[m, 3] / vw - band[m], p[m, 3] / vw + band[m], color=line.get_color(),
                                 alpha=0.2, lw=0, label="± mesh band (GCI)")
        ax.axvline(0, color="0.6", lw=0.8)
        ax.set_title(members[0], fontsize=9)
        ax.legend(fontsize=7, loc="lower right")
    for k, ax in enumerate(drum_axes_):
        if k + cols >= len(panels):  # the lowest panel of its column
            ax.xaxis.set_tick_params(labelbottom=True)
            ax.set_xlabel("velocity along the surface, down-slope, / ΩR")
    axes[0, 0].invert_yaxis()
    for ax in axes[:, 0]:
        ax.set_ylabel("depth below the free surface [mm]")
    fig.suptitle("line through the drum centre, normal to the free surface", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "centre_line_profiles.png"), dpi=110)
    plt.close(fig)


def mesh_bands(f, metrics, out):
    """Per drum given on several meshes: its finest mesh's error against I beside the mesh band (GCI)
    and the DEM's statistical error of each bin; the bins beyond both filled."""
    series = metrics.get("mesh_series", [])
    if not series:
        return False
    fig, _, panels = panel_grid(len(series), 5.6, 4.2)
    I = f["dem/I"][:]
    for ax, s in zip(panels, series):
        fine = s["cases"][0]
        g = f[f"mesh_series/{fine}"]
        e, gci, dem, sig = f[f"cases/{fine}/error"][:], g["gci_velocity"][:], g["dem_error"][:], g["significant"][:]
        ok = (sig >= 0) & (I > 0)
        ax.scatter(I[ok], gci[ok], marker="_", color="0.45", s=40, label="mesh band (GCI)")
        if np.isfinite(dem[ok]).any():
            ax.scatter(I[ok], dem[ok], marker="_", color="tab:blue", s=40, label="DEM's statistical error |v_err|")
        yes, no = ok & (sig == 1), ok & (sig == 0)
        ax.scatter(I[yes], e[yes], color="tab:red", s=14, zorder=3, label=f"significant ({yes.sum()})")
        ax.scatter(I[no], e[no], facecolors="none", edgecolors="k", s=14, zorder=3, label=f"within the bands ({no.sum()})")
        ax.set_xscale("log")
        ax.set_yscale("log")
        top = np.nanmax(e[ok]) if ok.any() else 1.0
        ax.set_ylim(1e-4, 3 * top)  # a band far above every error (no convergence there) is cut
        ax.set_xlabel("I (DEM)")
        ax.set_ylabel("|U − v| / ΩR (finest mesh); bands")
        ax.set_title(f"{fine}: cellsPerBead {' / '.join(format(c, 'g') for c in s['cells_per_bead'])}", fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "mesh_bands.png"), dpi=110)
    plt.close(fig)
    return True


def table(rows, header):
    h = "".join(f"<th>{html.escape(c)}</th>" for c in header)
    b = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><tr>{h}</tr>{b}</table>"


def write_html(metrics, out):
    dem = metrics["dem"]
    vw = dem["wall_speed_m_s"]

    def drum_row(label, d):
        return [html.escape(label), fmt(d["angle_of_repose_deg"], ".1f"), fmt(d["surface_velocity_m_s"] and d["surface_velocity_m_s"] / vw, ".2f"),
                fmt(d["flowing_layer_thickness_m"] and 1000 * d["flowing_layer_thickness_m"], ".1f"),
                fmt(d["equilibrium_surface_depth_m"] and 1000 * d["equilibrium_surface_depth_m"], ".1f")]
    drum = [drum_row(f"DEM {dem['run']}", dem["drum"])] + [drum_row(c["name"], c["drum"]) for c in metrics["cases"]]
    err, ill = [], []
    for c in metrics["cases"]:
        ve, split = c["velocity_error"], c["velocity_error_by_wellposedness"]
        cp = c["error_rise_below_I"]
        rise = (f"{fmt(cp['I_star'])} [{fmt(cp['I_star_16'])}, {fmt(cp['I_star_84'])}]" if cp["I_star"]
                else f"none ({fmt(100 * (cp['resamples_with_a_rise'] or 0), '.0f')} % of resamples show one)")
        err.append([html.escape(c["name"]), html.escape(c["law"]), html.escape(c["regularisation"])]
                   + [f"{fmt(ve[r]['median'])} / {fmt(ve[r]['rms'])} ({ve[r]['n']})" for r in ("bed", "flowing", "rising", "creeping")]
                   + [" / ".join(f"{fmt(split[on][k]['median'])} ({split[on][k]['n']})"
                                 for k in ("wellposed", "illposed_unregularised", "regularised")) for on in ("on_dem_I", "on_continuum_I")]
                   + [rise, fmt(c["drum_frame_speed_ratio"]["creeping"]["median"], ".2f")])
        for law, fr in c["illposed_fraction"].items():
            ill.append([html.escape(c["name"]), html.escape(law), fmt(fr["dem_bed"] and 100 * fr["dem_bed"], ".1f"),
                        fmt(fr["continuum_bed_unregularised"] and 100 * fr["continuum_bed_unregularised"], ".1f")])
    mesh_rows, count_rows = [], []
    scale = {"angle_deg": (1, "°"), "surface_velocity": (1 / vw, " ΩR"), "layer_thickness": (1000, " mm"),
             "equilibrium_depth": (1000, " mm")}
    for sr in metrics.get("mesh_series", []):
        for name, u in sr["measures"].items():
            k, unit = scale[name]
            mesh_rows.append([html.escape(sr["cases"][0]), html.escape(name),
                              f"{fmt(u['fine'] and k * u['fine'], '.4g')} ± {fmt(u['gci'] and k * u['gci'], '.2g')}{unit}",
                              fmt(u["extrapolated"] and k * u["extrapolated"], ".4g"), fmt(u["order"], ".3g"),
                              html.escape(u["convergence"]), fmt(u["safety_factor"], ".3g")])
        v = sr["velocity"]
        count_rows.append([html.escape(sr["cases"][0])] + [
            f"{v['by_class'][c]['significant']} / {v['by_class'][c]['compared']}" if c in v["by_class"] else "—"
            for c in ("all", "wellposed", "illposed_unregularised", "regularised")] + [
            f"{v['by_region'][r]['significant']} / {v['by_region'][r]['compared']}" if r in v["by_region"] else "—"
            for r in ("flowing", "rising", "creeping")])
    mesh_html = ""
    if mesh_rows:
        mesh_html = f"""<h2>Mesh uncertainty</h2>
<p>Drums given on two or three meshes: the finest mesh's drum measures with Roache's grid convergence index
(Richardson extrapolation; order observed from three levels up to 2, safety factor 1.25; or assumed 1 with two
levels or non-monotone ones, 3), and the bins whose difference from the DEM exceeds both the mesh band and the
DEM's statistical error (significant / compared).</p>
{table(mesh_rows, ["drum (finest)", "measure", "finest ± GCI", "extrapolated", "order", "convergence", "F_s"])}
{table(count_rows, ["drum (finest)", "all", "well-posed", "ill-posed, unregularised", "regularised", "flowing",
                    "rising", "creeping"])}
<img src="mesh_bands.png">
"""
        notes = metrics.get("mesh_notes", [])
        if notes:
            mesh_html += "<p>No mesh uncertainty: " + html.escape("; ".join(notes)) + "</p>"
    page = f"""<!doctype html><html><head><meta charset="utf-8"><title>DEM against continuum: {html.escape(dem['run'])}</title>
<style>body{{font-family:sans-serif;max-width:1200px;margin:auto}} table{{border-collapse:collapse;margin:1em 0}}
td,th{{border:1px solid #bbb;padding:3px 8px;font-size:90%}} img{{max-width:100%}}</style></head><body>
<h1>DEM against continuum μ(I): {html.escape(dem['run'])} ({dem['rpm']:g} rpm)</h1>
<p>DEM fields from <code>{html.escape(dem['file'])}</code>; continuum fields averaged over their last write times and
sampled onto the DEM's {dem['bin_size_m'] * 1000:g} mm bins (exact cell–bin overlap, granular-volume weighted).
Velocity errors are |U − v| normalised by the wall speed ΩR = {vw:.3f} m/s. Regions: {html.escape(metrics['regions']['definition'])}.</p>
<h2>Drum-scale measures</h2>
{table(drum, ["flow", "angle of repose [°]", "surface velocity / ΩR", "flowing layer [mm]", "equilibrium surface depth [mm]"])}
<img src="centre_line_profiles.png">
<h2>Velocity error</h2>
<p>median / rms of |U − v| / ΩR (number of bins); then the median in three classes, on the DEM's I and on the continuum's:
well-posed (C(I) of the case's law ≤ 0) / ill-posed and unregularised (C &gt; 0) / regularised (the bin holds capped or
minimum-strain-rate material: Newtonian there, hence neither); the I below which the error rises (hinge fit over the
unregularised bins, 16–84 % bootstrap interval); the continuum's speed relative to the drum over the DEM's (median over
the creeping zone's bins): does it creep as fast as the DEM?</p>
{table(err, ["case", "law", "regularisation", "bed", "flowing", "rising", "creeping", "on the DEM's I: well / ill / regularised",
             "on the continuum's I: well / ill / regularised", "error rises below I", "creep rate / DEM's"])}
<img src="velocity_maps.png">
<img src="error_vs_I.png">
<h2>Where the equations are ill-posed</h2>
<p>Fraction of the bed with C(I) &gt; 0: on the DEM's I (valid bins), and on the continuum's I where no regularisation
is active (the cap makes the material Newtonian there, hence well-posed).</p>
{table(ill, ["case", "law (its coefficients)", "DEM bed [%]", "continuum bed, unregularised [%]"])}
<img src="wellposedness_maps.png">
{mesh_html}
<p>Numbers: <a href="metrics.json">metrics.json</a>; per-bin table: <a href="compare.h5">compare.h5</a>.</p>
</body></html>
"""
    tmp = os.path.join(out, "compare.html.tmp")
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(page)
    os.replace(tmp, os.path.join(out, "compare.html"))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    with open(os.path.join(out, "metrics.json"), encoding="utf-8") as fh:
        metrics = json.load(fh)
    with h5py.File(os.path.join(out, "compare.h5"), "r") as f:
        cases = list(f["cases"])
        cases = [c["name"] for c in metrics["cases"] if c["name"] in cases]
        vw, R = f.attrs["wall_speed"], f.attrs["drum_radius"]
        xe, ye = f["grid/x_edges"][:].ravel(), f["grid/y_edges"][:].ravel()
        speed_maps(f, cases, vw, R, xe, ye, out)
        wellposedness_maps(f, cases, R, xe, ye, out)
        error_against_I(f, cases, metrics, out)
        centre_line(f, cases, metrics, vw, out)
        mesh_bands(f, metrics, out)
    write_html(metrics, out)
    print(f"written: {out}/compare.html", file=sys.stderr)


if __name__ == "__main__":
    main()
