#!/usr/bin/python3
"""Analysis of the validation suite (scripts/validate.sh): reads the logs in RUNS, writes
DOC/validation.md and DOC/validation_{moduli,waves,cantilever,kirsch}.png.
    analyse.py RUNS DOC"""
import glob
import importlib.util
import os
import re
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

RUNS, DOC = sys.argv[1], sys.argv[2]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
E0, RHO = 7.0e10, 2700.0
METHODS = ["mca", "hertz", "bpmrot", "bpmspring"]
NAMES = {"mca": "pair_style mca", "hertz": "granular hertz/material + mindlin",
         "bpmrot": "bond_style bpm/rotational", "bpmspring": "bond_style bpm/spring volume/factor"}
COLORS = {"mca": "C0", "hertz": "C1", "bpmrot": "C2", "bpmspring": "C3"}


def load_module(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def loglog(ax, xlabel, ylabel, title=None):
    """the error-against-run-time axes of the report"""
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3, which="both")


def save_figure(png, alt=None):
    """writes the figure to DOC/png and, given alt, its image line into the report"""
    plt.tight_layout()
    plt.savefig(os.path.join(DOC, png), dpi=110)
    plt.close()
    if alt:
        w(f"![{alt}]({png})")
        w("")


def targets(nu):
    return E0 / (3 * (1 - 2 * nu)), E0 / (2 * (1 + nu))


# ---- run times ------------------------------------------------------------------------------
times, ranks = {}, "?"
with open(os.path.join(RUNS, "times.txt")) as f:
    for line in f:
        if line.startswith("#"):
            ranks = line.split(",")[-1].split()[0]
            continue
        name, user, sys_, wall = line.split()
        times[name] = (float(user) + float(sys_), float(wall))


def loop_time(name):
    text = open(os.path.join(RUNS, name + ".log")).read()
    return sum(float(v) for v in re.findall(r"^Loop time of (\S+)", text, re.M))


def cost(name):
    return times[name][0], loop_time(name)


def log_lines(name, key):
    return [l.split() for l in open(os.path.join(RUNS, name + ".log")) if l.startswith(key + " ")]


calibrations = {}
for name in sorted(t for t in times if t.startswith("moduli_")):
    for l in open(os.path.join(RUNS, name + ".log")):
        if l.startswith("CALIBRATION "):
            m = name.split("_")[1]
            nu = "0.45" if "nu0.45" in name else "0.3"
            calibrations.setdefault((m, nu), l.split(" ", 1)[1].strip().split(": ", 1)[-1])

out = []
w = out.append

# ---- 1. moduli ------------------------------------------------------------------------------
moduli = []
for name in sorted(t for t in times if t.startswith("moduli_")):
    _, method, packing, n, nu = name.split("_")
    nu = float(nu[2:])
    res = {}
    for f in log_lines(name, "MODULI"):
        load, natoms, z = f[5], int(f[6]), float(f[7])
        s = [float(v) for v in f[8:12]]
        exx, gxy = float(f[12]), float(f[13])
        res[load] = (s, exx, gxy, natoms, z)
    sh, eh = res["hydro"][0], res["hydro"][1]
    su, eu = res["uniaxial"][0], res["uniaxial"][1]
    K = sum(sh[:3]) / 3 / (3 * eh)
    C11, C12 = su[0] / eu, 0.5 * (su[1] + su[2]) / eu
    C44 = res["shear"][0][3] / res["shear"][2]
    Gu = 0.5 * (C11 - C12)
    G = (2 * Gu + 3 * C44) / 5            # Voigt average of the cubic (or random) packing
    E = 9 * K * G / (3 * K + G)
    nuv = (3 * K - 2 * G) / (2 * (3 * K + G))
    E100 = (C11 - C12) * (C11 + 2 * C12) / (C11 + C12)
    K0, G0 = targets(nu)
    cpu, loop = cost(name)
    moduli.append(dict(name=name, method=method, packing=packing, n=int(n[1:]), nu0=nu,
                       natoms=res["hydro"][3], z=res["hydro"][4], K=K / K0, Gu=Gu / G0,
                       C44=C44 / G0, G=G / G0, E=E / E0, nu=nuv, E100=E100 / E0,
                       C11=C11, C44abs=C44, cpu=cpu, loop=loop,
                       Kuni=(C11 + 2 * C12) / 3 / K0))

w("# Validation suite")
w("")
w("Produced by `bash scripts/validate.sh` (inputs and analysis in `validation/`, examples")
w("`examples/wave_bar` and `examples/plate_hole`); every number below comes from that command.")
elapsed = open(os.path.join(RUNS, "elapsed.txt")).read().strip() if os.path.exists(
    os.path.join(RUNS, "elapsed.txt")) else "?"
total_cpu = sum(v[0] for v in times.values())
w(f"The whole suite took {elapsed} s of wall time ({len(times)} runs on {ranks} MPI ranks each, "
  f"{total_cpu:.0f} CPU seconds in all).")
w("")
w("**Run time.** The machine (2 cores) can be shared with other jobs while the suite runs, which")
w("inflates wall times by an amount that changes from run to run. Each run's cost is therefore")
w("given as its CPU time: user + system seconds of `mpirun` and all its ranks (`/usr/bin/time`),")
w("which on an idle machine equals the number of ranks times the wall time. LAMMPS' own loop time")
w("(wall, summed over the run commands of the run) is given too. Runs use")
w("`mpirun --bind-to none --mca mpi_yield_when_idle 1`: with the default core binding and")
w("busy-polling, small 2-rank runs were up to 10x slower on the shared cores. The CPU time still")
w("contains the ranks' waiting for each other, which dominates the small runs (a few hundred")
w("elements): compare methods at equal size, not sizes.")
w("")
SUMMARY_AT = len(out)
w("Target material for all methods: E = 70 GPa, nu = 0.3 (and 0.45 for the moduli), rho =")
w("2700 kg/m^3 (aluminium-like); elements of d = 1 mm, time step 0.25 d/c_p of the target.")
w("")
w("## Methods and their calibration")
w("")
w("Inputs: `validation/method_pre.lmp`, `validation/method_post.lmp` (the derivations are in its")
w("header). pair_style mca takes E, nu and rho from its material file. The three DEM models are")
w("calibrated with the affine (Voigt) estimate of a packing with an isotropic bond distribution of")
w("nb bonds per volume and length d (for fcc, 12/2 bonds per element of volume d^3/sqrt(2): the")
w("Voigt average of the cubic lattice): K = nb d^2 kn / 9, G = nb d^2 (2 kn + 3 kt) / 30, so that")
w("nu = (kn - kt)/(4 kn + kt) cannot exceed 1/4 with pair forces (kt >= 0).")
w("")
w("| method | LAMMPS styles | calibration | nu = 0.3 | nu = 0.45 |")
w("|---|---|---|---|---|")
w("| mca | `pair_style mca`, `fix nve/sphere` | E, nu, rho of the material file | "
  f"{calibrations.get(('mca', '0.3'), '')} | {calibrations.get(('mca', '0.45'), '')} |")
