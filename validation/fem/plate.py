#!/usr/bin/python3
"""FEM reference of the plate with a hole (examples/plate_hole/plate_geometry.lmp, plate_load.lmp):
2d plane stress, CPS8R, the nominal circular hole of radius a d, solved by CalculiX (ccx).

The MCA plate: hexagonal packing of spacing d, atoms on 0 <= x <= 16a, rows of spacing sqrt3/2 d
on 0 <= y <= 16a d, the hole centred on a lattice site (xc, yc) (one row off the plate's middle,
as in.plate_hole puts it); the body is the union of the hexagonal cells, so it extends d/2 in x
and sqrt3/4 d in y beyond the atom centres. Load: a uniform traction S on both ends (the gross
section stress). Half model (x >= xc, ux = 0 on x = xc), mapped mesh of three blocks around the
hole, graded towards it. Kt: sxx / S at the top of the hole (x = xc, y = yc + a), the node
value ccx extrapolates from the integration points (and averages over the elements there).
  plate.py all RUNS      meshes, runs ccx (one at a time), writes RUNS/plate.md
Lengths in units of d, E = 1, S = 1. ccx expands plane-stress elements into one layer of 20-node
bricks of the section's thickness, a slab with free faces, which is in plane stress only as its
thickness goes to 0 (1 d thick, Kt came out 0.66% higher at a = 3 and 0.19% at a = 12, mesh N =
16): the section is THICK = 0.01 d thin, the end loads scaled with it.
"""
import math
import os
import subprocess
import sys
import numpy as np

NU = 0.3
S3 = math.sqrt(3.0)
THICK = 0.01                   # the section's thickness / d (plane stress: thin)


def geometry(a, stretch=1.0):
    """Hole radius, half length X, distances Yt, Yb of the top and bottom edges from the hole
    centre: the MCA body of plate_geometry.lmp."""
    W = 16 * a
    nrows = int(math.floor(2 * W / S3 + 1e-9)) + 1          # rows k S3/2 <= W
    yc = round(0.5 * W / S3) * S3
    X = stretch * (0.5 * W + 0.5)                          # stretch: a longer plate
    Yt = (nrows - 1) * S3 / 2 + S3 / 4 - yc
    Yb = yc + S3 / 4
    return float(a), X, Yt, Yb, nrows * S3 / 2


def mesh(a, N, stretch=1.0, q=2.0):
    """Nodes and CPS8R elements of the half plate x >= 0 (hole centre at 0): blocks A (right
    edge), B (top), C (bottom); 2N, N, N elements along the hole, 2N radially, graded by t^q."""
    R, X, Yt, Yb, _ = geometry(a, stretch)
    t1, t2 = math.atan2(Yt, X), math.atan2(-Yb, X)
    blocks = [  # (theta0, theta1, outer point from, outer point to, elements along)
        (t2, t1, (X, -Yb), (X, Yt), 2 * N),
        (t1, 0.5 * math.pi, (X, Yt), (0.0, Yt), N),
        (-0.5 * math.pi, t2, (0.0, -Yb), (X, -Yb), N)]
    nr = 2 * N
    key, xy, elems = {}, [], []

    def node(p):
        k = (round(p[0], 8), round(p[1], 8))
        if k not in key:
            key[k] = len(xy) + 1
            xy.append(p)
        return key[k]

    for th0, th1, o0, o1, ns in blocks:
        def P(s, t):
            th = th0 + s * (th1 - th0)
            inner = np.array([R * math.cos(th), R * math.sin(th)])
            outer = (1 - s) * np.array(o0) + s * np.array(o1)
            g = t ** q
            return (1 - g) * inner + g * outer
        for i in range(ns):
            for j in range(nr):
                s0, s1, tt0, tt1 = i / ns, (i + 1) / ns, j / nr, (j + 1) / nr
                sm, tm = 0.5 * (s0 + s1), 0.5 * (tt0 + tt1)
                # counter-clockwise in (s, t): s runs along the hole, t outwards
                c = [P(s0, tt0), P(s0, tt1), P(s1, tt1), P(s1, tt0)]
                mids = [P(s0, tm), P(sm, tt1), P(s1, tm), P(sm, tt0)]
                ids = [node(p) for p in c + mids]
                # orient counter-clockwise in (x, y)
                x = np.array([xy[k - 1] for k in ids[:4]])
                area = 0.5 * np.sum(x[:, 0] * np.roll(x[:, 1], -1) - np.roll(x[:, 0], -1) * x[:, 1])
                if area < 0:
                    ids = [ids[0], ids[3], ids[2], ids[1], ids[7], ids[6], ids[5], ids[4]]
                elems.append(ids)
    return np.array(xy), elems, (R, X, Yt, Yb)


