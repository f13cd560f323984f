#!/usr/bin/python3
"""FEM reference of the MCA cantilever (validation/in.cantilever, examples/cantilever): a linear
elastic box of C3D20R hexahedra, structured mesh, solved by CalculiX (ccx).

The MCA body of 10m x m x m fcc cells (lattice constant a, 2m+1 atomic planes) is the box of the
atom centres extended by a/4 on every side (cells closed by mirror planes at the surfaces). Its
first three planes are frozen: the FEM body starts at the centres of the last frozen plane, x = a,
clamped there (u = 0), and ends at x = 10m a + a/4. The end load P (along -z) acts where MCA's
acts, on the centres of the last atomic plane: a uniform shear traction on the section x = 10m a,
whose moment about every section is MCA's (a traction on the end face, a/4 further out, would
add P a/4 to it). Tip deflection: the mean of -uz over that section, integrated with the face's
shape functions.

  cantilever.py write M N DIR   write DIR/beam.inp, section of N x N elements
  cantilever.py read DIR        print the tip deflection from DIR/beam.dat
Lengths in units of a, E = 1, P = 1: the tip deflection printed is the compliance w E a / P
(dimensionless); w = value * P / (E a) for any E and P (linear elasticity, same nu).
"""
import sys
import numpy as np

NU = 0.3


