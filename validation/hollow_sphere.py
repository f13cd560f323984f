#!/usr/bin/python3
"""Hollow elastic sphere under internal pressure (validation/in.hollow_sphere) against Lame's
solution at the element centres:
    sigma_rr = p a^3/(b^3 - a^3) (1 - b^3/r^3),  sigma_tt = p a^3/(b^3 - a^3) (1 + b^3/(2 r^3)).
Reads sphere_PACKING_raN_S.dump (S = 1, 2, 3: after 10, 20, 30 breathing-mode times 1/omega of
the hold) in the current folder and times.txt ('packing ra elements user sys wall' per run, from
scripts/validate-sphere.sh), prints the page's markdown tables.

Each element's radial and hoop stress from its stress tensor, rhat the unit radial vector at its
centre: sigma_rr = rhat.sigma.rhat, sigma_tt = (trace - sigma_rr)/2 (the mean of the two hoop
directions). Rows by the distance of the centre from the bore, u = r - a, and from the outer
surface, v = b - r (in d): the bore row u < 0.75 and the outer row v < 0.75 (the surface layers:
a conforming packing puts them at half a layer, 0.41 d, with the next elements at 0.8 d and
more), the interior the rest, and the interior in shells of width d from u = 0.75. Static: the
change of each element's hoop stress between the dumps at 20/omega and 30/omega."""
import glob
import re
import numpy as np

d, p = 1e-3, 1.0e8
ROW_DEPTH = 0.75    # d: the bore and outer rows


def lame(r, a, b):
    c = p * a**3 / (b**3 - a**3)
    return c * (1 - b**3 / r**3), c * (1 + b**3 / (2 * r**3))


def read(name):
    """centres (N x 3), diameters, stress tensors (N x 3 x 3) of a dump of in.hollow_sphere"""
    data = np.loadtxt(name, skiprows=9)
    s = np.empty((len(data), 3, 3))
    for k, (i, j) in enumerate([(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]):
        s[:, i, j] = s[:, j, i] = data[:, 5 + k]
    return data[:, 1:4], data[:, 4], s


def radial_hoop(x, s):
    r = np.linalg.norm(x, axis=1)
    n = x / r[:, None]
    srr = np.einsum("ni,nij,nj->n", n, s, n)
    return r, srr, 0.5 * (np.trace(s, axis1=1, axis2=2) - srr)


times = {}
try:
    for line in open("times.txt"):
        packing, ra, n, user, system, wall = line.split()
        times[(packing, int(ra))] = (int(n), float(user) + float(system), float(wall))
except FileNotFoundError:
    pass

runs = sorted({(m[0], int(m[1])) for f in glob.glob("sphere_*_ra*_3.dump")
               for m in re.findall(r"sphere_(\w+?)_ra(\d+)_3", f)},
              key=lambda run: (run[0] != "conforming", run[1]))
summary, profiles = [], []
for packing, ra in runs:
    a, b = ra * d, 2 * ra * d
    x, diameter, s = read(f"sphere_{packing}_ra{ra}_3.dump")
    r, srr, stt = radial_hoop(x, s)
    stt_before = radial_hoop(*read(f"sphere_{packing}_ra{ra}_2.dump")[::2])[2]
    srr_lame, stt_lame = lame(r, a, b)
    ratio = stt / stt_lame
    u, v = (r - a) / d, (b - r) / d
    rows = {"bore": u < ROW_DEPTH, "outer": v < ROW_DEPTH}
    rows["interior"] = ~(rows["bore"] | rows["outer"])
    shells = []
    for lo in np.arange(ROW_DEPTH, (b - a) / d, 1.0):
        pick = rows["interior"] & (u >= lo) & (u < lo + 1.0)
        if pick.any():
            shells.append((lo, pick))
    every = [("bore row", rows["bore"])] + [(f"{lo:.2f}", pick) for lo, pick in shells] + \
        [("outer row", rows["outer"])]
    worst = max(every, key=lambda shell: abs(ratio[shell[1]].mean() - 1))
    drift = np.abs(stt - stt_before).max() / p
    drift_rows = max(abs(ratio[pick].mean() - (stt_before / stt_lame)[pick].mean())
                     for pick in rows.values())
    n, cpu, wall = times.get((packing, ra), (len(r), np.nan, np.nan))
    summary.append((packing, ra, n, cpu, wall, {k: (ratio[m], srr[m] / p, srr_lame[m] / p,
                                                     diameter[m] / d) for k, m in rows.items()},
                    worst[0], ratio[worst[1]].mean(), drift, drift_rows))
    profiles.append((packing, ra, [(name, pick.sum(), ratio[pick], (r[pick].mean() - a) / d,
                                    srr[pick].mean() / p, srr_lame[pick].mean() / p)
                                   for name, pick in every]))


def cell(q):
    return f"{q.mean():.3f} ({q.std():.3f}; {q.min():.2f} .. {q.max():.2f})"


print("Hoop stress of the elements against Lame's at their centres, sigma_tt / sigma_tt(Lame): mean "
      "(standard deviation; lowest .. highest) per row; the radial stress of the surface rows, "
      "mean sigma_rr / p of the elements and of Lame's at their centres; the worst shell of the "
      "profile (below); elements (mean diameter / d per row: bore, interior, outer), CPU time "
      "(user + system of mpirun and its 2 ranks, packing included) and wall time.")
print()
print("| packing | a / d | bore row | interior | outer row | sigma_rr / p, bore row: MCA, Lame | outer row: MCA, Lame | worst shell (u = r - a in d): mean ratio | elements (diameters / d) | CPU (s) | wall (s) |")
print("|---" * 11 + "|")
for packing, ra, n, cpu, wall, rows, worst_name, worst_ratio, _, _ in summary:
    cells = " | ".join(cell(rows[k][0]) for k in ("bore", "interior", "outer"))
    radial = " | ".join(f"{rows[k][1].mean():+.3f}, {rows[k][2].mean():+.3f}" for k in ("bore", "outer"))
    sizes = ", ".join(f"{rows[k][3].mean():.2f}" for k in ("bore", "interior", "outer"))
    print(f"| {packing} | {ra} | {cells} | {radial} | {worst_name}: {worst_ratio:.3f} | {n} ({sizes}) "
          f"| {cpu:.0f} | {wall:.0f} |")
print()
print("Static state: the largest change of an element's hoop stress between the dumps at 20/omega "
      "and 30/omega of the hold, in units of p, and the largest change of a row's mean ratio.")
print()
print("| packing | a / d | largest change of an element's sigma_tt / p | of a row's mean ratio |")
print("|---|---|---|---|")
for packing, ra, *_, drift, drift_rows in summary:
    print(f"| {packing} | {ra} | {drift:.1e} | {drift_rows:.1e} |")
for packing, ra, shells in profiles:
    print()
    print(f"Profile, {packing} packing, a = {ra} d: the bore row, shells of width d by the distance "
          "u = r - a of the centres from the bore (the shell's lower bound), the outer row.")
    print()
    print("| shell | elements | mean u (d) | sigma_tt / Lame | sigma_rr / p: MCA, Lame |")
    print("|---|---|---|---|---|")
    for name, count, q, mean_u, mca_rr, lame_rr in shells:
        print(f"| {name} | {count} | {mean_u:.2f} | {cell(q)} | {mca_rr:+.3f}, {lame_rr:+.3f} |")
