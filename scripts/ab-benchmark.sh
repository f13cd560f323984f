#!/usr/bin/env bash
# Interleaved A/B timing of the benchmark scene (bench/in.bench) with two plugin builds: the
# current one (scripts/build.sh) and another build folder, e.g. one of a checkout before a change
# (git worktree add /tmp/before <commit> && MCA_BUILD_DIR=/tmp/before/build bash
# /tmp/before/scripts/build.sh). Per style the fastest of REPEATS runs of each build, the runs of
# the two alternating, and their ratio.
#   bash scripts/ab-benchmark.sh OTHER_BUILD_DIR [style ...]   (default: mca mcaplastic mcafracture)
set -euo pipefail
cd "$(dirname "$0")/.."
other=$(cd "${1:?usage: ab-benchmark.sh OTHER_BUILD_DIR [style ...]}" && pwd)
shift
styles=${*:-mca mcaplastic mcafracture}
source scripts/build-dir.sh
bash scripts/build.sh >/dev/null
N=${N:-20}; STEPS=${STEPS:-200}; REPEATS=${REPEATS:-5}
loop_time() {    # lmp style -> loop time (s)
  (cd bench && "$1" -in in.bench -var style "$2" -var n "$N" -var steps "$STEPS" -log none \
     -echo none 2>&1) | awk '/^Loop time/ {print $4}'
}
echo "| style | this build (s) | $other (s) | this / other |"
echo "|---|---|---|---|"
for style in $styles; do
  best_a=1e30; best_b=1e30
  for _ in $(seq "$REPEATS"); do
    a=$(loop_time "$MCA_BUILD_DIR/lmp" "$style"); b=$(loop_time "$other/lmp" "$style")
    best_a=$(awk -v x="$a" -v y="$best_a" 'BEGIN {print (x < y ? x : y)}')
    best_b=$(awk -v x="$b" -v y="$best_b" 'BEGIN {print (x < y ? x : y)}')
  done
  awk -v s="$style" -v a="$best_a" -v b="$best_b" 'BEGIN {printf "| %s | %.3f | %.3f | %.3f |\n", s, a, b, a / b}'
done
