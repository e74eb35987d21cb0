"""The sweep's page (./Allrun --sweep): OUT/report/index.html, OUT/report.md and the trend figures
OUT/report/sweep/*.png, from what the sweep's stages wrote under OUT: dem.h5 (a group per speed),
each speed's DEM log, the pooled and per-speed fits (report/fits[/rpmNN]/fits.json), the continuum
drums (continuum/rpmNN/*) and compare at each speed (report/compare/rpmNN: metrics.json, compare.h5).

    scripts/sweep-report OUT [--case DIR] [--mode quick|reduced|case] [--started EPOCH]

The regions are compare's (compare.h5's `dem/region`, its codes read by name from the `values`
attribute), the errors by region and class (on the DEM's I) and the ill-posed fraction of the
DEM's bed compare's metrics.json.
"""
import glob
import html
import os
import re
import time

import numpy as np

from rheodrum import dem_wall
from rheodrum.compare_codes import REGIONS, codes
from rheodrum.report_tables import (continuum_rows, page_arguments, fit_rows, fmt, layer_mm, read, read_json, stages, surface_ratio,
                                   table_html, table_md, write_pages)

METRIC_REGION = {"flowing layer": "flowing", "rising bed": "rising", "creeping zone": "creeping"}
CLASSES = (("wellposed", "well-posed"), ("illposed_unregularised", "ill-posed, unregularised"), ("regularised", "regularised"))


def speed_of(group):
    return float(group[3:])


def dem_speed(out, group, h5):
    """The DEM at one speed: dem.h5's attributes, the log's steadiness verdict, θ and |D_vol|/|D_dev| by region."""
    g = h5[group]
    log = read(os.path.join(out, "dem", group, "log.txt"))
    verdict = re.findall(r"steadiness: (spin-up .*)$", log, flags=re.M)
    row = {"group": group, "rpm": float(g.attrs["rpm"]), "snapshots": int(g.attrs["snapshots"]),
           "smallest_resolved_I": float(g.attrs.get("smallest_resolved_I", np.nan)),
           "error_blocks": int(g.attrs.get("error_blocks", 0)), "steadiness": verdict[-1] if verdict else "no verdict in the log",
           "valid_bins": int(np.sum(np.asarray(g["valid"]) == 1))}
    cmp_h5 = os.path.join(out, "report/compare", group, "compare.h5")
    if os.path.exists(cmp_h5):
        import h5py
        with h5py.File(cmp_h5, "r") as c:
            region = np.asarray(c["dem/region"])
            names = codes(c["dem/region"])
        theta = np.asarray(g["theta"])
        ratio = np.asarray(g["compressibility_ratio"])
        valid = np.asarray(g["valid"]) == 1
        for name in REGIONS:
            inside = valid & (region == names[name]) & np.isfinite(theta)
            row[f"theta_{METRIC_REGION[name]}"] = float(np.median(theta[inside])) if inside.any() else None
        finite = valid & np.isin(region, [names[n] for n in REGIONS]) & np.isfinite(ratio)
        row["compressibility_p95"] = float(np.percentile(ratio[finite], 95)) if finite.any() else None
        row["compressibility_max"] = float(np.max(ratio[finite])) if finite.any() else None
    return row


