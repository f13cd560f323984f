#!/usr/bin/env bash
# Speed benchmark: the same periodic fcc packing (4 n^3 elements, 12 neighbours each) run with
# pair_style mca (elastic, and elastic-plastic while yielding), pair_style gran/hooke/history and
# bond_style bpm/rotational, on 1 and 2 MPI
# ranks; fastest of REPEATS interleaved runs each. Writes doc/benchmarks.md.
#   bash scripts/benchmark.sh            (n = 20: 32000 elements, 200 steps)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
N=${N:-20}; STEPS=${STEPS:-200}; REPEATS=${REPEATS:-5}
out=doc/benchmarks.md
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
natoms=$((4 * N * N * N))

run_once() {    # style ranks -> "loop_time|pair/bond/comm/neigh split"
  local log; log=$(mktemp)
  (cd bench && mpirun -np "$2" ../build/lmp -in in.bench -var style "$1" -var n "$N" \
     -var steps "$STEPS" -log none -echo none >"$log" 2>&1) || { cat "$log" >&2; exit 1; }
  echo "$(awk '/^Loop time/ {print $4}' "$log")|$(awk '/^(Pair|Bond|Neigh|Comm) +\|/ {printf "%s %.1f%% ", $1, $NF}' "$log")"
  rm -f "$log"
}

{
  echo "# Benchmarks"
  echo
  echo "Produced by \`bash scripts/benchmark.sh\` on $(nproc) cores ($(lscpu | awk -F: '/Model name/ {gsub(/^ +/,"",$2); print $2}'))."
  echo "Scene: \`bench/in.bench\`, periodic fcc packing of $natoms elements (12 bonded neighbours"
  echo "each), non-uniform initial velocity field, $STEPS steps, fastest of $REPEATS interleaved runs."
  echo "Throughput is element-steps per second of the LAMMPS loop time."
  echo
  echo "| style | ranks | loop time (s) | element-steps/s | vs gran/hooke/history, same ranks | speed-up 1 -> 2 ranks | time split |"
  echo "|---|---|---|---|---|---|---|"
} >"$out"

# Repetitions are interleaved over all styles and rank counts, so that a slow spell of a shared
# machine does not fall on one configuration only; each keeps its fastest run.
declare -A T S
for rep in $(seq "$REPEATS"); do
  for style in mca mcaplastic gran bpm; do
    for ranks in 1 2; do
      r=$(run_once "$style" "$ranks")
      t=${r%%|*}
      if [ -z "${T[$style$ranks]:-}" ] || awk "BEGIN {exit !($t < ${T[$style$ranks]})}"; then
        T[$style$ranks]=$t; S[$style$ranks]=${r#*|}
      fi
      echo "[mca-bench] run $rep: $style on $ranks rank(s): $t s" >&2
    done
  done
done
name() { case $1 in mca) echo "pair_style mca (elastic)";; mcaplastic) echo "pair_style mca (elastic-plastic, yielding)";; gran) echo "pair_style gran/hooke/history";; bpm) echo "bond_style bpm/rotational";; esac; }
for style in mca mcaplastic gran bpm; do
  for ranks in 1 2; do
    t=${T[$style$ranks]}
    awk -v n="$natoms" -v s="$STEPS" -v t="$t" -v g="${T[gran$ranks]}" -v t1="${T[${style}1]}" \
        -v name="$(name $style)" -v ranks="$ranks" -v timesplit="${S[$style$ranks]}" 'BEGIN {
      printf "| %s | %d | %.3f | %.3g | %.2f | %s | %s |\n", name, ranks, t, n*s/t, g/t,
             (ranks == 2 ? sprintf("%.2f", t1/t) : "-"), timesplit }' >>"$out"
  done
done
cat >>"$out" <<'TEXT'

Targets of the elastic core: MCA at least 0.5x the element-step rate of gran/hooke/history on
one core, and at least 1.8x faster on 2 ranks than on 1. This machine is shared: single runs
vary by up to 20%, which is why the runs are interleaved and the fastest of each is kept.
MCA does more per pair than a Hookean contact: two passes over the bonds (the mean-stress
increment of the step first, then the stresses, eqs. 6-8), a 2x2 split per direction, the
rotation of the stored tangential stress, and two extra communications per step. Purely elastic
runs skip the averaged stress (eq. 4) in the force loop and do no plasticity work (compile-time
specialisation); the averaged stress is evaluated when `compute mca/atom` asks for it. The
elastic-plastic row has every element yielding: trial pass, radial return (eq. 9), pair
consistency and force pass (eq. 10), one more communication.
TEXT
cat "$out"
