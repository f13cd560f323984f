#!/usr/bin/python3
"""FEM reference of the 2d MCA cantilever (validation/in.cantilever2d): plane stress, CPS8
(8-node quadrilaterals, full integration), structured mesh, solved by CalculiX (ccx).

The MCA beam: N rows of hexagonally packed discs of diameter d (rows along x at y_k = k s,
s = sqrt3/2 d; rows of even k start at x = 0, rows of odd k at x = d/2, atoms up to
x = len = 10 N d), the elements with x <= 1.1 d frozen, the last element of each row loaded.
Body: the union of the elements' cells. The hexagonal cell of a disc has the area d s; row k is
taken as the strip y_k - s/2 .. y_k + s/2, d wide per element, the same body to first order: the
cells' zigzag edges are not followed (the mirror-closed cells of the outer rows have the area d s
too; the cells of the rows' last elements, 4/3 and 7/6 d s, fill part of the steps beyond the
loaded segments, which the strips leave empty: filling those steps changes the compliance by at
most 0.002%, 3 and 13 rows, mesh j = 4).
In x each row's strip runs from the centre of its last frozen element, x_c(k) = d (even k) or d/2
(odd k), to d/2 beyond its last element's centre: even rows d .. len + d/2, odd rows d/2 .. len.
Clamp (u = 0): the boundary of the body with the frozen material, the segment x = x_c(k) of each
strip and the horizontal steps d/2 <= x <= d between strips of different start. Load: each tip
element's share P/N as a uniform shear traction (along -y) on the segment of its strip through
its centre, x = x_tip(k) = len (even k) or len - d/2 (odd k), an interior mesh line; consistent
nodal forces of the quadratic edges (1/6, 4/6, 1/6). Tip deflection: the mean over the rows of
-uy averaged along those segments with the edges' shape functions (the load-weighted mean), as
MCA's mean over its tip group.

Mesh: a grid of spacing d/(2j) in x and s/j in y (every x breakpoint is a multiple of d/2), the
cells of the grid inside the body are the elements; j elements across each row.

  cantilever2d.py write N J DIR [T]   write DIR/beam.inp and DIR/tip_weights.txt (section T thick,
                                      default THICK)
  cantilever2d.py read DIR            print the tip deflection from DIR/beam.dat
  cantilever2d.py elements N J        print the number of elements of that mesh
Lengths in units of d, E = 1, P = 1: the tip deflection printed (the computed one times the
section's thickness) is the compliance w E t / P of plane stress, dimensionless: w = value * P /
(E t) for any E, P, t and d (linear elasticity, same nu). ccx expands plane-stress elements into
one layer of 20-node bricks of the section's thickness, a slab with free faces, which is in plane
stress only as its thickness goes to 0: THICK = 0.01 d (scripts/validate-fem.sh also solves one
mesh 1 d thick, to show what a thick slab changes).
"""
import math
import sys
import numpy as np
from cantilever import print_tip    # this folder: the same tip mean as the 3d beam

NU = 0.3
S = math.sqrt(3.0) / 2.0       # row spacing / d
THICK = 0.01                   # the section's thickness / d (plane stress: thin)


def rows_geometry(n):
    """Per row k: (y_k, x_c, x_tip, x_end) in d: the centre line, the clamp (centre of the last
    frozen element), the loaded segment (centre of the last element) and the strip's end."""
    length = 10.0 * n
    out = []
    for k in range(n):
        odd = k % 2 == 1
        x_tip = length - 0.5 if odd else length
        out.append((k * S, 0.5 if odd else 1.0, x_tip, x_tip + 0.5))
    return out


def elements(n, j):
    """Each row's strip is 10 N - 1/2 d long, j elements across and 2 j per d along x."""
    return n * (20 * n - 1) * j * j


