#!/usr/bin/env bash
# Speed benchmark: the same periodic fcc packing (4 n^3 elements, 12 neighbours each) run with
# pair_style mca, pair_style gran/hooke/history and bond_style bpm/rotational, on 1 and 2 MPI
# ranks; best of REPEATS runs each. Writes doc/benchmarks.md.
#   bash scripts/benchmark.sh            (n = 20: 32000 elements, 200 steps)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
N=${N:-20}; STEPS=${STEPS:-200}; REPEATS=${REPEATS:-3}
out=doc/benchmarks.md
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
natoms=$((4 * N * N * N))

loop_time() {    # style ranks -> best loop time (s) and the pair/bond/comm/neigh split
  local best="" line
  for _ in $(seq "$REPEATS"); do
    log=$(mktemp)
    (cd bench && mpirun -np "$2" ../build/lmp -in in.bench -var style "$1" -var n "$N" \
       -var steps "$STEPS" -log none -echo none >"$log" 2>&1) || { cat "$log"; exit 1; }
    t=$(awk '/^Loop time/ {print $4}' "$log")
    if [ -z "$best" ] || awk "BEGIN {exit !($t < $best)}"; then
      best=$t
      split=$(awk '/^(Pair|Bond|Neigh|Comm) +\|/ {printf "%s %.1f%% ", $1, $NF}' "$log")
    fi
    rm -f "$log"
  done
  echo "$best|$split"
}

{
  echo "# Benchmarks"
  echo
  echo "Produced by \`bash scripts/benchmark.sh\` on $(nproc) cores ($(lscpu | awk -F: '/Model name/ {gsub(/^ +/,"",$2); print $2}'))."
  echo "Scene: \`bench/in.bench\`, periodic fcc packing of $natoms elements (12 bonded neighbours"
  echo "each), non-uniform initial velocity field, $STEPS steps, best of $REPEATS runs."
  echo "Throughput is element-steps per second of the LAMMPS loop time."
  echo
  echo "| style | ranks | loop time (s) | element-steps/s | vs gran/hooke/history, same ranks | speed-up 1 -> 2 ranks | time split |"
  echo "|---|---|---|---|---|---|---|"
} >"$out"

declare -A T S
for style in mca gran bpm; do
  for ranks in 1 2; do
    r=$(loop_time "$style" "$ranks")
    T[$style$ranks]=${r%%|*}; S[$style$ranks]=${r#*|}
    echo "[mca-bench] $style on $ranks rank(s): ${T[$style$ranks]} s" >&2
  done
done
name() { case $1 in mca) echo "pair_style mca (elastic)";; gran) echo "pair_style gran/hooke/history";; bpm) echo "bond_style bpm/rotational";; esac; }
for style in mca gran bpm; do
  for ranks in 1 2; do
    t=${T[$style$ranks]}
    awk -v n="$natoms" -v s="$STEPS" -v t="$t" -v g="${T[gran$ranks]}" -v t1="${T[${style}1]}" \
        -v name="$(name $style)" -v ranks="$ranks" -v timesplit="${S[$style$ranks]}" 'BEGIN {
      printf "| %s | %d | %.3f | %.3g | %.2f | %s | %s |\n", name, ranks, t, n*s/t, g/t,
             (ranks == 2 ? sprintf("%.2f", t1/t) : "-"), timesplit }' >>"$out"
  done
done
echo >>"$out"
cat "$out"
