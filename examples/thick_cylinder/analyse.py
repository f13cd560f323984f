#!/usr/bin/python3
"""Thick-walled cylinder (plane strain, von Mises, elastic-perfectly plastic) against Hill's
solution: first-yield pressure k (1 - a^2/b^2) and the pressure at which the plastic front reaches
radius c, p(c) = k (1 - c^2/b^2 + 2 ln(c/a)), k = yield/sqrt(3). Reads cylinder_ra*.txt (and
times.txt: 'ra elements seconds'), writes cylinder.png and prints a markdown table."""
import glob
import re
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

yield_stress, d = 1.0e8, 1e-3
k = yield_stress / np.sqrt(3.0)
times = {}
try:
    for line in open("times.txt"):
        ra, n, t = line.split()
        times[int(ra)] = (int(n), float(t))
except FileNotFoundError:
    pass

rows = []
plt.figure(figsize=(6.5, 4.2))
cs = np.linspace(1.0, 2.0, 101)
plt.plot(cs, (1 - cs**2 / 4 + 2 * np.log(cs)), "k-", label="Hill (plane strain, von Mises)")
for name in sorted(glob.glob("cylinder_ra*.txt"), key=lambda s: int(re.findall(r"\d+", s)[0])):
    ra = int(re.findall(r"\d+", name)[0])
    a, b = ra * d, 2 * ra * d
    data = np.loadtxt(name)
    p, front, epl = data[:, 0], data[:, 1], data[:, 2]
    yielded = np.nonzero(epl > 0)[0]
    p_first = p[yielded[0]] if len(yielded) else np.nan
    p_first_theory = k * (1 - a * a / (b * b))
    # the front is the largest radius of a yielded element centre: it moves in steps of a layer
    target = 1.4 * a
    reached = np.nonzero(front >= target)[0]
    p_c = p[reached[0]] if len(reached) else np.nan
    c_reached = front[reached[0]] if len(reached) else np.nan
    p_c_theory = k * (1 - c_reached**2 / b**2 + 2 * np.log(c_reached / a))
    plastic = front > 0
    plt.plot(front[plastic] / a, p[plastic] / k, ".", ms=3, label=f"MCA, a = {ra} d")
    n, t = times.get(ra, (0, float("nan")))
    rows.append((ra, n, t, p_first / p_first_theory - 1, c_reached / a, p_c / p_c_theory - 1))
plt.xlabel("plastic front radius c / a")
plt.ylabel("internal pressure p / k")
plt.title("Thick-walled cylinder b = 2a: pressure against plastic front", fontsize=10)
plt.legend(fontsize=8)
plt.grid(alpha=0.3)
plt.tight_layout()
plt.savefig("cylinder.png", dpi=120)

print("| inner radius a (elements) | elements | run time (s, 2 ranks) | first-yield pressure error | front reached c/a | p(c) error |")
print("|---|---|---|---|---|---|")
for ra, n, t, e1, c, e2 in rows:
    print(f"| {ra} | {n} | {t:.1f} | {100*e1:+.1f}% | {c:.3f} | {100*e2:+.1f}% |")
sys.exit(0)