def write(n, j, path, thick=THICK):
    geo = rows_geometry(n)
    # grid of the node positions (mid-side nodes included): x = 0.5 + i h/2, y = -s/2 + l s/(2j)
    hx = 1.0 / (2 * j)                           # element size along x, in d
    nix = int(round(10.0 * n / hx))              # elements along x over 0.5 .. len + 0.5
    niy = n * j
    X = lambda i: 0.5 + i * hx / 2               # noqa: E731  grid index -> x
    Y = lambda l: -S / 2 + l * S / (2 * j)       # noqa: E731  grid index -> y
    elems = []
    used = np.zeros((2 * nix + 1, 2 * niy + 1), dtype=bool)
    for le in range(niy):
        k = le // j
        _, x_c, _, x_end = geo[k]
        for ie in range(nix):
            x0, x1 = X(2 * ie), X(2 * ie + 2)
            if x0 < x_c - 1e-9 or x1 > x_end + 1e-9:
                continue
            i, l = 2 * ie, 2 * le
            c = [(i, l), (i + 2, l), (i + 2, l + 2), (i, l + 2),
                 (i + 1, l), (i + 2, l + 1), (i + 1, l + 2), (i, l + 1)]
            elems.append(c)
            for p in c:
                used[p] = True
    assert len(elems) == elements(n, j)
    nid = -np.ones(used.shape, dtype=np.int64)
    lines = ["*HEADING", f"cantilever2d rows={n} j={j}", "*NODE"]
    cnt = 0
    for i in range(used.shape[0]):
        for l in range(used.shape[1]):
            if used[i, l]:
                cnt += 1
                nid[i, l] = cnt
                lines.append(f"{cnt}, {X(i):.12g}, {Y(l):.12g}")
    lines.append("*ELEMENT, TYPE=CPS8, ELSET=EALL")
    for e, c in enumerate(elems, 1):
        lines.append(f"{e}, " + ", ".join(str(nid[p]) for p in c))
    # clamp: the nodes in the closure of a strip's frozen part (x <= x_c(k), |y - y_k| <= s/2)
    clamp = []
    for (i, l), v in np.ndenumerate(nid):
        if v < 0:
            continue
        x, y = X(i), Y(l)
        if any(abs(y - yk) <= S / 2 + 1e-9 and x <= x_c + 1e-9 for yk, x_c, _, _ in geo):
            clamp.append(v)
    lines.append("*NSET, NSET=NCLAMP")
    lines += [f"{v}," for v in clamp]
    # the loaded segments: per row, j edges of length s/j along x = x_tip(k), each with the share
    # 1/(n j) of P = 1 in the nodal ratios 1/6, 4/6, 1/6
    f = {}
    for k, (_, _, x_tip, _) in enumerate(geo):
        i = int(round((x_tip - 0.5) / (hx / 2)))
        for le in range(k * j, (k + 1) * j):
            for l, share in ((2 * le, 1 / 6), (2 * le + 1, 4 / 6), (2 * le + 2, 1 / 6)):
                v = int(nid[i, l])
                assert v > 0
                f[v] = f.get(v, 0.0) + share / (n * j)
    lines.append("*NSET, NSET=NTIP")
    lines += [f"{v}," for v in sorted(f)]
    lines.append("*MATERIAL, NAME=EL")
    lines.append("*ELASTIC")
    lines.append(f"1.0, {NU}")
    lines.append("*SOLID SECTION, ELSET=EALL, MATERIAL=EL")
    lines.append(f"{thick:g}")
    lines.append("*BOUNDARY")
    lines.append("NCLAMP, 1, 2, 0.0")
    lines.append("*STEP")
    lines.append("*STATIC")
    lines.append("*CLOAD")   # ccx reads at most 20 characters per field
    for v in sorted(f):
        lines.append(f"{v}, 2, {-f[v]:.12e}")
    lines.append("*NODE PRINT, NSET=NTIP")
    lines.append("U")
    lines.append("*END STEP")
    with open(f"{path}/beam.inp", "w") as fh:
        fh.write("\n".join(lines) + "\n")
    # the weights of the loaded nodes in the mean over the segments: their load shares
    with open(f"{path}/tip_weights.txt", "w") as fh:
        fh.write(f"# node, share of the load; thickness {thick!r}\n")
        for v in sorted(f):
            fh.write(f"{v} {f[v]:.15e}\n")
    print(f"elements {len(elems)} nodes {cnt} dof {2 * (cnt - len(clamp))}")


def read(path):
    thick = float(open(f"{path}/tip_weights.txt").readline().split()[-1])
    print_tip(path, 1, thick)


if __name__ == "__main__":
    if sys.argv[1] == "write":
        write(int(sys.argv[2]), int(sys.argv[3]), sys.argv[4],
              float(sys.argv[5]) if len(sys.argv) > 5 else THICK)
    elif sys.argv[1] == "elements":
        print(elements(int(sys.argv[2]), int(sys.argv[3])))
    else:
        read(sys.argv[2])
