"""Which non-local amplitude A fits the DEM's creeping zone (issue 19): the drum with the
non-local fluidity (nonlocalFluidity: muS, mu2, I0 of the coefficient file's nonlocalFluidityCoeffs,
the Jop fit's in `compare fit`'s muIFits) at each A, beside the local Jop law on the same
coefficients, all on the DEM's bins through `compare`. Per run: the angle of repose, the surface
velocity and the flowing layer, the median velocity error per region, the solver time per
revolution; the best A is the one with the smallest median error in the creeping zone.

    continuum/studies/nonlocal-A-study CASE_DIR DEM_H5 OUT_DIR [--A 0.2,0.35,0.48,0.7,1.0]
        [--coefficients FILE|literature] [--set key=value ...] [--jobs 2]

Results: OUT_DIR/nonlocal-A.md, nonlocal-A.json, nonlocal-A.png and compare/ (compare's report of
all the runs, with the centre-line profiles).
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys

from rheodrum import ROOT
from rheodrum.drumstudy import prepare, run_one
from rheodrum.coefficients import with_coefficient
from rheodrum.foam_case import entry

NGF = "nonlocalFluidity"


def mm(metres):
    return None if metres is None else 1e3 * metres


def coefficient_file(source, A, path):
    """The coefficient file with A set in nonlocalFluidityCoeffs (written to path)."""
    try:
        text = with_coefficient(source, NGF, "A", A)
    except KeyError:
        sys.exit(f"nonlocal-A-study: {source} has no {NGF}Coeffs with an A (compare fit writes it with the Jop fit)")
    with open(path, "w") as f:
        f.write(text)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("dem_h5")
    ap.add_argument("out")
    ap.add_argument("--A", default="0.2,0.35,0.48,0.7,1.0", help="non-local amplitudes, comma-separated")
    ap.add_argument("--coefficients", default="literature", help="coefficient file (muIFits) or literature")
    ap.add_argument("--set", action="append", default=[], help="drumProperties key=value for every run")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    try:
        amplitudes = [float(x) for x in a.A.split(",")]
    except ValueError:
        sys.exit(f"nonlocal-A-study: --A '{a.A}': comma-separated numbers >= 0 expected")
    if not amplitudes or any(x < 0 for x in amplitudes):
        sys.exit(f"nonlocal-A-study: --A '{a.A}': amplitudes must be >= 0")
    for f in (a.case, a.dem_h5):
        if not os.path.exists(f):
            sys.exit(f"nonlocal-A-study: {f} not found")
    source = os.path.join(ROOT, "cases/common/continuum/constant/muILiterature") if a.coefficients == "literature" \
        else a.coefficients
    os.makedirs(a.out, exist_ok=True)
    level = next((s.split("=", 1)[1] for s in a.set if s.startswith("cellsPerBead=")), None) \
        or entry(os.path.join(a.case, "constant/drumProperties"), "cellsPerBead", "0.5")
    jobs = [dict(name="JopMuI", A=None, law="JopMuI", coefficients=os.path.abspath(source))]
    for A in amplitudes:
        jobs.append(dict(name=f"{NGF}-A{A:g}", A=A, law=NGF,
                         coefficients=coefficient_file(source, A, os.path.join(os.path.abspath(a.out), f"coefficients-A{A:g}"))))
    for j in jobs:
        j["dir"] = os.path.join(os.path.abspath(a.out), "runs", j["name"])
        prepare(a.case, j["dir"], j["law"], level, j["coefficients"], a.set)
    print(f"nonlocal-A-study: {len(jobs)} drums ({a.case}, cellsPerBead {level}), {a.jobs} at a time", flush=True)
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for j in pool.map(run_one, jobs):
            print(f"  {j['name']}: rc {j['rc']}, {j['wall_s']} s", flush=True)
    failed = [j["name"] for j in jobs if j["rc"] != 0]
    if failed:
        sys.exit(f"nonlocal-A-study: runs failed: {', '.join(failed)} (their allrun.out under {a.out}/runs)")
    cmp_dir = os.path.join(a.out, "compare")
    subprocess.run([os.path.join(ROOT, "build/compare/compare"), a.dem_h5, *[j["dir"] for j in jobs], "-o", cmp_dir],
                   check=True, stdout=subprocess.DEVNULL)
    metrics = json.load(open(os.path.join(cmp_dir, "metrics.json")))
    by_dir = {os.path.realpath(c["case"]): c for c in metrics["cases"]}
    omega_r = metrics["dem"]["wall_speed_m_s"]
    rows = []
    for j in jobs:
        c = by_dir[os.path.realpath(j["dir"])]
        err = c["velocity_error"]
        rows.append(dict(name=j["name"], A=j["A"], angle_deg=c["drum"]["angle_of_repose_deg"],
                         surface_velocity_over_wall=c["drum"]["surface_velocity_m_s"] / omega_r,
                         layer_mm=mm(c["drum"]["flowing_layer_thickness_m"]),
                         error={r: err[r]["median"] for r in ("bed", "flowing", "rising", "creeping") if r in err},
                         solver_s=j.get("solver_s"), end_time_s=j.get("end_time"), steady_at_s=j.get("steady_at")))
    dem = metrics["dem"]["drum"]
    nonlocal_rows = [r for r in rows if r["A"] is not None]
    scored = [r for r in nonlocal_rows if r["error"].get("creeping") is not None]
    best = min(scored, key=lambda r: r["error"]["creeping"]) if scored else None
    result = dict(case=a.case, dem=a.dem_h5, coefficients=source, cells_per_bead=level,
                  dem_drum=dict(angle_deg=dem["angle_of_repose_deg"], surface_velocity_over_wall=dem["surface_velocity_m_s"] / omega_r,
                                layer_mm=mm(dem["flowing_layer_thickness_m"])),
                  runs=rows, best_A=best["A"] if best else None)
    json.dump(result, open(os.path.join(a.out, "nonlocal-A.json"), "w"), indent=1)
    fmt = lambda v, f: "—" if v is None else format(v, f)  # noqa: E731
    lines = [f"# The non-local amplitude A against the DEM's creeping zone ({os.path.basename(os.path.normpath(a.case))})", "",
             f"Coefficients: {source}; mesh cellsPerBead {level}. Errors: median |U − v|/ΩR on the DEM's bins per region "
             "(compare's regions: rising bed, flowing layer, creeping zone).", "",
             "| run | A | angle | surface velocity / ΩR | flowing layer [mm] | bed | flowing | rising | creeping | steady at [s] | solver [s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|",
             f"| DEM | | {fmt(result['dem_drum']['angle_deg'], '.1f')}° | {fmt(result['dem_drum']['surface_velocity_over_wall'], '.2f')} | "
             f"{fmt(result['dem_drum']['layer_mm'], '.1f')} | | | | | | |"]
    for r in rows:
        e = r["error"]
        lines.append(f"| {r['name']} | {fmt(r['A'], 'g')} | {fmt(r['angle_deg'], '.1f')}° | {fmt(r['surface_velocity_over_wall'], '.2f')} | "
                     f"{fmt(r['layer_mm'], '.1f')} | {fmt(e.get('bed'), '.3f')} | {fmt(e.get('flowing'), '.3f')} | "
                     f"{fmt(e.get('rising'), '.3f')} | {fmt(e.get('creeping'), '.3f')} | "
                     f"{fmt(r['steady_at_s'], '.2f') if r['steady_at_s'] else 'not by ' + fmt(r['end_time_s'], '.2f')} | "
                     f"{fmt(r['solver_s'], '.0f')} |")
    if best:
        jop = rows[0]["error"].get("creeping")
        lines += ["", f"Best A for the creeping zone: **{best['A']:g}** (median error {best['error']['creeping']:.3f}; "
                      f"local Jop on the same coefficients {fmt(jop, '.3f')})."]
    else:
        lines += ["", "No bins of the DEM's creeping zone were compared: no best A."]
    open(os.path.join(a.out, "nonlocal-A.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        for region, style in (("creeping", "o-"), ("flowing", "s-"), ("bed", "^-")):
            pts = [(r["A"], r["error"][region]) for r in nonlocal_rows if r["error"].get(region) is not None]
            if pts:
                line, = ax.plot(*zip(*pts), style, label=f"NGF, {region}")
                if rows[0]["error"].get(region) is not None:
                    ax.axhline(rows[0]["error"][region], color=line.get_color(), ls=":", label=f"local Jop, {region}")
        ax.set_xlabel("non-local amplitude A")
        ax.set_ylabel("median |U − v| / ΩR")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "nonlocal-A.png"), dpi=120)
    except ImportError:
        print("nonlocal-A-study: matplotlib missing, no figure", file=sys.stderr)


if __name__ == "__main__":
    main()
