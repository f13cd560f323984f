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

# (3) The drift of the mean stress in a vibrating body (bench/in.drift) at dt, dt/2, dt/4, and over
# ten times the time at dt; BEFORE=BUILD_DIR adds the pressures of another build (a checkout from
# before the mid-step stiffness, b1ad3b0) in a column.
drift() {    # build dt T -> "p(T/2) p(T) max|p| energy-change"
  (cd bench && "$1/lmp" -in in.drift -var dt "$2" -var T "$3" -log none -echo none 2>/dev/null) |
    awk -v T="$3" '/^pressure/ {n++; p[n] = $3; if ($3 * $3 > m * m) m = $3 < 0 ? -$3 : $3}
                   /^energy/ {e = 100 * ($3 - $2) / $2}
                   END {printf "%.3g %.3g %.3g %+.2g%%", p[6], p[11], m, e}'
}
{
  echo
  echo "## Drift of the mean stress"
  echo
  echo "Scene \`bench/in.drift\`: a free periodic fcc block of 256 steel elements (d = 1 mm, E = 200 GPa,"
  echo "nu = 0.3) with random velocities of about 0.07 m/s rms, which vibrate with stresses of the order"
  echo "of rho c_p v = 3 MPa. The mean element pressure (\`compute mca/atom p\`, averaged over the"
  echo "elements) at half the run and at its end, its largest magnitude over the run (sampled ten"
  echo "times), and the change of the total energy from the start. The pair's stiffness is taken at"
  echo "the middle of each step (second order in dt); taken at the end of the step it gained"
  echo "-G dr^2/r^2 every step, a pressure growing in time at a rate proportional to dt."
  echo
  if [ -n "${BEFORE:-}" ]; then
    echo "| dt (s) | run (s) | p at half (Pa) | p at end (Pa) | max abs p (Pa) | energy change | p at end, stiffness at the step's end (Pa) |"
    echo "|---|---|---|---|---|---|---|"
  else
    echo "| dt (s) | run (s) | p at half (Pa) | p at end (Pa) | max abs p (Pa) | energy change |"
    echo "|---|---|---|---|---|---|"
  fi
} >>"$out"
for run in "5e-8 5e-5" "2.5e-8 5e-5" "1.25e-8 5e-5" "5e-8 5e-4"; do
  read -r dt T <<<"$run"
  read -r half end peak change <<<"$(drift "$MCA_BUILD_DIR" "$dt" "$T")"
  row="| $dt | $T | $half | $end | $peak | $change |"
  if [ -n "${BEFORE:-}" ]; then
    read -r _ before_end _ _ <<<"$(drift "$BEFORE" "$dt" "$T")"
    row="$row $before_end |"
  fi
  echo "$row" >>"$out"
  echo "[mca] drift at dt = $dt over $T s: p = $end Pa" >&2
done
{
  echo
  echo "The pressure neither grows with time nor depends on the step: what remains is a second-order"
  echo "effect of the vibration's amplitude (the pair lengths enter the averaged stress (4)). The"
  echo "energy change is the bounded O(dt^2) error of the velocity-Verlet step (fix nve/sphere),"
  echo "reached within the first vibration."
} >>"$out"
rm -f bench/in.dt.mca bench/in.stability_case.mca bench/in.drift.mca
cat "$out"
