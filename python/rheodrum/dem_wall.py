"""The DEM's drum wall (dem.h5's RUN/wall, docs/homogenisation.md "Layout"): per run, the bead-wall
contacts per sector, and the whole wall's summary that the DEM figures' page and the report show."""
import math
import os

import h5py
import numpy as np

HEADER = ["speed", "wall contacts per snapshot", "contact-point slip / ΩR", "centre slip / ΩR", "sliding fraction",
          "μ_w,eff range (sectors)"]
NOTE = ("Bead–wall contacts per sector of the wall (dem.h5's RUN/wall): contact-weighted means over the whole wall, "
        "and the range over the sectors of the mobilised friction μ_w,eff = τ_w/σ_w (sectors with a contact per "
        "snapshot or more). Slip is along the wall's motion (< 0: the beads lag the wall); centre slip is against "
        "solid rotation, Ω(R − a).")


def read_wall(group):
    """A run group's wall measures (arrays per sector) and its μ_c; None if it has none."""
    if "wall" not in group:
        return None
    w = {k: group["wall"][k][:].ravel() for k in group["wall"]}
    w["friction_coefficient"] = float(group["wall"].attrs["wall_friction"])
    return w


def read_walls(path):
    """[(rpm, omega, drum radius, wall)] of every run of dem.h5 that has a wall group, slowest first."""
    out = []
    with h5py.File(path, "r") as f:
        radius = float(f["grid"].attrs["drum_radius"])
        for name, g in f.items():
            wall = None if name == "grid" else read_wall(g)
            if wall is not None:
                out.append((float(g.attrs["rpm"]), float(g.attrs["omega"]), radius, wall))
    return sorted(out, key=lambda r: r[0])


def summary(w):
    """The whole wall's contact-weighted means, and the range of μ_w,eff over well-sampled sectors."""
    n = np.nan_to_num(w["contacts"])
    total = n.sum()

    def mean(key):
        return float(np.nansum(w[key] * n) / total) if total > 0 else math.nan
    mu = w["friction"][(n >= 1) & np.isfinite(w["friction"])]
    return {"contacts": float(total), "contact_slip": mean("contact_slip"), "centre_slip": mean("centre_slip"),
            "sliding_fraction": mean("sliding_fraction"),
            "friction_range": (float(mu.min()), float(mu.max())) if mu.size else (math.nan, math.nan)}


def summary_row(rpm, omega, radius, w):
    """One row of HEADER."""
    s, speed = summary(w), abs(omega) * radius

    def slip(v):
        return format(v / speed, ".3f") if speed > 0 else f"{v:.3g} m/s"
    lo, hi = s["friction_range"]
    return [f"{rpm:g} rpm", f"{s['contacts']:.0f}", slip(s["contact_slip"]), slip(s["centre_slip"]),
            f"{s['sliding_fraction']:.3f}", f"{lo:.3f} to {hi:.3f}"]


def summary_rows(path):
    """HEADER's rows of every run of dem.h5 with a wall group; none if the file is not there."""
    return [summary_row(*w) for w in read_walls(path)] if os.path.exists(path) else []
