#!/usr/bin/env bash
# Global MPI collectives per time step, pair_style mca against gran/hooke/history: the benchmark
# scene (bench/in.bench, 4 x 8^3 = 2048 elements) on 2 ranks, counted with MPI's profiling
# interface (bench/pmpi_count.c, LD_PRELOAD) in a run of 0 and of STEPS steps; their difference
# over STEPS is the count per step of the run, its setup left out. Writes its section of
# doc/benchmarks.md (scripts/benchmark.sh calls it; alone it takes about a minute).
#   bash scripts/count-collectives.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/build-dir.sh
bash scripts/build.sh >/dev/null
STEPS=${STEPS:-300}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
lib=$MCA_BUILD_DIR/pmpi_count.so
mpicc -O2 -shared -fPIC bench/pmpi_count.c -o "$lib"
work=$(mktemp -d)
count() {    # style steps -> "allreduce collectives" of rank 0
  (cd bench && MCA_PMPI_OUT="$work/out" mpirun -x LD_PRELOAD="$lib" -x MCA_PMPI_OUT -np 2 \
     "$MCA_BUILD_DIR/lmp" -in in.bench -var style "$1" -var n 8 -var steps "$2" -log none \
     -echo none >"$work/log" 2>&1) || { cat "$work/log" >&2; exit 1; }
  awk '{v[$1] = $2} END {print v["allreduce"], v["collectives"]}' "$work/out"
}
section=$work/section
{
  echo "<!-- collectives: scripts/count-collectives.sh -->"
  echo "## Global collectives per step"
  echo
  echo "\`bash scripts/count-collectives.sh\`: MPI collectives per time step on 2 ranks (the scene"
  echo "above with 2048 elements, $STEPS steps, thermo output every 100 steps, setup left out; counted"
  echo "with MPI's profiling interface, \`bench/pmpi_count.c\`). LAMMPS itself makes one \`MPI_Allreduce\`"
  echo "per step, its check whether to reneighbor; the rest come with the thermo output (where"
  echo "pair_style mca also checks its forces) and with the reneighborings."
  echo
  echo "| style | MPI_Allreduce per step | all collectives per step |"
  echo "|---|---|---|"
  for style in mca mcaplastic mcafracture gran; do
    read -r a0 c0 <<<"$(count $style 0)"
    read -r a1 c1 <<<"$(count $style "$STEPS")"
    case $style in
      mca) label="MCA elastic" ;; mcaplastic) label="MCA elastic-plastic" ;;
      mcafracture) label="MCA with fracture, contacts and welding" ;; gran) label="gran/hooke/history" ;;
    esac
    awk -v l="$label" -v a0="$a0" -v a1="$a1" -v c0="$c0" -v c1="$c1" -v s="$STEPS" \
      'BEGIN {printf "| %s | %.2f | %.2f |\n", l, (a1 - a0) / s, (c1 - c0) / s}'
  done
  echo
  echo "An element found unstable in a step (its volume changing by more than half) is kept by its"
  echo "rank and reported by all ranks before atoms next migrate, at the next energy evaluation or"
  echo "at the end of the run, whichever comes first, so that the check needs no collective per step."
  echo "<!-- /collectives -->"
} >"$section"
page=doc/benchmarks.md
/usr/bin/python3 - "$page" "$section" <<'PY'
import re, sys
page, section = sys.argv[1], open(sys.argv[2]).read()
text = open(page).read()
pattern = re.compile(r"<!-- collectives:.*?<!-- /collectives -->\n", re.S)
text = pattern.sub(lambda m: section, text) if pattern.search(text) else text.rstrip("\n") + "\n\n" + section
open(page, "w").write(text)
PY
rm -rf "$work"
sed -n '/<!-- collectives/,/<!-- \/collectives/p' "$page"
