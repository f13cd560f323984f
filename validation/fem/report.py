#!/usr/bin/python3
"""Tables of doc/validation_fem.md from the runs of scripts/validate-fem.sh.
  report.py RUNS OUT.md"""
import glob
import math
import os
import re
import sys
import numpy as np

NU = 0.3
runs, out = sys.argv[1], sys.argv[2]


def timoshenko(m):
    """Compliance w E a / P of examples/cantilever/plot.py's beam theory, lengths in a."""
    h, L = m + 0.5, 10.0 * m - 1.25
    I, A, G = h ** 4 / 12.0, h * h, 1.0 / (2 * (1 + NU))
    kappa = 10 * (1 + NU) / (12 + 11 * NU)
    return L ** 3 / (3 * I) + L / (kappa * G * A)


# the free-surface area factors pair_style mca gives the bonds of a (100) fcc face in its tangent
# plane and the bonds along an edge (mca_physics.h: surface_area_factor, edge_area_factor), and
# the offset of a surface element's contact points, in half lattice constants (SURFACE_OFFSET R,
# R = a / (2 sqrt2)) per open side, and that of an edge element (EDGE_OFFSET R)
FACE_FACTOR, EDGE_FACTOR, OFFSET, EDGE_OFFSET = 1.5, 2.0, 5.0 / 36.0, 701.0 / 2268.0


def spring_layer_model(m, offsets=False, edge_offset=EDGE_OFFSET):
    """Axial and bending stiffness, against the continuum of the same section, of the beam's fcc
    lattice taken as springs along the bonds, each carrying the axial strain at its midpoint with
    the area of its pair (the mean of its two faces, scaled as pair_style mca scales them at the
    faces and edges); with offsets, the bonds between surface elements carry it at their contact
    points (mca_pair.h pair_offset()), edge_offset at the edges. Lengths in half lattice
    constants; bending about y.
    Returns (EA, EI)."""
    n = 2 * m
    def edge_or_face(y, z):
        return (y in (0, n)) + (z in (0, n))
    def offset(y, z):
        """the element's offset: along each open side"""
        e = edge_offset if edge_or_face(y, z) == 2 else OFFSET
        return (e * ((y == n) - (y == 0)), e * ((z == n) - (z == 0)))
    def face_factor(y, z, dy, dz):
        """the factor element (y, z) gives its face toward (y + dy, z + dz)"""
        open_sides = edge_or_face(y, z)
        if open_sides == 2:
            return EDGE_FACTOR    # every bond with a component along the edge
        if open_sides == 1:
            in_tangent_plane = dy == 0 if y in (0, n) else dz == 0
            return FACE_FACTOR if in_tangent_plane else 1.0
        return 1.0
    EA = EI = 0.0
    # one period along x: the atoms of the planes x = 0 and 1, each with its 4 bonds toward +x
    for x, y, z in ((x, y, z) for x in (0, 1) for y in range(n + 1) for z in range(n + 1)
                    if (x + y + z) % 2 == 0):
        for dy, dz in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            if not (0 <= y + dy <= n and 0 <= z + dz <= n):
                continue
            w = 0.5 * (face_factor(y, z, dy, dz) + face_factor(y + dy, z + dz, -dy, -dz))
            lever = z + 0.5 * dz - m
            oi, oj = offset(y, z), offset(y + dy, z + dz)
            if offsets and any(oi) and any(oj):
                # the mean of the two, without its component along the bond (1, dy, dz)/sqrt2
                ey, ez = 0.5 * (oi[0] + oj[0]), 0.5 * (oi[1] + oj[1])
                along = 0.5 * (ey * dy + ez * dz)
                lever += ez - along * dz
            EA += w
            EI += w * lever * lever
    h = n + 1    # the section: (2m + 1) half lattice constants square, 4 bonds per unit area
    return EA / (4 * h * h), EI / (4 * h ** 4 / 12)


def read_kv(path):
    t = open(path).read().split()
    return {t[i]: t[i + 1] for i in range(0, len(t) - 1, 2)}


def richardson(w):
    """Extrapolation from the three finest values of a series refined by 2: order p and limit."""
    w1, w2, w3 = w[-3:]
    r = (w2 - w1) / (w3 - w2)
    p = math.log(r, 2)
    return p, w3 + (w3 - w2) / (r - 1)


def cantilever_fem():
    res = {}
    for d in sorted(glob.glob(f"{runs}/cantilever_m*_n*")):
        mm = re.search(r"_m(\d+)_n(\d+)$", d)
        m, n = int(mm.group(1)), int(mm.group(2))
        info = read_kv(f"{d}/info.txt")
        tip = read_kv(f"{d}/tip.txt")
        cpu = sum(float(v) for v in open(f"{d}/time.txt").read().split()[:2])
        res.setdefault(m, []).append(dict(n=n, el=int(info["elements"]), nodes=int(info["nodes"]),
                                          dof=int(info["dof"]), cpu=cpu, w=float(tip["tip"]),
                                          wn=float(tip["nodemean"])))
    for m in res:
        res[m].sort(key=lambda r: r["n"])
    return res


def mca_runs(prefix="mca_m"):
    """CANTILEVER lines of validation/in.cantilever: method m natoms P tip h L tip80."""
    out = {}
    for f in sorted(glob.glob(f"{runs}/{prefix}*.log")):
        for line in open(f):
            if line.startswith("CANTILEVER "):
                p = line.split()
                out[int(p[2])] = dict(natoms=int(p[3]), P=float(p[4]), w=float(p[5]),
                                      h=float(p[6]), L=float(p[7]), w80=float(p[8]))
    return out


def example_tip():
    """Mean z displacement of the tip atoms (x >= 29.9 a) of examples/cantilever."""
    a = math.sqrt(2.0) * 1e-3
    ini = np.loadtxt(f"{runs}/example_initial.dump", skiprows=9)
    fin = np.loadtxt(f"{runs}/example_final.dump", skiprows=9)
    ini, fin = ini[np.argsort(ini[:, 0])], fin[np.argsort(fin[:, 0])]
    tip = ini[:, 1] >= 29.9 * a
    return (ini[tip, 3] - fin[tip, 3]).mean(), len(ini)