def trend_figures(out, speeds, metrics, fits):
    """Against rpm: the drum measures (DEM and each law), θ by region, |D_vol|/|D_dev|, the
    ill-posed fraction, and the Jop fit's coefficients per speed (the pooled fit as a band)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    folder = os.path.join(out, "report", "sweep")
    os.makedirs(folder, exist_ok=True)
    rpm = np.array([s["rpm"] for s in speeds])
    laws = sorted({c["name"] for m in metrics.values() for c in m["cases"]})

    def case_series(key):
        return {law: np.array([next((key(c, m) for c in m["cases"] if c["name"] == law), np.nan) if m else np.nan
                               for m in (metrics.get(s["group"]) for s in speeds)], dtype=float) for law in laws}

    def dem_series(key):
        return np.array([key(metrics[s["group"]]) if s["group"] in metrics else np.nan for s in speeds], dtype=float)

    def nan(v):
        return np.nan if v is None else v

    fig, axes = plt.subplots(2, 3, figsize=(14, 7.5), constrained_layout=True)
    panels = [("angle of repose [°]", lambda c, m: nan(c["drum"]["angle_of_repose_deg"]),
               lambda m: nan(m["dem"]["drum"]["angle_of_repose_deg"])),
              ("surface velocity / ΩR", lambda c, m: nan(surface_ratio(c["drum"], m["dem"]["wall_speed_m_s"])),
               lambda m: nan(surface_ratio(m["dem"]["drum"], m["dem"]["wall_speed_m_s"]))),
              ("flowing layer [mm]", lambda c, m: nan(layer_mm(c["drum"])), lambda m: nan(layer_mm(m["dem"]["drum"])))]
    for ax, (label, case_key, dem_key) in zip(axes[0], panels):
        ax.plot(rpm, dem_series(dem_key), "ko-", label="DEM")
        for law, y in case_series(case_key).items():
            ax.plot(rpm, y, ".--", label=law)
        ax.set_xlabel("rpm")
        ax.set_ylabel(label)
        ax.set_title(label, fontsize=10)
    axes[0][0].legend(fontsize=8)
    ax = axes[1][0]
    for key, label in (("theta_flowing", "flowing layer"), ("theta_rising", "rising bed"), ("theta_creeping", "creeping zone")):
        ax.plot(rpm, [nan(s.get(key)) for s in speeds], "o-", label=label)
    ax.set_xlabel("rpm")
    ax.set_ylabel("median θ [°]")
    ax.set_title("DEM coaxiality angle θ (median by region)", fontsize=10)
    ax.legend(fontsize=8)
    ax = axes[1][1]
    ax.plot(rpm, [nan(s.get("compressibility_p95")) for s in speeds], "o-", label="95th percentile")
    ax.plot(rpm, [nan(s.get("compressibility_max")) for s in speeds], "s--", label="largest")
    ax.set_xlabel("rpm")
    ax.set_ylabel("|D_vol| / |D_dev|")
    ax.set_title("DEM compressibility over the valid bed", fontsize=10)
    ax.legend(fontsize=8)
    ax = axes[1][2]
    # Every law compare knows, on the coefficients of the drums (muIFits, the pooled fit): the same
    # for each case of a speed, so the first case's.
    known = sorted({law for m in metrics.values() for c in m["cases"][:1] for law in c["illposed_fraction"]})
    for law in known:
        y = [m["cases"][0]["illposed_fraction"].get(law, {}).get("dem_bed", np.nan) if m else np.nan
             for m in (metrics.get(s["group"]) for s in speeds)]
        y = 100 * np.array(y, dtype=float)
        never = np.nanmax(y, initial=0) == 0  # several such laws draw one line: say so in the legend
        ax.plot(rpm, y, "o-" if not never else ":", label=f"{law} (0 at every speed)" if never else law)
    ax.set_xlabel("rpm")
    ax.set_ylabel("% of the DEM's bed")
    ax.set_title("where each law (pooled fit) is ill-posed on the DEM's I", fontsize=10)
    ax.legend(fontsize=8)
    fig.savefig(os.path.join(folder, "trends.tmp.png"), dpi=100)
    plt.close(fig)
    os.replace(os.path.join(folder, "trends.tmp.png"), os.path.join(folder, "trends.png"))

    # The Jop fit per speed beside the pooled one.
    pooled = fits["pooled"].get("laws", {}).get("JopMuI", {})
    if "parameters" in pooled:
        names = list(pooled["parameters"])
        fig, axes = plt.subplots(1, len(names), figsize=(4.5 * len(names), 3.6), constrained_layout=True)
        for ax, name in zip(np.atleast_1d(axes), names):
            value = [fits[s["group"]].get("laws", {}).get("JopMuI", {}).get("parameters", {}).get(name, {}) for s in speeds]
            ax.errorbar(rpm, [p.get("value", np.nan) for p in value], yerr=[p.get("std_error", np.nan) or np.nan for p in value],
                        fmt="o", capsize=3, label="each speed's bins")
            v, e = pooled["parameters"][name]["value"], pooled["parameters"][name]["std_error"] or 0
            ax.axhspan(v - e, v + e, color="0.8", label="all speeds (± standard error)")
            ax.axhline(v, color="0.4", lw=1)
            ax.set_xlabel("rpm")
            ax.set_title(f"Jop fit: {name}", fontsize=10)
        np.atleast_1d(axes)[0].legend(fontsize=8)
        fig.savefig(os.path.join(folder, "jop_fit_by_speed.tmp.png"), dpi=100)
        plt.close(fig)
        os.replace(os.path.join(folder, "jop_fit_by_speed.tmp.png"), os.path.join(folder, "jop_fit_by_speed.png"))


def main():
    a = page_arguments(__doc__)
    out = a.out
    wall_rows = dem_wall.summary_rows(os.path.join(out, "dem.h5"))
    import h5py
    with h5py.File(os.path.join(out, "dem.h5"), "r") as h5:
        groups = sorted((k for k in h5 if k.startswith("rpm")), key=speed_of)
        speeds = [dem_speed(out, g, h5) for g in groups]
    metrics = {}
    for s in speeds:
        m = read_json(os.path.join(out, "report/compare", s["group"], "metrics.json"))
        if m:
            metrics[s["group"]] = m
    fits = {"pooled": read_json(os.path.join(out, "report/fits/fits.json"))}
    for s in speeds:
        fits[s["group"]] = read_json(os.path.join(out, "report/fits", s["group"], "fits.json"))
    trend_figures(out, speeds, metrics, fits)

    # Per speed, the DEM.
    dem_header = ["rpm", "angle of repose [°]", "surface velocity / ΩR", "flowing layer [mm]", "valid bins",
                  "smallest resolved I", "steadiness (DEM log)"]
    dem_rows = []
    for s in speeds:
        m = metrics.get(s["group"])
        d = m["dem"]["drum"] if m else {}
        wall = m["dem"]["wall_speed_m_s"] if m else None
        dem_rows.append([f"{s['rpm']:g}", fmt(d.get("angle_of_repose_deg"), ".1f"),
                         fmt(surface_ratio(d, wall) if m else None, ".2f"), fmt(layer_mm(d) if m else None, ".1f"),
                         str(s["valid_bins"]),
                         fmt(s["smallest_resolved_I"], ".3g") if s["error_blocks"] > 0 else "no errors (too few blocks)",
                         s["steadiness"]])
    trend_header = ["rpm", "median θ flowing [°]", "median θ rising [°]", "median θ creeping [°]",
                    "|D_vol|/|D_dev| 95th pct", "|D_vol|/|D_dev| largest"]
    trend_rows = [[f"{s['rpm']:g}", fmt(s.get("theta_flowing"), ".1f"), fmt(s.get("theta_rising"), ".1f"),
                   fmt(s.get("theta_creeping"), ".1f"), fmt(s.get("compressibility_p95"), ".3g"),
                   fmt(s.get("compressibility_max"), ".3g")] for s in speeds]

    # The fits: all speeds' bins, then each speed's.
    fit_header = ["bins of", "law", "coefficients ± standard error", "rmse", "bins"]
    fit_table = []
    for label, key in [("all speeds", "pooled")] + [(f"{s['rpm']:g} rpm", s["group"]) for s in speeds]:
        fit_table += [[label] + r for r in fit_rows(fits[key], other_norm=key == "pooled")]
    norm = fits["pooled"].get("stress_norm_definition", "SPEC's")

    # Per speed and law, the continuum against the DEM.
    case_header = ["rpm", "continuum case", "steadiness", "angle [°] (DEM)", "surface v / ΩR (DEM)", "layer [mm] (DEM)",
                   "median error: bed"] + [f"{r}" for r in REGIONS] + [c for _, c in CLASSES] + ["DEM bed ill-posed for its law"]
    case_rows = []
    for s in speeds:
        m = metrics.get(s["group"])
        steadiness = {r[0]: r[1] for r in continuum_rows(os.path.join(out, "continuum", s["group"]))}
        if not m:
            for name, verdict in steadiness.items():
                case_rows.append([f"{s['rpm']:g}", name, verdict] + ["—"] * (len(case_header) - 3))
            continue
        wall, dd = m["dem"]["wall_speed_m_s"], m["dem"]["drum"]
        for c in m["cases"]:
            e, wp, d = c["velocity_error"], c["velocity_error_by_wellposedness"]["on_dem_I"], c["drum"]
            own = c["illposed_fraction"].get(c["law"], {}).get("dem_bed")
            case_rows.append([f"{s['rpm']:g}", c["name"], steadiness.get(c["name"], "?"),
                              f"{fmt(d['angle_of_repose_deg'], '.1f')} ({fmt(dd['angle_of_repose_deg'], '.1f')})",
                              f"{fmt(surface_ratio(d, wall), '.2f')} ({fmt(surface_ratio(dd, wall), '.2f')})",
                              f"{fmt(layer_mm(d), '.1f')} ({fmt(layer_mm(dd), '.1f')})",
                              f"{fmt(e['bed']['median'])} ({e['bed']['n']})"]
                             + [f"{fmt(e[METRIC_REGION[r]]['median'])} ({e[METRIC_REGION[r]]['n']})" for r in REGIONS]
                             + [f"{fmt(wp[k]['median'])} ({wp[k]['n']})" for k, _ in CLASSES]
                             + [fmt(own and 100 * own, ".0f") + " %"])
    skipped = [f"{os.path.relpath(p, out)}: {read(p).strip()}" for p in sorted(glob.glob(os.path.join(out, "continuum", "rpm*", "*.skipped")))]

    stage_rows = [[n, t, title] for n, t, title in stages(out)]
    total = sum(t for _, t, _ in stages(out))
    stage_note = f"sum of stage times {total} s (this and earlier invocations; the drums and comparisons run side by side)"
    if a.started:
        stage_note += f"; this ./Allrun took {round(time.time() - a.started)} s from start to report"
    rates = re.findall(r"([0-9.e+]+) particle-steps/s$",
                       "\n".join(read(p) for p in glob.glob(os.path.join(out, "dem/rpm*/log.txt"))), flags=re.M)
    generated = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    rpm_list = ", ".join(format(s["rpm"], "g") for s in speeds)
    head = (f"rheodrum sweep of {a.case or '?'} ({a.mode} protocol): {len(speeds)} speeds, "
            f"{rpm_list} rpm, each from the previous one's final state; "
            f"DEM at {rates[-1] if rates else '?'} particle-steps/s (last speed); generated {generated}")
    errors_note = ("Median |U − v| / ΩR on the DEM's bins (bins) by region of the DEM's flow and by class on the "
                   "DEM's I (compare's: well-posed, ill-posed and unregularised, regularised); the drum measures "
                   "of the continuum with the DEM's in brackets. The continuum drums: Jop fitted over all speeds' "
                   "bins, Barker & Gray's partial regularisation of that fit, the non-local fluidity on that fit "
                   "(the literature A); every speed's drum at the quick study's mesh level.")
    links = " ".join(f'<a href="compare/{s["group"]}/compare.html">{s["rpm"]:g} rpm</a>' for s in speeds if s["group"] in metrics)
    img = "".join(f'<img src="sweep/{n}">' for n in ("trends.png", "jop_fit_by_speed.png")
                  if os.path.exists(os.path.join(out, "report/sweep", n)))
    page = f"""<!doctype html><html><head><meta charset="utf-8"><title>rheodrum sweep</title>
