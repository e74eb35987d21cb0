"""Figures of the DEM fields and the friction-law fits, and an index page.

    compare/figures DEM_H5 FITS_JSON [-o DIR]

Per run: maps over the drum cross-section of |σk|/|σc| (log colour), ∇·v (±1 1/s), |D_vol|/|D_dev|
and θ; a histogram of θ (50 log-spaced bins). All runs: θ histograms stacked as rows by speed; θ
against I coloured by φ; ξ1/δ1 against ξ2/δ2 coloured by θ with the line of equality; φ against I;
μ against I (linear and log axes) coloured by θ with the three fitted laws. Writes DIR/index.html
and DIR/manifest.json (every file written).
"""
import argparse
import html
import json
import math
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as colors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

import numpy as np  # noqa: E402

from rheodrum import dem_wall  # noqa: E402

THETA_BINS = np.logspace(math.log10(0.01), math.log10(45.0), 51)


def load(path):
    runs = []
    with h5py.File(path, "r") as f:
        grid = {k: f["grid"][k][:] for k in ("x_edges", "y_edges")}
        radius = float(f["grid"].attrs["drum_radius"])
        for name, g in f.items():
            if name == "grid":
                continue
            r = {k: g[k][:] for k in ("valid", "flags", "I", "mu", "phi", "theta", "div_v", "kinetic_contact_ratio",
                                      "compressibility_ratio", "xi1_delta1", "xi2_delta2")}
            for k in ("I_err", "mu_err", "phi_err", "theta_err"):  # statistical errors, where homogenise gave them
                r[k] = g[k][:] if k in g else np.full_like(r["I"], np.nan)
            r["name"], r["rpm"] = name, float(g.attrs["rpm"])
            r["smallest_resolved_I"] = float(g.attrs.get("smallest_resolved_I", np.nan))
            r["error_blocks"] = int(g.attrs.get("error_blocks", 0))
            r["omega"] = float(g.attrs["omega"])
            wall = dem_wall.read_wall(g)
            if wall is not None:
                r["wall"] = wall
            runs.append(r)
    if not runs:
        sys.exit(f"figures: {path} holds no runs")
    return grid, radius, sorted(runs, key=lambda r: r["rpm"])


def save(fig, out, name, written):
    path = os.path.join(out, name)
    fig.savefig(path + ".tmp.png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    os.replace(path + ".tmp.png", path)
    written.append(name)


def drum_map(grid, radius, data, mask, title, label, norm, cmap):
    fig, ax = plt.subplots(figsize=(5, 4.3))
    shown = np.where(mask, data, np.nan)
    m = ax.pcolormesh(grid["x_edges"], grid["y_edges"], shown, norm=norm, cmap=cmap)
    ax.add_patch(plt.Circle((0, 0), radius, fill=False, color="k", lw=1))
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title)
    fig.colorbar(m, ax=ax, label=label)
    return fig