res = cantilever_fem()
L = []
L.append("""# FEM references for the validation bodies

Generated by `bash scripts/validate-fem.sh` (CalculiX `ccx` from the Debian package
calculix-ccx; mesh and input writers, result readers: `validation/fem/*.py`). Every number on this
page comes from that script; the FEM input decks and outputs stay in `validation/fem/runs/`.

## 1. Cantilever (validation/in.cantilever, examples/cantilever)

Body: the MCA beam of 10m x m x m fcc cells (lattice constant a = sqrt(2) d, 2m+1 atomic planes
thick) is the union of its elements' cells, which the surface elements close with mirror planes:
the box of the atom centres extended by a/4 on every side, section (m + 1/2) a square. Its first
three atomic planes are frozen (`fix freeze`, x <= 1.1 a); the FEM body starts at the centres of
the last frozen plane, x = a, fully clamped there (u = 0), and ends at x = 10m a + a/4. Load: the
end load P along -z as a uniform shear traction on the section x = 10m a, where MCA's load acts
(on the centres of the last atomic plane; consistent nodal forces). Tip deflection: the mean of
-uz over the section x = 10m a (the plane of the loaded atoms, whose mean displacement MCA
reports), integrated with the face shape functions.
Linear elasticity, nu = 0.3: the results are given as the compliance w E a / P, the same for
any E, P and d (w = compliance x P / (E a)).

Mesh: C3D20R (20-node hexahedra, reduced integration), structured; n x n elements in the
section, 8n along the free length, n/2 (at least 1) over the a/4 beyond the loaded plane; the
meshes refine by 2 in every direction (from n = 2 on). CPU: user + sys of ccx (SPOOLES, OMP_NUM_THREADS=1).
Richardson: from the three finest meshes, with the observed order p (the clamped edges are
singular, so p is below the element's 3; the extrapolated value is the reference).
""")
summary = []
for m in sorted(res):
    rows = res[m]
    fin = rows[-1]["w"]
    p, wext = richardson([r["w"] for r in rows])
    L.append(f"### m = {m}: {2 * m + 1} atomic planes, 10m x m x m = {10 * m} x {m} x {m} cells\n")
    L.append("| mesh n | elements | nodes | DOF | CPU (s) | tip compliance w E a / P | change against finest | against Richardson |")
    L.append("|---|---|---|---|---|---|---|---|")
    for r in rows:
        L.append(f"| {r['n']} | {r['el']} | {r['nodes']} | {r['dof']} | {r['cpu']:.2f} | {r['w']:.6f} | "
                 f"{100 * (r['w'] / fin - 1):+.4f}% | {100 * (r['w'] / wext - 1):+.4f}% |")
    L.append(f"| Richardson (p = {p:.2f}) | | | | | {wext:.6f} | {100 * (wext / fin - 1):+.4f}% | |")
    if len(rows) >= 4:
        p0, w0 = richardson([r["w"] for r in rows[:-1]])
        L.append(f"\nRichardson from the three meshes before (n = {rows[-4]['n']}, {rows[-3]['n']}, "
                 f"{rows[-2]['n']}): {w0:.6f} (p = {p0:.2f}), {100 * (w0 / wext - 1):+.4f}% against the one above.")
    L.append(f"\nMean over the tip-plane nodes (unweighted) on the finest mesh: {rows[-1]['wn']:.6f} "
             f"({100 * (rows[-1]['wn'] / fin - 1):+.4f}% against the section mean).\n")
    summary.append((m, wext, fin, timoshenko(m)))

L.append("### FEM against Timoshenko beam theory\n")
L.append("Timoshenko: the formula of examples/cantilever/plot.py (thickness h = (2m+1) a/2, free length "
         "L = (10m - 1.25) a from midway between the last clamped and the first free plane to the loaded "
         "plane, shear coefficient 10(1 + nu)/(12 + 11 nu)). The FEM body is clamped a/4 further back "
         "(at the last frozen plane) and its clamp also stops the warping and the Poisson contraction of "
         "the section, which beam theory leaves free.\n")
L.append("| m | planes | h / a | L / a | FEM (Richardson) | FEM (finest) | Timoshenko | Timoshenko / FEM - 1 |")
L.append("|---|---|---|---|---|---|---|---|")
for m, wext, fin, wt in summary:
    L.append(f"| {m} | {2 * m + 1} | {m + 0.5:g} | {10 * m - 1.25:g} | {wext:.4f} | {fin:.4f} | {wt:.4f} | "
             f"{100 * (wt / wext - 1):+.2f}% |")
L.append("")
fem = {m: wext for m, wext, _, _ in summary}
# the reference of examples/cantilever/plot.py (the main job), kept in the repository
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "cantilever_reference.txt"), "w") as f:
    f.write("# m, tip compliance w E a / P of the cantilever body (C3D20R, Richardson), nu = 0.3;\n"
            "# written by scripts/validate-fem.sh (validation/fem/report.py)\n")
    for m, wext, _, _ in summary:
        f.write(f"{m} {wext:.6f}\n")

def cpu_of(path):
    """User + sys CPU seconds of a run's time file (user sys wall)."""
    return sum(float(v) for v in open(path).read().split()[:2])


def plate_fem_meshes(path):
    """Per hole radius a of plate.md (not the long plate): (N, CPU, Kt) of each mesh."""
    out, a = {}, None
    for line in open(path):
        head = re.match(r"### a = (\d+):", line)
        if head:
            a = None if "as long" in line else int(head.group(1))
            continue
        c = [x.strip() for x in line.strip().strip("|").split("|")]
        if a is not None and len(c) >= 6 and c[0].isdigit():
            out.setdefault(a, []).append((int(c[0]), float(c[4]), float(c[5])))
    return out


