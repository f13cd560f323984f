#!/usr/bin/python3
"""FEM reference of the 3d plate with a central through-hole (validation/in.plate_hole3d): C3D20R
bricks, a structured mesh of one eighth of the body, solved by CalculiX (ccx); and the page that
compares MCA with it (doc/validation_hole3d.md, written by scripts/validate-hole3d.sh).

The body: the nominal plate 2X x 2Y x 2T = 6a x 6a x a/2 with the hole of radius a along z,
centred at the origin (the union of the MCA elements' cells: the packing's centres lie on its
surface inset by h/2 = sqrt(2/3)/2 d, validation/plate_hole3d.geo). Load: MCA pulls the end
elements, whose centres lie on the planes x = +-(X - h/2), with fix addforce; the FEM applies
its uniform traction S on those planes, the body beyond them present and free. Eighth model
(x, y, z >= 0; symmetry planes x = 0, y = 0 and the mid-plane z = 0). Mesh: three blocks in the
plane (A from the hole to the loaded plane, B from the hole to the edge y = Y, C the strip beyond
the loaded plane), N elements along the hole in each of A and B (an eighth of it each), 2N
outwards graded towards the hole as t^2, N/2 through the half thickness; refined by 2.
Kt = sxx / S at the hole edge on the y axis in the mid-plane (x = 0, y = a, z = 0), the node
value ccx extrapolates from the integration points.
  plate3d.py ends DATA OUT A D   the end elements of a packing (DATA, metres) and the area of the
                                 end each carries, signed (-: the end at -x): a LAMMPS atomfile
  plate3d.py fem RUNS            meshes and runs ccx (one at a time) for a = 3, 6, 12 d
  plate3d.py page FEM MCA PAGE   the page, from the FEM runs and the MCA runs (MCA/a*.dump, .txt,
                                 .time)
Lengths in units of d, E = 1, S = 1.
"""
import glob
import math
import os
import re
import subprocess
import sys
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plate import el_print_blocks, frd_stress, loads_and_output  # noqa: E402  (ccx files)

NU = 0.3
INSET = math.sqrt(2.0 / 3.0) / 2        # half the layer spacing of regular tetrahedra / d
RADII = (3, 6, 12)
MESHES = (4, 8, 16)
FIELD_MESH = MESHES[-1]                 # the mesh whose integration points average over cells


def geometry(a):
    """Hole radius, half length, half width, half thickness and the loaded plane x = Xl, in d."""
    X, Y, T = 3.0 * a, 3.0 * a, 0.25 * a
    return float(a), X, Y, T, X - INSET


def blocks(a, N):
    """The three plane blocks: (P(u, v), elements along u, along v); u, v in [0, 1]."""
    R, X, Y, T, Xl = geometry(a)
    tc = math.atan2(Y, Xl)

    def arc_block(th0, th1, o0, o1):
        def P(u, v):
            th = th0 + u * (th1 - th0)
            inner = np.array([R * math.cos(th), R * math.sin(th)])
            g = v * v                     # graded towards the hole
            return (1 - g) * inner + g * ((1 - u) * np.array(o0) + u * np.array(o1))
        return P

    def strip(u, v):
        return np.array([Xl + v * (X - Xl), u * Y])

    return [(arc_block(0.0, tc, (Xl, 0.0), (Xl, Y)), N, 2 * N),
            (arc_block(tc, 0.5 * math.pi, (Xl, Y), (0.0, Y)), N, 2 * N),
            (strip, N, 1)]


