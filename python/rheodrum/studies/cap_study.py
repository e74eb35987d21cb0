"""Does the viscosity cap decide the drum? A drum case run at several caps nuMax (each 10x the
last, say), to steady state (or the case's revolutions): the drum-scale measures and how much they
change from one cap to the next, the rms difference of the mean flow, and where the cap is active
(the fraction of the bins of compare's regions — rising bed, creeping zone, flowing layer — that are
regularised, muIRegularised).

    continuum/studies/cap-study CASE_DIR OUT_DIR [--caps 1000,10000] [--law JopMuI]
        [--coefficients FILE|literature] [--set key=value ...] [--times 4] [--jobs 2]

Results: OUT_DIR/cap.md and cap.json.
"""
import argparse
import concurrent.futures
import json
import os
import sys

from rheodrum.drumstudy import bin_fields, l2_difference, prepare, run_one
from rheodrum.foam_case import entry


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--caps", default="1000,10000")
    ap.add_argument("--law", default="JopMuI")
    ap.add_argument("--coefficients", default="")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--times", type=int, default=4)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    props = os.path.join(a.case, "constant/drumProperties")
    if not os.path.isfile(props):
        sys.exit(f"cap-study: {a.case}: no constant/drumProperties (not a drum case)")
    level = entry(props, "cellsPerBead")
    level = next((s.split("=", 1)[1] for s in a.set if s.startswith("cellsPerBead=")), level)
    os.makedirs(a.out, exist_ok=True)
    jobs = []
    for cap in a.caps.split(","):
        work = os.path.abspath(os.path.join(a.out, f"{a.law}-nuMax{cap}"))
        prepare(a.case, work, a.law, level, a.coefficients, a.set + [f"nuMax={cap}"])
        jobs.append(dict(law=a.law, cells_per_bead=float(level), nu_max=float(cap), dir=work))
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        list(pool.map(run_one, jobs))
    fields = []
    for j in jobs:
        f = bin_fields(j["dir"], a.times)
        fields.append(f)
        z = f["regions"]
        j["regularised_fraction"] = {k: (float((f["regularised"][m] > 0.5).mean()) if m.any() else None) for k, m in z.items()}
        j["zone_bins"] = {k: int(m.sum()) for k, m in z.items()}
    rows = ["| nuMax [m²/s] | steady at [s] | angle [°] | u_surf/ΩR | layer [mm] | Δangle [°] | Δu_surf [%] | Δlayer [%] | "
            "rms Δu/ΩR | capped: rising bed | capped: creeping zone | capped: flowing layer |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    f = lambda v, s=".3g": "—" if v is None else format(v, s)  # noqa: E731
    for k, j in enumerate(jobs):
        d = {}
        if k > 0:
            p = jobs[k - 1]
            if None not in (j.get("angle_deg"), p.get("angle_deg")):
                d["angle"] = j["angle_deg"] - p["angle_deg"]
            for key, name in (("surface_velocity_over_wall", "us"), ("layer_mm", "layer")):
                if j.get(key) and p.get(key):
                    d[name] = 100 * (j[key] / p[key] - 1)
            d["l2"] = l2_difference(fields[k - 1], fields[k])
            j["change_from_previous"] = d
        r = j["regularised_fraction"]
        rows.append(f"| {j['nu_max']:g} | {f(j.get('steady_at'), '.2f') if j.get('steady_at') else 'not steady (ΔKE %s %%)' % f(j.get('last_energy_change_pct'), '.2g')} | "
                    f"{f(j.get('angle_deg'), '.1f')} | {f(j.get('surface_velocity_over_wall'), '.3f')} | {f(j.get('layer_mm'), '.1f')} | "
                    f"{f(d.get('angle'), '+.2f')} | {f(d.get('us'), '+.1f')} | {f(d.get('layer'), '+.1f')} | {f(d.get('l2'), '.3f')} | "
                    f"{f(r['rising bed'], '.2f')} | {f(r['creeping zone'], '.2f')} | {f(r['flowing layer'], '.2f')} |")
    head = (f"Cap study of {a.case}, {a.law}, cellsPerBead {level} ({', '.join(a.set) or 'case settings'}); "
            f"means over the last {a.times} writes; capped: fraction of the zone's bins where the cap acts\n\n")
    open(os.path.join(a.out, "cap.md"), "w", encoding="utf-8").write(head + "\n".join(rows) + "\n")
    json.dump(jobs, open(os.path.join(a.out, "cap.json"), "w"), indent=1)
    print(head + "\n".join(rows))


if __name__ == "__main__":
    main()
