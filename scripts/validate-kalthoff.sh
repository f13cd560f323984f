#!/usr/bin/env bash
# Validation: the Kalthoff-Winkler test. An edge-notched plate of maraging steel
# (validation/in.kalthoff: 200 x 100 mm, 2d plane strain, notches 50 mm long and 50 mm apart)
# struck between its notches by a projectile at 32 m/s (the struck face moves at 16 m/s); at
# this speed each notch tip grows a brittle crack at about 70 degrees to the notch axis. Runs the
# scene on amorphous packings (validation/kalthoff.py packing) of three element sizes, on other
# packings of the same sizes (seeds), on two hexagonal lattices and on scripts/conforming_packing.py
# (whose rows a crack follows), and with other choices of fracture energy, criterion, strength
# and loading; measures the crack angles (validation/kalthoff.py) and writes
# doc/validation_kalthoff.md and doc/validation_kalthoff.png (about an hour on 2 cores, most
# of it the three packings of d = 0.25 mm). CPU time of each run: user + sys of mpirun and its 2 ranks (the packing is
# made before, on 1 rank, and timed apart). Runs go to
# validation/runs/kalthoff/.  ANALYSE_ONLY=1 redoes the page from the runs there; RESUME=1 keeps
# the runs done there. SIZES="1e-3 5e-4" overrides the element sizes of the main runs.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
source scripts/build-dir.sh
bash scripts/build.sh >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
runs=$root/validation/runs/kalthoff
sizes=${SIZES:-"1e-3 5e-4 2.5e-4"}
# the checks, at d = 1 mm unless given: tag and the in.kalthoff variables that differ from the
# main runs (the amorphous packing of seed 2026)
checks=("seed2_d1e-3|-var seed 2 -var pack kalthoff_amorphous_d1e-3_s2"
        "seed3_d1e-3|-var seed 3 -var pack kalthoff_amorphous_d1e-3_s3"
        "seed2_d5e-4|-var d 5e-4 -var seed 2 -var pack kalthoff_amorphous_d5e-4_s2"
        "seed3_d5e-4|-var d 5e-4 -var seed 3 -var pack kalthoff_amorphous_d5e-4_s3"
        "seed2_d2.5e-4|-var d 2.5e-4 -var seed 2 -var pack kalthoff_amorphous_d2.5e-4_s2"
        "seed3_d2.5e-4|-var d 2.5e-4 -var seed 3 -var pack kalthoff_amorphous_d2.5e-4_s3"
        "hex_x_d1e-3|-var packing hex_x"
        "hex_y_d1e-3|-var packing hex_y"
        "conforming_d1e-3|-var packing conforming"
        "borden_d1e-3|-var GF 2.213e4"
        "normal_d1e-3|-var crit normal"
        "mises_d1e-3|-var crit mises"
        "st1.5_d1e-3|-var ST 1.5e9 -var SC 6e9"
        "st3_d1e-3|-var ST 3e9 -var SC 1.2e10"
        "v32_d1e-3|-var v 32.0")

run() {   # tag, variables...: the packing (if it is not there yet: 1 rank, timed apart), the run
  local tag=$1; shift
  [ -s "$runs/$tag.time" ] && return 0    # RESUME: done before (time writes it at the end)
  echo "[mca] kalthoff $tag: $*" >&2
  (cd "$runs" && /usr/bin/time -o "$tag.packtime" -f "%U %S %e" "$MCA_BUILD_DIR/lmp" \
    -in "$root/validation/in.kalthoff" -var scripts "$root/scripts" -var tag "$tag" "$@" \
    -var packonly yes -log "log.pack_$tag" -screen none)
  (cd "$runs" && /usr/bin/time -o "$tag.time" -f "%U %S %e" mpirun --bind-to none \
    --mca mpi_yield_when_idle 1 -np 2 "$MCA_BUILD_DIR/lmp" -in "$root/validation/in.kalthoff" \
    -var scripts "$root/scripts" -var tag "$tag" "$@" -log "log.$tag" -screen none)
}