def write(a, N, path, stretch=1.0, field=False):
    xy, elems, (R, X, Yt, Yb) = mesh(a, N, stretch)
    L = ["*HEADING", f"plate with a hole a={a} N={N}", "*NODE"]
    L += [f"{i + 1}, {p[0]:.12g}, {p[1]:.12g}" for i, p in enumerate(xy)]
    L.append("*ELEMENT, TYPE=CPS8R, ELSET=EALL")
    L += [f"{e + 1}, " + ", ".join(str(v) for v in ids) for e, ids in enumerate(elems)]
    sym = [i + 1 for i, p in enumerate(xy) if abs(p[0]) < 1e-9]
    L.append("*NSET, NSET=NSYM")
    L += [f"{v}," for v in sym]
    bottom = min(sym, key=lambda v: xy[v - 1][1])
    top = [i + 1 for i, p in enumerate(xy) if abs(p[0]) < 1e-9 and abs(p[1] - R) < 1e-9]
    L.append("*NSET, NSET=NTOP")
    L.append(f"{top[0]},")
    L += ["*MATERIAL, NAME=EL", "*ELASTIC", f"1.0, {NU}",
          "*SOLID SECTION, ELSET=EALL, MATERIAL=EL", f"{THICK:g}",
          "*BOUNDARY", "NSYM, 1, 1, 0.0", f"{bottom}, 2, 2, 0.0",
          "*STEP", "*STATIC"]
    # traction S = 1 on x = X: consistent nodal forces of the 3-node edges (1/6, 2/3, 1/6)
    f = {}
    for ids in elems:
        for e in range(4):
            n0, n1, nm = ids[e], ids[(e + 1) % 4], ids[4 + e]
            if abs(xy[n0 - 1][0] - X) < 1e-9 and abs(xy[n1 - 1][0] - X) < 1e-9:
                le = abs(xy[n1 - 1][1] - xy[n0 - 1][1])
                for v, w in ((n0, 1 / 6), (n1, 1 / 6), (nm, 2 / 3)):
                    f[v] = f.get(v, 0.0) + w * le * THICK
    L.append("*CLOAD")   # ccx reads at most 20 characters per field
    L += loads_and_output(f, field)
    with open(f"{path}/plate.inp", "w") as fh:
        fh.write("\n".join(L) + "\n")
    return len(elems), len(xy), top[0]


def frd_stress(path, node):
    """sxx of one node from the STRESS block of a .frd (fixed columns: 3+10, then 12 each)."""
    inside = False
    with open(path) as fh:
        for line in fh:
            if line.startswith(" -4") and "STRESS" in line:
                inside = True
            elif inside and line.startswith(" -3"):
                inside = False
            elif inside and line.startswith(" -1") and int(line[3:13]) == node:
                return float(line[13:25])
    raise RuntimeError(f"node {node} not in {path}")


def loads_and_output(forces, field):
    """The lines after *CLOAD of a ccx step: the nodal forces along x, the node stress, and with
    FIELD the stress at every integration point (for averages over MCA cells)."""
    lines = [f"{v}, 1, {w:.12e}" for v, w in sorted(forces.items())]
    if field:
        lines += ["*EL PRINT, ELSET=EALL", "S, COORD, EVOL"]
    return lines + ["*NODE FILE", "S", "*END STEP"]


def el_print_blocks(dat):
    """The blocks of an *EL PRINT of S, COORD and EVOL in a ccx .dat: the stresses and the
    global coordinates of the integration points (rows: element, point, values) and the
    elements' volumes (rows: element, volume)."""
    blocks, name = {}, None
    for line in open(dat):
        words = line.split()
        if not words:
            continue
        if words[0] in ("stresses", "global", "volume"):
            name = words[0]
            blocks[name] = []
        elif name:
            blocks[name].append([float(w) for w in words])
    return np.array(blocks["stresses"]), np.array(blocks["global"]), np.array(blocks["volume"])


def ip_field(dat):
    """Integration points of the *EL PRINT of plate.dat: x, y, sxx and the volume each stands
    for (ccx expands CPS8R into 20-node bricks of 8 points: an eighth of the element's)."""
    stress, coord, volumes = el_print_blocks(dat)
    volume = {int(r[0]): r[1] for r in volumes}
    per_element = np.bincount(stress[:, 0].astype(int))
    weight = np.array([volume[int(e)] / per_element[int(e)] for e in stress[:, 0]])
    return coord[:, 2], coord[:, 3], stress[:, 2], weight


def heywood(d_over_w):
    return (2 + (1 - d_over_w) ** 3) / (1 - d_over_w)