cost_cantilever, cost_plate, cost_conforming = {}, {}, {}
mca = mca_runs() if glob.glob(f"{runs}/mca_m*.log") else {}
axial = mca_runs("mca_axial_m")
if mca:
    E = float(open(f"{runs}/mca_E.txt").read())
    L.append("### MCA against FEM\n")
    L.append("MCA: `validation/in.cantilever` (target material nu030: E = "
             f"{E:g} Pa, nu = 0.3; load P giving 1.4 MPa bending stress at the clamp), run as "
             "`cd validation && mpirun -np 2 ../build/lmp -in in.cantilever -var vdir $PWD -var method "
             "mca -var m M` (m = 1 with `-var periods 10`, as scripts/validate.sh does). FEM: the "
             "Richardson value above times P / (E a). 'On their axes': the same run with "
             "`-var mcaoptions \"surface_offset no\"`, the surface bonds acting on their "
             "axes.\n")
    L.append("| m | planes | elements | P (N) | MCA tip (m) | FEM tip (m) | MCA / FEM - 1 | Timoshenko (m) | MCA / Timoshenko - 1 | last 20% | CPU (s) | surface bonds on their axes: MCA / FEM - 1, CPU (s) |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    error_axial = {}
    for m in sorted(mca):
        r = mca[m]
        a = 2 * r["h"] / (2 * m + 1)
        wf = fem[m] * r["P"] / (E * a) if m in fem else float("nan")
        wt = timoshenko(m) * r["P"] / (E * a)
        cost_cantilever[m] = (cpu_of(f"{runs}/mca_m{m}.time"), r["w"] / wf - 1, r["natoms"])
        error_axial[m] = axial[m]["w"] / wf - 1 if m in axial else float("nan")
        L.append(f"| {m} | {2 * m + 1} | {r['natoms']} | {r['P']:.5g} | {r['w']:.5e} | {wf:.5e} | "
                 f"{100 * (r['w'] / wf - 1):+.2f}% | {wt:.5e} | {100 * (r['w'] / wt - 1):+.2f}% | "
                 f"{100 * (r['w'] / r['w80'] - 1):+.2f}% | {cost_cantilever[m][0]:.1f} | "
                 f"{100 * error_axial[m]:+.2f}%, {cpu_of(f'{runs}/mca_axial_m{m}.time'):.1f} |")
    L.append("")
    L.append("'last 20%': the change of the MCA tip deflection over the last fifth of the run. The error "
             "against the FEM of the same body is the error of the method; the error against Timoshenko "
             "mixes it with beam theory's own (the table above).\n")
    ms = sorted(mca)
    def model_errors(offsets, digits=1, edge_offset=EDGE_OFFSET):
        return " / ".join(f"{100 * (1 / spring_layer_model(m, offsets, edge_offset)[1] - 1):+.{digits}f}%"
                          for m in ms)
    L.append("Why the surface bonds act at offset contact points (`spring_layer_model()` of "
             "validation/fem/report.py): the beam's lattice taken as springs along its bonds, each "
             "carrying the axial strain at its midpoint with its pair's area, scaled at the faces "
             f"({FACE_FACTOR:g}) and edges ({EDGE_FACTOR:g}) as pair_style mca scales them. Its axial "
             "stiffness EA is that of the continuum section exactly (the free bar of section 2 carries "
             "E within its stated error): the area factors restore the force of the bonds a surface "
             "element lacks. Its bending stiffness is short: 1/EI - 1 = " + model_errors(False)
             + " at m = " + " / ".join(str(m) for m in ms) + ", as MCA with the surface bonds on "
             "their axes (" + " / ".join(f"{100 * error_axial[m]:+.1f}%" for m in ms)
             + "), falling as 1/planes^2: the bonds of a surface element lie at its centre and on its "
             "inner side, the outer half of its cell, farthest from the neutral axis, has none, and "
             "the factors put the missing force back at the centre, not its moment. Face areas cannot "
             "give both (larger tangent faces that give the moment overstiffen the bar in tension; "
             "smaller inner faces break the fabric identity (4) of the elements below). A bond between "
             "two surface elements therefore acts at a contact point offset outward by 5/36 of the "
             "plane spacing, the offset that removes the 1/planes^2 term from the model (there: "
             + model_errors(True, 2, OFFSET) + "). The edges of the section, farthest from both axes, "
             "then leave a term falling as 1/planes^3, which an offset of 701/2268 of the plane "
             "spacing along each open axis of an edge element removes (there: "
             + model_errors(True, 3) + "; at m = 8 "
             f"{100 * (1 / spring_layer_model(8, True)[1] - 1):+.4f}% against "
             f"{100 * (1 / spring_layer_model(8)[1] - 1):+.2f}% without offsets): the contact point moves "
             "with the relative rotation of the two elements, in the bond's stresses and in their "
             "strain traces, and its force gives them the matching torques (doc/pair_style_mca.md, "
             "keyword surface_offset). MCA: " + " / ".join(f"{100 * cost_cantilever[m][1]:+.2f}%" for m in ms)
             + ".\n")
if os.path.exists(f"{runs}/example_final.dump") and 3 in fem:
    w, n = example_tip()
    a, E, P = math.sqrt(2.0) * 1e-3, 2.0e11, 40.0
    wf, wt = fem[3] * P / (E * a), timoshenko(3) * P / (E * a)
    L.append("### examples/cantilever (m = 3, E = 200 GPa, P = 40 N, fix damping/cundall)\n")
    L.append("Run as `cd examples/cantilever && mpirun -np 2 ../../build/lmp -in in.cantilever`; "
             "tip deflection: the mean z displacement of the atoms with x >= 29.9 a (what plot.py "
             "reports).\n")
    L.append("| elements | MCA tip (m) | FEM tip (m) | MCA / FEM - 1 | Timoshenko (m) | MCA / Timoshenko - 1 |")
    L.append("|---|---|---|---|---|---|")
    L.append(f"| {n} | {w:.5e} | {wf:.5e} | {100 * (w / wf - 1):+.2f}% | {wt:.5e} | {100 * (w / wt - 1):+.2f}% |")
    L.append("")

L.append("""## 2. Free thin bar (bench/in.bar)

Periodic along x, free in y and z, m x m fcc cells in section, stretched along x. Its continuum
reference needs no FEM: a prismatic bar with free lateral faces under a uniform axial strain is
in uniaxial stress, exactly, so the axial stress over the strain is E (2e11 Pa for steel_like),
whatever the section. The bar's section (m + 1/2) a square is the same union of closed cells as
above, which bench/in.bar uses for its stress.
""")
def fem_cell_averages(a, x, y):
    """The FEM's sxx / S (finest mesh, N = 32) of the plate with a hole of radius a d, averaged
    over each element's cell: the integration points nearer the element's centre (x, y, in d)
    than any other's (the Voronoi cell of the centres, within the body; close to the Laguerre
    cell MCA uses). The half model x >= 0 is mirrored: the body and its load are symmetric in x.
    None where the FEM has no field."""
    from scipy.spatial import cKDTree
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from plate import ip_field
    dat = f"{runs}/plate_a{a}_N32/plate.dat"
    if not os.path.exists(dat):
        return None
    xf, yf, sf, wf = ip_field(dat)
    xf, yf, sf, wf = np.r_[xf, -xf], np.r_[yf, yf], np.r_[sf, sf], np.r_[wf, wf]
    owner = cKDTree(np.c_[x, y]).query(np.c_[xf, yf])[1]
    weight = np.bincount(owner, weights=wf, minlength=len(x))
    return np.bincount(owner, weights=sf * wf, minlength=len(x)) / np.maximum(weight, 1e-300)


def first_ring_against_cell_averages(analysed):
    """The elements of the first ring near the top of the hole against the FEM's average of sxx
    over each one's cell; analysed: per hole radius, the MCA analysis and its FEM cell averages."""
    L.append("The first ring of elements (centres at r = a + sqrt3/4 d) within 20 degrees of the "
             "top of the hole, against the FEM (finest mesh, N = 32) averaged over each element's "
             "cell: its integration points nearer the element's centre than any other's (the "
             "Voronoi cell of the centres, within the body; the half model x >= 0 mirrored).\n")
    L.append("| a | elements in the ring segment | MCA sxx / S, mean | FEM cell average, mean | "
             "largest element error | mean error |")
    L.append("|---|---|---|---|---|---|")
    for a, (r, average) in analysed.items():
        if average is None:
            continue
        x, y = r["x"] / r["d"], r["y"] / r["d"]
        ring = (np.hypot(x, y) < a + 0.6) & (y > 0) & (np.abs(np.arctan2(x, y)) < np.radians(20))
        err = r["sxx"][ring] / average[ring] - 1
        worst = err[np.argmax(np.abs(err))]
        L.append(f"| {a} | {ring.sum()} | {r['sxx'][ring].mean():.4f} | {average[ring].mean():.4f} | "
                 f"{100 * worst:+.1f}% | {100 * err.mean():+.1f}% |")
    L.append("")


pl = os.path.join(runs, "plate.md")
if os.path.exists(pl):
    L.append(open(pl).read())
if os.path.exists(f"{runs}/plate_kt.txt"):
    # the reference of examples/plate_hole/plot.py for the conforming packings, kept in the repository
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "plate_reference.txt"), "w") as f:
        f.write("# a (hole radius in d), Kt of the plate with the nominal hole (CPS8R, Richardson), nu = 0.3;\n"
                "# written by scripts/validate-fem.sh (validation/fem/report.py)\n")
        for line in open(f"{runs}/plate_kt.txt"):
            if line.split():
                f.write(" ".join(line.split()[:2]) + "\n")