if [ -z "${ANALYSE_ONLY:-}" ]; then
  [ -z "${RESUME:-}" ] && rm -rf "$runs"
  mkdir -p "$runs"
  for d in $sizes; do
    run "d$d" -var d "$d"
  done
  for entry in "${checks[@]}"; do
    read -r -a vars <<<"${entry#*|}"
    run "${entry%%|*}" "${vars[@]}"
  done
fi

tags=""
for d in $sizes; do tags="$tags d$d"; done
checktags=""
for entry in "${checks[@]}"; do checktags="$checktags ${entry%%|*}"; done
/usr/bin/python3 - "$runs" doc/validation_kalthoff.md doc/validation_kalthoff.png "$tags" "$checktags" <<'PY'
import os, sys
import numpy as np
runs, out, png, tags, checks = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4].split(), sys.argv[5].split()
sys.path.insert(0, "validation")
import kalthoff as kw

def cpu(tag, ext="time"):
    path = f"{runs}/{tag}.{ext}"
    if not os.path.exists(path):
        return float("nan")
    user, sys_, wall = (float(v) for v in open(path).read().split()[:3])
    return user + sys_

def ok(angle):
    return kw.BAND[0] <= angle <= kw.BAND[1]

def mm(tag):
    return float(tag.rsplit("_d", 1)[-1].lstrip("d")) * 1e3

labels = [f"d = {mm(t):g} mm" for t in tags]
main = kw.figure(runs, png, tags, labels)
rest = {t: kw.measure(runs, t) for t in checks}
for r in main + list(rest.values()):
    print(kw.summary(r))
inband = [sum(ok(r[s]["angle"]) for s in ("left", "right")) for r in main]

def angles(r):
    mark = lambda c: f"{c['angle']:.1f}" + ("" if ok(c["angle"]) else " (out)")
    return f"{mark(r['left'])} | {mark(r['right'])} | {r['left']['path_angle']:.1f} / {r['right']['path_angle']:.1f}"

def order(r):
    return f"{r['psi6']:.2f} | {r['corr10']:.2f}"

def rows(r):
    if r["corr10"] < 0.5:
        return "-"
    near = lambda v: ", ".join(f"{a}" for a in v if 20 <= a <= 110)
    return f"{near(r['rows_left'])} / {near(r['rows_right'])}"

def bands(r, name, upto=30e-3):
    return ", ".join(f"{a:.0f}" for lo, a in r[name]["bands"] if lo < upto)