<style>body{{font-family:sans-serif;max-width:1200px;margin:auto}} table{{border-collapse:collapse;margin:1em 0}}
td,th{{border:1px solid #bbb;padding:3px 8px;font-size:85%}} img{{max-width:100%}}</style></head><body>
<h1>rheodrum: the drum against speed, DEM and continuum μ(I)</h1><p>{html.escape(head)}</p>
<h2>Trends with speed</h2>{img}
<h2>The DEM at each speed</h2>{table_html(dem_header, dem_rows)}
{table_html(trend_header, trend_rows)}
<p>θ: the angle between the principal axes of stress and strain rate (dem.h5 theta), median over the valid bins
of each region (compare's regions at that speed); |D_vol|/|D_dev| over the valid bed. DEM figures, one row per speed
where the figure has one: <a href="dem/index.html">dem/index.html</a>.</p>
<h2>The drum wall (DEM)</h2><p>{html.escape(dem_wall.NOTE)}</p>{table_html(dem_wall.HEADER, wall_rows) if wall_rows else "<p>no wall measures in dem.h5</p>"}
{'<img src="dem/wall.png">' if os.path.exists(os.path.join(out, "report/dem/wall.png")) else ''}
<h2>Friction-law fits ({html.escape(norm)})</h2>{table_html(fit_header, fit_table)}
<p>All speeds' valid bins together (the reference study's fit), then each speed's alone; the pooled fit also in the other
stress norm, labelled. Files: <a href="fits/fits.json">fits/fits.json</a>, fits/rpmNN/fits.json.</p>
<h2>The continuum at each speed</h2><p>{html.escape(errors_note)}</p>{table_html(case_header, case_rows)}
<p>{html.escape('; '.join(skipped))}</p><p>compare at each speed: {links}</p>
<h2>Stages</h2>{table_html(["#", "seconds", "stage"], stage_rows)}<p>{html.escape(stage_note)}.</p>
</body></html>
"""
    md = f"""# rheodrum sweep

{head}

Figures: report/sweep/trends.png, report/sweep/jop_fit_by_speed.png; DEM figures report/dem/index.html;
compare at each speed: report/compare/rpmNN/compare.html.

## The DEM at each speed

{table_md(dem_header, dem_rows)}

{table_md(trend_header, trend_rows)}

## The drum wall (DEM)

{dem_wall.NOTE}

{table_md(dem_wall.HEADER, wall_rows) if wall_rows else "no wall measures in dem.h5"}

## Friction-law fits ({norm})

{table_md(fit_header, fit_table)}

## The continuum at each speed

{errors_note}

{table_md(case_header, case_rows)}

{'; '.join(skipped)}

## Stages

{table_md(["#", "seconds", "stage"], stage_rows)}

{stage_note}.
"""
    write_pages(((os.path.join(out, "report/index.html"), page), (os.path.join(out, "report.md"), md)))
    print(f"written: {out}/report/index.html, {out}/report.md, {out}/report/sweep/trends.png")


if __name__ == "__main__":
    main()
