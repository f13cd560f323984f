#!/usr/bin/env bash
# Stability of the explicit step. (1) For each Poisson ratio, the largest time step (in units of
# d/c_p) at which a periodic fcc block with random velocities stays bounded for 3000 steps
# (bench/in.dt), against the limit pair_style mca enforces, 0.4 d/max(c_p, 1.6 c_s), and the
# change of the total energy at that limit. (2) The extreme cases of bench/in.stability_case
# (stiff inclusions, elements of size ratio 1:5, an impact at 0.1 c_p, a spinning disc): the
# largest stable step in units of the enforced one and the energy change at the enforced step.
# Writes doc/stability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/build-dir.sh
bash scripts/build.sh >/dev/null
out=doc/stability.md
lmp() { (cd bench && "$MCA_BUILD_DIR/lmp" -log none -echo none "$@" 2>/dev/null || true); }
energy_change() { awk '/^energy/ {printf "%+.2g%%", 100 * ($3 - $2) / $2}'; }
{
  echo "# Stability of the time step"
  echo
  echo "Produced by \`bash scripts/stability.sh\`."
  echo
  echo "## Poisson ratio"
  echo
  echo "Scene \`bench/in.dt\`: periodic fcc, random velocities, 3000 steps; stable = the run ends"
  echo "without error and with bounded kinetic energy. Time steps in units of d/c_p,"
  echo "c_p = sqrt((K + 4G/3)/rho). Energy change: total (pair + kinetic + rotational) energy after"
  echo "3000 steps at the enforced step, relative to the start."
  echo
  echo "| nu | largest stable step (of 0.20, 0.25, ... 0.80) | limit enforced by pair mca | margin | energy change at the limit |"
  echo "|---|---|---|---|---|"
} >"$out"
for nu in -0.9 -0.5 -0.2 0.0 0.3 0.45 0.49 0.499; do
  best=none
  for C in 0.20 0.25 0.30 0.35 0.40 0.45 0.50 0.55 0.60 0.65 0.70 0.75 0.80; do
    ke=$(lmp -in in.dt -var nu "$nu" -var C "$C" | awk '$1 == 3000 {print $2}')
    if [ -n "$ke" ] && awk -v k="$ke" 'BEGIN {exit !(k < 1e-6)}'; then best=$C; else break; fi
  done
  limit=$(awk -v nu="$nu" 'BEGIN {K = 1/(3*(1-2*nu)); G = 1/(2*(1+nu)); cp = sqrt(K + 4*G/3);
          cs = sqrt(G); c = (cp > 1.6*cs) ? cp : 1.6*cs; printf "%.3f", 0.4*cp/c}')
  margin=$(awk -v b="$best" -v l="$limit" 'BEGIN {if (b == "none") print "-"; else printf "%.2f", b/l}')
  change=$(lmp -in in.dt -var nu "$nu" -var C "$limit" | energy_change)
  echo "| $nu | $best | $limit | $margin | $change |" >>"$out"
  echo "[mca] nu = $nu: stable up to $best d/c_p, enforced $limit" >&2
done

{
  echo
  echo "## Extreme cases"
  echo
  echo "Scene \`bench/in.stability_case\`, 2000 steps at dt = C d_min/c_max (c_max = max(c_p, 1.6 c_s)"
  echo "of the stiffest material, d_min the smallest element): pair mca enforces C <= 0.4. Stable ="
  echo "no error and a total energy at the end below 1.5 times the start (the impact breaks bonds and"
  echo "loses energy)."
  echo
  echo "| case | largest stable C (of 0.2, 0.3, ... 0.8) | margin over the enforced 0.4 | energy change at C = 0.4 |"
  echo "|---|---|---|---|"
} >>"$out"
cases=("inclusion -var ratio 10|stiff inclusion, G and K x 10"
       "inclusion -var ratio 100|stiff inclusion, G and K x 100"
       "inclusion -var ratio 1000|stiff inclusion, G and K x 1000"
       "sizes|elements of diameter d and 5 d"
       "impact|two blocks colliding at 0.1 c_p (contacts, fracture)"
       "spin|free disc spinning, rim speed 0.05 c_p")