def mesh(a, N):
    """Nodes (id -> x, y, z) and C3D20R elements (20 node ids each) of the eighth model; the ids
    of the nodes on the loaded plane with their consistent forces, and the Kt node."""
    R, X, Y, T, Xl = geometry(a)
    nz = max(1, N // 2)
    key, xyz, elems = {}, [], []

    def node(p, k):
        kk = (round(p[0], 9), round(p[1], 9), k)
        if kk not in key:
            key[kk] = len(xyz) + 1
            xyz.append((p[0], p[1], k * T / (2 * nz)))
        return key[kk]

    for P, nu_, nv in blocks(a, N):
        # (i, j) right-handed in (x, y), so that the bricks have positive Jacobians
        du = P(1e-3, 0.5) - P(0.0, 0.5)
        dv = P(0.5, 1e-3) - P(0.5, 0.0)
        swap = du[0] * dv[1] - du[1] * dv[0] < 0
        ni, nj = (nv, nu_) if swap else (nu_, nv)

        def at(i, j, k):
            u, v = (j / (2 * nj), i / (2 * ni)) if swap else (i / (2 * ni), j / (2 * nj))
            return node(P(u, v), k)
        for i in range(0, 2 * ni, 2):
            for j in range(0, 2 * nj, 2):
                for k in range(0, 2 * nz, 2):
                    c = [(i, j, k), (i + 2, j, k), (i + 2, j + 2, k), (i, j + 2, k),
                         (i, j, k + 2), (i + 2, j, k + 2), (i + 2, j + 2, k + 2), (i, j + 2, k + 2)]
                    mid = [(i + 1, j, k), (i + 2, j + 1, k), (i + 1, j + 2, k), (i, j + 1, k),
                           (i + 1, j, k + 2), (i + 2, j + 1, k + 2), (i + 1, j + 2, k + 2),
                           (i, j + 1, k + 2), (i, j, k + 1), (i + 2, j, k + 1),
                           (i + 2, j + 2, k + 1), (i, j + 2, k + 1)]
                    elems.append([at(*p) for p in c + mid])
    xyz = np.array(xyz)
    # uniform traction S = 1 on the plane x = Xl: on each 8-node face (rectangles in y, z) its
    # corners take -1/12 and its mid-sides 1/3 of the face's force
    force = {}
    for ids in elems:
        for face in ((0, 1, 5, 4, 8, 17, 12, 16), (1, 2, 6, 5, 9, 18, 13, 17),
                     (2, 3, 7, 6, 10, 19, 14, 18), (3, 0, 4, 7, 11, 16, 15, 19)):
            f = [ids[n] for n in face]
            p = xyz[np.array(f) - 1]
            if np.all(np.abs(p[:, 0] - Xl) < 1e-9):
                area = np.ptp(p[:4, 1]) * np.ptp(p[:4, 2])
                for n, w in zip(f, (-1 / 12,) * 4 + (1 / 3,) * 4):
                    force[n] = force.get(n, 0.0) + w * area
    # the C3D20R faces above list the element's vertical faces only (the loaded plane is vertical);
    # each face of the plane belongs to an element of A and one of C: halve
    force = {n: 0.5 * w for n, w in force.items()}
    top = [i + 1 for i, p in enumerate(xyz) if abs(p[0]) < 1e-9 and abs(p[1] - R) < 1e-9
           and abs(p[2]) < 1e-9]
    return xyz, elems, force, top[0]


def write(a, N, path, field=False):
    xyz, elems, force, top = mesh(a, N)
    L = ["*HEADING", f"3d plate with a hole a={a} N={N}", "*NODE"]
    L += [f"{i + 1}, {p[0]:.12g}, {p[1]:.12g}, {p[2]:.12g}" for i, p in enumerate(xyz)]
    L.append("*ELEMENT, TYPE=C3D20R, ELSET=EALL")
    for e, ids in enumerate(elems):
        L.append(f"{e + 1}, " + ", ".join(str(v) for v in ids[:15]) + ",")
        L.append(", ".join(str(v) for v in ids[15:]))
    for name, axis in (("NX0", 0), ("NY0", 1), ("NZ0", 2)):
        L.append(f"*NSET, NSET={name}")
        L += [f"{i + 1}," for i, p in enumerate(xyz) if abs(p[axis]) < 1e-9]
    L += ["*MATERIAL, NAME=EL", "*ELASTIC", f"1.0, {NU}",
          "*SOLID SECTION, ELSET=EALL, MATERIAL=EL",
          "*BOUNDARY", "NX0, 1, 1, 0.0", "NY0, 2, 2, 0.0", "NZ0, 3, 3, 0.0",
          "*STEP", "*STATIC", "*CLOAD"]
    L += loads_and_output(force, field)
    with open(f"{path}/plate3d.inp", "w") as fh:
        fh.write("\n".join(L) + "\n")
    return len(elems), len(xyz), top, sum(force.values())


def hole_edge_profile(frd, a, N):
    """sxx along the hole edge at the top, x = 0, y = a, from z = 0 to T: (z, sxx) of the nodes."""
    xyz, _, _, _ = mesh(a, N)
    edge = [i + 1 for i, p in enumerate(xyz) if abs(p[0]) < 1e-9 and abs(p[1] - a) < 1e-9]
    return [(xyz[i - 1][2], frd_stress(frd, i)) for i in sorted(edge, key=lambda i: xyz[i - 1][2])]


def run_fem(runs):
    """All meshes; RUNS/plate3d_fem.txt: a N elements nodes DOF CPU Kt Kt_max_over_z."""
    rows = []
    for a in RADII:
        for N in MESHES:
            d = f"{runs}/a{a}_N{N}"
            os.makedirs(d, exist_ok=True)
            ne, nn, top, total = write(a, N, d, field=(N == FIELD_MESH))
            print(f"[fem] plate3d a={a} N={N}: {ne} elements, {nn} nodes, load {total:.6f} "
                  f"(Y T = {geometry(a)[2] * geometry(a)[3]:g})", file=sys.stderr)
            subprocess.run(["/usr/bin/time", "-o", "time.txt", "-f", "%U %S %e", "ccx", "-i",
                            "plate3d"], cwd=d, stdout=open(f"{d}/ccx.log", "w"),
                           stderr=subprocess.STDOUT, check=True)
            if "ERROR" in open(f"{d}/ccx.log").read():
                raise RuntimeError(f"ccx failed in {d}")
            cpu = sum(float(v) for v in open(f"{d}/time.txt").read().split()[:2])
            kt = frd_stress(f"{d}/plate3d.frd", top)
            kmax = max(s for _, s in hole_edge_profile(f"{d}/plate3d.frd", a, N))
            rows.append(f"{a} {N} {ne} {nn} {3 * nn} {cpu:.2f} {kt:.8f} {kmax:.8f}")
    with open(f"{runs}/plate3d_fem.txt", "w") as fh:
        fh.write("\n".join(rows) + "\n")


def read_packing(path):
    """Atom ids and centres (N x 3) of a data file of atom_style mca."""
    lines = open(path).read().split("\n")
    count = int(next(l for l in lines if l.endswith(" atoms")).split()[0])
    start = next(k for k, l in enumerate(lines) if l.startswith("Atoms")) + 2
    rows = [l.split() for l in lines[start:start + count]]
    return np.array([int(r[0]) for r in rows]), np.array([[float(v) for v in r[9:12]] for r in rows])


def end_shares(data, out, a, d):
    """The elements whose centres lie on the loaded planes x = +-Xl and the area of the end face
    (2Y x 2T) each carries: its centre's Voronoi cell within the face, sampled on a grid of d/40;
    written as a LAMMPS atomfile, negative at the end at -x (there the load pulls towards -x)."""
    from scipy.spatial import cKDTree
    R, X, Y, T, Xl = geometry(a)
    ids, p = read_packing(data)
    p = p / d
    h = 1.0 / 40
    gy, gz = np.meshgrid(np.arange(-Y + h / 2, Y, h), np.arange(-T + h / 2, T, h))
    grid = np.c_[gy.ravel(), gz.ravel()]
    lines = []
    for sign in (-1, 1):
        end = np.nonzero(np.abs(p[:, 0] - sign * Xl) < 0.1)[0]
        owner = cKDTree(p[end][:, 1:]).query(grid)[1]
        area = np.bincount(owner, minlength=len(end)) * h * h
        lines += [f"{ids[i]} {sign * w * d * d:.12e}" for i, w in zip(end, area)]
        print(f"plate3d ends: {len(end)} elements at x = {sign * Xl:+.4f} d, area "
              f"{area.sum():.6f} d^2 (2Y 2T = {4 * Y * T:g})", file=sys.stderr)
    with open(out, "w") as fh:
        fh.write(f"# the end elements' signed shares of the end face (m^2), plate3d.py ends\n"
                 f"{len(lines)}\n" + "\n".join(lines) + "\n")


def ip_field(dat):
    """Integration points of the *EL PRINT of plate3d.dat: centres (N x 3), sxx and the volume
    each stands for (an eighth of its brick's: C3D20R has 2 x 2 x 2 points)."""
    stress, coord, volume = el_print_blocks(dat)
    weight = volume[np.searchsorted(volume[:, 0], stress[:, 0]), 1] / 8
    return coord[:, 2:5], stress[:, 2], weight


def cell_averages(dat, centres):
    """The FEM's sxx / S averaged over each MCA element's cell: the integration points nearer its
    centre (in d) than any other's (the Voronoi cell of the centres, within the body; close to the
    Laguerre cell MCA uses), the eighth model mirrored in x, y and z."""
    from scipy.spatial import cKDTree
    p, sxx, w = ip_field(dat)
    mirrors = [np.array([sx, sy, sz]) for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)]
    p = np.concatenate([p * m for m in mirrors])
    sxx, w = np.tile(sxx, len(mirrors)), np.tile(w, len(mirrors))
    owner = cKDTree(centres).query(p)[1]
    weight = np.bincount(owner, weights=w, minlength=len(centres))
    return np.bincount(owner, weights=sxx * w, minlength=len(centres)) / np.maximum(weight, 1e-300)


