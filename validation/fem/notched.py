#!/usr/bin/python3
"""FEM reference of the notched bar (examples/notched_bar/in.notched_bar): 2d plane strain,
elastic-plastic (von Mises, linear hardening), CalculiX (ccx) on a gmsh mesh.

Two bodies. The lattice bar: the union of the hexagonal cells of the bar's free elements, i.e.
those neither in the frozen left grip nor in the right grip that the load moves: its notches
are the staircase the lattice cuts, not the nominal semicircles. The conforming bar
(in.notched_bar -var packing conforming, notched_conforming.geo): the lattice bar's outline with
round notches of radius 3 d centred on its edges, between the faces of its grips (half a layer
before the lines of the first free columns). The grips are rigid in MCA, and every element is
displaced by U x / L at each load step (displace_atoms): the body's edges shared with a grip
get ux = U x / L, uy = 0. U grows to 0.12 mm in 30 equal increments (as in.notched_bar); the
load is the x reaction on the left edges per unit thickness.
  notched.py all RUNS   meshes (gmsh), runs ccx, writes RUNS/notched_h*/load.txt (lattice bar;
                        its element positions come from RUNS/notched_mca/bar_01.dump, its first
                        load step) and RUNS/notched_conforming_h*/load.txt
Lengths in m."""
import math
import os
import subprocess
import sys
import numpy as np

D = 1.0e-3
E, NU, YIELD, HARDENING = 2.0e11, 0.3, 3.0e8, 2.0e9
U_END, STEPS = 1.2e-4, 30
MESH_SIZES = (1.0, 0.5, 0.25)    # gmsh's largest element size, in d
S3 = math.sqrt(3.0)


def elements(dump):
    """Lattice sites (x, y) of the elements in a dump of the run (id x y ...): its positions
    moved by less than 1% of d, so they snap back onto the hexagonal lattice."""
    rows = np.loadtxt(dump, skiprows=9)
    xs = np.round(rows[:, 1] / (0.5 * D)) * 0.5 * D
    ys = np.round(rows[:, 2] / (0.5 * S3 * D)) * 0.5 * S3 * D
    return xs, ys


def vertex_key(x, y):
    """Hexagon vertices lie on the grid x = i d/2, y = j d/(2 sqrt3)."""
    return (int(round(2 * x / D)), int(round(2 * S3 * y / D)))


def hexagon(x, y):
    """Keys of the 6 vertices of the cell at (x, y), counter-clockwise: the neighbours are at 0,
    60, ... degrees, so the vertices at 30, 90, ... at distance d/sqrt3."""
    r = D / S3
    return [vertex_key(x + r * math.cos(math.radians(30 + 60 * k)),
                       y + r * math.sin(math.radians(30 + 60 * k))) for k in range(6)]


def key_point(k):
    return (0.5 * D * k[0], D / (2 * S3) * k[1])


def body(dump):
    """The counter-clockwise outline of the free elements' cells, as keys, with each edge's
    kind: 0 free, 1 shared with the left grip, 2 with the right one; and the bar length."""
    xs, ys = elements(dump)
    L = xs.max()
    kind = np.where(xs <= 1.1 * D, 1, np.where(xs >= L - 1.1 * D, 2, 0))
    grip_edges, count = {}, {}
    for x, y, k in zip(xs, ys, kind):
        h = hexagon(x, y)
        for e in range(6):
            a, b = h[e], h[(e + 1) % 6]
            if k:
                grip_edges[frozenset((a, b))] = k
            else:
                count[(a, b)] = count.get((a, b), 0) + 1
    # an edge of two free cells appears once in each direction: the outline is what is left
    outline = {a: b for (a, b) in count if (b, a) not in count}
    start = next(iter(outline))
    loop, a = [start], outline[start]
    while a != start:
        loop.append(a)
        a = outline[a]
    if len(loop) != len(outline):
        raise SystemExit("notched.py: the free cells do not form one body")
    kinds = [grip_edges.get(frozenset((loop[i], loop[(i + 1) % len(loop)])), 0)
             for i in range(len(loop))]
    return loop, kinds, L, len(xs), int((kind == 0).sum())