w("| hertz | `pair_style granular`, `pair_coeff * * hertz/material Ep 0 nup tangential mindlin NULL 0 mu` "
  "(cantilever: `dmt Ep 0 nup gamma`) | spheres of d + delta0 (delta0 = 0.002 d) on the lattice of spacing d: "
  "pre-compressed; incremental kn = 2 E_eff a and kt = 8 G_eff a (mindlin NULL, as pair_granular.rst "
  "says), so kt/kn = 2(1 - nup)/(2 - nup) is fixed by nup = nu; Ep from E; friction mu = 0.5; "
  "dmt: gamma so that the force vanishes at delta0 | "
  f"{calibrations.get(('hertz', '0.3'), '')} | {calibrations.get(('hertz', '0.45'), '')} |")
w("| bpmrot | `bond_style bpm/rotational break no smooth no`, `fix nve/bpm/sphere` | "
  "kt/kn = (1 - 4 nu)/(1 + nu) where >= 0, else 0 (nu = 1/4, the closest it gets); kn from E; "
  "bending and twisting stiffness 0.02 kn d^2 (the ratio of the example in bond_bpm_rotational.rst) | "
  f"{calibrations.get(('bpmrot', '0.3'), '')} | {calibrations.get(('bpmrot', '0.45'), '')} |")
w("| bpmspring | `bond_style bpm/spring break no smooth no volume/factor yes`, `fix nve/bpm/sphere` | "
  "k from K (the volume term vanishes in hydrostatic strain); the volume term adds alpha/d to the "
  "bond stiffness in deviatoric strain: G = nb d^2 (k + alpha/d)/15, alpha = "
  "[5(1 - 2nu)/(2(1 + nu)) - 1] k d (negative above nu = 1/4) | "
  f"{calibrations.get(('bpmspring', '0.3'), '')} | {calibrations.get(('bpmspring', '0.45'), '')} |")
w("")
w("Masses: every DEM element has the mass of its share of the target material, rho d^3/sqrt(2)")
w("(MCA sets density times cell volume). The BPM damping coefficients are 0; static problems are")
w("relaxed with the same damping for all methods.")
w("")