# the fit's reach: within BAND of the y-z plane and REACH of the hole (in d), the 2d plate's
# (examples/plate_hole/plot.py) first; the others show how much the choice moves Kt
FITS = ((1.6, 3.6), (2.5, 3.6), (3.5, 3.6), (1.6, 5.0), (3.5, 5.0))


def fit_kt(c, s, a, band=FITS[0][0], reach=FITS[0][1]):
    """Kt from element values s = sxx / S at centres c (in d) around the hole of radius a: the
    value at the hole edge on the y axis in the mid-plane of the least-squares fit
    c0 + c1 t + c2 t^2 + c3 x^2 + c4 z^2 (t = r - a) to the elements within band of the y-z plane
    and reach of the hole, y > 0, as the 2d plate's with the thickness's term; without it where
    all centres lie within 1 d of the mid-plane (a slab about two layers thick: the fit then gives
    the mean through the thickness). Returns c0, its standard error,
    the number fitted and whether the z term was fitted."""
    x, y, z = c.T
    r = np.hypot(x, y)
    fit = (y > 0) & (r < a + reach) & (np.abs(x) < band)
    t = r[fit] - a
    cols = [np.ones_like(t), t, t * t, x[fit] ** 2]
    thick = np.abs(z[fit]).max() > 1.0
    if thick:
        cols.append(z[fit] ** 2)
    A = np.column_stack(cols)
    c, res = np.linalg.lstsq(A, s[fit], rcond=None)[:2]
    # the standard error of c0 from the residual scatter of the elements about the fit
    var = res[0] / (len(t) - len(cols)) * np.linalg.inv(A.T @ A)[0, 0]
    return c[0], math.sqrt(var), int(fit.sum()), thick