L = []
L += ["# Validation: the Kalthoff-Winkler test", "",
 "Produced by `bash scripts/validate-kalthoff.sh` (input `validation/in.kalthoff`, analysis and",
 "packing `validation/kalthoff.py`; one run after the other on 2 MPI ranks).", "",
 "## Set-up", "",
 "An edge-notched plate of maraging steel is struck between its two notches; at this speed each",
 "notch tip grows a brittle crack at about 70 degrees to the notch axis (Kalthoff and Winkler 1988;",
 "Kalthoff 2000), the failure mode that a shear band replaces at higher speeds. The set-up is that",
 "of the peridynamics literature (Silling 2003, and the Kalthoff-Winkler inputs of CabanaPD and",
 "Peridynamics.jl) and of the phase-field one (Borden et al. 2012, section 4.3):", "",
 "- plate 200 mm across (x) by 100 mm along the notches and the impact (y), 2d plane strain (9 mm",
 "  thick as the peridynamics inputs; in plane strain the thickness only scales the forces);",
 "- two edge notches from the struck edge y = 0, centred at x = -25 and +25 mm (50 mm apart,",
 "  symmetric about x = 0), 1.5 mm wide, with round ends whose tips are at y = 50 mm;",
 "- the projectile (the same steel) hits the edge between the notches at v0 = 32 m/s. With equal",
 "  impedances the struck face moves at v0/2 while they touch: the elements of the struck face",
 "  between the notch flanks move at a prescribed 16 m/s (after a ramp over 1 us), as in CabanaPD",
 "  and Borden et al. (16.5 m/s); the rest of the plate is free. Simulated time 90 us;",
 "- maraging steel 18Ni(300): E = 190 GPa, nu = 0.3, 8000 kg/m^3 (Borden et al.; Silling and the",
 "  peridynamics inputs take E = 191 GPa); fracture energy GF = K_IC^2 (1 - nu^2)/E = 3.88e4 J/m^2",
 "  (plane strain) from K_IC = 90 MPa m^1/2, the toughness of Silling 2003 (Borden et al. use",
 "  2.213e4 J/m^2: a check below); elastic-brittle, no plasticity: bond strength `fracture drucker",
 "  2.1e9 8.4e9 energy 3.88e4`, a Drucker-Prager cone through the tensile strength 2.1 GPa of the",
 "  aged steel with a compressive strength 4 times that, which breaks in pure shear at 0.92 times",
 "  the tensile strength, near the maximum-principal-stress behaviour of a brittle crack. The",
 "  characteristic length E GF / ST^2 is 1.7 mm; elements must be below 4 G GF / ST^2 = 2.6 mm.", "",
 "**How the angle is measured** (`validation/kalthoff.py`). The points of a crack are the bonds",
 "that broke (`store/local` records of mode 4), at their interaction surface, on the outer side of",
 f"the notch and ahead of its tip. Those {kw.R0 * 1e3:g} to {kw.R1 * 1e3:g} mm from the tip (past the",
 "round notch end, over the first 25 mm of the path) are fitted by a straight line through the",
 "tip (total least squares); its angle to the notch axis (+y) is the crack angle: 90 degrees is",
 "straight across, parallel to the struck face, 0 straight ahead along the notch. The crack of",
 "the notch at x = -25 mm (left) and that at +25 mm (right) are the lower and the upper crack of",
 "the usual drawing with the notches horizontal. The angle of the line from the tip to the",
 "farthest broken bond (whole path) is given too.", "",
 "**Elements: an amorphous packing.** A crack in a regular packing runs along its close-packed",
 "rows when they lie near its path (the checks below), so the main runs use amorphous packings",
 "(`kalthoff.py packing`): two regular layers of elements along the plate's edges, the notch",
 "flanks and the round notch ends (made as `scripts/conforming_packing.py` makes its surface",
 "layers), and inside them random points relaxed by that tool's repulsive springs for 100 steps",
 "only (the tool relaxes gmsh's mesh for 300, and its interior is one crystal: below);",
 "diameters the mean lengths of each element's Delaunay edges (0.8 to 1.4 d), bonded with the",
 "tolerance that bonds every edge (0.5-0.55). The orientation order of a packing is measured by",
 "the bond-orientation parameter psi6 of its elements (the mean of exp(6 i theta) over an",
 "element's Delaunay edges): the mean |psi6| is 1 in a hexagonal lattice and about 0.72 in these",
 "packings, and the correlation of psi6 between elements 10 d apart is 1 for one crystal and",
 "0.01-0.02 here: local hexagonal order, no common orientation beyond a few elements.", "",
 "## Result", "",
 "| d | elements | mean abs(psi6) | psi6 correlation at 10 d | left crack (deg) | right crack (deg) | whole path, left / right (deg) | first break, left / right (us) | CPU (s): run + packing |",
 "|---|---|---|---|---|---|---|---|---|"]
for r, t, lab in zip(main, tags, labels):
    L.append(f"| {lab} | {r['elements']} | {order(r)} | {angles(r)} | "
             f"{r['left']['t_init'] * 1e6:.1f} / {r['right']['t_init'] * 1e6:.1f} | {cpu(t):.0f} + {cpu(t, 'packtime'):.0f} |")
# the same element size on other packings (seeds): the scatter of the angle from the packing
scatter = []
for r, t, lab in zip(main, tags, labels):
    group = [r] + [rest[c] for c in checks if c.startswith("seed") and c.endswith("_" + t)]
    a = np.array([g[s]["angle"] for g in group for s in ("left", "right")])
    scatter.append((lab, len(group), a))