if os.path.exists(f"{runs}/plate_kt.txt") and glob.glob(f"{runs}/plate_mca_a*.dump"):
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../examples/plate_hole"))
    from plot import analyse      # examples/plate_hole/plot.py: Kt as the example defines it
    from plot import heywood as analyse_heywood
    from plot import conforming_kt
    kt_fem = {int(p[0]): float(p[1]) for p in (l.split() for l in open(f"{runs}/plate_kt.txt")) if p}
    L.append("### MCA against FEM\n")
    L.append("MCA: `cd examples/plate_hole && mpirun -np 2 ../../build/lmp -in in.plate_hole -var a A "
             "-var tag _fem`; Kt as `examples/plate_hole/plot.py` defines it (sxx / S of the elements "
             "on the axis above the hole, extrapolated to the hole edge y = a_eff by a parabola through "
             "the first three rows; a_eff: the radius of a hole of the deleted elements' area). FEM: "
             "the Richardson value above, of the hole of radius a (the last column: how much Heywood's "
             "Kt changes from D = 2a to D = 2a_eff, an estimate of that difference). Heywood: plot.py's "
             "reference, with a_eff.\n")
    L.append("| a | elements | a_eff / d | MCA Kt | FEM Kt | MCA / FEM - 1 | Heywood | MCA / Heywood - 1 | Heywood / FEM - 1 | Heywood(2a_eff) / Heywood(2a) - 1 |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    for a in sorted(kt_fem):
        f = f"{runs}/plate_mca_a{a}.dump"
        if not os.path.exists(f):
            continue
        r = analyse(f)
        kf = kt_fem[a]
        cost_plate[a] = (cpu_of(f"{runs}/plate_mca_a{a}.time"), r["kt"] / kf - 1, r["elements"])
        L.append(f"| {a} | {r['elements']} | {r['a_eff'] / r['d']:.3f} | {r['kt']:.4f} | {kf:.4f} | "
                 f"{100 * (r['kt'] / kf - 1):+.1f}% | {r['kt_ref']:.4f} | {100 * (r['kt'] / r['kt_ref'] - 1):+.1f}% | "
                 f"{100 * (r['kt_ref'] / kf - 1):+.1f}% | "
                 f"{100 * (r['kt_ref'] / analyse_heywood(2 * a * r['d'] / r['width']) - 1):+.2f}% |")
    L.append("")
    conforming = [a for a in sorted(kt_fem) if os.path.exists(f"{runs}/plate_conforming_a{a}.dump")]
    if conforming:
        L.append("### MCA on packings that follow the hole, against FEM\n")
        L.append("MCA: `cd examples/plate_hole && mpirun -np 2 ../../build/lmp -in "
                 "in.plate_hole_conforming -var a A -var tag _fem`: the same body with the nominal "
                 "circular hole, filled by `scripts/conforming_packing.py` (gmsh's frontal-Delaunay "
                 "triangles of side d: the surface layer on the body's outline inset by sqrt3/4 d, "
                 "a regular second layer under it, the nodes further in relaxed; "
                 "doc/howto_packing.md). Kt as plot.py defines "
                 "it for these packings: the hole-edge value of a least-squares fit c0 + c1 t + c2 t^2 "
                 "+ c3 (x/d)^2 (t = (r - a)/d) to sxx / S of the elements within 1.6 d of the axis and "
                 "3.6 d of the hole. FEM: the Richardson value of the same body above; and, element-"
                 "averaged as MCA is, the same fit to the FEM field averaged over the MCA elements' "
                 "cells (report.py's `fem_cell_averages`, as for the first ring below): what the fit itself misses, from element averages "
                 "at centres 0.43 d and more inside the hole edge, and MCA's error against the FEM "
                 "with that taken out.\n")
        L.append("| a | elements | CPU (s) | MCA Kt | FEM Kt | MCA / FEM - 1 | the fit to the FEM's cell "
                 "averages | its / FEM - 1 | MCA / it - 1 | first element: r / a | its sxx / S | "
                 "Kirsch at r, scaled to the FEM's Kt |")
        L.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
        analysed = {}
        for a in conforming:
            r = analyse(f"{runs}/plate_conforming_a{a}.dump")
            kf = kt_fem[a]
            cpu = cpu_of(f"{runs}/plate_conforming_a{a}.time")
            cost_conforming[a] = (cpu, r["kt"] / kf - 1, r["elements"])
            average = fem_cell_averages(a, r["x"] / r["d"], r["y"] / r["d"])
            analysed[a] = (r, average)
            averaged = "| - | - | - "
            if average is not None:
                kt_avg = conforming_kt(r["x"], r["y"], average, r["a_eff"], r["d"])[0]
                averaged = (f"| {kt_avg:.4f} | {100 * (kt_avg / kf - 1):+.1f}% | "
                            f"{100 * (r['kt'] / kt_avg - 1):+.1f}% ")
            L.append(f"| {a} | {r['elements']} | {cpu:.1f} | {r['kt']:.4f} | {kf:.4f} | "
                     f"{100 * (r['kt'] / kf - 1):+.1f}% {averaged}| {r['first_y'] / r['a_eff']:.3f} | "
                     f"{r['first']:.4f} | {r['first_ref']:.4f} |")
        L.append("")
        first_ring_against_cell_averages(analysed)


def notched_fem(name):
    """Per mesh of notched.py's body NAME (coarsest first): largest element size h (d), info
    line, CPU, and the load curve [(U, load)]."""
    out = []
    for d in glob.glob(f"{runs}/{name}_h*"):
        if not os.path.exists(f"{d}/load.txt"):
            continue
        info = open(f"{d}/load.txt").readline().split()
        curve = np.loadtxt(f"{d}/load.txt", comments="#")
        out.append(dict(h=float(d.rsplit("_h", 1)[1]), el=int(info[2]), nodes=int(info[4]),
                        dof=int(info[6]), mca_el=int(info[8]) if info[8].isdigit() else None,
                        cpu=cpu_of(f"{d}/time.txt"), u=curve[:, 0], p=curve[:, 1]))
    return sorted(out, key=lambda r: -r["h"])


def notched_against_fem(nf, mca_load, mca_text):
    """The mesh table of a notched-bar body and MCA's load curve against its finest mesh;
    returns the errors along the curve and the index of the largest."""
    ref = nf[-1]
    L.append("| h (d) | elements | nodes | DOF | CPU (s) | elastic slope (N/m per m) | load at U = 0.12 mm (N/m) | slope against finest | final load against finest |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for r in nf:
        k, kref = r["p"][0] / r["u"][0], ref["p"][0] / ref["u"][0]
        L.append(f"| {r['h']:g} | {r['el']} | {r['nodes']} | {r['dof']} | {r['cpu']:.1f} | {k:.5e} | "
                 f"{r['p'][-1]:.5e} | {100 * (k / kref - 1):+.3f}% | {100 * (r['p'][-1] / ref['p'][-1] - 1):+.3f}% |")
    L.append("")
    m = np.loadtxt(mca_load, comments="#")
    if len(m) != len(ref["u"]) or np.max(np.abs(m[:, 0] - ref["u"])) > 1e-12:
        raise SystemExit(f"report.py: the MCA and FEM load steps of {mca_load} differ")
    err = m[:, 1] / ref["p"] - 1
    worst = int(np.argmax(np.abs(err)))
    L.append(mca_text + " FEM: the finest mesh above.\n")
    L.append("| U (mm) | MCA load (N/m) | FEM load (N/m) | MCA / FEM - 1 |")
    L.append("|---|---|---|---|")
    for i in (0, 1, 2, 4, 9, 14, 19, 24, 29):
        L.append(f"| {1e3 * m[i, 0]:.3f} | {m[i, 1]:.5e} | {ref['p'][i]:.5e} | {100 * err[i]:+.2f}% |")
    L.append("")
    L.append(f"Elastic slope (the first step): MCA {100 * err[0]:+.2f}% against the FEM; along the "
             f"whole curve the largest difference is {100 * err[worst]:+.2f}% (at U = "
             f"{1e3 * m[worst, 0]:.3f} mm).\n")
    return err, worst


cost_notched = cost_notched_conforming = None
nf = notched_fem("notched")
mca_load = f"{runs}/notched_mca/load.txt"
if len(nf) >= 3 and os.path.exists(mca_load):
    L.append("## 4. Notched bar (examples/notched_bar), 2d plane strain, elastic-plastic\n")
    L.append("Body: the union of the hexagonal cells of the bar's free elements (`validation/fem/notched.py`; "
             "the element positions from the MCA run's first load step): 60 d long between the grips, "
             "its two notches the staircase of cells the lattice leaves where in.notched_bar deletes "
             "the discs within 3 d of the notch centres (the nominal semicircles of radius 3 d are not "
             "the body). The grips are rigid in MCA and every element is displaced by U x / L at each "
             "load step: the edges the body shares with a grip's cells get ux = U x / L, uy = 0. "
             "Plane strain, E = 200 GPa, nu = 0.3, von Mises yield 300 MPa with linear hardening "
             "2 GPa (notched.mca), U to 0.12 mm in 30 equal increments (small strain). gmsh (mesher 6, "
             "recombined into quadrilaterals, second order: CPE8R, CPE6 where a triangle is left), "
             "refined by halving the largest element size h. Load: the x reaction on the left grip "
             "per unit thickness.\n")
    err, worst = notched_against_fem(
        nf, mca_load, "### MCA against FEM\n\nMCA: `examples/notched_bar/in.notched_bar` (run in "
        "validation/fem/runs/notched_mca; load: the force on the frozen left grip, `f_hold[1]`, after "
        "each load step's relaxation).")
    cost_notched = (cpu_of(f"{runs}/notched_mca.time"), float(err[worst]), nf, nf[-1])
    ncf = notched_fem("notched_conforming")
    conforming_load = f"{runs}/notched_conforming_mca/load_conforming.txt"
    if len(ncf) >= 3 and os.path.exists(conforming_load):
        L.append("### The bar with round notches, on a packing that follows them\n")
        L.append("Body: the lattice bar's outline (x from -d/2 to 60.5 d, y from -sqrt3/4 d to "
                 "19 sqrt3/2 d + sqrt3/4 d) with two semicircular notches of radius 3 d centred on its "
                 "edges at x = 30 d, between the faces of its grips (`notched.py`'s conforming_body: "
                 "x from sqrt3 d - d/2 to 60.5 d - sqrt3 d, half a layer before the first free "
                 "columns); the rest as above.\n")
        err_c, worst_c = notched_against_fem(
            ncf, conforming_load, "MCA: `examples/notched_bar/in.notched_bar -var packing conforming` "
            "(run in validation/fem/runs/notched_conforming_mca): the body filled by "
            "`scripts/conforming_packing.py` from `notched_conforming.geo`, the grips the two element "
            "columns at each end.")
        dumps = sorted(glob.glob(f"{runs}/notched_conforming_mca/barc_*.dump"))
        cost_notched_conforming = (cpu_of(f"{runs}/notched_conforming_mca.time"),
                                   float(err_c[worst_c]), int(open(dumps[0]).readlines()[3]))
# The DEM styles on the same bodies, from the runs of scripts/validate.sh (validation/runs), when
# they are there: the cantilevers of validation/in.cantilever and the plates of
# validation/in.plate_hole, against the same FEM references; CPU as validate.sh timed them.
DEM_STYLES = {"hertz": "granular dmt + mindlin", "bpmrot": "bpm/rotational",
              "bpmspring": "bpm/spring"}
dem_runs = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "runs")
dem_cpu = {}
if os.path.exists(os.path.join(dem_runs, "times.txt")):
    for line in open(os.path.join(dem_runs, "times.txt")):
        p = line.split()
        if len(p) >= 3 and not p[0].startswith("#"):
            dem_cpu[p[0]] = float(p[1]) + float(p[2])
dem_cantilever, dem_plate = {}, {}
for style in DEM_STYLES:
    for m in sorted(fem) if mca else []:
        name = f"cantilever_{style}_m{m}"
        log = os.path.join(dem_runs, name + ".log")
        if name not in dem_cpu or not os.path.exists(log):
            continue
        line = [l for l in open(log) if l.startswith("CANTILEVER ")]
        if not line:
            continue
        q = line[-1].split()
        P, w, h = float(q[4]), float(q[5]), float(q[6])
        a = 2 * h / (2 * m + 1)
        E_beam = float(open(f"{runs}/mca_E.txt").read())
        dem_cantilever.setdefault(style, []).append((dem_cpu[name], w / (fem[m] * P / (E_beam * a)) - 1, m))
    for a in sorted(kt_fem) if cost_plate else []:
        name = f"plate_{style}_a{a}"
        dump = os.path.join(dem_runs, name + ".dump")
        if name in dem_cpu and os.path.exists(dump):
            dem_plate.setdefault(style, []).append((dem_cpu[name], analyse(dump)["kt"] / kt_fem[a] - 1, a))
DEM_MARKERS = {"hertz": "v:", "bpmrot": "D:", "bpmspring": "P:"}

if cost_cantilever or cost_plate:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3 if cost_notched else 2, figsize=(16 if cost_notched else 11, 6.2))
    L.append("## 5. Error against CPU time\n")
    L.append("What each method pays for its error on these bodies: CPU seconds (user + sys; MCA on 2 "
             "MPI ranks, both counted, including the relaxation to static equilibrium; CalculiX on one "
             "thread) against the error of the quantity above, each against the FEM reference of its "
             "own body (MCA's resolution is its body: a thicker beam, a larger hole in elements). "
             "CalculiX's coarse meshes are what a user would pick instead. For the plate, MCA's error "
             "also holds the staircase hole the lattice cuts, which the FEM of the circular hole does "
             "not have (section 3), except on the conforming packings, whose hole is round. For "
             "the notched bar, the largest load error along the curve, MCA at "
             "the one resolution of the example. The DEM styles (grey, and the table after the "
             "first) ran the same cantilever and plate bodies in scripts/validate.sh (doc/validation.md, "
             "sections 3 and 4, with their calibrations), on 2 MPI ranks as well; they are shown when "
             "that script's runs are in validation/runs.\n")
    L.append("![error against CPU time](validation_fem_cost.png)\n")
    L.append("| body | MCA elements | MCA CPU (s) | MCA error | cheapest CalculiX mesh below that error | its CPU (s) | its error |")
    L.append("|---|---|---|---|---|---|---|")
    ax = axes[0]
    for m in sorted(res):
        rows = res[m]
        _, wext = richardson([r["w"] for r in rows])
        ax.loglog([r["cpu"] for r in rows], [100 * abs(r["w"] / wext - 1) for r in rows], "o-",
                  ms=4, label=f"CalculiX C3D20R, body m = {m}")
        if m in cost_cantilever:
            cpu, err, n = cost_cantilever[m]
            below = [r for r in rows if abs(r["w"] / wext - 1) < abs(err)]
            b = min(below, key=lambda r: r["cpu"]) if below else None
            L.append(f"| cantilever m = {m} ({2 * m + 1} planes) | {n} | {cpu:.1f} | {100 * err:+.2f}% | "
                     + (f"n = {b['n']} ({b['el']} elements) | {b['cpu']:.2f} | {100 * (b['w'] / wext - 1):+.3f}% |"
                        if b else "none | | |"))
    ms = sorted(cost_cantilever)
    ax.loglog([cost_cantilever[m][0] for m in ms], [100 * abs(cost_cantilever[m][1]) for m in ms],
              "ks-", ms=7, label="MCA, m = " + ", ".join(str(m) for m in ms))
    for style, pts in dem_cantilever.items():
        ax.loglog([c for c, _, _ in pts], [100 * abs(e) for _, e, _ in pts], DEM_MARKERS[style],
                  color="0.45", ms=6, label=f"{DEM_STYLES[style]}, m = " + ", ".join(str(m) for _, _, m in pts))
    ax.set_title("cantilever: tip deflection")
    ax.set_xlabel("CPU time (s)")
    ax.set_ylabel("|error| against the FEM of the same body (%)")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    ax.grid(True, which="both", alpha=0.3)
    ax = axes[1]
    meshes = plate_fem_meshes(pl) if os.path.exists(pl) else {}
    for a in sorted(meshes):
        kref = kt_fem[a]
        ax.loglog([c for _, c, _ in meshes[a]], [100 * abs(k / kref - 1) for _, _, k in meshes[a]], "o-",
                  ms=4, label=f"CalculiX CPS8R, a = {a} d")
        if a in cost_plate:
            cpu, err, n = cost_plate[a]
            below = [(c, N, k) for N, c, k in meshes[a] if abs(k / kref - 1) < abs(err)]
            b = min(below) if below else None
            L.append(f"| plate with a hole, a = {a} d (Kt) | {n} | {cpu:.1f} | {100 * err:+.1f}% | "
                     + (f"N = {b[1]} | {b[0]:.2f} | {100 * (b[2] / kref - 1):+.2f}% |" if b else "none | | |"))
    for a in sorted(cost_conforming):
        cpu, err, n = cost_conforming[a]
        below = [(c, N, k) for N, c, k in meshes.get(a, []) if abs(k / kt_fem[a] - 1) < abs(err)]
        b = min(below) if below else None
        L.append(f"| plate with a hole, a = {a} d, conforming packing (Kt) | {n} | {cpu:.1f} | "
                 f"{100 * err:+.1f}% | "
                 + (f"N = {b[1]} | {b[0]:.2f} | {100 * (b[2] / kt_fem[a] - 1):+.2f}% |" if b else "none | | |"))
    pa = sorted(cost_plate)
    if pa:
        ax.loglog([cost_plate[a][0] for a in pa], [100 * abs(cost_plate[a][1]) for a in pa], "ks-",
                  ms=7, label="MCA, a = " + ", ".join(f"{a} d" for a in pa))
    pc = sorted(cost_conforming)
    if pc:
        ax.loglog([cost_conforming[a][0] for a in pc], [100 * abs(cost_conforming[a][1]) for a in pc],
                  "k^--", ms=7, label="MCA, conforming packing, a = " + ", ".join(f"{a} d" for a in pc))
    for style, pts in dem_plate.items():
        ax.loglog([c for c, _, _ in pts], [100 * abs(e) for _, e, _ in pts], DEM_MARKERS[style],
                  color="0.45", ms=6, label=f"{DEM_STYLES[style]}, a = " + ", ".join(f"{a} d" for _, _, a in pts))
    ax.set_title("plate with a hole: Kt")
    ax.set_xlabel("CPU time (s)")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    ax.grid(True, which="both", alpha=0.3)
    if cost_notched:
        cpu, err, meshes, ref = cost_notched
        coarse = [r for r in meshes if r is not ref]
        errs = [float(np.max(np.abs(r["p"] / ref["p"] - 1))) for r in coarse]
        ax = axes[2]
        ax.loglog([r["cpu"] for r in coarse], [100 * e for e in errs], "o-", ms=4,
                  label="CalculiX CPE8R, against its finest mesh")
        ax.loglog([cpu], [100 * abs(err)], "ks", ms=7,
                  label=f"MCA, the example ({ref['mca_el']} elements)")
        if cost_notched_conforming:
            ax.loglog([cost_notched_conforming[0]], [100 * abs(cost_notched_conforming[1])], "k^",
                      ms=7, label="MCA, round notches on a conforming packing (its own FEM)")
        ax.set_title("notched bar: largest load error along the curve")
        ax.set_xlabel("CPU time (s)")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=1)
        ax.grid(True, which="both", alpha=0.3)
        below = [(r["cpu"], r, e) for r, e in zip(coarse, errs) if e < abs(err)]
        b = min(below, key=lambda t: t[0]) if below else None
        L.append(f"| notched bar (load along the curve) | {ref['mca_el']} | {cpu:.1f} | "
                 f"{100 * err:+.2f}% | " + (f"h = {b[1]['h']:g} d ({b[1]['el']} elements) | {b[0]:.2f} | "
                                              f"{100 * b[2]:.3f}% |" if b else "none | | |"))
        if cost_notched_conforming:
            L.append(f"| notched bar, round notches, conforming packing (load along the curve) | "
                     f"{cost_notched_conforming[2]} | {cost_notched_conforming[0]:.1f} | "
                     f"{100 * cost_notched_conforming[1]:+.2f}% | | | |")
    fig.tight_layout()
    fig.savefig(os.path.join(os.path.dirname(os.path.abspath(out)), "validation_fem_cost.png"), dpi=90)
    L.append("")
    if dem_cantilever or dem_plate:
        L.append("The DEM styles on the same bodies, against the same FEM references (the plates: the "
                 "staircase hole of the lattice, as MCA's lattice plates):\n")
        L.append("| body | style | CPU (s) | error against the FEM |")
        L.append("|---|---|---|---|")
        for style, pts in dem_cantilever.items():
            for cpu, err, m in pts:
                L.append(f"| cantilever m = {m} ({2 * m + 1} planes) | {DEM_STYLES[style]} | {cpu:.1f} | "
                         f"{100 * err:+.1f}% |")
        for style, pts in dem_plate.items():
            for cpu, err, a in pts:
                L.append(f"| plate with a hole, a = {a} d (Kt) | {DEM_STYLES[style]} | {cpu:.1f} | "
                         f"{100 * err:+.1f}% |")
        L.append("")


