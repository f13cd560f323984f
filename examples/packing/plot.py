#!/usr/bin/python3
"""Packing example (in.packing, in.use_packing): the diameters of packing.data, the gaps of its
Laguerre (radical) neighbours, i.e. the faces a complete cell of each element has, computed here
from the lower convex hull of the lifted points (x, |x|^2 - R^2), and what pair_style mca gives
for each bonding tolerance of scan.txt (one line per run of in.use_packing). Writes packing.png."""
import numpy as np
from scipy.spatial import ConvexHull
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

text = open("packing.data").read()
head, atoms = text.split("Atoms # mca")
lo, hi = [float(v) for v in [l for l in head.splitlines() if "xlo" in l][0].split()[:2]]
box = hi - lo
a = np.array([[float(v) for v in l.split()] for l in atoms.strip().splitlines()])
x, r, n = a[:, 9:12] - lo, a[:, 2] / 2, len(a)
phi = (4 / 3 * np.pi * r**3).sum() / box**3

# periodic images within 0.3 box of the faces, then the weighted Delaunay (regular) triangulation
pts, rad, idx = [x], [r], [np.arange(n)]
for s in np.array(np.meshgrid([-1, 0, 1], [-1, 0, 1], [-1, 0, 1])).T.reshape(-1, 3):
    if not s.any():
        continue
    y = x + s * box
    m = np.all((y > -0.3 * box) & (y < 1.3 * box), axis=1)
    pts.append(y[m]); rad.append(r[m]); idx.append(np.arange(n)[m])
pts, rad, idx = np.vstack(pts), np.concatenate(rad), np.concatenate(idx)
hull = ConvexHull(np.c_[pts, (pts**2).sum(1) - rad**2])
pairs = set()
for simplex, eq in zip(hull.simplices, hull.equations):
    if eq[3] < 0:                                   # lower hull: the Laguerre dual
        for i in range(4):
            for j in range(i + 1, 4):
                p, q = sorted((simplex[i], simplex[j]))
                if p < n:                           # each pair once, from an original element
                    pairs.add((p, idx[q]) if p < idx[q] else (idx[q], p))
pairs = np.array(sorted(pairs))
gap = np.linalg.norm(x[pairs[:, 1]] - x[pairs[:, 0]] - box * np.round((x[pairs[:, 1]] - x[pairs[:, 0]]) / box), axis=1)
gap = (gap - r[pairs[:, 0]] - r[pairs[:, 1]]) / (2 * np.minimum(r[pairs[:, 0]], r[pairs[:, 1]]))
faces = 2 * len(pairs) / n

scan = np.loadtxt("scan.txt", ndmin=2)
scan = scan[np.argsort(scan[:, 0])]

fig, ax = plt.subplots(1, 3, figsize=(13, 3.9))
ax[0].hist(2 * r * 1e3, bins=24, color="0.6", edgecolor="k")
ax[0].set_xlabel("diameter (mm)")
ax[0].set_ylabel("elements")
ax[0].set_title(f"{n} spheres, solid fraction {phi:.3f}", fontsize=9)
g = np.sort(gap)
ax[1].plot(g, np.arange(1, len(g) + 1) / len(g), "k-")
for t in scan[:, 0]:
    ax[1].axvline(t, color="C0", lw=0.8, ls=":")
ax[1].set_xlabel("gap / smaller diameter")
ax[1].set_ylabel("fraction of Laguerre faces with a smaller gap")
ax[1].set_title(f"{faces:.2f} Laguerre faces per element (dotted: tolerances run)", fontsize=9)
ax[1].set_xlim(-0.01, 1.0)
ax[1].grid(alpha=0.3)
ax[2].plot(scan[:, 0], scan[:, 7], "o-", label="K / K input")
ax[2].plot(scan[:, 0], scan[:, 8], "s-", label="G / G input")
ax[2].plot(scan[:, 0], scan[:, 6], "^-", label="sum of cell volumes / box volume")
ax[2].plot(scan[:, 0], scan[:, 3], "v-", label="mean fabric residual")
ax[2].axhline(1.0, color="k", lw=0.8)
ax[2].set_xlabel("pair_style mca tolerance")
ax[2].set_ylim(0, 1.2)
ax[2].legend(fontsize=7, loc="lower right")
ax[2].grid(alpha=0.3)
fig.tight_layout()
fig.savefig("packing.png", dpi=110)
print(f"{n} spheres, solid fraction {phi:.4f}, {faces:.2f} Laguerre faces per element; "
      f"faces with gap below 0.01 / 0.1 / 0.3 / 0.5 of the smaller diameter: "
      + " / ".join(f"{(gap < t).mean():.3f}" for t in (0.01, 0.1, 0.3, 0.5)) + f", largest gap {gap.max():.3f}")
for row in scan:
    print(f"tol {row[0]:g}: {row[1]:.2f} bonds per element, {row[2]:.0f} without bonds, residual mean {row[3]:.3f} "
          f"max {row[4]:.3f}, cell volumes / box {row[6]:.4f}, K/K0 {row[7]:.4f}, G/G0 {row[8]:.4f}")