L += ["", "The same sizes on other amorphous packings (seeds 2026, 2, 3; the runs of the checks below):", "",
      "| d | packings | crack angles, left and right of each (deg) | mean (deg) | standard deviation (deg) | in the band |",
      "|---|---|---|---|---|---|"]
for lab, n, a in scatter:
    L.append(f"| {lab} | {n} | {', '.join(f'{v:.1f}' for v in a)} | {a.mean():.1f} | "
             f"{a.std(ddof=1) if len(a) > 1 else float('nan'):.1f} | {sum(ok(v) for v in a)} of {len(a)} |")
means = [a.mean() for _, _, a in scatter]
passed = sum(ok(m) for m in means) >= 2
verdict = "PASS" if passed else "FAIL"
good = [k for k, m in enumerate(means) if ok(m)]
single = np.concatenate([scatter[k][2] for k in good]) if good else np.zeros(0)
L += ["", f"**Verdict against 63-72 degrees (experiment about 70): {verdict}.** The crack angle of an "
      "element size, the mean over its two cracks and its packings, lies in the band at "
      f"{sum(ok(m) for m in means)} of {len(means)} sizes ("
      + ", ".join(f"{m:.1f} at {lab}" for m, (lab, _, _) in zip(means, scatter)) + "; the test asks for two)."]
if len(single):
    out_ = single[[not ok(v) for v in single]]
    L += [f"Crack by crack, {sum(ok(v) for v in single)} of the {len(single)} angles at these sizes lie in the band"
          + (f", the others at {out_.min():.1f}-{out_.max():.1f} degrees: the model's angle lies at the"
             " upper edge of the band, where the scatter from the packing (the standard deviations above)"
             " puts single cracks on either side of it." if len(out_) else ".")
          + " The test is made on the mean because a single crack carries that scatter; read crack by"
          f" crack (both cracks of the reference packing in the band at two sizes), it fails: both at "
          f"{sum(n == 2 for n in inband)} of {len(main)} sizes."]
L += ["", "Crack speed from 10 to 60 mm from the tip: "
      + ", ".join(f"{np.nanmean([r[s]['speed'] for s in ('left', 'right')]):.0f} m/s at {lab}" for r, lab in zip(main, labels))
      + " (the Rayleigh speed of the steel is 2.8 km/s).", "",
 "How each path turns: the angle of its points in 5 mm bands of distance from the tip, 0-5 mm",
 "(from 2 mm), 5-10 mm, ... to 30 mm (deg):", ""]
for r, lab in zip(main, labels):
    L.append(f"- {lab}: left {bands(r, 'left')}; right {bands(r, 'right')}")
L += ["", "![damage field](validation_kalthoff.png)", "",
 "Top: the damage (broken fraction of each element's bonds) at 90 us, with the experiment's 70",
 "degrees (dashed, green) and the band 63-72 degrees from both notch tips, and the fitted lines",
 "(cyan). Bottom: the distance of the farthest broken bond from each notch tip against time (its",
 "slope is the crack speed), and the angle of the crack points in 5 mm bands.", ""]

groups = [("Packings", "The same scene (d = 1 mm unless given) on other amorphous packings (other seeds) "
           "and on regular ones. Crack angles of a crystal's close-packed rows: the row directions of its mean "
           "psi6 as angles of the left / right crack between 20 and 110 degrees.",
           ["seed2_d1e-3", "seed3_d1e-3", "seed2_d5e-4", "seed3_d5e-4", "seed2_d2.5e-4",
            "seed3_d2.5e-4", "hex_x_d1e-3", "hex_y_d1e-3", "conforming_d1e-3"]),
          ("Material and loading", "The amorphous packing of d = 1 mm with one choice changed.",
           ["borden_d1e-3", "normal_d1e-3", "mises_d1e-3", "st1.5_d1e-3", "st3_d1e-3", "v32_d1e-3"])]
