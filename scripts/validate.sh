#!/usr/bin/env bash
# Validation suite: problems with known answers at several resolutions, MCA side by side with
# LAMMPS' granular (hertz/material + mindlin) and bonded-particle (bpm/rotational, bpm/spring with
# volume/factor) models, each calibrated to the same target material. Error against run time:
#   1. elastic moduli K, G, E, nu of a periodic block, regular fcc and random packings, nu = 0.3 and
#      0.45; and of compacted polydisperse packings (MCA, examples/packing)
#   2. P- and S-wave speeds (standing plane waves), and a pulse in a free thin bar (MCA, examples/wave_bar)
#   3. cantilever tip deflection against Timoshenko beam theory
#   4. stress concentration at a hole in a plate, 2d plane stress (Kirsch; MCA: examples/plate_hole,
#      the DEM models: validation/in.plate_hole)
#   5. the same MCA scenes with the unit of length scaled by 1000 (d = 1 m instead of 1 mm)
#   6. uniaxial-stress hardening curves, linear and Ludwik hardening, with unloading (MCA)
#   7. thick-walled cylinder (scripts/validate-cylinder.sh), 8. Brazilian disc
#      (scripts/validate-brazilian.sh), 9. centre-cracked plate with a fracture energy
#      (scripts/validate-fracture.sh) and 10. the Kalthoff-Winkler test
#      (scripts/validate-kalthoff.sh), whose own pages the report summarises
# Writes doc/validation.md and doc/validation_*.png (validation/analyse.py); the logs go to
# validation/runs/. Every run's CPU time (user + sys of mpirun and all ranks, /usr/bin/time) and
# its wall time are recorded in validation/runs/times.txt.
#   bash scripts/validate.sh                 (7 to 10 included; the wall time: doc/validation.md)
#   NP=1 bash scripts/validate.sh            (ranks per run, default 2)
#   SKIP_OWN_PAGES=1 bash scripts/validate.sh  (without 7 to 10: their pages are kept as they are)
#   ANALYSE_ONLY=1 bash scripts/validate.sh  (redo the report from the runs already there)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/build-dir.sh
bash scripts/build.sh >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
NP=${NP:-2}
root=$PWD
lmp=$MCA_BUILD_DIR/lmp
runs=$root/validation/runs
# --bind-to none and yield: on a machine shared with other jobs, ranks bound to the cores the
# other jobs use and busy-polling for messages were up to 10 times slower
mpi=(mpirun --bind-to none --mca mpi_yield_when_idle 1 -np "$NP")
METHODS="mca hertz bpmrot bpmspring"

run() {    # NAME DIR lammps-args... : one run, its log in $runs/NAME.log, its times appended
  local name=$1 dir=$2
  shift 2
  echo "[validate] $name" >&2
  (cd "$dir" && /usr/bin/time -o "$runs/$name.time" -f "%U %S %e" "${mpi[@]}" "$lmp" \
     -log "$runs/$name.log" -screen none "$@") || { tail -n 20 "$runs/$name.log" >&2; exit 1; }
  echo "$name $(cat "$runs/$name.time")" >>"$runs/times.txt"
  rm -f "$runs/$name.time"
}

own_pages() {    # 7-10: the studies with their own pages (ANALYSE_ONLY passes on to them)
  [ -n "${SKIP_OWN_PAGES:-}" ] && return
  echo "[validate] thick-walled cylinder (scripts/validate-cylinder.sh)" >&2
  bash scripts/validate-cylinder.sh >/dev/null
  echo "[validate] Brazilian disc (scripts/validate-brazilian.sh)" >&2
  bash scripts/validate-brazilian.sh >/dev/null
  echo "[validate] centre-cracked plate (scripts/validate-fracture.sh)" >&2
  bash scripts/validate-fracture.sh >/dev/null
  echo "[validate] Kalthoff-Winkler test (scripts/validate-kalthoff.sh)" >&2
  bash scripts/validate-kalthoff.sh >/dev/null
}