def richardson(k1, k2, k3):
    """The limit and the order of three values on meshes refined by 2."""
    rr = (k2 - k1) / (k3 - k2)
    return k3 + (k3 - k2) / (rr - 1), math.log(abs(rr), 2)


def read_kv(path):
    w = open(path).read().split()
    return {w[k]: w[k + 1] for k in range(0, len(w) - 1, 2)}


def cpu_of(path):
    """User + sys CPU seconds of a /usr/bin/time file (user sys wall)."""
    return sum(float(v) for v in open(path).read().split()[:2])


def mca_run(stem, a, fem_runs):
    """An MCA run's geometry and static check (STEM.txt), element centres (in d) and sxx / S
    (STEM.dump), the FEM's cell averages, and the first ring within 20 degrees of the top."""
    g = read_kv(f"{stem}.txt")
    D = np.loadtxt(f"{stem}.dump", skiprows=9)
    c, s = D[:, 1:4] / float(g["d"]), D[:, 4] / float(g["S"])
    avg = cell_averages(f"{fem_runs}/a{a}_N{FIELD_MESH}/plate3d.dat", c)
    x, y = c[:, 0], c[:, 1]
    ring = (np.hypot(x, y) < a + 0.6) & (y > 0) & (np.abs(np.arctan2(x, y)) < np.radians(20))
    return g, c, s, avg, ring


def corrected_sxx(stem, S):
    """sxx / S corrected for each cell's fabric (compute mca/atom cxx, the dump's last column)"""
    D = np.loadtxt(f"{stem}.dump", skiprows=9)
    return D[:, 7] / S if D.shape[1] > 7 else None


def seeds_table(L, mca_runs, fem_runs, kf):
    """Kt at a = 12 d on the packings of gmsh's random seeds (a12: seed 1, gmsh's default, and
    a12_seedN); returns the errors against the FEM and against the fit to its cell averages."""
    stems = [(1, f"{mca_runs}/a12")] + sorted(
        (int(f.split("seed")[-1][:-5]), f[:-5]) for f in glob.glob(f"{mca_runs}/a12_seed*.dump"))
    if len(stems) < 2 or not os.path.exists(f"{stems[0][1]}.dump"):
        return None
    L.append("## Other packings of the same body at a = 12 d\n")
    L.append("gmsh's random seed (`Mesh.RandomSeed`, 1 by default; a .geo that includes "
             "plate_hole3d.geo and sets it) moves its tetrahedra: the same body, loads and fit on "
             "other packings, what the one above leaves to chance.\n")
    L.append("| seed | elements | CPU (s) | periods | largest force / (S d^2) | MCA Kt | MCA / FEM - 1 "
             "| MCA / fit to the FEM's cell averages - 1 | first ring (all), mean error "
             "| fabric-corrected: Kt | / FEM - 1 | first ring, mean error |")
    L.append("|---" * 12 + "|")
    errors = []
    for seed, stem in stems:
        g, c, s, avg, ring = mca_run(stem, 12, fem_runs)
        kt, se = fit_kt(c, s, 12)[:2]
        kt_avg = fit_kt(c, avg, 12)[0]
        ring_err = (s[ring] / avg[ring] - 1).mean()
        sc = corrected_sxx(stem, float(g["S"]))
        kt_c, se_c = fit_kt(c, sc, 12)[:2] if sc is not None else (np.nan, np.nan)
        ring_c = (sc[ring] / avg[ring] - 1).mean() if sc is not None else np.nan
        errors.append((kt / kf - 1, kt / kt_avg - 1, ring_err, kt_c / kf - 1, ring_c))
        L.append(f"| {seed} | {g['elements']} | {cpu_of(f'{stem}.time'):.1f} | {g['periods']} | "
                 f"{float(g['fres_max']):.1e} | {kt:.4f} +- {se:.4f} | {100 * (kt / kf - 1):+.1f}% | "
                 f"{100 * (kt / kt_avg - 1):+.1f}% | {100 * ring_err:+.1f}% | "
                 f"{kt_c:.4f} +- {se_c:.4f} | {100 * (kt_c / kf - 1):+.1f}% | "
                 f"{100 * ring_c:+.1f}% |")
    e = np.array(errors)
    L.append("| mean (standard deviation) | | | | | | " + " | ".join(
        f"{100 * e[:, k].mean():+.1f}% ({100 * e[:, k].std(ddof=1):.1f}%)" for k in (0, 1, 2)) +
        " | | " + " | ".join(f"{100 * e[:, k].mean():+.1f}% ({100 * e[:, k].std(ddof=1):.1f}%)"
                             for k in (3, 4)) + " |")
    L.append("")
    L.append("The fabric-corrected columns fit the same way the stress that each element's bonds "
             "carry, corrected for the fabric of its cell (compute mca/atom cxx: exact for a "
             "uniform stress in any cell, where the averaged stress (4) is sym(F S) with F the "
             "cell's fabric; [compute mca/atom](compute_mca_atom.md)). It is output only: the "
             "dynamics and the criteria use (4).\n")
    return e


