#!/usr/bin/python3
"""Notched bar in tension (in.notched_bar): load against grip displacement with the
net-section yield load of plane strain (2/sqrt3 yield x net width, no hardening) for
reference, and the map of equivalent plastic strain at the last step. Writes notched_bar.png;
`plot.py conforming` draws the run of `-var packing conforming` (load_conforming.txt,
barc_*.dump) into notched_bar_conforming.png."""
import glob
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

yield_stress, d = 3.0e8, 1e-3
conforming = sys.argv[1:] == ["conforming"]
suffix = "_conforming" if conforming else ""
load = np.loadtxt(f"load{suffix}.txt")
last = sorted(glob.glob("barc_*.dump" if conforming else "bar_*.dump"))[-1]
data = np.loadtxt(last, skiprows=9)
x, y, epl = data[:, 1], data[:, 2], data[:, 3]
# section of the packing: the cells reach half a row beyond the outer centres (a conforming
# packing's rows along its edges are those of the hexagonal lattice)
width = y.max() - y.min() + (np.sqrt(3) / 2 * d if conforming else d)
net = width - 2 * 3e-3                          # minus the two notches
p_net = 2 / np.sqrt(3) * yield_stress * net

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 3.8), gridspec_kw={"width_ratios": [1, 1.6]})
ax1.plot(load[:, 0] * 1e3, load[:, 1] / 1e6, "o-", ms=3, label="MCA")
ax1.axhline(p_net / 1e6, color="k", ls="--", lw=1, label="net-section yield, plane strain")
ax1.set_xlabel("grip displacement (mm)")
ax1.set_ylabel("load per unit thickness (MN/m)")
ax1.legend(fontsize=8)
ax1.grid(alpha=0.3)
sc = ax2.scatter(x * 1e3, y * 1e3, c=epl * 100, s=9, cmap="inferno")
ax2.set_aspect("equal")
ax2.set_xlabel("x (mm)")
ax2.set_ylabel("y (mm)")
ax2.set_title(f"equivalent plastic strain (%) at the last step ({len(x)} elements)", fontsize=9)
fig.colorbar(sc, ax=ax2, shrink=0.8)
fig.tight_layout()
fig.savefig(f"notched_bar{suffix}.png", dpi=110)
print(f"final load {load[-1, 1]:.4g} N/m, net-section yield load {p_net:.4g} N/m, "
      f"largest plastic strain {epl.max():.4g}")
