"""The study's front page: OUT/report/index.html and OUT/report.md, from what ./Allrun's stages
wrote under OUT (stage stamps, the DEM log, fits.json, the continuum logs, compare's metrics.json).

    scripts/report-index OUT [--case DIR] [--mode quick|paper|case|reduced]
"""
import glob
import html
import os
import re
import time

from rheodrum import dem_wall
from rheodrum.continuum_levels import describe, read as read_levels
from rheodrum.report_tables import (continuum_rows, page_arguments, fit_rows, fmt, layer_mm, read, read_json, stages,
                                    surface_ratio, table_html, table_md, write_pages)


def mesh_series_rows(metrics, levels=None):
    """Per drum given on two meshes (./Allrun runs each at its level and one coarser): the finer mesh's
    drum measures ± their GCI, whether the case's measured table calls that level converged, and the
    bins where the continuum differs from the DEM by more than both the mesh band and the DEM's
    statistical error (significant / compared), by class and region."""
    rows = []
    vw = metrics.get("dem", {}).get("wall_speed_m_s")
    for sr in metrics.get("mesh_series", []):
        m, v = sr["measures"], sr["velocity"]

        def band(name, scale, spec):
            u = m[name]
            return "—" if u["fine"] is None or u["gci"] is None else f"{format(u['fine'] * scale, spec)} ± {format(u['gci'] * scale, spec)}"

        def counts(group, key):
            c = v[group].get(key)
            return f"{c['significant']}/{c['compared']}" if c else "—"
        rows.append([sr["cases"][0], " / ".join(f"{c:g}" for c in sr["cells_per_bead"]),
                     describe(levels or {}, sr["cases"][0], max(sr["cells_per_bead"])),
                     band("angle_deg", 1, ".1f"), band("surface_velocity", 1 / vw if vw else 1, ".2f"),
                     band("layer_thickness", 1000, ".1f"), counts("by_class", "all"),
                     counts("by_class", "wellposed"), counts("by_class", "illposed_unregularised"),
                     counts("by_class", "regularised"), counts("by_region", "flowing"), counts("by_region", "rising"),
                     counts("by_region", "creeping")])
    note = ("Each drum on its mesh and one twice as coarse: Roache's grid convergence index with two levels (order 1 "
            "assumed, safety factor 3; SPEC §7). A bin's continuum–DEM difference counts as significant only where "
            "|U − v| exceeds both its GCI and the DEM's statistical error |v_err| (significant / compared bins). "
            + "; ".join(metrics.get("mesh_notes", [])))
    if levels:
        note += (" Converged at this level: by the case's measured convergence table (" + levels.get("made_by", "")
                 + "): angle, surface velocity and layer within " + ", ".join(f"{t:g}" for t in levels["tolerances"])
                 + " (°, %, %) of the next finer level; the changes are that table's, on its own DEM run and fit.")
    return rows, note


def growth_rows(out):
    """The growth map's summary (report/growth/growth.json): per stencil and class of the bed."""
    doc = read_json(os.path.join(out, "report/growth/growth.json"))
    rows = []
    for stencil, res in doc.get("stencils", {}).items():
        for cls, t in res["classes"].items():
            dem = (f"{t['dem_coherent']} of {t['dem_bins']}; {t['dem_coherent_where_grew']} of {t['dem_seen_where_grew']}"
                   if "dem_bins" in t else "no DEM data")
            rows.append([stencil, f"{res['dt']:.3g} s × {res['steps']}", cls, str(t["bins"]),
                         f"{t['grew']} ({100.0 * t['grew'] / t['bins']:.0f} %)",
                         f"{t['predicted_to_grow']}; {t['predicted_to_grow_unbounded']}", str(t["agree"]),
                         f"{fmt(t['median_measured'])}", f"{fmt(t['median_predicted'])}; {fmt(t['median_predicted_unbounded'])}",
                         dem])
    note = ""
    if doc:
        note = (f"{doc['law']} ({doc['coefficients']}), cellsPerBead {doc['cellsPerBead']}, from t = {doc['start']} s: "
                f"twin runs at a fixed step that resolves growth where the law is ill-posed, one with noise of "
                f"{doc['noise']:g} m/s in the bed; per 2.5 d bin the growth rate of the twins' cell-scale difference, "
                f"beside the predicted rate of the fastest wave in a box as wide as the ill-posed region and in one of "
                f"{doc['box_cells']} cells (an unbounded region). A short window here (docs/stability.md has the long "
                f"ones and the finer levels).")
    return rows, note