names = {"seed2_d1e-3": "amorphous, seed 2", "seed3_d1e-3": "amorphous, seed 3",
         "seed2_d5e-4": "amorphous, seed 2, d = 0.5 mm",
         "seed3_d5e-4": "amorphous, seed 3, d = 0.5 mm",
         "seed2_d2.5e-4": "amorphous, seed 2, d = 0.25 mm",
         "seed3_d2.5e-4": "amorphous, seed 3, d = 0.25 mm",
         "hex_x_d1e-3": "hexagonal lattice, rows along x (across the notches)",
         "hex_y_d1e-3": "hexagonal lattice, rows along y (along the notches)",
         "conforming_d1e-3": "`scripts/conforming_packing.py`",
         "conforming_d5e-4": "`scripts/conforming_packing.py`, d = 0.5 mm",
         "borden_d1e-3": "GF = 2.213e4 J/m^2 (Borden et al.)",
         "normal_d1e-3": "`fracture normal 2.1e9 8.4e9` (the pair's normal stress)",
         "mises_d1e-3": "`fracture mises 2.1e9` (Huber-Mises)",
         "st1.5_d1e-3": "`fracture drucker 1.5e9 6e9` (E GF/ST^2 = 3.3 mm)",
         "st3_d1e-3": "`fracture drucker 3e9 1.2e10` (E GF/ST^2 = 0.8 mm)",
         "v32_d1e-3": "struck face at 32 m/s (as Peridynamics.jl)"}
for title, text, group in groups:
    group = [t for t in group if t in rest]
    if not group:
        continue
    L += [f"## Checks: {title.lower()}", "", text, ""]
    if title == "Packings":
        L += ["| run | elements | mean abs(psi6) | psi6 correlation at 10 d | close-packed rows, left / right (deg) | left crack (deg) | right crack (deg) | whole path (deg) | CPU (s) |",
              "|---|---|---|---|---|---|---|---|---|"]
        for t in group:
            r = rest[t]
            L.append(f"| {names.get(t, t)} | {r['elements']} | {order(r)} | {rows(r)} | {angles(r)} | {cpu(t) + cpu(t, 'packtime'):.0f} |")
    else:
        L += ["| run | left crack (deg) | right crack (deg) | whole path (deg) | first break, left / right (us) | broken bonds | CPU (s) |",
              "|---|---|---|---|---|---|---|"]
        for t in group:
            r = rest[t]
            L.append(f"| {names.get(t, t)} | {angles(r)} | {r['left']['t_init'] * 1e6:.1f} / {r['right']['t_init'] * 1e6:.1f} | {r['broken']} | {cpu(t):.0f} |")
    L.append("")
def pair(t):
    r = rest.get(t)
    return f"{r['left']['angle']:.0f} / {r['right']['angle']:.0f}" if r else "-"

def path(t):
    r = rest.get(t)
    return f"{r['left']['path_angle']:.0f} / {r['right']['path_angle']:.0f}" if r else "-"

def mean2(r):
    return 0.5 * (r["left"]["angle"] + r["right"]["angle"])

L += ["## What the angle depends on", ""]
if "hex_x_d1e-3" in rest and "hex_y_d1e-3" in rest:
    c = rest.get("conforming_d1e-3")
    L += ["- **The packing's rows.** On the hexagonal lattice with rows across the notches the cracks",
          f"  run along the row through the notch tips: whole paths at {path('hex_x_d1e-3')} degrees (left /",
          "  right; the row lies at 90). With rows along the notches they run near the row at 60, at",
          f"  {path('hex_y_d1e-3')}. `scripts/conforming_packing.py` gives one hexagonal crystal over",
          f"  the plate (mean abs(psi6) {c['psi6']:.2f}, correlation {c['corr10']:.2f} at 10 d), whose rows" if c else None,
          f"  lie at {rows(c)} degrees for the left / right crack; its cracks run at {path('conforming_d1e-3')}." if c else None,
          "  In a regular packing a crack takes the direction of the nearest close-packed row, not the",
          "  material's: the validation needs the amorphous packing. (doc/howto_packing.md calls the",
          "  interior of the tool's packings irregular; on this plate it is one crystal.)"]