def wall_figure(runs, radius):
    """Slip of the wall contacts (contact points, bead centres) in units of the wall speed, the
    mobilised wall friction and the sliding fraction, around the wall; one curve per speed, 1σ bars."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for r, colour in zip(runs, plt.cm.viridis(np.linspace(0, 0.9, len(runs)))):
        w, speed = r["wall"], abs(r["omega"]) * radius
        label = f"{r['rpm']:g} rpm"
        scale = 1 / speed if speed > 0 else 1.0
        for key, style, text in (("contact_slip", "-", "contact points"), ("centre_slip", "--", "centres")):
            axes[0].errorbar(w["angle"], w[key] * scale, yerr=w[key + "_err"] * scale, fmt=style, color=colour,
                             capsize=2, label=f"{label}, {text}")
        axes[1].errorbar(w["angle"], w["friction"], yerr=w["friction_err"], fmt="-o", ms=3, color=colour, capsize=2,
                         label=label)
        axes[2].plot(w["angle"], w["sliding_fraction"], "-o", ms=3, color=colour, label=label)
    mu_c = runs[0]["wall"]["friction_coefficient"]
    axes[1].axhline(mu_c, color="k", ls=":", lw=1, label=f"μ_c = {mu_c:g}")
    axes[0].axhline(0, color="k", lw=0.5)
    axes[0].set_ylabel("slip / ΩR" if all(r["omega"] != 0 for r in runs) else "slip [m/s]")
    axes[1].set_ylabel("μ_w,eff = τ_w / σ_w")
    axes[2].set_ylabel("fraction of contacts sliding")
    for ax in axes:
        ax.set_xlabel("ψ: angle from the bottom, in the wall's motion [deg]")
        ax.set_xlim(0, 360)
        ax.set_xticks(range(0, 361, 90))
    axes[0].legend(fontsize=6)
    axes[1].legend(fontsize=7)
    fig.suptitle("the drum wall: slip, mobilised friction, sliding (sectors without contacts left out)")
    fig.tight_layout()
    return fig


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dem_h5")
    ap.add_argument("fits_json")
    ap.add_argument("-o", "--out", default="report")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    grid, radius, runs = load(a.dem_h5)
    with open(a.fits_json) as f:
        fits = json.load(f)
    # The DEM's μ is in SPEC's stress norm: the curves drawn over it are the fits in that norm.
    spec_laws = fits["laws"] if fits.get("stress_norm", "jop") == "jop" else fits["other_norm"]["laws"]
    written = []

    for r in runs:
        filled = (r["flags"].astype(int) & 1) == 0  # bins with beads
        n = r["name"]
        pos = r["kinetic_contact_ratio"][filled & (r["kinetic_contact_ratio"] > 0)]
        lo, hi = (pos.min(), pos.max()) if pos.size else (1e-6, 1.0)
        save(drum_map(grid, radius, r["kinetic_contact_ratio"], filled & (r["kinetic_contact_ratio"] > 0),
                      f"{n}: |σk|/|σc|", "|σk|/|σc|", colors.LogNorm(lo, max(hi, lo * 10)), "viridis"),
             a.out, f"map_kinetic_contact_{n}.png", written)
        save(drum_map(grid, radius, r["div_v"], filled, f"{n}: ∇·v", "∇·v [1/s]", colors.Normalize(-1, 1), "RdBu_r"),
             a.out, f"map_divergence_{n}.png", written)
        save(drum_map(grid, radius, r["compressibility_ratio"], filled, f"{n}: |D_vol|/|D_dev|", "|D_vol|/|D_dev|",
                      colors.Normalize(0, 1), "magma"), a.out, f"map_compressibility_{n}.png", written)
        save(drum_map(grid, radius, r["theta"], filled, f"{n}: coaxiality angle θ", "θ [deg]",
                      colors.Normalize(0, 45), "cividis"), a.out, f"map_theta_{n}.png", written)
        ok = (r["valid"] == 1) & np.isfinite(r["theta"])
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.hist(np.clip(r["theta"][ok], THETA_BINS[0], None), bins=THETA_BINS)
        ax.set_xscale("log")
        ax.set_xlabel("θ [deg]")
        ax.set_ylabel("valid bins")
        ax.set_title(f"{n}: coaxiality angle")
        save(fig, a.out, f"hist_theta_{n}.png", written)

    walled = [r for r in runs if "wall" in r]
    if walled:
        save(wall_figure(walled, radius), a.out, "wall.png", written)

    # θ histograms of all runs as rows, ordered by speed.
    rows = []
    for r in runs:
        ok = (r["valid"] == 1) & np.isfinite(r["theta"])
        h, _ = np.histogram(np.clip(r["theta"][ok], THETA_BINS[0], None), bins=THETA_BINS)
        rows.append(h / max(h.sum(), 1))
    fig, ax = plt.subplots(figsize=(6, 0.5 + 0.45 * len(runs)))
    m = ax.pcolormesh(THETA_BINS, np.arange(len(runs) + 1), np.array(rows), cmap="Greys")
    ax.set_xscale("log")
    ax.set_yticks(np.arange(len(runs)) + 0.5, [f"{r['rpm']:g} rpm" for r in runs])
    ax.set_xlabel("θ [deg]")
    fig.colorbar(m, ax=ax, label="fraction of valid bins")
    save(fig, a.out, "hist_theta_all.png", written)

    ok = [(r["valid"] == 1) for r in runs]
    cat = lambda key: np.concatenate([r[key][m] for r, m in zip(runs, ok)])  # noqa: E731
    I, mu, phi, theta = cat("I"), cat("mu"), cat("phi"), cat("theta")
    I_err, mu_err, phi_err, theta_err = cat("I_err"), cat("mu_err"), cat("phi_err"), cat("theta_err")

    def error_bars(ax, x, y, xerr, yerr):
        # 1-sigma statistical errors of the bins (batch means), behind the points.
        ok = np.isfinite(xerr) & np.isfinite(yerr)
        if ok.any():
            ax.errorbar(x[ok], y[ok], xerr=xerr[ok], yerr=yerr[ok], fmt="none", ecolor="0.75", elinewidth=0.6, zorder=0)
    r1, r2 = cat("xi1_delta1"), cat("xi2_delta2")

    fig, ax = plt.subplots(figsize=(5, 4))
    error_bars(ax, I, theta, I_err, theta_err)
    s = ax.scatter(I, theta, c=phi, s=10, cmap="viridis")
    ax.set_xscale("log")
    ax.set_xlabel("I")
    ax.set_ylabel("θ [deg]")
    fig.colorbar(s, ax=ax, label="φ")
    save(fig, a.out, "theta_vs_I.png", written)

    fig, ax = plt.subplots(figsize=(5, 4.3))
    fin = np.isfinite(r1) & np.isfinite(r2)
    s = ax.scatter(r1[fin], r2[fin], c=theta[fin], s=10, cmap="cividis", vmin=0, vmax=45)
    if fin.any():
        lim = np.nanpercentile(np.abs(np.concatenate([r1[fin], r2[fin]])), 98)
        ax.plot([-lim, lim], [-lim, lim], "k--", lw=1, label="ξ1/δ1 = ξ2/δ2")
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.legend()
    ax.set_xlabel("ξ1/δ1 [Pa s]")
    ax.set_ylabel("ξ2/δ2 [Pa s]")
    fig.colorbar(s, ax=ax, label="θ [deg]")
    save(fig, a.out, "collinearity.png", written)

    fig, ax = plt.subplots(figsize=(5, 4))
    error_bars(ax, I, phi, I_err, phi_err)
    ax.scatter(I, phi, s=8, c="0.4", label="valid bins (bars: 1σ statistical error)")
    if "parameters" in fits["phi"]:
        p = {k: v["value"] for k, v in fits["phi"]["parameters"].items()}
        curve = fits["phi"]["curve"]
        ax.plot(curve["I"], curve["value"], "r-", label=f"φ = {p['phi0']:.3f} − {p['a']:.3f} I")
    ax.set_xscale("log")
    ax.set_xlabel("I")
    ax.set_ylabel("φ")
    ax.legend()
    save(fig, a.out, "phi_vs_I.png", written)

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, log in zip(axes, (False, True)):
        error_bars(ax, I, mu, I_err, mu_err)
        s = ax.scatter(I, mu, c=theta, s=8, cmap="cividis", vmin=0, vmax=45)
        for (law, fit), style in zip(spec_laws.items(), ("r-", "b--", "g-.")):
            if "parameters" not in fit:
                continue  # not determined by these bins
            # The curve compare fit sampled from the law's one definition (MuILaws.hpp).
            ax.plot(fit["curve"]["I"], fit["curve"]["value"], style, label=f"{law} (RMSE {fit['rmse']:.3f})")
        if log:
            ax.set_xscale("log")
        ax.set_xlabel("I")
        ax.set_ylabel("μ")
    axes[0].legend()
    fig.colorbar(s, ax=axes, label="θ [deg]")
    save(fig, a.out, "mu_vs_I.png", written)

    # Index page: the fit table and every figure.
    rows_html = []
    tables = [(fits.get("stress_norm_definition", "SPEC's"), list(fits["laws"].items()) + [("phi(I)", fits["phi"])])]
    if "other_norm" in fits:
        tables.append((fits["other_norm"]["stress_norm_definition"], list(fits["other_norm"]["laws"].items())))
    for norm, fitted in tables:
        rows_html.append(f"<tr><th colspan=5>μ = |τ|/p, {html.escape(norm)}</th></tr>")
        for law, fit in fitted:
            if "error" in fit:
                rows_html.append(f"<tr><td>{html.escape(law)}</td><td colspan=4>not fitted: {html.escape(fit['error'])}</td></tr>")
                continue
            for k, (name, v) in enumerate(fit["parameters"].items()):
                first = k == 0
                rows_html.append(f"<tr><td>{html.escape(law) if first else ''}</td><td>{html.escape(name)}</td>"
                                 f"<td>{v['value']:.5g}</td><td>{v['std_error']:.2g}</td>"
                                 f"<td>{format(fit['rmse'], '.4f') if first else ''}</td></tr>")
    wall_rows = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in dem_wall.summary_row(r["rpm"], r["omega"], radius, r["wall"]))
                        + "</tr>" for r in runs if "wall" in r)
    wall_html = (f"<h2>The drum wall</h2><p>{html.escape(dem_wall.NOTE)} Around the wall: wall.png.</p><table><tr>"
                 + "".join(f"<th>{html.escape(h)}</th>" for h in dem_wall.HEADER) + f"</tr>{wall_rows}</table>" if wall_rows else "")
    imgs = "\n".join(f'<figure><img src="{w}" alt="{w}"><figcaption>{w}</figcaption></figure>' for w in written)
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>rheodrum: DEM fields and friction-law fits</title>
<style>body{{font-family:sans-serif;max-width:1100px;margin:auto}} table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:3px 8px;text-align:right}} figure{{display:inline-block;margin:6px}}
img{{max-width:520px}}</style></head><body>
<h1>DEM fields and friction-law fits</h1>
<p>Source: {html.escape(fits['source'])}; {fits['bins']} valid bins of {len(fits['runs'])} run(s)
({html.escape(', '.join(fits['runs']))}); weights: {html.escape(fits.get('weight', 'count' if fits['weighted'] else 'none'))}.</p>
<p>Statistical errors (batch means over blocks of snapshots, dem.h5's <code>*_err</code>): the smallest I resolved at 2σ
(I &gt; 2 I_err) per speed: {html.escape('; '.join(f"{r['rpm']:g} rpm: " + (format(r['smallest_resolved_I'], '.3g') if r['error_blocks'] > 0 else 'no errors (too few blocks or in situ)') for r in runs))}.</p>
<table><tr><th>law</th><th>parameter</th><th>value</th><th>std. error</th><th>RMSE</th></tr>
{''.join(rows_html)}
</table>
{wall_html}
{imgs}
</body></html>
"""
    with open(os.path.join(a.out, "index.html.tmp"), "w") as f:
        f.write(page)
    os.replace(os.path.join(a.out, "index.html.tmp"), os.path.join(a.out, "index.html"))
    written.append("index.html")
    with open(os.path.join(a.out, "manifest.json"), "w") as f:
        json.dump({"files": written}, f, indent=1)
    print(f"figures: {len(written)} files in {a.out}")


if __name__ == "__main__":
    main()
