#!/usr/bin/python3
"""Thick-walled cylinder (plane strain, von Mises, elastic-perfectly plastic) against Hill's
solution: first yield at p_e = k (1 - a^2/b^2), and the plastic front at radius c when
p = k (1 - c^2/b^2 + 2 ln(c/a)), k = yield/sqrt(3). Reads the cyl_raN_LL.dump files of
in.cylinder (and times.txt: 'ra elements seconds'), writes cylinder.png, prints a markdown table.

Two packings: the lattice's (cyl_raN_LL.dump, a staircase bore) and the conforming one
(cyl_cN_LL.dump, round bore and outer surface). First yield: in the elastic range the largest
stress intensity grows in proportion to p, so p_e = p / max(sint)/yield at the last elastic load
level; against Hill's p_e (the bore, r = a) and against the first yield of the elements' centres
in the exact solution (the element-averaged reference: the centres of the bore row lie half a
layer inside the body, where the stress intensity is lower); and the bore value extrapolated from
the elements within 3 d of the bore by the form of the exact solution, sint^2 = alpha + beta/r^4
(least squares), against Hill's. Front: yielding is patchy (the
packing is not radially symmetric), so c is the outer radius of the annulus from a whose area the
yielded elements fill, c = sqrt(a^2 + N_yielded A_cell / pi), A_cell = pi (b^2 - a^2) / N.

Second table: where first yield comes from. At the last elastic level, the elements' stress
intensity against the exact elastic plane-strain solution at their centres (Lame, nu = 0.3:
sint = sqrt(3 B^2 / r^4 + ((1 - 2 nu) A)^2), A = p a^2/(b^2 - a^2), B = A b^2), by row."""
import glob
import re
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

yield_stress, d, pmax, nlevels, nu = 1.0e8, 1e-3, 7.5e7, 40, 0.3
EXTRAPOLATION_DEPTH = 3.0    # elements within this many d of the bore
k = yield_stress / np.sqrt(3.0)


def hill(c, a, b):
    return k * (1 - c**2 / b**2 + 2 * np.log(c / a))


PACKINGS = {"ra": "lattice", "c": "conforming"}
LOADS = {"": "fix mca/pressure", "f": "fix addforce", "pressure": "fix mca/pressure",
         "addforce": "fix addforce"}
times = {}
try:
    for line in open("times.txt"):
        packing, ra, load, n, t = line.split()
        times[(packing, int(ra), LOADS[load])] = (int(n), float(t))
except FileNotFoundError:
    pass

# (packing, a/d, load): the runs of in.cylinder, load "f" for fix addforce
series = sorted({(PACKINGS[m[0]], int(m[1]), m[2]) for f in glob.glob("cyl_*_*.dump")
                 for m in re.findall(r"cyl_(ra|c)(\d+)(f?)_", f)},
                key=lambda s: (s[2], s[0] != "lattice", s[1]))
prefix = {packing: key for key, packing in PACKINGS.items()}
plt.figure(figsize=(6.5, 4.2))
cs = np.linspace(1.0, 2.0, 101)
plt.plot(cs, hill(cs, 1.0, 2.0) / k, "k-", label="Hill (plane strain, von Mises)")
rows, elastic_rows = [], []


def lame_intensity(r, p, a, b):
    A = p * a * a / (b * b - a * a)
    B = A * b * b
    return np.sqrt(3 * B * B / r**4 + ((1 - 2 * nu) * A) ** 2)


# rows of elements by distance from the bore (r - a) and from the outer surface (b - r), in d
ROWS = [("loaded bore row, r - a < 0.75", lambda u, v: u < 0.75),
        ("second row, 0.75 <= r - a < 1.6", lambda u, v: (u >= 0.75) & (u < 1.6)),
        ("interior, 1.6 d or more from both surfaces", lambda u, v: (u >= 1.6) & (v >= 1.6)),
        ("outer rows, b - r < 1.6", lambda u, v: (v < 1.6) & (u >= 1.6))]
