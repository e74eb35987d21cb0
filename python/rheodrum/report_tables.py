"""What the report pages share: reading a study's files, formatting numbers, HTML and Markdown
tables, the stage stamps of ./Allrun, and writing a page whole (write, then rename)."""
import argparse
import glob
import html
import json
import os
import re


def page_arguments(doc):
    """The report pages' command line: OUT [--case DIR] [--mode M] [--started EPOCH]."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--case", default="")
    ap.add_argument("--mode", default="quick")
    ap.add_argument("--started", type=float, help="when this ./Allrun began (seconds since the epoch)")
    return ap.parse_args()


def read(path):
    """A file's text, or "" if it cannot be read."""
    try:
        with open(path, encoding="utf-8") as fh:
            return fh.read()
    except OSError:
        return ""


def fmt(v, spec=".3g"):
    return "—" if v is None else format(v, spec)


def stages(out):
    """./Allrun's completed stages under OUT: (number, seconds, title), in order."""
    rows = []
    for stamp in glob.glob(os.path.join(out, ".stages", "*.done")):
        parts = read(stamp).strip().split("\t")
        if len(parts) == 3:
            rows.append((int(parts[0]), int(parts[1]), parts[2]))
    return sorted(rows)


def table_html(header, rows):
    h = "".join(f"<th>{html.escape(c)}</th>" for c in header)
    b = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><tr>{h}</tr>{b}</table>"


def table_md(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c).replace("|", "/") for c in r) + " |" for r in rows]
    return "\n".join(lines)


def write_pages(pages):
    """Write each (path, text) whole: a reader never sees half a page."""
    for path, text in pages:
        with open(path + ".tmp", "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(path + ".tmp", path)


def surface_ratio(drum, wall_speed):
    """A drum measure set's (compare's metrics.json `drum`) surface velocity / ΩR, None if unmeasured."""
    v = drum.get("surface_velocity_m_s")
    return None if v is None else v / wall_speed


def layer_mm(drum):
    """Its flowing-layer thickness [mm], None if unmeasured."""
    v = drum.get("flowing_layer_thickness_m")
    return None if v is None else 1000 * v


def read_json(path):
    """A JSON file's content, or {} if it cannot be read."""
    return json.loads(read(path) or "{}")


def fit_rows(fits, other_norm=True):
    """The table of a fits.json (compare fit, as read): the fits in its stress norm, then
    (other_norm) in the other, labelled."""
    rows = []
    sets = [(fits.get("stress_norm_definition", "SPEC's"), fits.get("laws", {}))]
    if other_norm and "other_norm" in fits:
        sets.append((fits["other_norm"]["stress_norm_definition"], fits["other_norm"]["laws"]))
    for norm, laws in sets:
        for law, r in laws.items():
            label = f"{law} ({norm})"
            if "error" in r:
                rows.append([label, "not determined: " + r["error"], "", ""])
                continue
            params = ", ".join(f"{k} = {fmt(p['value'], '.4g')} ± {fmt(p['std_error'], '.2g')}" for k, p in r["parameters"].items())
            rows.append([label, params, fmt(r["rmse"], ".3g"), str(r["bins"])])
    return rows


def wall_film(drum):
    if not drum or drum.get("wall_granular_fraction") is None:
        return "—"
    return f"α {drum['wall_granular_fraction']:.2f}, {drum['wall_speed_over_wall']:.3f} × wall speed"


def continuum_rows(folder):
    """The continuum drums under FOLDER: name, steadiness (granularSteadiness), solver time, the air
    film at the wall (compare drum's wall cells under the bed: α and speed over the wall's), directory."""
    rows = []
    for d in sorted(glob.glob(os.path.join(folder, "*"))):
        name = os.path.basename(d)
        if d.endswith(".skipped"):
            rows.append([name[:-8], read(d).strip(), "", "", ""])
            continue
        log = read(os.path.join(d, "log.foamRun"))
        steady = re.search(r"granularSteadiness: steady at t = ([0-9.eE+-]+)", log)
        last_t = re.findall(r"^Time = ([0-9.eE+-]+)", log, flags=re.M)
        clock = re.findall(r"ExecutionTime = ([0-9.]+) s", log)
        # An unsteady run's last measured change over the steadiness window (granularSteadiness).
        change = re.findall(r"change over ([0-9.eE+-]+) s: ([0-9.eE+-]+) % \(energy\), ([0-9.eE+-]+) % \(centre\)", log)
        why = (f" (last change over {float(change[-1][0]):.2f} s: kinetic energy {float(change[-1][1]):.1f} %, "
               f"centre {float(change[-1][2]):.2f} % R)") if change else ""
        rows.append([name, f"steady at t = {float(steady.group(1)):.2f} s" if steady
                     else f"not steady by t = {float(last_t[-1]):.2f} s{why}" if last_t else "did not run",
                     f"{float(clock[-1]):.0f} s" if clock else "—", wall_film(read_json(os.path.join(d, "drum.json"))), d])
    return rows