S3 = math.sqrt(3.0) / 2.0     # the row spacing of the 2d cantilever, in d
KAPPA = 10 * (1 + NU) / (12 + 11 * NU)


def hex_spring_layer_model(rows, offset=0.0):
    """spring_layer_model() of the 2d cantilever: N rows of hexagonally packed discs (rows along
    x), each bond carrying the axial strain at its midpoint with its pair's area and the x
    component of its force, per period d along x the in-row bond (weight 1) and the two bonds to
    the next row (1/4 each: half the x component, crossing the section every other period); the
    in-row bonds of the two surface rows scaled by 5/4 as pair_style mca scales them (the factor
    that gives the surface row the bulk's force along it), acting at offset (in row spacings)
    outward of their axes. Returns (EA, EI) against the continuum of the strip N s thick."""
    centre = (rows - 1) / 2.0
    EA = EI = 0.0
    for k in range(rows):
        surface = k in (0, rows - 1)
        w = 1.25 if surface else 1.0
        lever = abs(k - centre) + (offset if surface else 0.0)
        EA, EI = EA + w, EI + w * lever * lever
    for k in range(rows - 1):
        EA, EI = EA + 0.5, EI + 0.5 * (k + 0.5 - centre) ** 2
    return EA / (1.5 * rows), EI / (1.5 * rows ** 3 / 12.0)