first = lambda r: " and ".join(f"{r[s]['bands'][0][1]:.0f}" for s in ("left", "right"))
L += [f"- **The element size.** The fitted angle, the mean of the two cracks, is "
      + ", ".join(f"{mean2(r):.1f} at {lab}" for r, lab in zip(main, labels)) + "; the whole",
      "  path, " + ", ".join(f"{0.5 * (r['left']['path_angle'] + r['right']['path_angle']):.1f}"
                            for r in main) + ". Near the tip the cracks leave the round notch end",
      "  more nearly across, before they turn to about 70 (the 2-5 mm band: "
      + ", ".join(f"{first(r)} at {lab}" for r, lab in zip(main, labels)) + "):",
      "  the notch end, of radius 0.75 mm, is less than one element at d = 1 mm and three at 0.25 mm."]
if scatter and len(scatter[0][2]) > 2:
    spread = [(lab, a) for lab, n, a in scatter if len(a) > 2]
    sds = [f"{a.std(ddof=1):.1f} degrees ({lab})" for lab, a in spread]
    errors = [f"{a.std(ddof=1) / np.sqrt(len(a)):.1f} ({lab})" for lab, a in spread]
    L += ["- **The packing's randomness.** Over three packings of one size the crack angles scatter by "
          + (", ".join(sds[:-1]) + " and " if len(sds) > 1 else "") + sds[-1]
          + " (standard deviation; the mean of a size is known to "
          + (", ".join(errors[:-1]) + " and " if len(errors) > 1 else "") + errors[-1]
          + " degrees, its standard error): a crack in an amorphous packing meanders over a few "
          "elements, and", "  over the 25 mm of the fit that is a few degrees."]
mat = [t for t in ("borden_d1e-3", "normal_d1e-3", "mises_d1e-3", "st1.5_d1e-3", "st3_d1e-3", "v32_d1e-3") if t in rest]
if mat:
    L += ["- **Material and loading**, at d = 1 mm (where the fit is biased high by the start of the",
          f"  path, and the mean of a run's two cracks scatters by about {scatter[0][2].std(ddof=1) / np.sqrt(2):.0f} degrees "
          "between packings), the mean of the",
          f"  two cracks against {mean2(main[0]):.1f} of the reference: "
          + "; ".join(f"{names[t]} {mean2(rest[t]):.1f}" for t in mat) + ".",
          "  The cracks of `fracture drucker 3e9 1.2e10` stop after "
          f"{rest['st3_d1e-3']['left']['length'] * 1e3:.0f} and {rest['st3_d1e-3']['right']['length'] * 1e3:.0f} mm."
          if "st3_d1e-3" in rest else None,
          "  At 32 m/s the cracks branch and the far edge behind the struck strip breaks too; the fit of",
          "  the left crack takes in a branch." if "v32_d1e-3" in rest else None]
L += ["", "Sources: J.F. Kalthoff, S. Winkler, Failure mode transition at high rates of shear loading, in",
      "Impact Loading and Dynamic Behavior of Materials, DGM (1988) 185-195; J.F. Kalthoff, Modes of",
      "dynamic shear failure in solids, Int. J. Fract. 101 (2000) 1-31; S.A. Silling, Dynamic fracture",
      "modeling with a meshfree peridynamic code, in Computational Fluid and Solid Mechanics 2003,",
      "Elsevier, 641-644; M.J. Borden, C.V. Verhoosel, M.A. Scott, T.J.R. Hughes, C.M. Landis, A",
      "phase-field description of dynamic brittle fracture, CMAME 217-220 (2012) 77-95; the",
      "Kalthoff-Winkler examples of CabanaPD (examples/mechanics/kalthoff_winkler.cpp) and",
      "Peridynamics.jl (its Kalthoff-Winkler tutorial).", ""]
total = sum(cpu(t) + cpu(t, "packtime") for t in tags + checks)
L += [f"The runs of this page took {total / 60:.0f} CPU minutes (runs and packings).", ""]
L = [l for l in L if l is not None]
open(out, "w").write("\n".join(L) + "\n")
PY
echo "[mca] wrote doc/validation_kalthoff.md and doc/validation_kalthoff.png" >&2
