#!/usr/bin/python3
"""Thick-walled cylinder (plane strain, von Mises, elastic-perfectly plastic) against Hill's
solution: first yield at p_e = k (1 - a^2/b^2), and the plastic front at radius c when
p = k (1 - c^2/b^2 + 2 ln(c/a)), k = yield/sqrt(3). Reads the cyl_raN_LL.dump files of
in.cylinder (and times.txt: 'ra elements seconds'), writes cylinder.png, prints a markdown table.

First yield: in the elastic range the largest stress intensity grows in proportion to p, so
p_e = p / max(sint)/yield at the last elastic load level. Front: yielding is patchy (the
hexagonal packing is not radially symmetric), so c is the outer radius of the annulus from a
whose area the yielded elements fill, c = sqrt(a^2 + N_yielded A_cell / pi).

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
k = yield_stress / np.sqrt(3.0)


def hill(c, a, b):
    return k * (1 - c**2 / b**2 + 2 * np.log(c / a))


times = {}
try:
    for line in open("times.txt"):
        ra, n, t = line.split()
        times[int(ra)] = (int(n), float(t))
except FileNotFoundError:
    pass

resolutions = sorted({int(re.findall(r"cyl_ra(\d+)_", f)[0]) for f in glob.glob("cyl_ra*_*.dump")})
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
for ra in resolutions:
    a, b = ra * d, 2 * ra * d
    p_first, fronts, elastic = np.nan, [], None
    for level in range(1, nlevels + 1):
        data = np.loadtxt(f"cyl_ra{ra}_{level:02d}.dump", skiprows=9)
        r = np.hypot(data[:, 1], data[:, 2])
        epl, sint = data[:, 3], data[:, 4]
        p = level / nlevels * pmax
        if not np.any(epl > 0):
            p_first = p * yield_stress / sint.max()
            ratio = sint / lame_intensity(r, p, a, b)
            worst = np.argmax(sint)
            elastic = ([ratio[pick((r - a) / d, (b - r) / d)] for _, pick in ROWS],
                       (r[worst] - a) / d, ratio[worst])
            continue
        # yielding in the ring is patchy (the hexagonal packing is not radially symmetric): the
        # front is the radius of the annulus whose area the yielded elements fill
        cell_area = np.sqrt(3.0) / 2.0 * d * d
        c = np.sqrt(a * a + np.count_nonzero(epl > 0) * cell_area / np.pi)
        if c > a:
            fronts.append((c, p))
    fronts = np.array(fronts)
    errors = [p / hill(c, a, b) - 1 for c, p in fronts if 1.2 * a <= c <= 1.8 * a]
    if len(fronts):
        plt.plot(fronts[:, 0] / a, fronts[:, 1] / k, "o", ms=3, label=f"MCA, a = {ra} d")
    # a run without validate-cylinder.sh has no time; its element count is that of the dumps
    n, t = times.get(ra, (len(data), float("nan")))
    if elastic:    # a run that yields at its first level has no elastic level
        elastic_rows.append((ra, *elastic))
    rows.append((ra, n, t, p_first / (k * (1 - a * a / (b * b))) - 1,
                 np.mean(errors) if errors else np.nan, np.max(np.abs(errors)) if errors else np.nan))
plt.xlabel("plastic front radius c / a")
plt.ylabel("internal pressure p / k")
plt.title("Thick-walled cylinder b = 2a: pressure against plastic front", fontsize=10)
plt.legend(fontsize=8)
plt.grid(alpha=0.3)
plt.tight_layout()
plt.savefig("cylinder.png", dpi=120)

print("| inner radius a (elements) | elements | run time (s, 2 ranks) | first-yield pressure error | p(c) error, mean over 1.2a <= c <= 1.8a | largest |")
print("|---|---|---|---|---|---|")
for ra, n, t, e1, e2, e3 in rows:
    time = "-" if np.isnan(t) else f"{t:.1f}"
    print(f"| {ra} | {n} | {time} | {100*e1:+.1f}% | {100*e2:+.1f}% | {100*e3:.1f}% |")
print()
print("Elastic stress intensity of the elements at the last load level before yield, against the "
      "exact solution at their centres: mean (lowest .. highest) of each row; and the most stressed "
      "element, which sets the first yield above.")
print()
print("| a (elements) | " + " | ".join(name for name, _ in ROWS) + " | most stressed element: r - a (d), sint / exact |")
print("|---" * (len(ROWS) + 2) + "|")
for ra, elastic, at, worst in elastic_rows:
    cells = " | ".join(f"{q.mean():.3f} ({q.min():.3f} .. {q.max():.3f})" for q in elastic)
    print(f"| {ra} | {cells} | {at:.2f}, {worst:.3f} |")
sys.exit(0)