def conforming_body():
    """The conforming bar's free part, counter-clockwise points with each edge's kind (as
    body()), and L (the largest x of the element centres): the notches as polygons of 2 degree
    chords (their sag, 5e-4 d, is far below the meshes' size)."""
    h = S3 / 4 * D
    x0, x1, y0, y1 = -0.5 * D, 60.5 * D, -h, 19 * S3 / 2 * D + h
    left, right = x0 + S3 * D, x1 - S3 * D
    R, xn = 3 * D, 30 * D
    arc = [math.radians(180 - 2 * k) for k in range(91)]
    pts = [(left, y0)] + [(xn + R * math.cos(t), y0 + R * math.sin(t)) for t in arc]
    pts += [(right, y0), (right, y1)]
    pts += [(xn + R * math.cos(t), y1 - R * math.sin(t)) for t in reversed(arc)]
    pts += [(left, y1)]
    kinds = [0] * len(pts)
    kinds[len(arc) + 1] = 2       # (right, y0) -> (right, y1)
    kinds[-1] = 1                 # (left, y1) -> (left, y0)
    return pts, kinds, x1 - h


def write_geo(path, pts, kinds, h):
    n = len(pts)
    with open(path, "w") as f:
        for i, (x, y) in enumerate(pts):
            f.write(f"Point({i + 1}) = {{{x!r}, {y!r}, 0}};\n")
        for i in range(n):
            f.write(f"Line({i + 1}) = {{{i + 1}, {(i + 1) % n + 1}}};\n")
        f.write("Curve Loop(1) = {%s};\nPlane Surface(1) = {1};\n" % ", ".join(
            str(i + 1) for i in range(n)))
        for tag, want in ((1, 1), (2, 2)):
            lines = [str(i + 1) for i in range(n) if kinds[i] == want]
            f.write(f"Physical Curve({tag}) = {{{', '.join(lines)}}};\n")
        f.write("Physical Surface(3) = {1};\n")
        f.write(f"Mesh.CharacteristicLengthMax = {h * D!r};\n"
                "Mesh.MeshSizeFromPoints = 0;\nMesh.MeshSizeExtendFromBoundary = 0;\n"
                "Mesh.Algorithm = 6;\nMesh.RecombineAll = 1;\nMesh.ElementOrder = 2;\n"
                "Mesh.SecondOrderIncomplete = 1;\nMesh.MshFileVersion = 2.2;\n")


def read_msh(path):
    """Nodes {id: (x, y)}, surface elements [(abaqus type, nodes)], nodes of the physical curves
    1 and 2 (gmsh 2.2 ASCII: type 8 line3, 9 tri6, 16 quad8)."""
    lines = open(path).read().split("\n")
    nodes, elems, curve_nodes = {}, [], {1: set(), 2: set()}
    i = lines.index("$Nodes") + 2
    while lines[i] != "$EndNodes":
        v = lines[i].split()
        nodes[int(v[0])] = (float(v[1]), float(v[2]))
        i += 1
    i = lines.index("$Elements") + 2
    while lines[i] != "$EndElements":
        v = [int(t) for t in lines[i].split()]
        etype, ntags = v[1], v[2]
        phys, conn = v[3], v[3 + ntags:]
        if etype == 8 and phys in curve_nodes:
            curve_nodes[phys].update(conn)
        elif etype == 9:
            elems.append(("CPE6", conn))
        elif etype == 16:
            elems.append(("CPE8R", conn))
        i += 1
    return nodes, elems, curve_nodes