def timoshenko2d(rows, kappa=KAPPA):
    """Compliance w E t / P of plane-stress Timoshenko beam theory for the 2d cantilever,
    lengths in d: thickness h = rows s, lever L = (10 rows - 1) d from the centres of the last
    clamped elements to the loaded ones."""
    h, lever = rows * S3, 10.0 * rows - 1.0
    return 4 * (lever / h) ** 3 + 2 * (1 + NU) * (lever / h) / kappa


def cantilever2d_fem():
    """Per rows, the meshes of validation/fem/cantilever2d.py (coarsest first)."""
    out = {}
    for d in glob.glob(f"{runs}/cantilever2d_rows*_j*"):
        mm = re.search(r"_rows(\d+)_j(\d+)$", d)
        if not mm or not os.path.exists(f"{d}/tip.txt"):
            continue
        info, tip = read_kv(f"{d}/info.txt"), read_kv(f"{d}/tip.txt")
        out.setdefault(int(mm.group(1)), []).append(
            dict(j=int(mm.group(2)), el=int(info["elements"]), nodes=int(info["nodes"]),
                 dof=int(info["dof"]), cpu=cpu_of(f"{d}/time.txt"), w=float(tip["tip"])))
    for rows in out:
        out[rows].sort(key=lambda r: r["j"])
    return out


