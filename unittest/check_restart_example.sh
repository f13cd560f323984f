#!/bin/sh
# Runs the three inputs of examples/restart in WORK and checks that the runs continued from the
# restart file (in.continue) and from the data file (in.read_data) print the thermo output of
# the uninterrupted run (the second run of in.write), line by line, to a relative 1e-9.
#   check_restart_example.sh LMP EXAMPLE_DIR WORK [launcher ...]   (e.g. mpirun -np 2)
set -eu
lmp=$1 src=$2 work=$3
shift 3
rm -rf "$work"
mkdir -p "$work"
cd "$work"
cp "$src/in.write" "$src/in.continue" "$src/in.read_data" .
for input in write continue read_data; do
  "$@" "$lmp" -in "in.$input" -log "log.$input" -screen none
done
# the thermo lines of the RUN-th run of a log: between its "Step" header and its "Loop time"
thermo() {
  awk -v run="$2" '/^ +Step / {n++; on = (n == run); next} /^Loop time/ {on = 0} on && NF' "$1"
}
thermo log.write 3 >uninterrupted.txt
status=0
for continued in continue read_data; do
  thermo "log.$continued" 1 >"$continued.txt"
  if awk 'NR == FNR {ref[FNR] = $0; n = FNR; next}
          {m = FNR; split(ref[FNR], a); if (NF != split(ref[FNR], a)) bad = 1
           for (k = 1; k <= NF; k++) {d = $k - a[k]; if (d < 0) d = -d
             s = ($k < 0 ? -$k : $k); if (d > 1e-9 * s && d > 1e-300) bad = 1}}
          END {if (bad || m != n || n < 2) exit 1}' uninterrupted.txt "$continued.txt"; then
    echo "in.$continued: the $(wc -l <"$continued.txt") thermo lines of the uninterrupted run"
  else
    echo "in.$continued differs from the uninterrupted run:"
    diff uninterrupted.txt "$continued.txt" || true
    status=1
  fi
done
exit $status