def main():
    a = page_arguments(__doc__)
    out = a.out
    wall_rows = dem_wall.summary_rows(os.path.join(out, "dem.h5"))
    log = read(os.path.join(out, "dem/log.txt")) or "\n".join(read(p) for p in sorted(glob.glob(os.path.join(out, "dem/rpm*/log.txt"))))
    beads = re.search(r"(\d+) beads", log)
    rates = re.findall(r"([0-9.e+]+) particle-steps/s$", log, flags=re.M)
    fits = read_json(os.path.join(out, "report/fits/fits.json"))
    fit_table = fit_rows(fits)
    metrics = read_json(os.path.join(out, "report/compare/metrics.json"))
    drum_rows, finding_rows, region_rows = [], [], []
    if metrics:
        vw = metrics["dem"]["wall_speed_m_s"]

        def drum(label, d):
            return [label, fmt(d["angle_of_repose_deg"], ".1f"),
                    fmt(surface_ratio(d, vw), ".2f"), fmt(layer_mm(d), ".1f")]
        drum_rows.append(drum(f"DEM {metrics['dem']['run']}", metrics["dem"]["drum"]))
        for c in metrics["cases"]:
            drum_rows.append(drum(c["name"], c["drum"]))
            wp = c["velocity_error_by_wellposedness"]["on_dem_I"]
            cp = c["error_rise_below_I"]
            own = c["illposed_fraction"].get(c["law"], {})
            region_rows.append([c["name"]] + [f"{fmt(c['velocity_error'][r]['median'])} ({c['velocity_error'][r]['n']})"
                                              for r in ("flowing", "rising", "creeping")])
            finding_rows.append([c["name"], fmt(c["velocity_error"]["bed"]["median"])]
                                + [f"{fmt(wp[k]['median'])} ({wp[k]['n']})" for k in ("wellposed", "illposed_unregularised", "regularised")]
                                + [f"{fmt(cp['I_star'])} [{fmt(cp['I_star_16'])}, {fmt(cp['I_star_84'])}]" if cp["I_star"] else "no rise",
                                   fmt(own.get("dem_bed") and 100 * own["dem_bed"], ".0f") + " %"])
    levels = read_levels(os.path.join(a.case, "continuum-levels.json")) if a.case else {}
    mesh_rows, mesh_note = mesh_series_rows(metrics, levels)
    stage_rows = [[n, t, title] for n, t, title in stages(out)]
    total = sum(t for _, t, _ in stages(out))
    # Stage times overlap (the stability map beside the OpenFOAM build, the continuum drums one
    # per core), so the sum is CPU-side bookkeeping; the wall time is this invocation's.
    stage_note = f"sum of stage times {total} s (this and earlier invocations; some stages run side by side)"
    if a.started:
        stage_note += f"; this ./Allrun took {round(time.time() - a.started)} s from start to report"
    cont = continuum_rows(os.path.join(out, "continuum"))
    steady_note = ("Steady: the bed's kinetic energy and centre of mass each change by less than 1 % (of itself, "
                   "of R) over half a revolution (granularSteadiness). A drum not steady by its revolutions oscillates "
                   "at that level rather than settling late: on this case twice the revolutions did not settle the "
                   "log-linear drum at cellsPerBead 1 nor the Jop and log-linear ones at 0.5, while Jop's is steady "
                   "at cellsPerBead 2 (docs/continuum.md, \"The quick study's level\"); its measures are means over its "
                   "last writes and carry that oscillation. The wall cells under the bed fill with air carried in where the surface "
                   "meets the descending wall (a cell-thick film, α < 1, growing with time), a numerical artefact on which the bed "
                   "can slip (the table's speed below 1); where it slips most the drums tend to be unsteady, not always. "
                   "Giving those cells the bed's viscosity (interfaceViscosity granular) makes every drum steady at "
                   "cellsPerBead 1 but converges none at a coarser level, and costs the literature Jop drum its "
                   "converged level 1, so the mixture's viscosity stays (docs/continuum.md, \"The air film at the wall\").")
    generated = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    case = a.case or "?"
    steadiness = re.findall(r"steadiness: (spin-up .*?snapshots taken steady)", log)
    engine = "LAMMPS" if re.search(r"run in \S+ on LAMMPS", log) else "rheodrum's engine"
    head = (f"rheodrum study of {case} ({a.mode} protocol): {beads.group(1) if beads else '?'} beads, "
            f"DEM on {engine} at {rates[-1] if rates else '?'} particle-steps/s"
            + (f"; DEM steadiness: {'; '.join(steadiness)}" if steadiness else "") + f"; generated {generated}")
    fit_header = ["law", "coefficients ± standard error", "rmse", "bins"]
    drum_header = ["flow", "angle of repose [°]", "surface velocity / ΩR", "flowing layer [mm]"]
    finding_header = ["continuum case", "median error (bed)", "well-posed bins", "ill-posed, unregularised bins", "regularised bins",
                      "error rises below I", "DEM bed ill-posed for its law"]
    region_header = ["continuum case", "flowing layer", "rising bed", "creeping zone"]
    cont_header = ["continuum case", "steadiness", "solver time", "wall cells under the bed (air film)", "directory"]
    stage_header = ["#", "seconds", "stage"]
    mesh_header = ["drum (finer mesh)", "cellsPerBead", "converged at this level (measured)", "angle [°] ± GCI", "surface v / ΩR ± GCI", "layer [mm] ± GCI",
                   "significant: all bins", "well-posed", "ill-posed, unregularised", "regularised", "flowing layer",
                   "rising bed", "creeping zone"]
    growth, growth_note = growth_rows(out)
    growth_header = ["stencil", "step", "class", "bed bins", "grew", "predicted to grow (region; unbounded)", "agree",
                     "median measured [1/s]", "median predicted (region; unbounded) [1/s]",
                     "DEM coherent (all; where the continuum grew)"]
    growth_dem = ("DEM coherent: the bin's velocity rms in time exceeds what its beads moving independently give "
                  "by more than twice its error (dem.h5 v_fluct, v_fluct_noise).")
    key = "report/compare/centre_line_profiles.png"
    page = f"""<!doctype html><html><head><meta charset="utf-8"><title>rheodrum report</title>
<style>body{{font-family:sans-serif;max-width:1100px;margin:auto}} table{{border-collapse:collapse;margin:1em 0}}
td,th{{border:1px solid #bbb;padding:3px 8px;font-size:90%}} img{{max-width:100%}}</style></head><body>
<h1>rheodrum: DEM drum against the continuum μ(I) drum</h1><p>{html.escape(head)}</p>
<h2>Drum-scale measures</h2>{table_html(drum_header, drum_rows)}
{'<img src="compare/centre_line_profiles.png">' if os.path.exists(os.path.join(out, key)) else ''}
<h2>Mesh uncertainty: which differences are the rheology's</h2>
<p>{html.escape(mesh_note)}</p>{table_html(mesh_header, mesh_rows) if mesh_rows else "<p>no drum on two meshes</p>"}
<h2>Where the continuum departs from the DEM</h2>
<p>Median |U − v| / ΩR on the DEM's bins (number of bins): well-posed and ill-posed by the sign of C(I) of each
case's law on the DEM's I where the continuum is unregularised; regularised: bins with capped (or minimum-strain-rate)
material, Newtonian there, so neither. Full comparison: <a href="compare/compare.html">compare/compare.html</a>.</p>
{table_html(finding_header, finding_rows)}
<p>By region of the DEM's flow (median |U − v| / ΩR, bins): the rising bed moves with the drum, the
flowing layer down the slope, the creeping zone is the rest (slow, against the drum's rotation).</p>
{table_html(region_header, region_rows)}
<h2>Growth rates of the linearised equations (Jop law)</h2>
<p>{html.escape(read(os.path.join(out, "report/stability/summary.txt")))}</p>
{'<img src="stability/stability_map.png">' if os.path.exists(os.path.join(out, "report/stability/stability_map.png")) else ''}
<h2>Does the ill-posed bed grow? The continuum's growth map</h2>
<p>{html.escape(growth_note or "not run")}</p>{table_html(growth_header, growth) if growth else ""}
<p>{html.escape(growth_dem) if growth else ""}</p>
{'<img src="growth/growth_map.png">' if os.path.exists(os.path.join(out, "report/growth/growth_map.png")) else ''}
<h2>The drum wall (DEM)</h2><p>{html.escape(dem_wall.NOTE)}</p>{table_html(dem_wall.HEADER, wall_rows) if wall_rows else "<p>no wall measures in dem.h5</p>"}
{'<img src="dem/wall.png">' if os.path.exists(os.path.join(out, "report/dem/wall.png")) else ''}
<h2>Friction-law fits to the DEM</h2>{table_html(fit_header, fit_table)}
<p>DEM figures (maps, μ(I), φ(I), coaxiality): <a href="dem/index.html">dem/index.html</a>; fits:
<a href="fits/fits.json">fits.json</a>, OpenFOAM fragment <a href="fits/muIFits">muIFits</a>.</p>
<h2>Continuum runs</h2>{table_html(cont_header, cont)}<p>{html.escape(steady_note)}</p>
<h2>Stages</h2>{table_html(stage_header, stage_rows)}<p>{html.escape(stage_note)}.</p>
</body></html>
"""
    md = f"""# rheodrum report

{head}

Front page with figures: report/index.html; the comparison: report/compare/compare.html.

## Drum-scale measures

{table_md(drum_header, drum_rows)}

## Mesh uncertainty: which differences are the rheology's

{mesh_note}

{table_md(mesh_header, mesh_rows) if mesh_rows else "no drum on two meshes"}

## Where the continuum departs from the DEM (|U − v| / ΩR)

{table_md(finding_header, finding_rows)}

By region of the DEM's flow (median |U − v| / ΩR, bins):

{table_md(region_header, region_rows)}

## Does the ill-posed bed grow? (report/growth)

{growth_note or "not run"}

{table_md(growth_header, growth) if growth else ""}

{growth_dem if growth else ""}

## The drum wall (DEM)

{dem_wall.NOTE}

{table_md(dem_wall.HEADER, wall_rows) if wall_rows else "no wall measures in dem.h5"}

## Friction-law fits (compare fit, {fits.get('bins', '?')} valid bins)

{table_md(fit_header, fit_table)}

## Continuum runs

{table_md(cont_header, cont)}

{steady_note}

## Stages

{table_md(stage_header, stage_rows)}

{stage_note}.
"""
    write_pages(((os.path.join(out, "report/index.html"), page), (os.path.join(out, "report.md"), md)))
    print(f"written: {out}/report/index.html, {out}/report.md")


if __name__ == "__main__":
    main()