def tolerances_table(L, mca_runs, fem_runs, kf):
    """Kt at a = 12 d on the first packing bonded with the tolerance the packing tool prints (a12)
    and larger ones (a12_tolT), and how many surface elements get the trace scale of a free
    surface (pair_style mca's log); returns (tolerance, Kt / FEM - 1) of each."""
    stems = [f"{mca_runs}/a12"] + sorted(f[:-5] for f in glob.glob(f"{mca_runs}/a12_tol*.dump"))
    if len(stems) < 2:
        return None
    errors = []
    L.append("## The bonding tolerance\n")
    L.append("The first packing at a = 12 d, bonded with the tolerance that scripts/"
             "conforming_packing.py prints (the first row) and with larger ones. pair_style mca "
             "bonds only the pairs whose cells share a face, whatever the tolerance, but gives a "
             "surface element the trace scale of a free surface only where its open side faces "
             "no listed neighbour it is not bonded to (doc/pair_style_mca.md, \"Free surfaces\", "
             "3); the log's count of those elements, and Kt, move with the tolerance.\n")
    L.append("| tolerance | surface elements | of them with a trace scale | MCA Kt | MCA / FEM - 1 | "
             "MCA / fit to the FEM's cell averages - 1 | first ring (all), mean error |")
    L.append("|---|---|---|---|---|---|---|")
    for stem in stems:
        log = open(f"{stem}.log").read()
        tol = re.findall(r"^pair_style\s+mca tolerance ([0-9.]+)", log, re.M)[0]
        cells = re.search(r"(\d+) surface elements closed by mirror planes, (\d+) of them", log)
        g, c, s, avg, ring = mca_run(stem, 12, fem_runs)
        kt, se = fit_kt(c, s, 12)[:2]
        kt_avg = fit_kt(c, avg, 12)[0]
        errors.append((tol, kt / kf - 1))
        L.append(f"| {tol} | {cells.group(1)} | {cells.group(2)} | {kt:.4f} +- {se:.4f} | "
                 f"{100 * (kt / kf - 1):+.1f}% | {100 * (kt / kt_avg - 1):+.1f}% | "
                 f"{100 * (s[ring] / avg[ring] - 1).mean():+.1f}% |")
    L.append("")
    return errors