start=$(date +%s)
if [ -z "${ANALYSE_ONLY:-}" ]; then
  # this script's own run files; the studies with their own pages keep theirs in subfolders
  # (their RESUME=1 reuses them)
  mkdir -p "$runs"
  find "$runs" -maxdepth 1 -type f -delete
  echo "# run cpu_user(s) cpu_sys(s) wall(s), $NP MPI ranks each" >"$runs/times.txt"
  v=(-var vdir "$root/validation")
  # 1. moduli
  for m in $METHODS; do
    for n in 3 5; do run "moduli_${m}_fcc_n${n}_nu0.3" validation -in in.moduli "${v[@]}" -var method $m -var packing fcc -var n $n -var nu 0.3; done
    for n in 3 5 7; do run "moduli_${m}_random_n${n}_nu0.3" validation -in in.moduli "${v[@]}" -var method $m -var packing random -var n $n -var nu 0.3; done
    run "moduli_${m}_fcc_n3_nu0.45" validation -in in.moduli "${v[@]}" -var method $m -var packing fcc -var n 3 -var nu 0.45
    run "moduli_${m}_random_n5_nu0.45" validation -in in.moduli "${v[@]}" -var method $m -var packing random -var n 5 -var nu 0.45
  done
  for N in 500 2000 8000; do
    run "packing_N$N" examples/packing -in in.packing -var N $N -var out "$runs/packing_N$N.data"
    run "poly_mca_N$N" examples/packing -in in.use_packing -var data "$runs/packing_N$N.data" \
      -var scan "$runs/scan_N$N.txt" -var resid "$runs/resid_N$N.dump"
  done
  # 2. plane waves, and the pulse in a free bar (MCA)
  for m in $METHODS; do
    for nx in 8 16 32 64; do run "wave_${m}_nx${nx}" validation -in in.wave "${v[@]}" -var method $m -var nx $nx; done
  done
  run wavebar examples/wave_bar -in in.wave_bar
  # 3. cantilever
  for m in $METHODS; do
    # the 3-plane beams of the DEM models are 6 times too compliant: slow (overdamped) at m = 1
    run "cantilever_${m}_m1" validation -in in.cantilever "${v[@]}" -var method $m -var m 1 -var periods 10
    for c in 2 3; do run "cantilever_${m}_m${c}" validation -in in.cantilever "${v[@]}" -var method $m -var m $c; done
  done
  run cantilever_mca_m4 validation -in in.cantilever "${v[@]}" -var method mca -var m 4
  # 4. plate with a hole (MCA)
  for a in 3 6 12; do
    run "plate_a$a" examples/plate_hole -in in.plate_hole -var a $a
    for m in hertz bpmrot bpmspring; do
      run "plate_${m}_a$a" "$runs" -in "$root/validation/in.plate_hole" "${v[@]}" -var method $m -var a $a
    done
  done
  # 5. unit of length: the same MCA scenes with d = 1 m
  run cantilever_mca_m2_d1 validation -in in.cantilever "${v[@]}" -var method mca -var m 2 -var d 1
  run plate_a3_d1 examples/plate_hole -in in.plate_hole -var a 3 -var d 1 -var tag _d1
  mv examples/plate_hole/plate_a3_d1.dump examples/plate_hole/plate_a3_d1.txt "$runs/"
  run wavebar_d1 examples/wave_bar -in in.wave_bar -var d 1 -var out bar_vx_d1.txt
  mv examples/wave_bar/bar_vx_d1.txt "$runs/wavebar_d1_vx.txt"
  # 6. hardening curves
  for mat in linear ludwik; do
    run "hardening_${mat}_fcc_n3" validation -in in.hardening "${v[@]}" -var packing fcc -var n 3 -var mat $mat
    for n in 3 5; do
      run "hardening_${mat}_random_n$n" validation -in in.hardening "${v[@]}" -var packing random -var n $n -var mat $mat
    done
  done
  own_pages
  echo "$(( $(date +%s) - start ))" >"$runs/elapsed.txt"
else
  own_pages
fi
(cd examples/wave_bar && /usr/bin/python3 plot.py >/dev/null)
(cd examples/plate_hole && /usr/bin/python3 plot.py plate_a3.dump plate_a6.dump plate_a12.dump >/dev/null)
/usr/bin/python3 validation/analyse.py "$runs" doc
cat doc/validation.md