def run_all(runs):
    out = ["## 3. Plate with a hole (examples/plate_hole), 2d plane stress\n",
           "Body: the MCA plate of `plate_geometry.lmp` (16a x 16a d of hexagonally packed discs, "
           "the union of their hexagonal cells: x from -d/2 to 16a d + d/2, the rows' cells from "
           "-sqrt3/4 d to (rows - 1) sqrt3/2 d + sqrt3/4 d, the hole centred on the lattice site of "
           "in.plate_hole, one row below the plate's middle) with the nominal circular hole of radius "
           "a d; uniform traction S on both ends (the gross-section stress of `plate_load.lmp`), "
           "free top and bottom edges, nu = 0.3. Half model (ux = 0 on the hole's vertical axis), "
           "CPS8R (8-node plane stress quadrilaterals, reduced integration; a section 0.01 d thin, "
           "since ccx solves plane stress as a slab of the section's thickness: 1 d thick, Kt came "
           "out 0.66% higher at a = 3), a mapped mesh of three "
           "blocks around the hole (2N + N + N elements along the half hole, 2N outwards, graded "
           "towards the hole as t^2), refined by 2. Kt = sxx / S at the top of the hole (x = xc, "
           "y = yc + a d): the nodal stress ccx extrapolates from the integration points. Heywood: "
           "[2 + (1 - D/W)^3] / (1 - D/W) with D = 2a and W the width of the rows "
           "(examples/plate_hole/plot.py uses it with D = 2 a_eff), for a long strip: the "
           "square plate's loaded ends, 8 hole radii from the hole, raise Kt above it (the last "
           "table: the same plate twice as long).\n"]
    kts = []
    for a, st in ((3, 1.0), (6, 1.0), (12, 1.0), (24, 1.0), (3, 2.0)):
        R, X, Yt, Yb, W = geometry(a, st)
        tag = f"a{a}" if st == 1.0 else f"a{a}_long"
        what = "" if st == 1.0 else f", {st:g} times as long (how much the loaded ends matter)"
        out.append(f"### a = {a}: hole radius {a} d, plate {2 * X:g} d long{what}, {Yt + Yb:.4f} d "
                   f"wide (hole centre {Yb:.4f} d above the bottom edge)\n")
        out.append("| N | elements | nodes | DOF | CPU (s) | Kt | change against finest | against Richardson |")
        out.append("|---|---|---|---|---|---|---|---|")
        rows = []
        for N in (4, 8, 16, 32):
            d = f"{runs}/plate_{tag}_N{N}"
            os.makedirs(d, exist_ok=True)
            ne, nn, top = write(a, N, d, st, field=(N == 32 and st == 1.0))
            print(f"[fem] plate {tag} N={N}", file=sys.stderr)
            subprocess.run(["/usr/bin/time", "-o", "time.txt", "-f", "%U %S %e", "ccx", "-i", "plate"],
                           cwd=d, stdout=open(f"{d}/ccx.log", "w"), stderr=subprocess.STDOUT, check=True)
            if "ERROR" in open(f"{d}/ccx.log").read():
                raise RuntimeError(f"ccx failed in {d}")
            cpu = sum(float(v) for v in open(f"{d}/time.txt").read().split()[:2])
            kt = frd_stress(f"{d}/plate.frd", top)
            rows.append((N, ne, nn, 2 * nn, cpu, kt))
        fin = rows[-1][5]
        k1, k2, k3 = [r[5] for r in rows[-3:]]
        rr = (k2 - k1) / (k3 - k2)
        kext = k3 + (k3 - k2) / (rr - 1)
        p = math.log(abs(rr), 2)
        for N, ne, nn, dof, cpu, kt in rows:
            out.append(f"| {N} | {ne} | {nn} | {dof} | {cpu:.2f} | {kt:.5f} | {100 * (kt / fin - 1):+.4f}% | "
                       f"{100 * (kt / kext - 1):+.4f}% |")
        out.append(f"| Richardson (p = {p:.2f}) | | | | | {kext:.5f} | {100 * (kext / fin - 1):+.4f}% | |")
        hw = heywood(2 * a / (Yt + Yb))
        if st == 1.0:
            kts.append(f"{a} {kext:.6f} {fin:.6f}")
        out.append(f"\nHeywood at D/W = {2 * a / (Yt + Yb):.4f}: {hw:.4f} ({100 * (hw / kext - 1):+.2f}% against "
                   "the FEM).\n")
    with open(f"{runs}/plate.md", "w") as fh:
        fh.write("\n".join(out) + "\n")
    with open(f"{runs}/plate_kt.txt", "w") as fh:     # a, Kt Richardson, Kt finest
        fh.write("\n".join(kts) + "\n")


if __name__ == "__main__":
    run_all(sys.argv[2])