def mca2d_runs(prefix="mca2d_rows"):
    """CANTILEVER2D lines of validation/in.cantilever2d: rows natoms P tip h L tip80 t."""
    out = {}
    for f in glob.glob(f"{runs}/{prefix}*.log"):
        for line in open(f):
            if line.startswith("CANTILEVER2D "):
                p = line.split()
                out[int(p[1])] = dict(natoms=int(p[2]), P=float(p[3]), w=float(p[4]),
                                      h=float(p[5]), L=float(p[6]), w80=float(p[7]),
                                      t=float(p[8]), cpu=cpu_of(f[:-4] + ".time"))
    return out


res2d = cantilever2d_fem()
if res2d:
    L.append("## 6. 2d cantilever (validation/in.cantilever2d), plane stress\n")
    L.append("Body (`validation/fem/cantilever2d.py`): the MCA beam of N rows of hexagonally packed "
             "discs (spacing d, rows along x, s = sqrt3/2 d apart, alternately starting at x = 0 and "
             "d/2, elements up to x = len = 10N d) as the union of its elements' cells, taken as "
             "strips: row k owns y_k - s/2 .. y_k + s/2 (a hexagonal cell has the area d s; the "
             "zigzag edges of the cells are not followed), thickness h = N s. The elements with "
             "x <= 1.1 d are frozen (`fix freeze`): each row's strip starts at the centre of its last "
             "frozen element (x = d, or d/2 in the rows that start at d/2) and ends d/2 beyond its "
             "last element; the body's boundary with the frozen cells (those segments, and the steps "
             "d/2 <= x <= d between rows) is clamped (u = 0). Load: P/N on the last element of each "
             "row, as a uniform shear traction on the segment of its strip through that element's "
             "centre (x = len, or len - d/2; consistent nodal forces). Tip deflection: the mean over "
             "the rows of -uy along those segments (shape-function integration), MCA's mean over its "
             "loaded elements. Plane stress, nu = 0.3: the compliance w E t / P (t the thickness) is "
             "dimensionless.\n")
    slab = f"{runs}/cantilever2d_slab_rows3_j4/tip.txt"
    thin = [r for r in res2d.get(3, []) if r["j"] == 4]
    slab_text = ""
    if os.path.exists(slab) and thin:
        slab_text = (f" (the mesh j = 4 of 3 rows as a slab 1 d thick: "
                     f"{100 * (float(read_kv(slab)['tip']) / thin[0]['w'] - 1):+.2f}%)")
    L.append("Mesh: CPS8 (8-node plane-stress quadrilaterals, full integration), structured, on a "
             "grid of d/(2j) in x and s/j in y (every breakpoint of the body is a grid line), "
             "refined by 2 up to 65000 elements (`EMAX2D`). ccx expands plane elements into one "
             "layer of 20-node bricks of the section's thickness, a slab with free faces, in plane "
             "stress as it gets thin: 0.01 d here" + slab_text + ". CPU and Richardson as in "
             "section 1.\n")
    ref2d = {}
    for rows in sorted(res2d):
        meshes = res2d[rows]
        fin = meshes[-1]["w"]
        L.append(f"### {rows} rows: {10 * rows} d long, h = {rows * S3:.4f} d\n")
        L.append("| mesh j | elements | nodes | DOF | CPU (s) | tip compliance w E t / P | change against finest | against Richardson |")
        L.append("|---|---|---|---|---|---|---|---|")
        if len(meshes) < 3:
            for r in meshes:
                L.append(f"| {r['j']} | {r['el']} | {r['nodes']} | {r['dof']} | {r['cpu']:.2f} | "
                         f"{r['w']:.6f} | {100 * (r['w'] / fin - 1):+.4f}% | |")
            L.append("")
            continue
        p, wext = richardson([r["w"] for r in meshes])
        ref2d[rows] = wext
        for r in meshes:
            L.append(f"| {r['j']} | {r['el']} | {r['nodes']} | {r['dof']} | {r['cpu']:.2f} | {r['w']:.6f} | "
                     f"{100 * (r['w'] / fin - 1):+.4f}% | {100 * (r['w'] / wext - 1):+.4f}% |")
        L.append(f"| Richardson (p = {p:.2f}) | | | | | {wext:.6f} | {100 * (wext / fin - 1):+.4f}% | |")
        if len(meshes) >= 4:
            p0, w0 = richardson([r["w"] for r in meshes[:-1]])
            L.append(f"\nRichardson from the three meshes before (j = {meshes[-4]['j']}, "
                     f"{meshes[-3]['j']}, {meshes[-2]['j']}): {w0:.6f} (p = {p0:.2f}), "
                     f"{100 * (w0 / wext - 1):+.4f}% against the one above.")
        L.append("")
    mca2d = mca2d_runs()
    if mca2d and ref2d:
        E2d = float(open(f"{runs}/mca2d_E.txt").read())
        shear_5_6 = max(abs(timoshenko2d(r, 5.0 / 6.0) / timoshenko2d(r) - 1) for r in mca2d)
        L.append("### MCA against FEM\n")
        L.append("MCA: `cd validation && ../build/lmp -in in.cantilever2d -var vdir $PWD -var rows N` "
                 f"(1 MPI rank; target material nu030: E = {E2d:g} Pa, nu = 0.3, `pair_style mca "
                 "plane stress thickness` d; load P giving 1.4 MPa bending stress at the clamp; "
                 "relaxed as validation/in.cantilever). Compliance: MCA's tip deflection times E t / P. "
                 "FEM: the Richardson value above. Timoshenko: plane stress, h = N s, lever L = "
                 "(10N - 1) d from the centres of the last clamped elements to the loaded ones (the "
                 "same in every row), shear coefficient 10(1 + nu)/(12 + 11 nu) as in section 1 (5/6: "
                 f"at most {100 * shear_5_6:.2f}% more); it knows neither the steps of the clamp nor "
                 "those of the loaded end.\n")
        axial2d = mca2d_runs("mca2d_axial_rows")
        L.append("| rows | elements | P (N) | MCA tip (m) | MCA compliance | FEM compliance | MCA / FEM - 1 | Timoshenko | MCA / Timoshenko - 1 | Timoshenko / FEM - 1 | last 20% | CPU (s) | surface bonds on their axes: MCA / FEM - 1, CPU (s) |")
        L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        def compliance(r):
            return r["w"] * E2d * r["t"] / r["P"]
        error2d, error2d_axial = {}, {}
        for rows in sorted(mca2d):
            r = mca2d[rows]
            c = compliance(r)
            wf = ref2d.get(rows, float("nan"))
            wt = timoshenko2d(rows)
            error2d[rows] = c / wf - 1
            a = axial2d.get(rows)
            error2d_axial[rows] = compliance(a) / wf - 1 if a else float("nan")
            L.append(f"| {rows} | {r['natoms']} | {r['P']:.5g} | {r['w']:.5e} | {c:.1f} | {wf:.1f} | "
                     f"{100 * error2d[rows]:+.2f}% | {wt:.1f} | {100 * (c / wt - 1):+.2f}% | "
                     f"{100 * (wt / wf - 1):+.2f}% | {100 * (r['w'] / r['w80'] - 1):+.2f}% | "
                     f"{r['cpu']:.1f} | {100 * error2d_axial[rows]:+.2f}%, "
                     f"{a['cpu'] if a else float('nan'):.1f} |")
        L.append("")
        rs = sorted(mca2d)
        def pct(values, digits=2):
            return " / ".join(f"{100 * v:+.{digits}f}%" for v in values)
        L.append("'last 20%': as in section 1. Why the bonds of the surface rows act at offset contact "
                 "points (`hex_spring_layer_model()` of validation/fem/report.py): the spring model of "
                 "section 1 on the hexagonal rows, the in-row bonds of the surface rows scaled by 5/4 as "
                 "pair_style mca scales them. Its axial stiffness is exact; its bending stiffness is "
                 "short by 1/EI - 1 = " + pct([1 / hex_spring_layer_model(r)[1] - 1 for r in rs], 1)
                 + " at " + " / ".join(str(r) for r in rs) + " rows, as MCA with the surface bonds "
                 "on their axes (" + pct([error2d_axial[r] for r in rs], 1) + "), a term in "
                 "1/rows^2 (exactly: the model's EI lacks (rows/4 - 1/8) of the bonds' weight times "
                 "the row spacing squared); an offset of 1/10 of the row spacing outward removes it "
                 "(there: " + pct([1 / hex_spring_layer_model(r, 0.1)[1] - 1 for r in rs])
                 + "). MCA with it: " + pct([error2d[r] for r in rs]) + ".\n")