def page(fem_runs, mca_runs, out_path):
    rows = {}
    for line in open(f"{fem_runs}/plate3d_fem.txt"):
        v = line.split()
        rows.setdefault(int(v[0]), []).append([int(v[1]), int(v[2]), int(v[3]), int(v[4]),
                                               float(v[5]), float(v[6]), float(v[7])])
    L = ["# 3d plate with a hole: MCA against CalculiX\n",
         "Written by `scripts/validate-hole3d.sh` (validation/fem/plate3d.py page) from the runs "
         "it made; the numbers are those runs'. Issue 32's target: \"a 3d body with a hole against "
         "CalculiX (C3D10 or C3D20) of the same body, Kt within 3% at 12 elements per radius\".\n",
         "## Setup\n",
         "Body: a plate 6a long (x, the load), 6a wide (y) and a/2 thick (z) with a central circular "
         "through-hole of radius a along z, elastic, E = 70 GPa, nu = 0.3 (the 2d plate's material, "
         "examples/plate_hole/plate.mca), at a = 3, 6 and 12 d (d the element size): the same shape "
         "in units of a at every resolution.\n",
         "MCA (`validation/in.plate_hole3d`, full body, 2 MPI ranks): the packing of "
         "`scripts/conforming_packing.py` (gmsh's surface nodes at spacing d, an fcc interior) from "
         "`validation/plate_hole3d.geo`, the surface of the element centres: the plate inset by "
         "sqrt(2/3)/2 d (the hole grows by as much), so that the elements' cells fill the nominal "
         "plate. The tolerance and skin are the ones the tool prints (the skin 1% larger: the tool "
         "prints it rounded, and pair_style mca refuses the rounded value). Load as the 2d conforming "
         "plate's (examples/plate_hole/in.plate_hole_conforming): a traction S = 10 MPa on both "
         "ends, carried by the end elements, whose centres lie on x = +-(3a - sqrt(2/3)/2 d), with "
         "fix addforce, each S times its share of the end face 6a x a/2 (its centre's Voronoi cell "
         "on the face: `plate3d.py ends`); the run starts from the uniaxial-stress solution and "
         "relaxes with viscous damping critical for the plate's first extensional mode (w1 = pi c0 "
         "/ L, c0 = sqrt(E / rho / (1 - nu^2))), the rotations damped at the same rate "
         "(fix viscous/sphere), 3 periods of that mode and then one period at a "
         "time until the mean sxx / S of the elements at the top of the hole (within 1.6 d of the "
         "y-z plane, centres below r = a + 1 d) changes by less than 1e-4 of itself over a period "
         "(at most 40 periods).\n",
         "FEM (`validation/fem/plate3d.py`, CalculiX ccx, one thread): the same body, one eighth "
         "of it (x, y, z >= 0, symmetry on x = 0, y = 0 and the mid-plane z = 0), C3D20R bricks on "
         "a structured mesh (three blocks in the plane: from the hole to the loaded plane, from the "
         "hole to the edge y = 3a, and the strip beyond the loaded plane; N elements along each "
         "eighth of the hole, 2N outwards graded towards the hole as t^2, N/2 through the half "
         "thickness), refined by 2. The uniform traction S acts on the plane of the MCA end "
         "elements' centres, x = 3a - sqrt(2/3)/2 d, with the body beyond it present and free "
         "(consistent nodal forces of the 8-node faces), as MCA's fix addforce acts on those "
         "centres. Kt = sxx / S at the hole edge on the y axis in the mid-plane (x = 0, y = a, "
         "z = 0): the nodal stress ccx extrapolates from the integration points; the peak of the "
         "hoop stress along the hole edge through the thickness is there (the 'max over z' "
         "column).\n"]
    kt_fem = {}
    for a in sorted(rows):
        R, X, Y, T, Xl = geometry(a)
        r = rows[a]
        kext, p = richardson(*[v[5] for v in r[-3:]])
        kt_fem[a] = kext
        fin = r[-1][5]
        L.append(f"### FEM, a = {a}: plate {2 * X:g} x {2 * Y:g} x {2 * T:g} d, loaded plane "
                 f"x = {Xl:.4f} d\n")
        L.append("| N | elements | nodes | DOF | CPU (s) | Kt (mid-plane) | change against finest | "
                 "against Richardson | max over z |")
        L.append("|---|---|---|---|---|---|---|---|---|")
        for N, ne, nn, dof, cpu, kt, kmax in r:
            L.append(f"| {N} | {ne} | {nn} | {dof} | {cpu:.2f} | {kt:.5f} | "
                     f"{100 * (kt / fin - 1):+.4f}% | {100 * (kt / kext - 1):+.4f}% | {kmax:.5f} |")
        L.append(f"| Richardson (p = {p:.2f}) | | | | | {kext:.5f} | {100 * (kext / fin - 1):+.4f}% "
                 "| | |\n")
    L.append("## MCA against FEM\n")
    L.append("Kt of MCA: the value at the hole edge (x = 0, r = a, z = 0) of the least-squares fit "
             "c0 + c1 t + c2 t^2 + c3 (x/d)^2 + c4 (z/d)^2 (t = (r - a)/d) to sxx / S of the elements "
             "within 1.6 d of the y-z plane and 3.6 d of the hole (y > 0, both halves of the "
             "thickness), the 2d conforming plate's fit (doc/validation_fem.md, section 3) with a term "
             "for the thickness; at a = 3 the plate is 1.5 d thick and its element centres lie "
             "within 0.34 d of the mid-plane, so the z term is left out and the fit gives the mean "
             "through the "
             "thickness. FEM: the Richardson value above; and, element-averaged as MCA is, the same "
             "fit to the FEM's field (finest mesh) averaged over the MCA elements' cells (the "
             "integration points nearer the element's centre than any other's, the eighth model "
             "mirrored): what the fit misses from element averages whose centres lie 0.41 d and more "
             "inside the hole edge, and MCA's error with that taken out. MCA Kt +- the standard "
             "error of the fit's "
             "hole-edge value, from the scatter of the elements about the fit. Static: the change "
             "of the monitored mean over the last period, and the largest force left on an element "
             "(its bonds', the end load and the damping) over S d^2. CPU: user + sys of the LAMMPS run, "
             "both ranks (on a machine shared with other jobs), without making the packing.\n")
    L.append("| a | elements | CPU (s) | periods | last period's change | largest force / (S d^2) | "
             "MCA Kt | FEM Kt | MCA / FEM - 1 | fit to the FEM's cell averages | its / FEM - 1 | "
             "MCA / it - 1 | fitted |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    ring_rows, row_rows, fit_rows, summary = [], [], [], {}
    for a in sorted(kt_fem):
        stem = f"{mca_runs}/a{a}"
        if not os.path.exists(f"{stem}.dump"):
            continue
        g, c, s, avg, ring = mca_run(stem, a, fem_runs)
        kt, kt_se, fitted, thick = fit_kt(c, s, a)
        kt_avg = fit_kt(c, avg, a)[0]
        kf = kt_fem[a]
        spread = []
        for band, reach in FITS:
            k, se = fit_kt(c, s, a, band, reach)[:2]
            k_avg = fit_kt(c, avg, a, band, reach)[0]
            spread.append((k / kf - 1, k_avg / kf - 1, k / k_avg - 1))
            fit_rows.append(f"| {a} | {band:g} | {reach:g} | {k:.4f} +- {se:.4f} | "
                            f"{100 * (k / kf - 1):+.1f}% | {100 * (k_avg / kf - 1):+.1f}% | "
                            f"{100 * (k / k_avg - 1):+.1f}% |")
        cpu = cpu_of(f"{stem}.time")
        periods = int(g["periods"])
        change = float(g["kt_top"]) / float(g["kt_top_period_before"]) - 1
        L.append(f"| {a} | {g['elements']} | {cpu:.1f} | {periods} | {100 * change:+.4f}% | "
                 f"{float(g['fres_max']):.1e} | {kt:.4f} +- {kt_se:.4f} | {kf:.4f} | "
                 f"{100 * (kt / kf - 1):+.1f}% | "
                 f"{kt_avg:.4f} | {100 * (kt_avg / kf - 1):+.1f}% | {100 * (kt / kt_avg - 1):+.1f}% | "
                 f"{fitted}{'' if thick else ' (no z term)'} |")
        x, y, z = c.T
        mid = ring & (np.abs(z) <= np.abs(z[ring]).min() + 0.5)
        level = np.round(z / 0.25).astype(int)      # rows of nodes within a quarter of d
        for lv in sorted(set(level[ring])):
            sel = ring & (level == lv)
            err = s[sel] / avg[sel] - 1
            row_rows.append(f"| {a} | {z[sel].mean():+.2f} | {sel.sum()} | {s[sel].mean():.4f} | "
                            f"{avg[sel].mean():.4f} | {100 * err.mean():+.1f}% | "
                            f"{100 * err[np.argmax(np.abs(err))]:+.1f}% |")
        # (at a = 3 the whole ring lies within 0.5 d of the mid-plane: one row)
        for name, sel in (("all", ring), ("nearest the mid-plane", mid))[:1 + (mid.sum() < ring.sum())]:
            err = s[sel] / avg[sel] - 1
            if name == "all":
                summary[a] = (kt / kf - 1, kt / kt_avg - 1, err.mean(), int(g["elements"]), cpu,
                              kt_se / kf, spread)
            ring_rows.append(f"| {a} | {name} (centres within {np.abs(z[sel]).max():.2f} d of the "
                             "mid-plane) | "
                             f"{sel.sum()} | "
                             f"{s[sel].mean():.4f} | {avg[sel].mean():.4f} | "
                             f"{100 * err[np.argmax(np.abs(err))]:+.1f}% | {100 * err.mean():+.1f}% |")
    L.append("")
    L.append("The first ring of elements (centres on the hole's surface inset, r = a + sqrt(2/3)/2 d) "
             "within 20 degrees of the top of the hole, against the FEM (finest mesh) averaged over "
             "each element's cell as above: all of them through the thickness, and those of the "
             "layer nearest the mid-plane (centres within 0.5 d of the ring's centre nearest the "
             "mid-plane).\n")
    L.append("| a | ring elements | count | MCA sxx / S, mean | FEM cell average, mean | largest element "
             "error | mean error |")
    L.append("|---|---|---|---|---|---|---|")
    L += ring_rows
    L.append("")
    L.append("The same ring row by row through the thickness (gmsh's triangulation of the hole's "
             "surface lays its nodes in rows of nearly equal z; the rows at the plate's faces "
             "first and last):\n")
    L.append("| a | z / d | count | MCA sxx / S, mean | FEM cell average, mean | mean error | "
             "largest element error |")
    L.append("|---|---|---|---|---|---|---|")
    L += row_rows
    L.append("")
    L.append("How much the fit's reach moves Kt (band: the largest distance from the y-z plane, "
             "reach: from the hole, in d; the first row of each a is the one above). The fit to the "
             "FEM's cell averages moves with it as MCA's does: the fit's own error; MCA against "
             "it, the last column, is MCA's.\n")
    L.append("| a | band | reach | MCA Kt | MCA / FEM - 1 | fit to the FEM's cell averages / FEM - 1 | "
             "MCA / it - 1 |")
    L.append("|---|---|---|---|---|---|---|")
    L += fit_rows
    L.append("")
    seeds = seeds_table(L, mca_runs, fem_runs, kt_fem[12]) if 12 in summary else None
    tols = tolerances_table(L, mca_runs, fem_runs, kt_fem[12]) if 12 in summary else None
    L.append("## Summary\n")
    L.append("| a / d | MCA Kt / FEM - 1 | MCA Kt / fit to the FEM's cell averages - 1 | first ring "
             "(all), mean error | elements | CPU (s) |")
    L.append("|---|---|---|---|---|---|")
    for a, (e_kt, e_avg, e_ring, n, cpu, _, _) in sorted(summary.items()):
        L.append(f"| {a} | {100 * e_kt:+.1f}% | {100 * e_avg:+.1f}% | {100 * e_ring:+.1f}% | {n} | "
                 f"{cpu:.1f} |")
    L.append("")
    if 12 in summary:
        e, e_avg, e_ring, _, _, se, spread = summary[12]
        lo, hi = min(v[0] for v in spread), max(v[0] for v in spread)
        own_lo, own_hi = min(v[2] for v in spread), max(v[2] for v in spread)
        kts = seeds[:, 0] if seeds is not None else np.array([e])
        met = np.all(np.abs(kts) <= 0.03)
        text = ("Verdict against issue 32's target (Kt within 3% at 12 elements per radius): "
                f"{'PASS' if met else 'FAIL'} with the tolerance the packing tool prints: MCA's Kt "
                f"is {100 * e:+.1f}% against the FEM at a = 12 d")
        if seeds is not None:
            text += (f", {100 * kts.min():+.1f}% to {100 * kts.max():+.1f}% on {len(kts)} packings "
                     f"(mean {100 * kts.mean():+.1f}%)")
        text += (f"; the standard error of one packing's fit, {100 * se:.1f}%, overstates the "
                 "scatter between packings. It rests on the 2d study's extrapolation, whose reach "
                 f"matters: on the first packing {100 * lo:+.1f}% to {100 * hi:+.1f}% with the reach "
                 f"changed. With the fit's own error taken out (the same fit to the FEM's cell "
                 f"averages), MCA's elements near the hole are {100 * own_lo:+.1f}% to "
                 f"{100 * own_hi:+.1f}% above the FEM on the first packing")
        if seeds is not None:
            text += f", {100 * seeds[:, 1].mean():+.1f}% on average over the packings"
        corrected_text = ""
        if seeds is not None and np.all(np.isfinite(seeds[:, 3])):
            corrected_text = (" With the fabric-corrected stress (compute mca/atom cxx) the "
                              f"{len(kts)} packings give {100 * seeds[:, 3].min():+.1f}% to "
                              f"{100 * seeds[:, 3].max():+.1f}% (standard deviation "
                              f"{100 * seeds[:, 3].std(ddof=1):.1f}% against "
                              f"{100 * seeds[:, 0].std(ddof=1):.1f}%), the first ring "
                              f"{100 * seeds[:, 4].mean():+.1f}% on average" +
                              (": the spread between packings is mostly that of the cells' "
                               "fabric, and the rest is the method's error at the hole."
                               if seeds[:, 3].std() < 0.5 * seeds[:, 0].std() else "."))
        text += (f", and the first ring's mean is {100 * e_ring:+.1f}%, its elements scattering by "
                 "tens of percent and by rows through the thickness (the tables above)")
        text += (": the Kt within 3% comes with an element-level error near the hole of about the "
                 "size of the target, partly cancelled by the fit's." if met else ".")
        if tols:
            text += (" And it depends on the bonding tolerance: on the first packing Kt is "
                     + ", ".join(f"{100 * e:+.1f}% at {t}" for t, e in tols)
                     + " (the tool's tolerance first), through the surface elements' trace scale.")
            robust = met and all(abs(e) <= 0.03 for _, e in tols)
            text += (" The target is therefore met " + ("and holds at every tolerance tried."
                     if robust else "on the documented procedure, but not independently of the "
                     "bonding tolerance, nor by a margin over MCA's element-level error near the "
                     "hole.") if met else "")
        L.append(text + corrected_text + "\n")
    L.append("Before (commit 0eab313, which added this page), pair_style mca counted a surface "
             "cell's open directions by its fabric's eigenvalues below 0.9, which took part of "
             "these irregular faces for edges; now they are read from the cell's outward normal "
             "([pair_style mca](pair_style_mca.md), \"Free surfaces\"). MCA's Kt at a = 12 d was "
             "then -0.5% against the FEM (-2.5% to +1.0% over the five packings), the first ring's "
             "mean +1.0%.\n")
    L.append("Before the packing tool made its own layer under a 3d surface and an fcc interior "
             "(commit 936854a), it took gmsh's tetrahedra as they are (interior nodes about 1.4 d "
             "apart, 25027 elements at a = 12 d): MCA's Kt at a = 12 d was +0.8% against the FEM "
             "(+0.0% to +2.8% over the five packings, mean +1.5%), the first ring's mean +1.9%, "
             "and Kt +1.1%, +5.7% and +4.1% at bonding tolerances 0.75, 0.85 and 0.95.\n")
    with open(out_path, "w") as fh:
        fh.write("\n".join(L) + "\n")


if __name__ == "__main__":
    if sys.argv[1] == "fem":
        run_fem(sys.argv[2])
    elif sys.argv[1] == "ends":
        end_shares(sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]))
    elif sys.argv[1] == "page":
        page(sys.argv[2], sys.argv[3], sys.argv[4])