def write_inp(path, nodes, elems, curve_nodes, L):
    # ccx reads fields of at most 20 characters: 13 significant digits
    with open(path, "w") as f:
        f.write("*NODE, NSET=NALL\n")
        for n, (x, y) in nodes.items():
            f.write(f"{n}, {x:.13g}, {y:.13g}\n")
        for t in ("CPE8R", "CPE6"):
            group = [c for (tt, c) in elems if tt == t]
            if not group:
                continue
            f.write(f"*ELEMENT, TYPE={t}, ELSET=EALL\n")
            for k, c in enumerate(group):
                f.write(f"{len(elems) * (t == 'CPE6') + k + 1}, {', '.join(map(str, c))}\n")
        f.write("*NSET, NSET=LEFT\n" + "\n".join(map(str, sorted(curve_nodes[1]))) + "\n")
        f.write("*MATERIAL, NAME=M\n*ELASTIC\n%.13g, %.13g\n*PLASTIC\n%.13g, 0.0\n%.13g, 1.0\n"
                % (E, NU, YIELD, YIELD + HARDENING))
        f.write("*SOLID SECTION, ELSET=EALL, MATERIAL=M\n1.0\n")
        # automatic increments (the staircase corners yield at once), output at the 30 load steps
        f.write("*TIME POINTS, NAME=T, GENERATE\n%.13g, 1.0, %.13g\n" % (1.0 / STEPS, 1.0 / STEPS))
        f.write("*STEP, INC=10000\n*STATIC\n%.13g, 1.0, 1e-6, %.13g\n*BOUNDARY\n"
                % (1.0 / STEPS, 1.0 / STEPS))
        # both grips move with the stretch U x / L of every element (uy = 0)
        for n in sorted(curve_nodes[1] | curve_nodes[2]):
            f.write(f"{n}, 1, 1, {U_END * nodes[n][0] / L:.13g}\n{n}, 2, 2, 0.0\n")
        f.write("*NODE PRINT, NSET=LEFT, TOTALS=ONLY, TIME POINTS=T\nRF\n*END STEP\n")


def read_load(dat):
    """(U, load per unit thickness) after each increment, from the reaction totals of LEFT."""
    out, t = [], None
    lines = open(dat).read().split("\n")
    for i, line in enumerate(lines):
        if "total force" in line and "time" in line:
            t = round(float(line.split()[-1]) * STEPS) / STEPS    # printed with 7 digits
            v = next(l for l in lines[i + 1:] if l.strip())
            out.append((t * U_END, -float(v.split()[0])))
    return out


def solve(runs, name, pts, kinds, L, info):
    """Meshes of the body at MESH_SIZES, each solved by ccx into RUNS/NAME_hH/load.txt."""
    for h in MESH_SIZES:
        d = os.path.join(runs, f"{name}_h{h:g}")
        if os.path.exists(os.path.join(d, "load.txt")):
            continue
        os.makedirs(d, exist_ok=True)
        write_geo(os.path.join(d, "bar.geo"), pts, kinds, h)
        subprocess.run(["gmsh", "-2", "bar.geo", "-o", "bar.msh"], cwd=d, check=True,
                       stdout=subprocess.DEVNULL)
        nodes, elems, curve_nodes = read_msh(os.path.join(d, "bar.msh"))
        write_inp(os.path.join(d, "bar.inp"), nodes, elems, curve_nodes, L)
        with open(os.path.join(d, "ccx.log"), "w") as log:
            subprocess.run(["/usr/bin/time", "-o", "time.txt", "-f", "%U %S %e", "ccx", "-i",
                            "bar"], cwd=d, check=True, stdout=log, stderr=subprocess.STDOUT)
        load = read_load(os.path.join(d, "bar.dat"))
        if len(load) != STEPS:
            raise SystemExit(f"notched.py: ccx gave {len(load)} of {STEPS} increments in {d}")
        with open(os.path.join(d, "load.txt"), "w") as f:
            f.write(f"# elements {len(elems)} nodes {len(nodes)} DOF {2 * len(nodes)} ({info})\n")
            for u, p in load:
                f.write(f"{u!r} {p!r}\n")
        for junk in ("bar.frd", "bar.msh", "spooles.out", "bar.12d"):
            if os.path.exists(os.path.join(d, junk)):
                os.remove(os.path.join(d, junk))


def run_all(runs):
    loop, kinds, L, natoms, nfree = body(os.path.join(runs, "notched_mca", "bar_01.dump"))
    solve(runs, "notched", [key_point(k) for k in loop], kinds, L,
          f"MCA: {natoms} elements, {nfree} free")
    pts, kinds, L = conforming_body()
    solve(runs, "notched_conforming", pts, kinds, L, "the conforming bar")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "all":
        run_all(sys.argv[2])
    else:
        raise SystemExit(__doc__)
