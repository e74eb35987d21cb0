"""Write an O-grid blockMeshDict for a 2-D drum (axis z, one cell thick, empty front and back).

    continuum/mesh/drum-blockmesh --radius R --cell-size H [--thickness T] [-o system/blockMeshDict]

Five blocks: a central square of half-width R/2 and four blocks between its sides and the
circle. The square's sides bulge outwards (arcs that leave each corner at 15 degrees to the
straight side), so that the three cells meeting at a corner have angles of 120 degrees instead
of 90 and 135: the straight square made the corner cells the most skewed of the mesh, and the
interface gave spurious air velocities there. The corners are where cells of three blocks
meet: by default the mesh is turned so that they lie at 0, 90, 180 and 270 degrees, away from
the free surface of a bed filled below the axis (a corner at 225 degrees, 3 mm under the quick
drum's surface, made its surface velocity 25 % too fast). The cell size H sets every count
(cases use H = d / cellsPerBead). Patches: drumWall
(the circle), frontAndBack (empty), or with --periodic back and front (cyclic), the drum's
periodic axis, --axial-cells cells over --thickness.
"""
import argparse
import math
import os

from rheodrum.drum_properties import power_of_two

CORNER_BULGE_DEG = 15.0  # angle between a square side's arc and its chord at the corners


def wall_grading(nr, layers):
    """The outer blocks' radial grading (from the wall inwards) and cell count: of the nr uniform
    cells, the wall's is split into `layers`, and each of the next cells into half as many as the
    one before (2 ... 1), so that sizes double from the wall's h/layers to h."""
    if layers == 1:
        return "1", nr
    bands, k = [], layers
    while k > 1 and len(bands) < nr - 1:
        bands.append((1, k))
        k //= 2
    bands.append((nr - len(bands), nr - len(bands)))  # the rest, uniform
    cells = sum(c for _, c in bands)
    return "(" + " ".join(f"({length / nr:.10g} {c / cells:.10g} 1)" for length, c in bands) + ")", cells


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--radius", type=float, required=True)
    ap.add_argument("--cell-size", type=float, required=True)
    ap.add_argument("--thickness", type=float, default=None, help="axial length; default: the cell size")
    ap.add_argument("--axial-cells", type=int, default=1, help="cells along the axis (default 1)")
    ap.add_argument("--periodic", action="store_true", help="periodic axis (cyclic front and back) instead of 2-D (empty)")
    ap.add_argument("--rotate", type=float, default=45.0,
                    help="turn the mesh about the axis by this many degrees; the square's corners lie "
                         "at 45 + ROTATE degrees (default: at 0, 90, 180 and 270, away from the free "
                         "surface of a bed filled below the axis)")
    ap.add_argument("--wall-layers", type=int, default=1,
                    help="split the wall's cell into this many layers (a power of 2), the next cells "
                         "halving in size towards it, so that no cell is more than twice its "
                         "neighbour (default 1: uniform)")
    ap.add_argument("-o", "--out", default="system/blockMeshDict")
    a = ap.parse_args()
    if not (a.radius > 0 and a.cell_size > 0 and a.cell_size < a.radius):
        ap.error("need 0 < --cell-size < --radius")
    if power_of_two(a.wall_layers):
        ap.error(f"--wall-layers {a.wall_layers}: must be {power_of_two(a.wall_layers)}")
    R, h = a.radius, a.cell_size
    t = a.thickness or h
    s = 0.5 * R                      # half-width of the central square
    c = R / math.sqrt(2.0)           # the circle at 45 degrees
    bulge = s * math.tan(math.radians(CORNER_BULGE_DEG) / 2)  # how far a side's midpoint bulges out
    n = max(2, round(2 * s / h))     # cells along a side of the square
    nr = max(2, round((R - s - bulge) / h))  # cells from the square to the circle (at the side midpoints)
    cr, sr = math.cos(math.radians(a.rotate)), math.sin(math.radians(a.rotate))
    turn = lambda x, y: (cr * x - sr * y, sr * x + cr * y)  # noqa: E731
    corners = [turn(x, y) for x, y in [(-s, -s), (s, -s), (s, s), (-s, s), (-c, -c), (c, -c), (c, c), (-c, c)]]
    verts = [(x, y, 0.0) for x, y in corners] + [(x, y, t) for x, y in corners]
    vtext = "\n".join(f"    ({x:.10g} {y:.10g} {z:.10g})  // {i}" for i, (x, y, z) in enumerate(verts))
    nz = a.axial_cells
    if nz < 1 or (nz > 1 and not a.periodic):
        ap.error("--axial-cells > 1 needs --periodic (a 2-D mesh has one cell along the axis)")
    radial, nr_cells = wall_grading(nr, a.wall_layers)
    blocks = [("0 1 2 3", n, n, "1"), ("4 5 1 0", n, nr_cells, radial), ("5 6 2 1", n, nr_cells, radial),
              ("6 7 3 2", n, nr_cells, radial), ("7 4 0 3", n, nr_cells, radial)]
    btext = []
    for b, nx, ny, grading in blocks:
        ids = [int(i) for i in b.split()]
        btext.append(f"    hex ({' '.join(map(str, ids + [i + 8 for i in ids]))}) ({nx} {ny} {nz}) simpleGrading (1 {grading} 1)")
    arcs = [(4, 5, (0, -R)), (5, 6, (R, 0)), (6, 7, (0, R)), (7, 4, (-R, 0))]
    sides = [(0, 1, (0, -s - bulge)), (1, 2, (s + bulge, 0)), (2, 3, (0, s + bulge)), (3, 0, (-s - bulge, 0))]
    etext = []
    for i, j, point in arcs + sides:
        x, y = turn(*point)
        for z, off in ((0.0, 0), (t, 8)):
            etext.append(f"    arc {i + off} {j + off} ({x:.10g} {y:.10g} {z:.10g})")
    wall = "\n".join(f"            ({i} {j} {j + 8} {i + 8})" for i, j, _ in arcs)
    back, front = [], []
    for b, *_ in blocks:
        ids = [int(i) for i in b.split()]
        back.append(f"            ({ids[0]} {ids[3]} {ids[2]} {ids[1]})")
        front.append(f"            ({ids[0] + 8} {ids[1] + 8} {ids[2] + 8} {ids[3] + 8})")
    if a.periodic:
        ends = f"""    back
    {{
        type cyclic;
        neighbourPatch front;
        faces
        (
{chr(10).join(back)}
        );
    }}
    front
    {{
        type cyclic;
        neighbourPatch back;
        faces
        (
{chr(10).join(front)}
        );
    }}"""
    else:
        ends = f"""    frontAndBack
    {{
        type empty;
        faces
        (
{chr(10).join(back + front)}
        );
    }}"""
    cells = (n * n + 4 * n * nr_cells) * nz
    text = f"""FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      blockMeshDict;
}}
// Generated by continuum/mesh/drum-blockmesh: R = {R:g} m, cell size {h:g} m, {cells} cells.

scale 1;

vertices
(
{vtext}
);

blocks
(
{chr(10).join(btext)}
);

edges
(
{chr(10).join(etext)}
);

boundary
(
    drumWall
    {{
        type wall;
        faces
        (
{wall}
        );
    }}
{ends}
);
"""
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out + ".tmp", "w") as f:
        f.write(text)
    os.replace(a.out + ".tmp", a.out)
    print(f"{a.out}: {cells} cells")


if __name__ == "__main__":
    main()
