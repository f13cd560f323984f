#!/usr/bin/python3
"""Brazilian disc test (in.brazilian): platen force against platen closure, with the peak
expected if the disc splits from its centre (analyse.py), and the crack picture: the elements
at the end of the run and every broken bond where and when it broke. Writes brazilian.png.
Usage: plot.py [TAG] [LOG] [PNG]: TAG = n20_a20 (the default run), LOG = log.lammps,
PNG = brazilian.png; the validation runs: plot.py n40_a20 log.n40_a20 n40.png."""
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import analyse

tag = sys.argv[1] if len(sys.argv) > 1 else "n20_a20"
log = sys.argv[2] if len(sys.argv) > 2 else "log.lammps"
png = sys.argv[3] if len(sys.argv) > 3 else "brazilian.png"
r = analyse.analyse(tag, log)
load, br = r["load"], r["broken"]
final = np.loadtxt(f"final_{tag}.dump", skiprows=9)
p_expected = r["expected"] * np.pi * r["D"] * analyse.T * analyse.ST / 2

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12.5, 4.8), gridspec_kw={"width_ratios": [1, 1]})
ax1.plot(load[:, 1] * 1e6, load[:, 2] / 1e3, "-", lw=1.2, label="MCA")
ax1.plot(r["u_peak"] * 1e6, r["peak"] / 1e3, "o", color="C0")
ax1.axhline(p_expected / 1e3, color="k", ls="--", lw=1,
            label=f"expected peak if the centre fails ({p_expected / 1e3:.2f} kN)")
ax1.set_xlabel("platen closure u (um)")
ax1.set_ylabel("platen force P (kN)")
ax1.grid(alpha=0.3)
axb = ax1.twinx()
axb.plot(load[:, 1] * 1e6, load[:, 4], color="C3", lw=1, label="broken bonds")
axb.set_ylabel("broken bonds", color="C3")
h1, l1 = ax1.get_legend_handles_labels()
h2, l2 = axb.get_legend_handles_labels()
ax1.legend(h1 + h2, l1 + l2, fontsize=8, loc="upper left")
ax1.set_title(f"{r['n']} elements across D, flats of half-angle {r['alpha_actual']:.1f} deg: "
              f"sigma_t/ST = {r['ratio']:.3f}" if r["alpha"] > 0 else
              f"round disc, {r['n']} elements across D: sigma_t/ST = {r['ratio']:.3f}", fontsize=9)

ax2.scatter(final[:, 1] * 1e3, final[:, 2] * 1e3, s=2e4 / r["elements"], c="0.85",
            edgecolors="0.6", linewidths=0.3)
pre = br[:, 2] <= r["t_peak"]
for sel_t, colour, when in ((~pre, "C3", "after"), (pre, "k", "up to")):
    # modes 1, 2: broke at the strength; with the fracture energy 3: started to soften, 4: broke
    for mode, marker, name in ((1, "o", "tensile break"), (2, "x", "shear break"),
                               (3, ".", "softening starts"), (4, "+", "break after softening")):
        sel = sel_t & (br[:, 6] == mode)
        if not sel.any():
            continue
        ax2.scatter(br[sel, 3] * 1e3, br[sel, 4] * 1e3, c=colour, s=6e3 / r["elements"] + 4,
                    marker=marker, linewidths=0.9, label=f"{name} {when} the peak ({np.sum(sel)})")
ax2.set_aspect("equal")
ax2.set_xlabel("x (mm)")
ax2.set_ylabel("y (mm)")
ax2.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
ax2.set_title("elements at the end and the bonds past their criterion", fontsize=9)
fig.tight_layout()
fig.savefig(png, dpi=110)
ipk = int(np.argmax(load[:, 2]))
drop = ipk + int(np.argmax(load[ipk:, 2] < 0.4 * r["peak"]))
print(f"peak load {r['peak'] / 1e3:.4g} kN at closure {r['u_peak'] * 1e6:.4g} um "
      f"({r['transits']:.0f} wave transits), below 40% of it "
      f"{(load[drop, 0] - load[ipk, 0]) * 1e6:.3g} us later; sigma_t/ST = {r['ratio']:.4f}, expected "
      f"{r['expected']:.4f} if the centre fails ({100 * r['error']:+.1f}%); first bond at its "
      f"criterion: {r['where']}, at {r['first_load']:.3f} of the peak; {r['softening_at_peak']} "
      f"bonds started to soften by the peak, {r['broken_at_peak']} broken then, "
      f"{int(np.sum(br[:, 6] != 3))} broken at the end")
