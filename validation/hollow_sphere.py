#!/usr/bin/python3
"""Hollow elastic sphere under internal pressure (validation/in.hollow_sphere) against Lame's
solution at the element centres:
    sigma_rr = p a^3/(b^3 - a^3) (1 - b^3/r^3),  sigma_tt = p a^3/(b^3 - a^3) (1 + b^3/(2 r^3)).
Reads sphere_PACKING_raN_S.dump (S = 2, 3: after 20 and 30 breathing-mode times 1/omega of the
hold) in the current folder and times.txt (per run 'packing ra elements net_force user system
wall', from scripts/validate-sphere.sh), prints the page's verdict and markdown tables.

Each element's radial and hoop stress from its stress tensor, rhat the unit radial vector at its
centre: sigma_rr = rhat.sigma.rhat, sigma_tt = (trace - sigma_rr)/2 (the mean of the two hoop
directions). Rows by the distance of the centre from the bore, u = r - a, and from the outer
surface, v = b - r (in d): the bore row u < 0.75 and the outer row v < 0.75 (the surface layers:
a conforming packing puts them at half a layer, 0.41 d, the next elements at 0.8 d and more),
the interior the rest, and the interior in shells of width d from u = 0.75 (the last one up to
v = 0.75, 1 to 2 d wide). Static: the change of each element's hoop stress between the dumps at
20/omega and 30/omega. Where the loaded open sides lie: sum V tr(sigma) = 4 pi p R^3 (below).
The surface rows' elements whose trace scale is 1 (compute mca/atom tscale), against the others.
Patch tests (validation/in.hollow_sphere_patch, patch_FIELD_raN.dump): the stresses of an exact
field imposed on the centres, per row against the field's: the hoop stress ratio and the
mean-stress error over p."""
import glob
import os
import re
import numpy as np

d, p = 1e-3, 1.0e8
ROW_DEPTH = 0.75    # d: the bore and outer rows
TARGET = 0.03       # issue 32: every shell's mean within 3% of Lame at a = 10 d, closer at 20 d


def lame(r, a, b):
    c = p * a**3 / (b**3 - a**3)
    return c * (1 - b**3 / r**3), c * (1 + b**3 / (2 * r**3))


PATCH_FIELDS = ("uniform", "cavity", "lame")


def patch_field(field, r, a, b):
    """hoop stress and mean stress of the exact fields of in.hollow_sphere_patch"""
    c = p * a**3 / (b**3 - a**3)
    cavity_tt = c * b**3 / (2 * r**3)    # 2 G B / r^3
    if field == "uniform":
        return -p + 0 * r, -p + 0 * r
    if field == "cavity":
        return cavity_tt, 0 * r
    return lame(r, a, b)[1], c + 0 * r