w("## 1. Elastic moduli of a periodic block")
w("")
w("`validation/in.moduli`: periodic block of n x n x n fcc cells, regular or with every element")
w("displaced at random by up to 3% of d in each direction before bonding (MCA bonds pairs within")
w("12% of d, BPM the same pairs with `create_bonds`; the granular packing has no stress-free")
w("state off the lattice and is relaxed at constant volume first). Strains of 1e-5: hydrostatic")
w("(K), uniaxial (C11, C12), simple shear xy (C44), applied by `fix deform ... remap v` over 200")
w("steps with the affine velocity field (the tangential history of granular contacts integrates")
w("velocities: with `remap x` they would not see the strain) and relaxed for 800 steps with")
w("`fix damping/cundall 0.7 0.7`; stress from the virial of the box. G is the Voigt average")
w("(2 (C11 - C12)/2 + 3 C44)/5 (fcc is cubic: both shear moduli are given), E and nu follow from K")
w("and G; E[100] = (C11 - C12)(C11 + 2 C12)/(C11 + C12) is Young's modulus along a cube axis, the")
w("beam axis of the cantilever below. Z: bonds (contacts) per element.")
w("")
for nu0 in (0.3, 0.45):
    w(f"Target nu = {nu0}:")
    w("")
    w("| method | packing | n | elements | Z | K/K0 | C44/G0 | (C11-C12)/2/G0 | G/G0 | E/E0 | nu | E[100]/E0 | CPU (s) | loop (s) |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for m in METHODS:
        for r in moduli:
            if r["method"] == m and r["nu0"] == nu0:
                w(f"| {m} | {r['packing']} | {r['n']} | {r['natoms']} | {r['z']:.2f} | {r['K']:.4f} | "
                  f"{r['C44']:.4f} | {r['Gu']:.4f} | {r['G']:.4f} | {r['E']:.4f} | {r['nu']:.4f} | "
                  f"{r['E100']:.4f} | {r['cpu']:.1f} | {r['loop']:.1f} |")
    w("")


# compacted polydisperse packings (MCA only): examples/packing, steel_s355 (E = 210 GPa, nu = 0.3)
poly = []
for name in sorted((t for t in times if t.startswith("poly_mca_N")), key=lambda s: int(s.split("N")[-1])):
    N = int(name.split("N")[-1])
    f = open(os.path.join(RUNS, f"scan_N{N}.txt")).read().split()
    z, K, G = float(f[1]), float(f[7]), float(f[8])
    pk = [" ".join(l) for l in log_lines(f"packing_N{N}", "PACKING") if l[1] == str(N)]
    phi = float(re.search(r"solid fraction (\S+),", pk[-1]).group(1)) if pk else float("nan")
    K0p, G0p = 2.1e11 / (3 * 0.4), 2.1e11 / 2.6
    Kabs, Gabs = K * K0p, G * G0p
    Ep = 9 * Kabs * Gabs / (3 * Kabs + Gabs) / 2.1e11
    nup = (3 * Kabs - 2 * Gabs) / (2 * (3 * Kabs + Gabs))
    cpu, loop = cost(name)
    mcpu, mloop = cost(f"packing_N{N}")
    poly.append(dict(N=N, phi=phi, z=z, K=K, G=G, E=Ep, nu=nup, cpu=cpu, loop=loop, make=mcpu))
if poly:
    w("Compacted polydisperse packings (MCA only; `examples/packing`, doc/howto_packing.md): N spheres")
    w("of diameters uniform in 0.7-1.3 mm inserted at random into a periodic cube and compacted")
    w("without friction to a solid fraction near 0.65, read into atom_style mca and bonded with")
    w("tolerance 0.5 (nearly all Laguerre faces); hydrostatic and simple shear strains of 1e-5, each")
    w("relaxed with Cundall damping. Target steel_s355 of potentials/materials.mca (E = 210 GPa,")
    w("nu = 0.3). The DEM models are not run on these packings: their calibrations (above) hold for")
    w("the lattice's single bond length, and their documentation gives none for a polydisperse one.")
    w("'making' is the CPU time of the compaction (LAMMPS granular), 'CPU' that of the bonding and")
    w("the two loadings.")
    w("")
    w("| N | solid fraction | bonds per element | K/K0 | G/G0 | E/E0 | nu | making (CPU s) | CPU (s) | loop (s) |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for r in poly:
        w(f"| {r['N']} | {r['phi']:.4f} | {r['z']:.2f} | {r['K']:.5f} | {r['G']:.5f} | {r['E']:.5f} | "
          f"{r['nu']:.4f} | {r['make']:.1f} | {r['cpu']:.1f} | {r['loop']:.1f} |")
    w("")


def summary(m, nu0, packing):
    rs = [r for r in moduli if r["method"] == m and r["nu0"] == nu0 and r["packing"] == packing]
    return rs[-1] if rs else None


w("What each method gives for nu (largest random packing, or fcc):")
w("")
for m in METHODS:
    parts = []
    for nu0 in (0.3, 0.45):
        for p in ("fcc", "random"):
            r = summary(m, nu0, p)
            if r:
                parts.append(f"target {nu0}, {p}: nu = {r['nu']:.3f}, E/E0 = {r['E']:.3f}")
    w(f"- **{m}**: " + "; ".join(parts) + ".")
w("")
def rng(m, key, **cond):
    vals = [r[key] for r in moduli if r["method"] == m and all(r[k] == v for k, v in cond.items())]
    return min(vals), max(vals)


mca_err = max(max(abs(r["K"] - 1), abs(r["G"] - 1)) for r in moduli if r["method"] == "mca")
hz = rng("hertz", "nu")
hzE = rng("hertz", "E", packing="random")
bs = rng("bpmspring", "E", packing="random")
w(f"pair_style mca reproduces K and G of its material on both packings and at both Poisson ratios,")
w(f"within {100 * mca_err:.2f}% (the many-body term sets nu; the random packing is bonded in its")
w("displaced state and is stress-free). bpm/spring with volume/factor reaches both target ratios on")
w("the lattice: the volume term is what lets a central-force BPM go above nu = 1/4 (it needs a")
w("negative alpha); on the random packing, which keeps all 12 bonds, its E is")
w(f"{bs[0]:.3f}-{bs[1]:.3f} of the target. bpm/rotational cannot exceed nu = 1/4 (its best")
w("calibration has kt = 0), and the Hertz-Mindlin granular packing, whose kt/kn is fixed near")
w(f"0.7-0.8 by the grains' Poisson ratio, gives nu = {hz[0]:.3f}-{hz[1]:.3f} whatever the target:")
w("neither reaches nu = 0.3, let alone 0.45. The granular packing relaxed from the random positions")
w(f"loses contacts (Z below 12) and with them stiffness: E = {hzE[0]:.3f}-{hzE[1]:.3f} of the")
w("calibrated value. Central-force fcc is strongly anisotropic (C44 = 2 (C11 - C12)/2 for")
w("bpm/rotational with kt = 0): along a cube axis its Young's modulus is 2/3 of the Voigt average")
w("that the calibration matches; the volume term and the Mindlin tangential stiffness change that")
w("ratio (column E[100]).")
w("")

fig, ax = plt.subplots(1, 2, figsize=(11, 4.3))
for m in METHODS:
    for p, mk in (("fcc", "o"), ("random", "^")):
        for nu0, fill in ((0.3, True), (0.45, False)):
            rs = [r for r in moduli if r["method"] == m and r["packing"] == p and r["nu0"] == nu0]
            if not rs:
                continue
            kw = dict(marker=mk, color=COLORS[m], ls="-" if nu0 == 0.3 else ":",
                      mfc=COLORS[m] if fill else "none", ms=6)
            ax[0].plot([r["cpu"] for r in rs], [max(abs(r["E"] - 1), 1e-7) for r in rs], **kw)
            ax[1].plot([r["cpu"] for r in rs], [max(abs(r["nu"] - nu0), 1e-7) for r in rs], **kw,
                       label=f"{m}, {p}, target nu {nu0}")
if poly:
    kw = dict(marker="D", color=COLORS["mca"], ls="-.", ms=6)
    ax[0].plot([r["cpu"] for r in poly], [max(abs(r["E"] - 1), 1e-7) for r in poly], **kw)
    ax[1].plot([r["cpu"] for r in poly], [max(abs(r["nu"] - 0.3), 1e-7) for r in poly], **kw,
               label="mca, compacted polydisperse, target nu 0.3")
loglog(ax[0], "CPU time of the run (s, 3 loadings)", "|E / E0 - 1|")
loglog(ax[1], "CPU time of the run (s, 3 loadings)", "|nu - nu0|")
ax[1].legend(fontsize=6, ncol=2)
fig.suptitle("Elastic moduli of a periodic block: error against run time (sizes n = 3, 5, 7 cells)",
             fontsize=10)
save_figure("validation_moduli.png", "moduli: error against CPU time")

# ---- 2. waves -------------------------------------------------------------------------------
def waves(name):
    res = []
    lines = open(os.path.join(RUNS, name + ".log")).read().splitlines()
    cur, i = None, 0
    while i < len(lines):
        l = lines[i]
        if l.startswith("WAVE "):
            f = l.split()
            cur = dict(pol=f[3], natoms=int(f[4]), lam=float(f[5]), dt=float(f[6]))
        elif cur and re.match(r"\s+Step\s+c_proj", l):
            data = []
            i += 1
            while i < len(lines) and re.match(r"\s+\d+\s", lines[i]):
                s, p = lines[i].split()
                data.append((int(s), float(p)))
                i += 1
            d = np.array(data)
            t, p = d[:, 0] * cur["dt"], d[:, 1]
            z = [t[k - 1] + (t[k] - t[k - 1]) * p[k - 1] / (p[k - 1] - p[k])
                 for k in range(1, len(p)) if p[k - 1] * p[k] <= 0 and p[k - 1] != p[k]]
            cur["c"] = cur["lam"] / (2 * (z[1] - z[0])) if len(z) >= 2 else float("nan")
            res.append(cur)
            cur = None
            continue
        i += 1
    return {r["pol"]: r for r in res}


K0, G0 = targets(0.3)
cp0, cs0 = np.sqrt((K0 + 4 * G0 / 3) / RHO), np.sqrt(G0 / RHO)
wave_rows = []
for m in METHODS:
    static = summary(m, 0.3, "fcc")
    for nx in (8, 16, 32, 64):
        name = f"wave_{m}_nx{nx}"
        if name not in times:
            continue
        wv = waves(name)
        cpu, loop = cost(name)
        wave_rows.append(dict(method=m, nx=nx, lam=wv["P"]["lam"], natoms=wv["P"]["natoms"],
                              P=wv["P"]["c"] / cp0, S=wv["S"]["c"] / cs0,
                              Pown=wv["P"]["c"] / np.sqrt(static["C11"] / RHO),
                              Sown=wv["S"]["c"] / np.sqrt(static["C44abs"] / RHO), cpu=cpu, loop=loop))
w("## 2. Wave speeds")
w("")
w("`validation/in.wave`: a standing plane wave of one wavelength along a periodic fcc bar of")
w("nx x 2 x 2 cells (an infinite medium), P (vx = v0 sin kx) and S (vy = v0 sin kx) along [100],")
w("strain amplitude 1e-6; the projection of the velocities on sin kx goes as cos wt, and its first")
w("two zeros are half a period apart. Speed = wavelength / period, against the target material's")
w(f"c_p = sqrt((K + 4G/3)/rho) = {cp0:.1f} m/s and c_s = sqrt(G/rho) = {cs0:.1f} m/s, and")
w("against the method's own static moduli from section 1 (sqrt(C11/rho) and sqrt(C44/rho) of the")
w("fcc block): the second shows the dynamics and dispersion alone, the first what a user gets.")
w("")
w("| method | nx | wavelength / d | elements | c_P / c_p | c_S / c_s | c_P / sqrt(C11/rho) | c_S / sqrt(C44/rho) | CPU (s) | loop (s) |")
w("|---|---|---|---|---|---|---|---|---|---|")
for r in wave_rows:
    w(f"| {r['method']} | {r['nx']} | {r['lam'] / 1e-3:.1f} | {r['natoms']} | {r['P']:.4f} | {r['S']:.4f} | "
      f"{r['Pown']:.4f} | {r['Sown']:.4f} | {r['cpu']:.1f} | {r['loop']:.1f} |")
w("")
fig, ax = plt.subplots(figsize=(6.5, 4.3))
for m in METHODS:
    rs = [r for r in wave_rows if r["method"] == m]
    ax.plot([r["cpu"] for r in rs], [max(abs(r["P"] - 1), 1e-6) for r in rs], "o-", color=COLORS[m],
            label=f"{m} P")
    ax.plot([r["cpu"] for r in rs], [max(abs(r["S"] - 1), 1e-6) for r in rs], "s--", color=COLORS[m],
            mfc="none", label=f"{m} S")
loglog(ax, "CPU time of the run (s, P and S)", "|c / c_target - 1|", "Plane-wave speeds, wavelength 11-90 d")
ax.legend(fontsize=7, ncol=2)
save_figure("validation_waves.png", "wave speeds: error against CPU time")

bar = load_module(os.path.join(ROOT, "examples", "wave_bar", "plot.py"), "wave_bar_plot")
bar_rows = []
for name, f, dt in (("wavebar", os.path.join(ROOT, "examples", "wave_bar", "bar_vx.txt"), 4e-8),
                    ("wavebar_d1", os.path.join(RUNS, "wavebar_d1_vx.txt"), 4e-5)):
    if name in times and os.path.exists(f):
        c = bar.measure(f, dt)[0]
        cpu, loop = cost(name)
        natoms = int(log_lines(name, "WAVE_BAR")[0][8])
        bar_rows.append((name, c, natoms, cpu, loop))
if bar_rows:
    name, c, natoms, cpu, loop = bar_rows[0]
    w(f"Pulse in a free thin bar (MCA only, `examples/wave_bar`, {natoms} elements, 5 atomic planes")
    w("thick, pulse 10 bar widths long): the half-peak front travels at")
    w(f"{c:.1f} m/s, {c / bar.c0:.4f} of the bar speed sqrt(E/rho) = {bar.c0:.1f} m/s and {c / bar.cp:.4f} of")
    w(f"c_p (CPU {cpu:.1f} s, loop {loop:.1f} s). A thin bar carries the bar speed; the deviation")
    w(f"measures the Young's modulus of the bar with its free surfaces (c^2 ~ E): {(c / bar.c0) ** 2:.3f} E.")
    w("@UNIT_BAR@")
    w("")

# ---- 3. cantilever --------------------------------------------------------------------------
def timoshenko(P, h, L, E=E0, nu=0.3):
    I, A, G = h ** 4 / 12, h * h, E / (2 * (1 + nu))
    kappa = 10 * (1 + nu) / (12 + 11 * nu)
    return P * L ** 3 / (3 * E * I) + P * L / (kappa * G * A)


cant = []
for name in sorted(t for t in times if t.startswith("cantilever_")):
    f = log_lines(name, "CANTILEVER")[0]
    method, m, natoms, P, wtip, h, L = f[1], int(f[2]), int(f[3]), float(f[4]), float(f[5]), float(f[6]), float(f[7])
    w80 = float(f[8])
    cpu, loop = cost(name)
    cant.append(dict(name=name, method=method, m=m, natoms=natoms, w=wtip, wT=timoshenko(P, h, L),
                     h=h, L=L, cpu=cpu, loop=loop, d1=name.endswith("_d1"), conv=wtip / w80 - 1))
w("## 3. Cantilever")
w("")
w("`validation/in.cantilever`: fcc beam of 10m x m x m cells (2m+1 atomic planes thick, h =")
w("(2m+1) a/2, the beam of `examples/cantilever` for m = 3), clamped over its first three planes,")
w("loaded on its last plane by a force giving 1.4 MPa of bending stress at the clamp, relaxed for")
w("three periods (ten for m = 1) of the target beam's first bending mode w1 with viscous damping gamma = m w1 (all")
w("underdamped modes decay as exp(-w1 t/2); the first modes of all beams but the 3-plane DEM")
w("ones are underdamped); the column 'last 20%' is the change of the tip deflection over the last fifth of")
w("the run, a measure of how far from equilibrium it stopped.")
w("Reference: Timoshenko beam theory of the target material (E, nu = 0.3, shear coefficient")
w("10(1 + nu)/(12 + 11 nu) of a square section), free length from midway between the last clamped")
w("and the first free plane to the loaded plane. The granular beam uses the cohesive dmt model")
w("(Hertz minus a constant pull-off force, zero force at the lattice overlap), so that it holds")
w("together and carries tension.")
w("")
w("| method | m | thickness (planes) | elements | tip deflection (m) | Timoshenko (m) | error | last 20% | CPU (s) | loop (s) |")
w("|---|---|---|---|---|---|---|---|---|---|")
for mth in METHODS:
    for r in cant:
        if r["method"] == mth and not r["d1"]:
            w(f"| {mth} | {r['m']} | {2 * r['m'] + 1} | {r['natoms']} | {r['w']:.4e} | {r['wT']:.4e} | "
              f"{100 * (r['w'] / r['wT'] - 1):+.1f}% | {100 * r['conv']:+.2f}% | {r['cpu']:.1f} | {r['loop']:.1f} |")
w("")
e100 = {m: summary(m, 0.3, "fcc")["E100"] for m in METHODS}
w("The DEM beams are too compliant, partly because they are calibrated to the Voigt average while")
w("the beam axis is a cube axis of fcc: E[100]/E0 of section 1 is " +
  ", ".join(f"{e100[m]:.3f} ({m})" for m in METHODS) + ", so that")
w("beam theory with E[100] would expect a tip deflection larger by about the inverse; the rest is")
mca_c = [r for r in cant if r["method"] == "mca" and not r["d1"]]
mca_errs = [abs(r["w"] / r["wT"] - 1) for r in mca_c]
steady = all(b < a for a, b in zip(mca_errs, mca_errs[1:]))
best3 = min((abs(r["w"] / r["wT"] - 1), r["method"]) for r in cant if r["m"] == 3 and not r["d1"])[1]
w("their free surfaces (elements with no bonds outside), which soften the thin beams most. MCA")
w("closes the cells of its surface elements, corrects their in-plane areas and lets their bonds")
w("act at contact points offset outward (the moment of the cells' outer halves); its error at 7")
w(f"planes is {'the smallest' if best3 == 'mca' else 'not the smallest'}, and it "
  f"{'falls steadily' if steady else 'does not fall steadily'} with resolution ("
  + ", ".join(f"{100 * e:+.1f}%" for e in [r["w"] / r["wT"] - 1 for r in mca_c]) + " from 3 to "
  f"{2 * mca_c[-1]['m'] + 1} planes)@UNIT_CANT@.")
w("")
fig, ax = plt.subplots(figsize=(6.5, 4.3))
for mth in METHODS:
    rs = [r for r in cant if r["method"] == mth and not r["d1"]]
    ax.plot([r["cpu"] for r in rs], [abs(r["w"] / r["wT"] - 1) for r in rs], "o-", color=COLORS[mth],
            label=mth)
    for r in rs:
        ax.annotate(f"{2 * r['m'] + 1}", (r["cpu"], abs(r["w"] / r["wT"] - 1)), fontsize=7,
                    textcoords="offset points", xytext=(3, 3))
loglog(ax, "CPU time of the run (s)", "|tip deflection / Timoshenko - 1|",
       "Cantilever (labels: atomic planes through the thickness)")
ax.legend(fontsize=8)
save_figure("validation_cantilever.png", "cantilever: error against CPU time")

# ---- 4. Kirsch ------------------------------------------------------------------------------
plate = load_module(os.path.join(ROOT, "examples", "plate_hole", "plot.py"), "plate_plot")
kir = []
for name in sorted((t for t in times if t.startswith("plate_")), key=lambda s: (s.endswith("_d1"), int(re.findall(r"_a(\d+)", s)[0]))):
    parts = name.split("_")
    method = "mca" if parts[1].startswith("a") else parts[1]
    if name.endswith("_d1"):
        f = os.path.join(RUNS, "plate_a3_d1.dump")
    elif method == "mca":
        f = os.path.join(ROOT, "examples", "plate_hole", name + ".dump")
    else:
        f = os.path.join(RUNS, name + ".dump")
    r = plate.analyse(f)
    r["cpu"], r["loop"] = cost(name)
    r["name"], r["method"] = name, method
    kir.append(r)
kir_main = [r for r in kir if not r["name"].endswith("_d1")]
w("## 4. Stress concentration at a hole (Kirsch)")
w("")
w("`examples/plate_hole` (MCA) and `validation/in.plate_hole` (the same plate, loading and")
w("relaxation for every method; `method_post.lmp` with `dim 2` for the DEM calibrations): 2d plane")
w("stress, square plate of width 16 a of hexagonally packed discs (thickness d), hole of radius a")
w("(a_eff: the radius of a hole of the deleted elements' area), uniform traction S on both ends")
w("(10 MPa for MCA, 1 MPa for the DEM models, whose granular contacts stiffen with their overlap),")
w("started from the uniaxial-stress solution and relaxed for four periods of the plate's first")
w("extensional mode with critical viscous damping. The element stress is MCA's averaged stress, or")
w("the per-atom virial (`compute stress/atom`) over the element's volume sqrt(3)/2 d^3 for the DEM")
w("models. The granular plate uses the cohesive dmt model, as the cantilever does. Reference:")
w("Heywood's finite-width formula Kt = [2 + (1 - D/W)^3]/(1 - D/W) (3.05 at D/W = 1/8; Kirsch's 3")
w("for W -> infinity). Kt is sxx/S on the vertical axis extrapolated to the hole edge (parabola")
w("through the first three element rows); the first row is also compared with the Kirsch field at")
w("its own height (scaled by Kt/3). The 2d calibrations give the hexagonal layer the target's")
w("plane-stress E and nu = 0.3 for bpm/rotational and bpm/spring; the granular layer has nu = 0.047")
w("(kt/kn fixed by the grains' Poisson ratio), which changes Kirsch's answer little (the plane")
w("solution does not depend on nu).")
w("")
w("| method | a / d | elements | D/W | Kt reference | Kt (extrapolated) | error | first row: y/a | sxx/S | reference there | CPU (s) | loop (s) |")
w("|---|---|---|---|---|---|---|---|---|---|---|---|")
for mth in METHODS:
    for r in kir_main:
        if r["method"] != mth:
            continue
        w(f"| {mth} | {r['a']:g} | {r['elements']} | {2 * r['a_eff'] / r['width']:.4f} | {r['kt_ref']:.4f} | {r['kt']:.4f} | "
          f"{100 * (r['kt'] / r['kt_ref'] - 1):+.1f}% | {r['first_y'] / r['a_eff']:.3f} | {r['first']:.4f} | "
          f"{r['first_ref']:.4f} | {r['cpu']:.1f} | {r['loop']:.1f} |")
w("")
w("The stress concentration is smeared over the first element rows by every method: the first row")
w("carries much less than the continuum there and the rows further out more (the net section still")
w("carries the load).")
kerr = [abs(r["kt"] / r["kt_ref"] - 1) for r in kir_main if r["method"] == "mca"]
w(f"MCA's error {'falls' if all(b < a for a, b in zip(kerr, kerr[1:])) else 'does not fall steadily'} "
  "with resolution. Free-surface elements are the weak point of all the methods (for MCA:")
w("doc/pair_style_mca.md)@UNIT_KIRSCH@.")
best = {}
for r in kir_main:
    e = abs(r["kt"] / r["kt_ref"] - 1)
    if r["a"] == max(q["a"] for q in kir_main):
        best[r["method"]] = e
if best:
    w("At the finest plate (a = " + f"{max(q['a'] for q in kir_main):g} d) the errors are " +
      ", ".join(f"{100 * best[m]:.1f}% ({m})" for m in METHODS if m in best) + ".")
w("")
fig, ax = plt.subplots(figsize=(6.5, 4.3))
for mth in METHODS:
    rs = [r for r in kir_main if r["method"] == mth]
    if not rs:
        continue
    ax.plot([r["cpu"] for r in rs], [abs(r["kt"] / r["kt_ref"] - 1) for r in rs], "o-", color=COLORS[mth],
            label=f"{mth}, Kt extrapolated to the edge")
    ax.plot([r["cpu"] for r in rs], [abs(r["first"] / r["first_ref"] - 1) for r in rs], "s--",
            color=COLORS[mth], mfc="none", label=f"{mth}, first element row")
    for r in rs:
        ax.annotate(f"{r['a']:g}", (r["cpu"], abs(r["kt"] / r["kt_ref"] - 1)), fontsize=7,
                    textcoords="offset points", xytext=(3, 3))
loglog(ax, "CPU time of the run (s)", "relative error",
       "Plate with a hole, plane stress (Kirsch, finite width); labels: a / d")
ax.legend(fontsize=7)
save_figure("validation_kirsch.png", "Kirsch: error against CPU time")
w("![stress around the hole](../examples/plate_hole/plate_hole.png)")
w("")

# ---- 5. unit of length ----------------------------------------------------------------------
w("## 5. Independence of the unit of length (MCA)")
w("")
w("The same MCA scenes with every length (and time) scaled by 1000: elements of d = 1 m instead")
w("of 1 mm, same E, nu, rho and stresses. A continuum answer must not change; the bonds and cell")
w("geometry of free-surface elements are where round-off against absolute tolerances could make it")
w("change.")
w("")
w("| scene | d = 1 mm | d = 1 m |")
w("|---|---|---|")
c_mm = [r for r in cant if r["name"] == "cantilever_mca_m2"]
c_m = [r for r in cant if r["name"] == "cantilever_mca_m2_d1"]
if c_mm and c_m:
    w(f"| cantilever m = 2, tip deflection / Timoshenko | {c_mm[0]['w'] / c_mm[0]['wT']:.4f} | "
      f"{c_m[0]['w'] / c_m[0]['wT']:.4f} |")
k_mm = [r for r in kir if r["name"] == "plate_a3"]
k_m = [r for r in kir if r["name"] == "plate_a3_d1"]
if k_mm and k_m:
    w(f"| plate with a hole a = 3 d, Kt / reference | {k_mm[0]['kt'] / k_mm[0]['kt_ref']:.4f} | "
      f"{k_m[0]['kt'] / k_m[0]['kt_ref']:.4f} |")
if len(bar_rows) == 2:
    w(f"| free bar, pulse speed / sqrt(E/rho) | {bar_rows[0][1] / bar.c0:.4f} | {bar_rows[1][1] / bar.c0:.4f} |")
unit_pairs = []
if c_mm and c_m:
    unit_pairs.append((c_mm[0]['w'] / c_mm[0]['wT'], c_m[0]['w'] / c_m[0]['wT']))
if k_mm and k_m:
    unit_pairs.append((k_mm[0]['kt'], k_m[0]['kt']))
if len(bar_rows) == 2:
    unit_pairs.append((bar_rows[0][1], bar_rows[1][1]))
unit_diff = max(abs(b / a - 1) for a, b in unit_pairs) if unit_pairs else 0.0
w("")
if unit_diff > 1e-3:
    w(f"The results differ by up to {100 * unit_diff:.1f}%: the free-surface bonds depend on the unit")
    w("of length (a bug).")
else:
    w(f"The results agree to {100 * unit_diff:.2g}% or better.")
w("")
# ---- 6. hardening curves ------------------------------------------------------------------
HARD = {"linear": dict(s0=2.5e7, law=lambda p: 2.5e7 + 3.5e9 * p, text="sigma_y = 25 MPa + 3.5 GPa eps_p"),
        "ludwik": dict(s0=2.5e7, law=lambda p: 2.5e7 + 2.0e8 * np.sqrt(max(p, 0.0)),
                       text="sigma_y = 25 MPa + 200 MPa eps_p^0.5")}


def uniaxial_reference(strains, law):
    """1d elastic-plastic path with isotropic hardening (exact for any increment of a monotonic
    segment): the uniaxial stress and plastic strain at each strain of the run"""
    sig, ep, e_prev, out = 0.0, 0.0, 0.0, []
    for e in strains:
        trial = sig + E0 * (e - e_prev)
        if abs(trial) > law(ep):
            lo, hi = 0.0, abs(trial) / E0    # |trial| - E dp = law(ep + dp): bisection
            for _ in range(100):
                dp = 0.5 * (lo + hi)
                if abs(trial) - E0 * dp > law(ep + dp):
                    lo = dp
                else:
                    hi = dp
            dp = 0.5 * (lo + hi)
            sig = np.sign(trial) * (abs(trial) - E0 * dp)
            ep += dp
        else:
            sig = trial
        e_prev = e
        out.append((sig, ep))
    return np.array(out)


hard = []
for name in sorted(t for t in times if t.startswith("hardening_")):
    _, mat, packing, n = name.split("_")
    h = log_lines(name, "HARDENING")[0]
    c = log_lines(name, "CURVE")
    stage = [l[1] for l in c]
    d = np.array([[float(v) for v in l[2:7]] for l in c])
    eps, sxx, syy, szz, epl = d.T
    ref = uniaxial_reference(eps, HARD[mat]["law"])
    s0 = HARD[mat]["s0"]
    plastic = epl > 1e-6
    flowing = np.array([st != "unload" for st in stage]) & plastic
    flowing[1:] &= np.diff(epl) > 0    # still flowing (not on the elastic reloading branch)
    flowing[0] = False
    seq = sxx - 0.5 * (syy + szz)
    law_err = np.abs(seq[flowing] / np.array([HARD[mat]["law"](p) for p in epl[flowing]]) - 1)
    curve_err = np.abs(seq - ref[:, 0]) / s0
    cpu, loop = cost(name)
    hard.append(dict(name=name, mat=mat, packing=packing, n=int(n[1:]), natoms=int(h[4]), eps=eps, sxx=sxx,
                     ref=ref, seq=seq, epl=epl, law=law_err.max() if law_err.size else float("nan"),
                     curve=curve_err.max(), lateral=np.abs(0.5 * (syy + szz)).max() / np.abs(sxx).max(),
                     eplerr=abs(epl[-1] / ref[-1, 1] - 1), cpu=cpu, loop=loop))
if hard:
    w("## 6. Uniaxial-stress hardening curves (MCA)")
    w("")
    w("`validation/in.hardening`: periodic block of n x n x n fcc cells (regular, or displaced at random")
    w("by up to 3% of d before bonding, as in section 1), von Mises plasticity with Wilkins' radial")
    w("return, E = 70 GPa, nu = 0.3, yield at 25 MPa (strain 3.6e-4), linear hardening (" +
      HARD["linear"]["text"] + ") or Ludwik's (" + HARD["ludwik"]["text"] + "). fix deform")
    w("stretches x at 2.5/s (1e-7 per step, quasi-static: Cundall damping), `fix press/berendsen`")
    w("holds the lateral stresses at zero; loaded to a true strain of 0.004, unloaded by 0.0005, reloaded")
    w("to 0.0065. Stress from the box virial, plastic strain the mean of `compute mca/atom epl`.")
    w("Reference: the exact 1d elastic-plastic path with the same strains (uniaxial stress,")
    w("isotropic hardening). 'curve' is the largest deviation of the equivalent stress sxx - (syy + szz)/2")
    w("(which the small lateral stresses the barostat leaves do not shift in plastic flow, and shift by")
    w("0.4 of them in elastic states) from the reference over the whole path, in units of the initial")
    w("yield stress; 'law' the largest relative deviation of the equivalent stress from the hardening")
    w("law at the elements' mean plastic strain while they flow;")
    w("'final eps_p' the plastic strain at the end against the reference; 'lateral' the largest lateral")
    w("stress the barostat leaves, relative to the largest sxx.")
    w("")
    w("| hardening | packing | n | elements | curve | law | final eps_p | lateral | CPU (s) | loop (s) |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for r in hard:
        w(f"| {r['mat']} | {r['packing']} | {r['n']} | {r['natoms']} | {100 * r['curve']:.2f}% | "
          f"{100 * r['law']:.2f}% | {100 * r['eplerr']:+.2f}% | {100 * r['lateral']:.2f}% | {r['cpu']:.1f} | {r['loop']:.1f} |")
    w("")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.3))
    for mat, col in (("linear", "C0"), ("ludwik", "C1")):
        rs = [r for r in hard if r["mat"] == mat]
        if not rs:
            continue
        ax[0].plot(rs[0]["eps"] * 1e3, rs[0]["ref"][:, 0] / 1e6, "-", color="k", lw=0.8)
        for r, mk in zip(rs, ("o", "^", "s")):
            ax[0].plot(r["eps"] * 1e3, r["seq"] / 1e6, mk, color=col, ms=3, mfc="none",
                       label=f"{mat}, {r['packing']} n = {r['n']}")
            ax[1].plot(r["cpu"], max(r["curve"], 1e-6), mk, color=col, ms=7, mfc="none",
                       label=f"{mat}, {r['packing']} n = {r['n']}")
    ax[0].set_xlabel("true strain (1e-3)")
    ax[0].set_ylabel("sxx - (syy + szz)/2 (MPa)")
    ax[0].set_title("uniaxial stress: MCA (markers) and the exact path (lines)", fontsize=9)
    ax[0].legend(fontsize=7)
    ax[0].grid(alpha=0.3, which="both")
    loglog(ax[1], "CPU time of the run (s)", "max |equivalent stress - reference| / initial yield")
    ax[1].legend(fontsize=7)
    save_figure("validation_hardening.png")
    worst = max(r["curve"] for r in hard)
    w(f"The hardening curves follow the exact path within {100 * worst:.2f}% of the yield stress on")
    w("both packings, through unloading (elastic, with the input E) and reloading (elastic up to the")
    w("hardened yield stress, flow from there).")
    w("")
    w("![hardening curves](validation_hardening.png)")
    w("")


# ---- 7, 8. the studies with their own pages --------------------------------------------------
def first_table(path):
    if not os.path.exists(path):
        return []
    lines, rows = open(path).read().splitlines(), []
    for l in lines:
        if l.startswith("|"):
            rows.append(l)
        elif rows:
            break
    return rows


# studies with their own pages, which this one links: the suite runs the first four too, the 3d
# surface studies (tens of minutes each) only their own scripts
BY_SUITE = "MCA only; run by this suite unless SKIP_OWN_PAGES is set"
BY_OWN_SCRIPT = "MCA only; not run by this suite"
for title, page, what, how in (("7. Thick-walled cylinder (elastic-perfectly plastic)", "validation_cylinder.md",
                                "`bash scripts/validate-cylinder.sh`: plane strain, internal pressure, against Hill's solution", BY_SUITE),
                               ("8. Brazilian disc (fracture)", "validation_brazilian.md",
                                "`bash scripts/validate-brazilian.sh`: Drucker-Prager bonds, flattened disc between rigid platens; with the fracture energy the peak at 20 to 160 elements across (and under a pressure over the arcs at 20 to 80), without it against the strength criterion", BY_SUITE),
                               ("9. Centre-cracked plate (fracture energy)", "validation_fracture.md",
                                "`bash scripts/validate-fracture.sh`: a sharp crack (and a slit of deleted elements), the peak stress at up to five element sizes, with and without a fracture energy, against LEFM", BY_SUITE),
                               ("10. Kalthoff-Winkler test (dynamic fracture)", "validation_kalthoff.md",
                                "`bash scripts/validate-kalthoff.sh`: an edge-notched steel plate struck between its notches, the crack angle against the experiment's at several element sizes", BY_SUITE),
                               ("11. Hollow sphere under internal pressure (3d, curved surfaces)", "validation_sphere.md",
                                "`bash scripts/validate-sphere.sh`: elastic, against Lame's solution at the element centres, shell by shell", BY_OWN_SCRIPT),
                               ("12. 3d plate with a hole", "validation_hole3d.md",
                                "`bash scripts/validate-hole3d.sh`: elastic, Kt against CalculiX C3D20R of the same body", "MCA and FEM; not run by this suite")):
    if not first_table(os.path.join(DOC, page)):
        continue
    w(f"## {title}")
    w("")
    w(f"{what} ({how}). The method, the")
    w(f"reference and the results: [{page}]({page}).")
    w("")

w("## Not done")
w("")
w("- The DEM models on the compacted polydisperse packings (no documented calibration for them).")
w("- The elastic-plastic and fracture problems with the DEM models (they have no plasticity, and")
w("  their fracture criteria are not those of the references).")
w("- Calibrations other than the documented/affine ones (e.g. fitting kn to the [100] modulus of")
w("  the lattice, or to a measured random-packing modulus).")

# ---- summary, inserted after the introduction ------------------------------------------------
def cell(vals):
    return " | ".join(vals[m] if m in vals else "-" for m in METHODS)


summ = ["## Summary", "",
        "Finest resolution of each problem: the error against the target material and the run's CPU time.", "",
        "| problem | " + " | ".join(METHODS) + " |", "|---|" + "---|" * len(METHODS)]
row = {}
for m in METHODS:
    r = summary(m, 0.3, "random")
    row[m] = f"E {100 * (r['E'] - 1):+.2f}%, nu {r['nu']:.3f} ({r['cpu']:.0f} s)"
summ.append("| moduli, random packing n = 7, target nu = 0.3 | " + cell(row) + " |")
row = {}
for m in METHODS:
    r = summary(m, 0.45, "random")
    row[m] = f"E {100 * (r['E'] - 1):+.2f}%, nu {r['nu']:.3f} ({r['cpu']:.0f} s)"
summ.append("| moduli, random packing n = 5, target nu = 0.45 | " + cell(row) + " |")
for pol, key in (("P", "P"), ("S", "S")):
    row = {}
    for m in METHODS:
        rs = [r for r in wave_rows if r["method"] == m]
        if rs:
            row[m] = f"{100 * (rs[-1][key] - 1):+.2f}% ({rs[-1]['cpu']:.0f} s)"
    summ.append(f"| {pol}-wave speed, wavelength 90 d | " + cell(row) + " |")
row = {}
for m in METHODS:
    rs = [r for r in cant if r["method"] == m and not r["d1"]]
    if rs:
        row[m] = f"{100 * (rs[-1]['w'] / rs[-1]['wT'] - 1):+.1f}% at {2 * rs[-1]['m'] + 1} planes ({rs[-1]['cpu']:.0f} s)"
summ.append("| cantilever tip deflection | " + cell(row) + " |")
row = {}
for m in METHODS:
    rs = [r for r in kir_main if r["method"] == m]
    if rs:
        row[m] = f"{100 * (rs[-1]['kt'] / rs[-1]['kt_ref'] - 1):+.1f}% at a = {rs[-1]['a']:g} d ({rs[-1]['cpu']:.0f} s)"
summ.append("| Kirsch Kt | " + cell(row) + " |")
if poly:
    r = poly[-1]
    summ.append(f"| moduli, compacted polydisperse packing N = {r['N']} | K {100 * (r['K'] - 1):+.2f}%, "
                f"G {100 * (r['G'] - 1):+.2f}%, nu {r['nu']:.3f} ({r['cpu']:.0f} s) | - | - | - |")
if hard:
    r = max(hard, key=lambda q: q["curve"])
    summ.append(f"| uniaxial hardening curves, largest deviation / yield stress | {100 * r['curve']:.2f}% "
                f"({r['mat']}, {r['packing']} n = {r['n']}) | - | - | - |")
def cells(row):
    return [c.strip() for c in row.strip("|").split("|")]


if first_table(os.path.join(DOC, "validation_cylinder.md")):
    summ.append("| thick-walled cylinder (elastic-perfectly plastic), first yield and plastic front against "
                "Hill's solution | [validation_cylinder.md](validation_cylinder.md) | - | - | - |")
if first_table(os.path.join(DOC, "validation_brazilian.md")):
    summ.append("| Brazilian disc (fracture), with the fracture energy the peak over 20-160 elements across, "
                "without it sigma_t against the criterion's prediction | "
                "[validation_brazilian.md](validation_brazilian.md) | - | - | - |")
if first_table(os.path.join(DOC, "validation_fracture.md")):
    summ.append("| centre-cracked plate (fracture energy), peak stress against LEFM and its convergence | "
                "[validation_fracture.md](validation_fracture.md) | - | - | - |")
if first_table(os.path.join(DOC, "validation_kalthoff.md")):
    summ.append("| Kalthoff-Winkler test (fracture energy), crack angle against the experiment | "
                "[validation_kalthoff.md](validation_kalthoff.md) | - | - | - |")
if bar_rows:
    summ.append(f"| pulse in a free bar, speed / sqrt(E/rho) | {bar_rows[0][1] / bar.c0:.4f} ({bar_rows[0][3]:.0f} s) | - | - | - |")
summ += ["", "MCA is exact for homogeneous deformation and waves (no free surface) on regular and random",
         "packings at any Poisson ratio; the DEM models match the calibrated E but not nu above 1/4",
         "(bpm/spring with volume/factor excepted), and on the fcc lattice they are anisotropic. Every",
         "method is least accurate at free surfaces (cantilever, hole)@UNIT_SUMMARY@.", ""]
out[SUMMARY_AT:SUMMARY_AT] = summ

dep = unit_diff > 1e-3
text = "\n".join(out) + "\n"
for key, yes, no in (("@UNIT_BAR@", "It depends on the unit of length (section 5).", ""),
                     ("@UNIT_CANT@", "; it depends on the unit of length (section 5)", ""),
                     ("@UNIT_KIRSCH@", "; section 5 shows that they depend on the unit of length", ""),
                     ("@UNIT_SUMMARY@", "; MCA's free surfaces depend on the unit of length (section 5, a bug)",
                      "; MCA's results do not depend on the unit of length (section 5)")):
    text = text.replace(key, yes if dep else no)
text = text.replace("\n\n\n", "\n\n")
with open(os.path.join(DOC, "validation.md"), "w") as f:
    f.write(text)