def times(pattern, exclude=None):
    """Sums of CPU (user + sys) and wall time of the runs whose time files match (and whose
    names do not start with exclude)."""
    cpu = wall = 0.0
    for f in glob.glob(pattern):
        if exclude and os.path.basename(f).startswith(exclude):
            continue
        v = [float(x) for x in open(f).read().split()[:3]]
        cpu, wall = cpu + v[0] + v[1], wall + v[2]
    return cpu, wall


fc, fw = times(f"{runs}/*_n*/time.txt")
pc, pw = times(f"{runs}/plate_a*_N*/time.txt")
nc, nw = times(f"{runs}/notched*_h*/time.txt")
mc, mw = times(f"{runs}/*.time", exclude="mca2d_")
L.append("## Runtime\n")
L.append(f"`bash scripts/validate-fem.sh` on this machine (2 cores, shared with other jobs), the sums over "
         f"its runs: cantilever FEM {fc:.0f} s CPU, {fw:.0f} s wall; plate FEM {pc:.0f} s CPU, {pw:.0f} s "
         f"wall; notched bar FEM {nc:.0f} s CPU, {nw:.0f} s wall; MCA (2 MPI ranks) {mc:.0f} s CPU, "
         f"{mw:.0f} s wall; in all {(fw + pw + nw + mw) / 60:.0f} minutes "
         "wall, most of it the finest cantilever mesh.\n")
c2c, c2w = times(f"{runs}/cantilever2d_*/time.txt")
m2c, m2w = times(f"{runs}/mca2d_*.time")
if c2w or m2w:
    L.append(f"The 2d cantilever (section 6): FEM {c2c:.0f} s CPU, {c2w:.0f} s wall; MCA (1 MPI rank) "
             f"{m2c:.0f} s CPU, {m2w:.0f} s wall; {(c2w + m2w) / 60:.0f} minutes wall more "
             "(`CANTILEVER2D_ONLY=1` runs that stage alone).\n")
L.append("""## Not done yet

- The plate with the staircase hole the lattice cuts (the union of the remaining elements'
  hexagonal cells): the FEM here has the nominal circular hole only.
- The notched bar at other resolutions (each its own staircase body, or its own conforming
  packing).
- The cantilever's finest mesh (n = 16) for m = 1, 2 and 4 (`NMAX=16`; each costs what m = 3's
  n = 16 above does, and several GB of memory): their references are extrapolated from n = 2, 4, 8.
""")
open(out, "w").write("\n".join(L).rstrip("\n") + "\n")