for packing, ra, load in series:
    a, b = ra * d, 2 * ra * d
    p_first, p_centres, p_extrapolated, fronts, elastic = np.nan, np.nan, np.nan, [], None
    for level in range(1, nlevels + 1):
        data = np.loadtxt(f"cyl_{prefix[packing]}{ra}{load}_{level:02d}.dump", skiprows=9)
        r = np.hypot(data[:, 1], data[:, 2])
        epl, sint = data[:, 3], data[:, 4]
        p = level / nlevels * pmax
        if not np.any(epl > 0):
            p_first = p * yield_stress / sint.max()
            p_centres = p * yield_stress / lame_intensity(r, p, a, b).max()
            # the bore value of the rows near it, by the form of the exact solution
            near = r - a < EXTRAPOLATION_DEPTH * d
            fit = np.polyfit(r[near] ** -4.0, sint[near] ** 2, 1)
            p_extrapolated = p * yield_stress / np.sqrt(np.polyval(fit, a ** -4.0))
            ratio = sint / lame_intensity(r, p, a, b)
            worst = np.argmax(sint)
            elastic = ([ratio[pick((r - a) / d, (b - r) / d)] for _, pick in ROWS],
                       (r[worst] - a) / d, ratio[worst])
            continue
        # yielding in the ring is patchy (the hexagonal packing is not radially symmetric): the
        # front is the radius of the annulus whose area the yielded elements fill
        cell_area = np.pi * (b * b - a * a) / len(r)
        c = np.sqrt(a * a + np.count_nonzero(epl > 0) * cell_area / np.pi)
        if c > a:
            fronts.append((c, p))
    fronts = np.array(fronts)
    errors = [p / hill(c, a, b) - 1 for c, p in fronts if 1.2 * a <= c <= 1.8 * a]
    if len(fronts) and not load:    # the fix addforce comparison is in the tables only
        plt.plot(fronts[:, 0] / a, fronts[:, 1] / k, "o" if packing == "lattice" else "s", ms=3,
                 mfc="none" if packing == "conforming" else None, label=f"MCA, {packing}, a = {ra} d")
    # a run without validate-cylinder.sh has no time; its element count is that of the dumps
    n, t = times.get((packing, ra, LOADS[load]), (len(data), float("nan")))
    if elastic:    # a run that yields at its first level has no elastic level
        elastic_rows.append((packing, ra, LOADS[load], *elastic))
    p_hill = k * (1 - a * a / (b * b))
    rows.append((packing, ra, LOADS[load], n, t, p_first / p_hill - 1, p_first / p_centres - 1,
                 p_extrapolated / p_hill - 1,
                 np.mean(errors) if errors else np.nan, np.max(np.abs(errors)) if errors else np.nan))
plt.xlabel("plastic front radius c / a")
plt.ylabel("internal pressure p / k")
plt.title("Thick-walled cylinder b = 2a: pressure against plastic front", fontsize=10)
plt.legend(fontsize=8)
plt.grid(alpha=0.3)
plt.tight_layout()
plt.savefig("cylinder.png", dpi=120)

print("| packing | load | inner radius a (elements) | elements | run time (s, 2 ranks) | first-yield pressure error: against Hill (bore) | against the exact solution at the element centres | extrapolated to the bore, against Hill | p(c) error, mean over 1.2a <= c <= 1.8a | largest |")
print("|---|---|---|---|---|---|---|---|---|---|")
for packing, ra, load, n, t, e1, e1c, e1x, e2, e3 in rows:
    time = "-" if np.isnan(t) else f"{t:.1f}"
    print(f"| {packing} | {load} | {ra} | {n} | {time} | {100*e1:+.1f}% | {100*e1c:+.1f}% | {100*e1x:+.1f}% | {100*e2:+.1f}% | {100*e3:.1f}% |")
print()
print("Elastic stress intensity of the elements at the last load level before yield, against the "
      "exact solution at their centres: mean (lowest .. highest) of each row; and the most stressed "
      "element, which sets the first yield above.")
print()
print("| packing | load | a (elements) | " + " | ".join(name for name, _ in ROWS) + " | most stressed element: r - a (d), sint / exact |")
print("|---" * (len(ROWS) + 4) + "|")
for packing, ra, load, elastic, at, worst in elastic_rows:
    cells = " | ".join(f"{q.mean():.3f} ({q.min():.3f} .. {q.max():.3f})" for q in elastic)
    print(f"| {packing} | {load} | {ra} | {cells} | {at:.2f}, {worst:.3f} |")
sys.exit(0)