def grid(m, n):
    """Node coordinates along x, y (= z): every element has a mid-side node, so the coordinate
    lists hold 2 n + 1 values. x: 8 n elements over the free length, n/2 (at least 1) over the
    a/4 beyond the loaded plane, so that x = 10 m a is a mesh plane."""
    s = m + 0.5                                   # section width / a
    y = np.linspace(-0.25, m + 0.25, 2 * n + 1)
    ne_main, ne_end = 8 * n, max(1, n // 2)
    x_tip = 10.0 * m
    xm = np.linspace(1.0, x_tip, 2 * ne_main + 1)
    xe = np.linspace(x_tip, x_tip + 0.25, 2 * ne_end + 1)[1:]
    return np.concatenate([xm, xe]), y, s, 2 * ne_main


def write(m, n, path):
    x, y, s, i_tip = grid(m, n)
    nx, ny = len(x), len(y)
    nid = -np.ones((nx, ny, ny), dtype=np.int64)   # node id of grid point (i, j, k), -1: none
    lines = ["*HEADING", f"cantilever m={m} n={n}", "*NODE"]
    cnt = 0
    for i in range(nx):
        for j in range(ny):
            for k in range(ny):
                # 20-node serendipity: no node where two or three indices are odd
                if (i % 2) + (j % 2) + (k % 2) >= 2:
                    continue
                cnt += 1
                nid[i, j, k] = cnt
                lines.append(f"{cnt}, {x[i]:.12g}, {y[j]:.12g}, {y[k]:.12g}")
    lines.append("*ELEMENT, TYPE=C3D20R, ELSET=EALL")
    eid = 0
    end_faces = []
    for i in range(0, nx - 1, 2):
        for j in range(0, ny - 1, 2):
            for k in range(0, ny - 1, 2):
                c = [(i, j, k), (i + 2, j, k), (i + 2, j + 2, k), (i, j + 2, k),
                     (i, j, k + 2), (i + 2, j, k + 2), (i + 2, j + 2, k + 2), (i, j + 2, k + 2)]
                mid = [(i + 1, j, k), (i + 2, j + 1, k), (i + 1, j + 2, k), (i, j + 1, k),
                       (i + 1, j, k + 2), (i + 2, j + 1, k + 2), (i + 1, j + 2, k + 2),
                       (i, j + 1, k + 2),
                       (i, j, k + 1), (i + 2, j, k + 1), (i + 2, j + 2, k + 1), (i, j + 2, k + 1)]
                ids = [nid[p] for p in c + mid]
                eid += 1
                lines.append(f"{eid}, " + ", ".join(str(v) for v in ids[:15]) + ",")
                lines.append(", ".join(str(v) for v in ids[15:]))
                if i + 2 == nx - 1:
                    end_faces.append(eid)       # face 4 of C3D20R: nodes 2-3-7-6, x = max
    lines.append("*NSET, NSET=NCLAMP")
    lines += [f"{v}," for v in nid[0].ravel() if v > 0]
    lines.append("*NSET, NSET=NTIP")
    lines += [f"{v}," for v in nid[i_tip].ravel() if v > 0]
    lines.append("*MATERIAL, NAME=EL")
    lines.append("*ELASTIC")
    lines.append(f"1.0, {NU}")
    lines.append("*SOLID SECTION, ELSET=EALL, MATERIAL=EL")
    lines.append("*BOUNDARY")
    lines.append("NCLAMP, 1, 3, 0.0")
    lines.append("*STEP")
    lines.append("*STATIC")
    # uniform shear traction P / area along -z on the section of the loaded atomic plane (a mesh
    # plane): *DLOAD TRxNU is user-defined,
    # so distribute it consistently instead: the nodal forces of a uniform traction on 8-node
    # serendipity faces (corners -1/12, mid-sides 1/3 of the face force)
    area = s * s
    f = np.zeros(cnt + 1)
    hf = (y[2] - y[0]) ** 2 / area             # face share of P = 1
    il = i_tip
    for j in range(0, ny - 1, 2):
        for k in range(0, ny - 1, 2):
            for (jj, kk) in [(j, k), (j + 2, k), (j, k + 2), (j + 2, k + 2)]:
                f[nid[il, jj, kk]] += -hf / 12.0
            for (jj, kk) in [(j + 1, k), (j + 2, k + 1), (j + 1, k + 2), (j, k + 1)]:
                f[nid[il, jj, kk]] += hf / 3.0
    lines.append("*CLOAD")   # ccx reads at most 20 characters per field
    for v in np.nonzero(f)[0]:
        lines.append(f"{v}, 3, {-f[v]:.12e}")
    lines.append("*NODE PRINT, NSET=NTIP")
    lines.append("U")
    lines.append("*END STEP")
    with open(f"{path}/beam.inp", "w") as fh:
        fh.write("\n".join(lines) + "\n")
    # weights of the tip-plane nodes for the section mean (same shape-function integration)
    w = {}
    for j in range(0, ny - 1, 2):
        for k in range(0, ny - 1, 2):
            for (jj, kk) in [(j, k), (j + 2, k), (j, k + 2), (j + 2, k + 2)]:
                w[nid[i_tip, jj, kk]] = w.get(nid[i_tip, jj, kk], 0.0) - hf / 12.0
            for (jj, kk) in [(j + 1, k), (j + 2, k + 1), (j + 1, k + 2), (j, k + 1)]:
                w[nid[i_tip, jj, kk]] = w.get(nid[i_tip, jj, kk], 0.0) + hf / 3.0
    with open(f"{path}/tip_weights.txt", "w") as fh:
        for v, wt in sorted(w.items()):
            fh.write(f"{v} {wt:.15e}\n")
    print(f"elements {eid} nodes {cnt} dof {3 * (cnt - int((nid[0] > 0).sum()))}")


def read_dat(path):
    """Displacements of the *NODE PRINT block: {node: (ux, uy[, uz])}."""
    u = {}
    with open(path) as fh:
        for line in fh:
            p = line.split()
            if len(p) in (3, 4):
                try:
                    u[int(p[0])] = tuple(float(v) for v in p[1:])
                except ValueError:
                    pass
    return u


def print_tip(path, component, scale=1.0):
    """The tip deflection, minus the displacement component of the nodes of DIR/tip_weights.txt,
    their weighted mean and their plain mean, times scale."""
    u = read_dat(f"{path}/beam.dat")
    wt = np.loadtxt(f"{path}/tip_weights.txt")
    uc = np.array([u[int(v)][component] for v in wt[:, 0]])
    mean_int = -(wt[:, 1] * uc).sum() / wt[:, 1].sum() * scale
    mean_nodes = -uc.mean() * scale
    print(f"tip {mean_int:.10e} nodemean {mean_nodes:.10e}")


def read(path):
    print_tip(path, 2)


if __name__ == "__main__":
    if sys.argv[1] == "write":
        write(int(sys.argv[2]), int(sys.argv[3]), sys.argv[4])
    else:
        read(sys.argv[2])