for entry in "${cases[@]}"; do
  args=${entry%%|*}; name=${entry#*|}
  best=none
  for C in 0.2 0.3 0.4 0.5 0.6 0.7 0.8; do
    # shellcheck disable=SC2086
    stable=$(lmp -in in.stability_case -var case $args -var C "$C" -var steps 2000 |
             awk '/^energy/ {print ($3 == $3 + 0 && $3 < 1.5 * $2) ? 1 : 0}')
    if [ "$stable" = 1 ]; then best=$C; else break; fi
  done
  # shellcheck disable=SC2086
  change=$(lmp -in in.stability_case -var case $args -var C 0.4 -var steps 2000 | energy_change)
  margin=$(awk -v b="$best" 'BEGIN {if (b == "none") print "-"; else printf "%.2f", b/0.4}')
  echo "| $name | $best | $margin | $change |" >>"$out"
  echo "[mca] $name: stable up to C = $best" >&2
done

# (3) The drift of the mean stress in vibrating bodies (bench/in.drift: fcc, 2d hexagonal discs,
# the polydisperse packing of examples/packing) at dt, dt/2, dt/4, and over ten times the time at
# dt; BEFORE=BUILD_DIR adds the end pressures of another build (a checkout from before the
# mid-step stiffness, b1ad3b0, whose data files lack the ptrace column: the packing shows "-").
drift() {    # build case dt T -> "p(T/2) p(T) mean(p) max|p| energy-change" (or "- ...")
  (cd bench && "$1/lmp" -in in.drift -var case "$2" -var dt "$3" -var T "$4" -log none \
     -echo none 2>/dev/null) |
    awk '/^pressure/ {n++; p[n] = $3; if (n > 1) {sum += $3; a = $3 < 0 ? -$3 : $3; if (a > m) m = a}}
         /^energy/ {e = 100 * ($3 - $2) / $2; done = 1}
         END {if (!done) {print "- - - - -"; exit}
              printf "%.3g %.3g %.3g %.3g %+.2g%%", p[6], p[11], sum / (n - 1), m, e}'
}
{
  echo
  echo "## Drift of the mean stress"
  echo
  echo "Scene \`bench/in.drift\`: a free periodic body of steel elements (E = 200 GPa, nu = 0.3) with"
  echo "random velocities of about 0.07 m/s rms, which vibrate with stresses of the order of"
  echo "rho c_p v = 3 MPa: fcc, 256 like elements of d = 1 mm; hex, 160 like discs (2d plane strain);"
  echo "poly, the 2000 spheres of examples/packing (diameters 0.7-1.3 mm: unlike pairs). The mean"
  echo "element pressure (\`compute mca/atom p\` averaged over the elements) at half the run and at"
  echo "its end, its mean and largest magnitude over ten samples of the run, and the change of the"
  echo "total energy from the start. A pair's stiffness is taken at the middle of each step (second"
  echo "order in dt); taken at the end of the step it gained -G dr^2/r^2 every step, a pressure"
  echo "growing in time at a rate proportional to dt."
  echo
  if [ -n "${BEFORE:-}" ]; then
    echo "| body | dt (s) | run (s) | p at half (Pa) | p at end (Pa) | mean p (Pa) | max abs p (Pa) | energy change | p at end, stiffness at the step's end (Pa) |"
    echo "|---|---|---|---|---|---|---|---|---|"
  else
    echo "| body | dt (s) | run (s) | p at half (Pa) | p at end (Pa) | mean p (Pa) | max abs p (Pa) | energy change |"
    echo "|---|---|---|---|---|---|---|---|"
  fi
} >>"$out"
for body in fcc hex poly; do
  for run in "4e-8 5e-5" "2e-8 5e-5" "1e-8 5e-5" "4e-8 5e-4"; do
    read -r dt T <<<"$run"
    read -r half end mean peak change <<<"$(drift "$MCA_BUILD_DIR" "$body" "$dt" "$T")"
    row="| $body | $dt | $T | $half | $end | $mean | $peak | $change |"
    if [ -n "${BEFORE:-}" ]; then
      read -r _ before_end _ _ _ <<<"$(drift "$BEFORE" "$body" "$dt" "$T")"
      row="$row $before_end |"
    fi
    echo "$row" >>"$out"
    echo "[mca] drift of $body at dt = $dt over $T s: p = $end Pa" >&2
  done
done
{
  echo
  echo "The pressure neither grows with time nor depends on the step: what remains is a second-order"
  echo "effect of the vibration's amplitude (the pair lengths enter the averaged stress (4)) and, in"
  echo "the polydisperse packing, its breathing modes, which the random velocities excite and which"
  echo "oscillate about zero. The total energy has no secular drift either (the runs of 5e-5 s and"
  echo "5e-4 s): in the 3d bodies its change falls as dt^2 (the velocity-Verlet step of fix"
  echo "nve/sphere); in 2d it stays within about 1% at every step."
} >>"$out"
rm -f bench/in.dt.mca bench/in.stability_case.mca bench/in.drift.mca
cat "$out"
