#!/usr/bin/env bash
# Stability of the explicit step: for each Poisson ratio, the largest time step (in units of
# d/c_p) at which a periodic fcc block with random velocities stays bounded for 3000 steps
# (bench/in.dt), against the limit pair_style mca enforces, 0.4 d/max(c_p, 1.6 c_s).
# Writes doc/stability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
out=doc/stability.md
{
  echo "# Stability of the time step"
  echo
  echo "Produced by \`bash scripts/stability.sh\` (scene: \`bench/in.dt\`, periodic fcc, random"
  echo "velocities, 3000 steps; stable = the run ends without error and with bounded kinetic energy)."
  echo "Time steps in units of d/c_p, c_p = sqrt((K + 4G/3)/rho)."
  echo
  echo "| nu | largest stable step (of 0.20, 0.25, ... 0.80) | limit enforced by pair mca | margin |"
  echo "|---|---|---|---|"
} >"$out"
for nu in -0.9 -0.5 -0.2 0.0 0.3 0.45 0.49 0.499; do
  best=none
  for C in 0.20 0.25 0.30 0.35 0.40 0.45 0.50 0.55 0.60 0.65 0.70 0.75 0.80; do
    ke=$(cd bench && ../build/lmp -in in.dt -var nu "$nu" -var C "$C" -log none -echo none 2>/dev/null \
         | awk '$1 == 3000 {print $2}' || true)
    if [ -n "$ke" ] && awk -v k="$ke" 'BEGIN {exit !(k < 1e-6)}'; then best=$C; else break; fi
  done
  limit=$(awk -v nu="$nu" 'BEGIN {K = 1/(3*(1-2*nu)); G = 1/(2*(1+nu)); cp = sqrt(K + 4*G/3);
          cs = sqrt(G); c = (cp > 1.6*cs) ? cp : 1.6*cs; printf "%.3f", 0.4*cp/c}')
  margin=$(awk -v b="$best" -v l="$limit" 'BEGIN {if (b == "none") print "-"; else printf "%.2f", b/l}')
  echo "| $nu | $best | $limit | $margin |" >>"$out"
  echo "[mca] nu = $nu: stable up to $best d/c_p, enforced $limit" >&2
done
rm -f bench/in.dt.mca
cat "$out"