def voigt_tensors(data, first):
    """N x 3 x 3 tensors from six Voigt columns (xx yy zz xy xz yz) from column first on"""
    s = np.empty((len(data), 3, 3))
    for k, (i, j) in enumerate([(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]):
        s[:, i, j] = s[:, j, i] = data[:, first + k]
    return s


def read(name):
    """centres (N x 3), diameters, stress tensors (N x 3 x 3), cell volumes, trace scales and the
    fabric-corrected stress tensors (compute mca/atom cxx ... cyz; None if the dump has none) of a
    dump of in.hollow_sphere or in.hollow_sphere_patch"""
    data = np.loadtxt(name, skiprows=9)
    corrected = voigt_tensors(data, 13) if data.shape[1] >= 19 else None
    return data[:, 1:4], data[:, 4], voigt_tensors(data, 5), data[:, 11], data[:, 12], corrected


def packing_centres(name):
    """the element centres of a data file of scripts/conforming_packing.py, by atom ID (the
    dumps are sorted by it)"""
    lines = open(name).read().split("Atoms")[1].splitlines()[1:]
    rows = [line.split() for line in lines if line.strip()]
    ids = np.array([int(row[0]) for row in rows])
    return np.array([[float(v) for v in row[-3:]] for row in rows])[np.argsort(ids)]


def lame_displacement(r, a, b):
    """Lame's radial displacement A r + B / r^2 (K and G of validation/hollow_sphere.mca)"""
    E, nu = 2.0e11, 0.3
    K, G = E / (3 * (1 - 2 * nu)), E / (2 * (1 + nu))
    return p * a**3 / (b**3 - a**3) * (r / (3 * K) + b**3 / (4 * G * r**2))


def radial_hoop(x, s):
    r = np.linalg.norm(x, axis=1)
    n = x / r[:, None]
    srr = np.einsum("ni,nij,nj->n", n, s, n)
    return r, srr, 0.5 * (np.trace(s, axis1=1, axis2=2) - srr)


def cell(q):
    return f"{q.mean():.3f} ({q.std():.3f}; {q.min():.2f} .. {q.max():.2f})"


times = {}
try:
    for line in open("times.txt"):
        packing, ra, n, force, user, system, wall = line.split()
        times[(packing, int(ra))] = (int(n), float(force), float(user) + float(system), float(wall))
except FileNotFoundError:
    pass

runs = sorted({(m[0], int(m[1])) for f in glob.glob("sphere_*_ra*_3.dump")
               for m in re.findall(r"sphere_(\w+?)_ra(\d+)_3", f)},
              key=lambda run: (run[0] != "conforming", run[1]))
results = []
for packing, ra in runs:
    a, b = ra * d, 2 * ra * d
    x, diameter, s, volume, trace_scale, corrected = read(f"sphere_{packing}_ra{ra}_3.dump")
    r, srr, stt = radial_hoop(x, s)
    x2, _, s2, _, _, _ = read(f"sphere_{packing}_ra{ra}_2.dump")
    stt_before = radial_hoop(x2, s2)[2]
    srr_lame, stt_lame = lame(r, a, b)
    ratio = stt / stt_lame
    u, v = (r - a) / d, (b - r) / d
    rows = {"bore": u < ROW_DEPTH, "outer": v < ROW_DEPTH}
    rows["interior"] = ~(rows["bore"] | rows["outer"])
    # shells of width d between the rows, the last one up to the outer row (up to 2 d wide)
    edges = np.arange(ROW_DEPTH, (b - a) / d - ROW_DEPTH - 1.0, 1.0)
    edges = np.append(edges, (b - a) / d - ROW_DEPTH)
    shells = [("bore row", rows["bore"])]
    for lo, hi in zip(edges[:-1], edges[1:]):
        shells.append((f"{lo:.2f} .. {hi:.2f}", rows["interior"] & (u >= lo) & (u < hi)))
    shells.append(("outer row", rows["outer"]))
    worst = max(shells, key=lambda shell: abs(ratio[shell[1]].mean() - 1))
    # the body the cells fill: its bore where the loaded open sides are (below), its outer
    # radius from the cells' volume
    moment = (volume * np.trace(s, axis1=1, axis2=2)).sum() / (4 * np.pi * p * a**3)
    a_cells = a * moment ** (1 / 3)
    b_cells = (3 * volume.sum() / (4 * np.pi) + a_cells**3) ** (1 / 3)
    bulk = trace_scale > 0.9999
    n, force, cpu, wall = times.get((packing, ra), (len(r), np.nan, np.nan, np.nan))
    # the radial displacement from the packing (a lattice is made in the input: no file)
    displacement = None
    if os.path.exists(f"sphere_c{ra}.data") and packing == "conforming":
        x0 = packing_centres(f"sphere_c{ra}.data")
        r0 = np.linalg.norm(x0, axis=1)
        u_r = np.einsum("ni,ni->n", x - x0, x0 / r0[:, None]) / lame_displacement(r0, a, b)
        displacement = {k: u_r[m].mean() for k, m in rows.items()}
    if corrected is not None:
        corrected = {k: (radial_hoop(x, corrected)[2] / stt_lame)[m] for k, m in rows.items()}
    results.append(dict(
        corrected=corrected,
        displacement=displacement,
        packing=packing, ra=ra, n=n, force=force, cpu=cpu, wall=wall,
        rows={k: (ratio[m], srr[m] / p, srr_lame[m] / p, diameter[m] / d) for k, m in rows.items()},
        worst=(worst[0], ratio[worst[1]].mean()),
        shells=[(name, m.sum(), ratio[m], (r[m].mean() - a) / d, srr[m].mean() / p,
                 srr_lame[m].mean() / p) for name, m in shells],
        drift=np.abs(stt - stt_before).max() / p,
        fill=volume.sum() / (4 * np.pi / 3 * (b**3 - a**3)),
        moment=moment,
        filled={k: (stt / lame(r, a_cells, b_cells)[1])[m].mean() for k, m in rows.items()},
        # surface elements whose cell keeps the trace scale 1 of the bulk, and the others
        unscaled={k: [(m & bulk).sum() / m.sum(), ratio[m & bulk], ratio[m & ~bulk]]
                  for k, m in rows.items() if k != "interior"},
        drift_rows=max(abs(ratio[m].mean() - (stt_before / stt_lame)[m].mean())
                       for m in rows.values())))

conforming = {run["ra"]: run for run in results if run["packing"] == "conforming"}


def deviation(ra):
    return abs(conforming[ra]["worst"][1] - 1)


def summary(ra):
    run = conforming[ra]
    rows = run["rows"]
    return (f"at a = {ra} d the bore row carries {rows['bore'][0].mean():.3f} of Lame's hoop stress, "
            f"the interior {rows['interior'][0].mean():.3f}, the outer row "
            f"{rows['outer'][0].mean():.3f}; the worst shell ({run['worst'][0]}) is "
            f"{100 * (run['worst'][1] - 1):+.1f}%")


verdict = []
if 10 in conforming:
    ok = deviation(10) <= TARGET
    verdict.append(f"{summary(10)}: {'PASS' if ok else 'FAIL'}")
else:
    verdict.append("a = 10 d was not run")
if 20 in conforming:
    ok = deviation(20) <= TARGET and (10 not in conforming or deviation(20) < deviation(10))
    verdict.append(f"{summary(20)}: {'PASS' if ok else 'FAIL'}")
else:
    verdict.append("a = 20 d was not run")
print("**Verdict** against the target (issue 32: within 3% of Lame at the element centres in every "
      "shell, the bore and outer rows included, at a = 10 d, and closer at a = 20 d), conforming "
      "packing: " + "; ".join(verdict) + ".")
print()
if conforming:
    print("The body the cells fill is not the nominal shell (checks below: its bore R where the loaded "
          "open sides are, its outer radius b' from the cells' volume). Against Lame's solution for "
          "that body, the conforming packing's bore row, interior and outer row carry " +
          "; ".join(f"{run['filled']['bore']:.3f}, {run['filled']['interior']:.3f}, "
                    f"{run['filled']['outer']:.3f} at a = {ra} d" for ra, run in conforming.items()) +
          " of the hoop stress at their centres.")
    print()
print("Hoop stress of the elements against Lame's at their centres, sigma_tt / sigma_tt(Lame): "
      "mean (standard deviation; lowest .. highest) per row; the radial stress of the surface "
      "rows, mean sigma_rr / p of the elements and of Lame's solution at their centres; the shell "
      "of the profiles below that is furthest from Lame (u = r - a, in d); the elements (the mean "
      "diameter / d of the bore row, interior, outer row); CPU time (user + system of mpirun and "
      "its 2 ranks, the packing included) and wall time.")
print()
print("| packing | a / d | bore row | interior | outer row | sigma_rr / p, bore row: MCA, Lame "
      "| outer row: MCA, Lame | worst shell: mean ratio | elements (diameters / d) | CPU (s) "
      "| wall (s) |")
print("|---" * 11 + "|")
for run in results:
    rows = run["rows"]
    ratios = " | ".join(cell(rows[k][0]) for k in ("bore", "interior", "outer"))
    radial = " | ".join(f"{rows[k][1].mean():+.3f}, {rows[k][2].mean():+.3f}" for k in ("bore", "outer"))
    sizes = ", ".join(f"{rows[k][3].mean():.2f}" for k in ("bore", "interior", "outer"))
    print(f"| {run['packing']} | {run['ra']} | {ratios} | {radial} | {run['worst'][0]}: "
          f"{run['worst'][1]:.3f} | {run['n']} ({sizes}) | {run['cpu']:.0f} | {run['wall']:.0f} |")
print()
print("Checks. Static state: the largest change of an element's hoop stress between the dumps at "
      "20/omega and 30/omega of the hold (in units of p), and of a row's mean ratio. The net force "
      "of the pressure on the closed bore at the end (0 on the exact sphere), over p 4 pi a^2. "
      "The body: the cells' volume over the shell's, 4/3 pi (b^3 - a^3); and where the loaded "
      "open sides are, from the elements' stresses: in static equilibrium sum V tr(sigma) over "
      "the elements is the pressure's moment P sum x.n dA over the open sides, 4 pi p R^3 if they "
      "enclose a sphere of radius R (Lame's field gives 4 pi p a^3), so R = a (sum V tr(sigma) / "
      "(4 pi p a^3))^(1/3).")
print()
print("| packing | a / d | largest change of an element's sigma_tt / p | of a row's mean ratio "
      "| net force of the pressure / (p 4 pi a^2) | cells / shell volume "
      "| sum V tr(sigma) / (4 pi p a^3) | R - a (d) |")
print("|---" * 8 + "|")
for run in results:
    radius = run["ra"] * (run["moment"] ** (1 / 3) - 1)
    print(f"| {run['packing']} | {run['ra']} | {run['drift']:.1e} | {run['drift_rows']:.1e} "
          f"| {run['force']:.1e} | {run['fill']:.4f} | {run['moment']:.4f} | {radius:+.3f} |")
print()
fabric = [run for run in results if run["corrected"]]
if fabric:
    print("The same runs with the stress corrected for each cell's fabric (compute mca/atom cxx ... "
          "cyz: the stress that the element's bonds carry, exact for a uniform stress in any cell; "
          "[compute mca/atom](compute_mca_atom.md)), against the averaged stress (4) above: hoop "
          "stress against Lame's at the centres, mean (standard deviation).")
    print()
    print("| packing | a / d | bore row: (4) | corrected | interior: (4) | corrected "
          "| outer row: (4) | corrected |")
    print("|---" * 8 + "|")
    for run in fabric:
        cells = " | ".join(f"{run['rows'][k][0].mean():.3f} ({run['rows'][k][0].std():.3f}) | "
                           f"{run['corrected'][k].mean():.3f} ({run['corrected'][k].std():.3f})"
                           for k in ("bore", "interior", "outer"))
        print(f"| {run['packing']} | {run['ra']} | {cells} |")
    print()
    ours = [run for run in fabric if run["packing"] == "conforming"]
    if ours:
        shifts = [run["corrected"]["bore"].mean() - run["rows"]["bore"][0].mean() for run in ours]
        print("On the conforming packings the correction makes the bore row's elements scatter " +
              ", ".join(f"{run['corrected']['bore'].std() / run['rows']['bore'][0].std():.2f}"
                        for run in ours) +
              " times as much as with (4) (a = " + ", ".join(str(run["ra"]) for run in ours) +
              " d), and moves its mean by " + ", ".join(f"{s:+.3f}" for s in shifts) +
              (": the deficit is not the fabric's weighting of single cells."
               if all(abs(s) < 0.01 for s in shifts) else "."))
        print()
moved = [run for run in results if run["displacement"]]
if moved:
    print("Where the elements went: the mean radial displacement of each row, from the packing to "
          "the end of the hold, against Lame's at the initial radius of each element.")
    print()
    print("| packing | a / d | bore row | interior | outer row |")
    print("|---" * 5 + "|")
    for run in moved:
        print(f"| {run['packing']} | {run['ra']} | " +
              " | ".join(f"{run['displacement'][k]:.4f}" for k in ("bore", "interior", "outer")) +
              " |")
    print()
print("Trace scale of the surface rows ([pair_style mca](pair_style_mca.md), \"Free surfaces\": below 1 "
      "where the body ends, 1 in the bulk and where a cell is open towards listed neighbours it is "
      "not bonded to): the share of each row whose elements keep 1, and the mean hoop stress "
      "ratio of those and of the others.")
print()
print("| packing | a / d | bore row: trace scale 1 | their sigma_tt / Lame | the others' | outer row: "
      "trace scale 1 | their sigma_tt / Lame | the others' |")
print("|---" * 8 + "|")


def share(q):
    return f"{q.mean():.3f}" if len(q) else "-"


for run in results:
    cells = " | ".join(f"{100 * run['unscaled'][k][0]:.1f}% | {share(run['unscaled'][k][1])} | "
                       f"{share(run['unscaled'][k][2])}" for k in ("bore", "outer"))
    print(f"| {run['packing']} | {run['ra']} | {cells} |")
for run in results:
    print()
    print(f"Profile, {run['packing']} packing, a = {run['ra']} d: the bore row, the interior in "
          "shells of width d by the distance u = r - a of the centres from the bore, the outer row.")
    print()
    print("| shell (u in d) | elements | mean u (d) | sigma_tt / Lame | sigma_rr / p: MCA, Lame |")
    print("|---|---|---|---|---|")
    for name, count, q, mean_u, mca_rr, lame_rr in run["shells"]:
        print(f"| {name} | {count} | {mean_u:.2f} | {cell(q)} | {mca_rr:+.3f}, {lame_rr:+.3f} |")

patches, patches_corrected = {}, {}
for ra in sorted(conforming):
    a, b = ra * d, 2 * ra * d
    for field in PATCH_FIELDS:
        try:
            x, _, s, _, _, corrected = read(f"patch_{field}_ra{ra}.dump")
        except OSError:
            continue
        r, _, stt = radial_hoop(x, s)
        exact_tt, exact_mean = patch_field(field, r, a, b)
        mean_error = (np.trace(s, axis1=1, axis2=2) / 3 - exact_mean) / p
        u, v = (r - a) / d, (b - r) / d
        rows = {"bore": u < ROW_DEPTH, "second": (u >= ROW_DEPTH) & (u < ROW_DEPTH + 1),
                "interior": (u >= ROW_DEPTH + 1) & (v >= ROW_DEPTH), "outer": v < ROW_DEPTH}
        patches[(ra, field)] = {k: ((stt / exact_tt)[m].mean(), mean_error[m].mean())
                                for k, m in rows.items()}
        if corrected is not None:
            patches_corrected[(ra, field)] = {
                k: (radial_hoop(x, corrected)[2] / exact_tt)[m].mean() for k, m in rows.items()}
if patches:
    print()
    print("Patch tests on the conforming packings (validation/in.hollow_sphere_patch: the field "
          "imposed on the centres, the stresses at once, no relaxation): per row, the mean hoop "
          "stress ratio against the field's at the centres, and the mean-stress error "
          "(tr(sigma)/3 - the field's)/p; the bore row of the relaxed run beside them.")
    print()
    print("| a / d | field | bore row | second shell (0.75 .. 1.75 d) | interior | outer row "
          "| bore row, relaxed run under p | hoop stress corrected for the fabric: bore row, "
          "second shell, outer row |")
    print("|---" * 8 + "|")
    for (ra, field), rows in patches.items():
        cells = " | ".join(f"{rows[k][0]:.3f}, {rows[k][1]:+.4f}"
                           for k in ("bore", "second", "interior", "outer"))
        relaxed = conforming[ra]["rows"]["bore"][0].mean() if field == "lame" else None
        fixed = patches_corrected.get((ra, field))
        fixed = ", ".join(f"{fixed[k]:.3f}" for k in ("bore", "second", "outer")) if fixed else "-"
        print(f"| {ra} | {field} | {cells} | {'-' if relaxed is None else f'{relaxed:.3f}'} "
              f"| {fixed} |")
    lame_runs = [ra for ra in conforming if (ra, "lame") in patches]
    if lame_runs:
        print()
        print("In Lame's field imposed, the bore row carries " +
              ", ".join(f"{patches[(ra, 'lame')]['bore'][0]:.3f}" for ra in lame_runs) +
              " of Lame's hoop stress at a = " + ", ".join(str(ra) for ra in lame_runs) +
              " d, against " + ", ".join(f"{conforming[ra]['rows']['bore'][0].mean():.3f}"
                                       for ra in lame_runs) +
              " in the relaxed run, and its mean stress is off by " +
              ", ".join(f"{patches[(ra, 'lame')]['bore'][1]:+.4f} p" for ra in lame_runs) +
              "; in the cavity field by " +
              ", ".join(f"{patches[(ra, 'cavity')]['bore'][1]:+.4f} p" for ra in lame_runs
                        if (ra, "cavity") in patches) +
              ", under the uniform pressure by " +
              ", ".join(f"{patches[(ra, 'uniform')]['bore'][1]:+.4f} p" for ra in lame_runs
                        if (ra, "uniform") in patches) + ".")
        print()
        relaxed = [conforming[ra]["rows"]["bore"][0].mean() for ra in lame_runs]
        imposed = [patches[(ra, "lame")]["bore"][0] for ra in lame_runs]
        falls = all(abs(1 - q2) < abs(1 - q1) for q1, q2 in zip(imposed, imposed[1:]))
        print("So the relaxed bore row's deficit against Lame (" +
              ", ".join(f"{100 * (1 - q):.1f}%" for q in relaxed) + ") has two parts. "
              "The elements' reading of the imposed field, " +
              ", ".join(f"{100 * (1 - q):.1f}%" for q in imposed) +
              (", which falls as the elements shrink" if falls else "") +
              ": an error of the bore cells' mean stress, small where the stress is isotropic (the "
              "uniform pressure) and as large as in Lame's field where it is deviatoric with a "
              "normal traction on the surface (the cavity field, which has no mean stress), the "
              "state of a pressed curved surface. And the relaxation under the load, which moves "
              "the elements off the imposed field: " +
              ", ".join(f"{100 * (q - r):.1f}%" for q, r in zip(imposed, relaxed)) + ".")
        moves = [conforming[ra]["displacement"] for ra in lame_runs]
        if all(moves):
            print()
            print("The bore row moves as the interior does: its mean radial displacement is " +
                  ", ".join(f"{100 * (m['bore'] / m['interior'] - 1):+.1f}%" for m in moves) +
                  " off the interior's (against Lame's at each element; table 'Where the elements "
                  "went'). So its hoop strain is the body's, and the deficit is in the stress "
                  "its cells make of it, not in the deformation.")
