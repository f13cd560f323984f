#!/usr/bin/python3
"""Stress concentration at the hole (plate_aN.dump and plate_aN.txt from in.plate_hole, or
plate_cN.dump and plate_cN.txt from in.plate_hole_conforming).

Reference: Kirsch, Kt = 3 for an infinite plate; for the finite width W, Heywood's formula
Kt = [2 + (1 - D/W)^3] / (1 - D/W) (gross-section stress; Howland's exact values for a long strip
within 0.5 % for D/W <= 0.5). D = 2 a_eff, a_eff the radius of a hole of the area of the deleted
elements (hexagonal cell area sqrt(3)/2 d^2 each). Measured: sxx/S of the elements on the vertical
axis above the hole (row by row, elements within d/2 of the axis); Kt is extrapolated to the hole
edge y = a_eff by a parabola through the first three rows. The first row is also compared with
the Kirsch field at its own height (infinite plate, scaled by the finite-width Kt over 3).
The conforming packing has the nominal hole of radius a, and no rows: Kt is the value at the hole
edge of a least-squares fit sxx/S = c0 + c1 t + c2 t^2 + c3 (x/d)^2 (t = (r - a)/d) to the elements
within 1.6 d of the axis and 3.6 d of the hole, against the FEM of the same body
(validation/fem/plate_reference.txt, written by scripts/validate-fem.sh).
Usage: plot.py plate_a3.dump plate_a6.dump ... (default plate_a6.dump); writes plate_hole.png
(plate_conforming.png if the last dump is of a conforming packing)."""
import os
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def heywood(d_over_w):
    return (2 + (1 - d_over_w) ** 3) / (1 - d_over_w)


def kirsch_axis(y_over_a):
    """sxx/S on the axis through the hole normal to the load, infinite plate"""
    q = 1.0 / np.asarray(y_over_a) ** 2
    return 1 + 0.5 * q + 1.5 * q * q


def fem_kt(a):
    """Kt of the plate with the nominal hole of radius a d (FEM, Richardson-extrapolated)."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "validation", "fem",
                        "plate_reference.txt")
    return {int(r[0]): r[1] for r in np.loadtxt(path, ndmin=2)}[int(a)]


def conforming_kt(x, y, sxx, a, d):
    """Kt from element values sxx/S at centres (x, y) around a round hole of radius a: the
    hole-edge value of the least-squares fit; returns it and the number of elements fitted."""
    r = np.hypot(x, y)
    fit = (y > 0) & (r < a + 3.6 * d) & (np.abs(x) < 1.6 * d)
    t = (r[fit] - a) / d
    A = np.column_stack([np.ones_like(t), t, t * t, (x[fit] / d) ** 2])
    return np.linalg.lstsq(A, sxx[fit], rcond=None)[0][0], int(fit.sum())


def analyse_conforming(g, x, y, sxx):
    d = g["d"]
    a = g["a"] * d
    kt, fitted = conforming_kt(x, y, sxx, a, d)
    axis = (y > 0) & (np.abs(x) < 0.5 * d) & (y < 4 * a)
    order = np.argsort(y[axis])
    prof_y, prof_s = y[axis][order], sxx[axis][order]
    kt_ref = fem_kt(g["a"])
    return dict(a=g["a"], d=d, a_eff=a, elements=int(g["elements"]), kt_ref=kt_ref, kt=kt,
                first=prof_s[0], first_ref=kirsch_axis(prof_y[0] / a) * kt_ref / 3,
                first_y=prof_y[0], prof_y=prof_y, prof_s=prof_s, x=x, y=y, sxx=sxx,
                conforming=True, fitted=fitted)


def analyse(dump):
    info = open(dump.replace(".dump", ".txt")).read().split()
    g = {info[k]: info[k + 1] for k in range(0, len(info) - 1, 2)}
    packing = g.pop("packing", "lattice")    # files of earlier versions: the lattice
    g = {k: float(v) for k, v in g.items()}
    d, S, xc, yc = g["d"], g["S"], g["xc"], g["yc"]
    D = np.loadtxt(dump, skiprows=9)
    x, y, sxx = D[:, 1] - xc, D[:, 2] - yc, D[:, 3] / S
    if packing == "conforming":
        return analyse_conforming(g, x, y, sxx)
    a = np.sqrt(g["hole_elements"] * np.sqrt(3) / 2 / np.pi) * d
    rows = np.round(y / (np.sqrt(3) / 2 * d)).astype(int)
    width = (rows.max() - rows.min() + 1) * np.sqrt(3) / 2 * d
    prof_y, prof_s = [], []
    for r in sorted(set(rows[y > 0])):
        s = (rows == r) & (np.abs(x) <= 0.51 * d)
        if s.any():
            prof_y.append(r * np.sqrt(3) / 2 * d)
            prof_s.append(sxx[s].mean())
    prof_y, prof_s = np.array(prof_y), np.array(prof_s)
    kt_ref = heywood(2 * a / width)
    c = np.polyfit(prof_y[:3], prof_s[:3], 2)
    kt = np.polyval(c, a)
    first_ref = kirsch_axis(prof_y[0] / a) * kt_ref / 3
    return dict(a=g["a"], d=d, a_eff=a, width=width, elements=int(g["elements"]), kt_ref=kt_ref,
                kt=kt, first=prof_s[0], first_ref=first_ref, first_y=prof_y[0], prof_y=prof_y,
                prof_s=prof_s, x=x, y=y, sxx=sxx, conforming=False)


def main(dumps):
    res = [analyse(f) for f in dumps]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.6))
    big = res[-1]
    win = (np.abs(big["x"]) < 4 * big["a_eff"]) & (np.abs(big["y"]) < 4 * big["a_eff"])
    sc = ax[0].scatter(big["x"][win] / big["a_eff"], big["y"][win] / big["a_eff"], c=big["sxx"][win],
                       s=max(1.0, 3000.0 / win.sum()), cmap="viridis", vmin=0, vmax=3)
    fig.colorbar(sc, ax=ax[0], label="sxx / S")
    ax[0].set_aspect("equal")
    ax[0].set_xlabel("x / a (load along x)")
    ax[0].set_ylabel("y / a")
    ax[0].set_title(f"a = {big['a']:g} d: {big['elements']} elements", fontsize=9)
    yy = np.linspace(1, 4, 200)
    ax[1].plot(yy, kirsch_axis(yy), "k-", lw=1, label="Kirsch, infinite plate")
    ax[1].plot(yy, kirsch_axis(yy) * big["kt_ref"] / 3, "k--", lw=1,
               label=f"scaled to the finite-width Kt = {big['kt_ref']:.3f} "
               f"({'FEM' if big['conforming'] else 'Heywood'})")
    for r in res:
        packing = ", conforming" if r["conforming"] else ""
        ax[1].plot(r["prof_y"] / r["a_eff"], r["prof_s"], "o-", ms=3,
                   label=f"MCA a = {r['a']:g} d{packing}: Kt = {r['kt']:.3f} (extrapolated)")
    ax[1].set_xlim(0.95, 4)
    ax[1].set_xlabel("y / a on the axis x = 0")
    ax[1].set_ylabel("sxx / S")
    ax[1].legend(fontsize=8)
    ax[1].grid(alpha=0.3)
    plt.tight_layout()
    plt.savefig("plate_conforming.png" if big["conforming"] else "plate_hole.png", dpi=110)
    for r in res:
        if r["conforming"]:
            print(f"a = {r['a']:g} d, conforming packing ({r['elements']} elements): Kt {r['kt']:.4f} "
                  f"against the FEM's {r['kt_ref']:.4f} ({100 * (r['kt'] / r['kt_ref'] - 1):+.1f}%; "
                  f"fit to {r['fitted']} elements); first element at y = {r['first_y'] / r['a_eff']:.3f} a: "
                  f"{r['first']:.4f} against {r['first_ref']:.4f}")
            continue
        print(f"a = {r['a']:g} d ({r['elements']} elements, a_eff = {r['a_eff'] / r['d']:.3f} d, "
              f"D/W = {2 * r['a_eff'] / r['width']:.4f}): Kt {r['kt']:.4f} against {r['kt_ref']:.4f} "
              f"({100 * (r['kt'] / r['kt_ref'] - 1):+.1f}%); first row at y = "
              f"{r['first_y'] / r['a_eff']:.3f} a: {r['first']:.4f} against {r['first_ref']:.4f}")


if __name__ == "__main__":
    main(sys.argv[1:] or ["plate_a6.dump"])
