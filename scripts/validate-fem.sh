#!/usr/bin/env bash
# FEM references of the validation bodies (CalculiX), and MCA's results against them; writes
# doc/validation_fem.md (validation/fem/report.py). Runs and FEM decks in validation/fem/runs/.
#   bash scripts/validate-fem.sh              (the wall time: doc/validation_fem.md, "Runtime")
#   SKIP_MCA=1 bash scripts/validate-fem.sh   (FEM only: no LAMMPS build or MCA runs; the
#                                              notched bar's FEM body needs its MCA run)
#   NMAX=16 bash scripts/validate-fem.sh      (finest cantilever mesh for every m; default 16 for
#                                              m = 3, the body of examples/cantilever, 8 for the
#                                              others: n = 16 takes about 6 CPU minutes and 4 GB)
#   RESUME=1 bash scripts/validate-fem.sh     (keep the cantilever FEM and MCA runs already done)
#   ANALYSE_ONLY=1 bash scripts/validate-fem.sh  (redo the page from the runs there)
#   CANTILEVER2D_ONLY=1 bash scripts/validate-fem.sh  (only the 2d cantilever's FEM and MCA runs
#                                              not in runs/ yet, then the page from all runs there:
#                                              delete runs/mca2d_* to redo its MCA runs)
#   EMAX2D=N bash scripts/validate-fem.sh     (largest 2d cantilever mesh in elements, default
#                                              65000: about a minute of ccx and 5 GB)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
runs=$root/validation/fem/runs
py=/usr/bin/python3                      # the python3 on PATH may lack numpy
fem=$root/validation/fem
# one thread: the machine is shared; the solver times in the page are single-core
export OMP_NUM_THREADS=1

bash "$root/scripts/fem-tools.sh" "[fem]"

ccx_run() {    # DIR: ccx on DIR/beam.inp, CPU user sys wall in DIR/time.txt
  (cd "$1" && /usr/bin/time -o time.txt -f "%U %S %e" ccx -i "${2:-beam}" >ccx.log 2>&1) \
    || { tail -n 20 "$1/ccx.log" >&2; exit 1; }
  if grep -q "ERROR" "$1/ccx.log"; then grep -A3 ERROR "$1/ccx.log" >&2; exit 1; fi
}

lmp_run() {    # NAME DIR lammps-args...: log in RUNS/NAME.log, CPU and wall in RUNS/NAME.time
  local name=$1 dir=$2
  shift 2
  [ -s "$runs/$name.time" ] && return    # RESUME: done before (time -o makes the file at the start)
  echo "[fem] MCA $name" >&2
  (cd "$dir" && /usr/bin/time -o "$runs/$name.time" -f "%U %S %e" mpirun --bind-to none \
    --mca mpi_yield_when_idle 1 -np "${NP:-2}" "$root/build/lmp" -log "$runs/$name.log" \
    -screen none "$@") || { tail -n 20 "$runs/$name.log" >&2; exit 1; }
}

# SCRIPT DIR SIZE MESH [MORE]: one cantilever mesh (validation/fem/SCRIPT write SIZE MESH DIR
# [MORE]), solved and its tip read into DIR/tip.txt, unless that is there (RESUME)
beam_fem() {
  local script=$1 d=$2
  shift 2
  [ -f "$d/tip.txt" ] && return
  mkdir -p "$d"
  echo "[fem] ${script%.py} $*" >&2
  $py "$fem/$script" write "$1" "$2" "$d" "${@:3}" >"$d/info.txt"
  ccx_run "$d"
  $py "$fem/$script" read "$d" >"$d/tip.txt"
  rm -f "$d"/beam.frd "$d"/beam.12d "$d"/spooles.out
}
# 6. 2d cantilever, plane stress: the bodies of validation/in.cantilever2d (rows 3 .. 13), CPS8
# meshes refined by 2 up to EMAX2D elements; and the 3-row beam's j = 4 mesh as a slab 1 d thick
# (what ccx's expansion of plane-stress elements into a slab of their thickness changes)
cantilever2d_fem() {
  local rows j
  for rows in 3 5 7 9 13; do
    for j in 1 2 4 8 16; do
      [ "$($py "$fem/cantilever2d.py" elements "$rows" "$j")" -gt "${EMAX2D:-65000}" ] && continue
      beam_fem cantilever2d.py "$runs/cantilever2d_rows${rows}_j${j}" "$rows" "$j"
    done
  done
  beam_fem cantilever2d.py "$runs/cantilever2d_slab_rows3_j4" 3 4 1.0
}
# its MCA runs, on 1 MPI rank
cantilever2d_mca() {
  local rows
  grep -m1 "^variable *E equal" validation/in.cantilever2d | awk '{print $4}' >"$runs/mca2d_E.txt"
  for rows in 3 5 7 9 13; do
    NP=1 lmp_run "mca2d_rows$rows" validation -in in.cantilever2d -var vdir "$root/validation" \
      -var rows "$rows"
    # the same beam with its surface bonds on their axes (what the offsets do)
    NP=1 lmp_run "mca2d_axial_rows$rows" validation -in in.cantilever2d \
      -var vdir "$root/validation" -var rows "$rows" -var mcaoptions "surface_offset no"
  done
}

start=$(date +%s)
if [ -n "${CANTILEVER2D_ONLY:-}" ] && [ -z "${ANALYSE_ONLY:-}" ]; then
  mkdir -p "$runs"
  cantilever2d_fem
  if [ -z "${SKIP_MCA:-}" ]; then
    bash scripts/build.sh >/dev/null
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    cantilever2d_mca
  fi
elif [ -z "${ANALYSE_ONLY:-}" ]; then
  [ -z "${RESUME:-}" ] && rm -rf "$runs"
  mkdir -p "$runs"
  # 1. cantilever: the bodies of validation/in.cantilever (m = 1..4, scripts/validate.sh)
  for m in 1 2 3 4; do
    nmax=${NMAX:-$([ "$m" -eq 3 ] && echo 16 || echo 8)}
    for n in 1 2 4 8 16; do
      [ "$n" -gt "$nmax" ] && continue
      beam_fem cantilever.py "$runs/cantilever_m${m}_n${n}" "$m" "$n"
    done
  done
  # 3. plate with a hole, 2d plane stress
  if [ -f "$fem/plate.py" ]; then
    $py "$fem/plate.py" all "$runs"
  fi
  cantilever2d_fem
  if [ -z "${SKIP_MCA:-}" ]; then
    bash scripts/build.sh >/dev/null
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    grep -m1 "^variable *E equal" validation/in.cantilever | awk '{print $4}' >"$runs/mca_E.txt"
    for m in 1 2 3 4; do
      per=(); [ "$m" -eq 1 ] && per=(-var periods 10)    # as scripts/validate.sh
      lmp_run "mca_m$m" validation -in in.cantilever -var vdir "$root/validation" -var method mca \
        -var m "$m" "${per[@]}"
      # the same beam with its surface bonds on their axes (what the offsets do)
      lmp_run "mca_axial_m$m" validation -in in.cantilever -var vdir "$root/validation" \
        -var method mca -var m "$m" "${per[@]}" -var mcaoptions "surface_offset no"
    done
    if [ ! -s "$runs/example.time" ]; then
      lmp_run example examples/cantilever -in in.cantilever
      mv examples/cantilever/initial.dump "$runs/example_initial.dump"
      mv examples/cantilever/final.dump "$runs/example_final.dump"
    fi
    for a in 3 6 12; do
      # tag _fem: the example's own plate_a*.txt stay as they are
      [ -s "$runs/plate_mca_a$a.time" ] && continue
      lmp_run "plate_mca_a$a" examples/plate_hole -in in.plate_hole -var a "$a" -var tag _fem
      mv "examples/plate_hole/plate_a${a}_fem.dump" "$runs/plate_mca_a$a.dump"
      mv "examples/plate_hole/plate_a${a}_fem.txt" "$runs/plate_mca_a$a.txt"
    done
    # the same plate on packings that follow the circular hole (gmsh, in.plate_hole_conforming;
    # a = 24: 169 000 elements, about 15 minutes)
    for a in 3 6 12 24; do
      [ -s "$runs/plate_conforming_a$a.time" ] && continue
      lmp_run "plate_conforming_a$a" examples/plate_hole -in in.plate_hole_conforming -var a "$a" \
        -var tag _fem
      for ext in dump txt data; do
        mv "examples/plate_hole/plate_c${a}_fem.$ext" "$runs/plate_conforming_a$a.$ext"
      done
    done
    # 4. notched bar: the example run in its own folder (its outputs stay there), then the FEM
    # of the body its elements make
    mkdir -p "$runs/notched_mca"
    cp examples/notched_bar/notched.mca "$runs/notched_mca/"
    lmp_run notched_mca "$runs/notched_mca" -in "$root/examples/notched_bar/in.notched_bar"
    mkdir -p "$runs/notched_conforming_mca"
    cp examples/notched_bar/notched.mca "$runs/notched_conforming_mca/"
    lmp_run notched_conforming_mca "$runs/notched_conforming_mca" \
      -in "$root/examples/notched_bar/in.notched_bar" -var packing conforming \
      -var scripts "$root/scripts" -var geo "$root/examples/notched_bar/notched_conforming.geo"
    echo "[fem] notched bar" >&2
    $py "$fem/notched.py" all "$runs"
    cantilever2d_mca
  fi
  echo "$(( $(date +%s) - start ))" >"$runs/elapsed.txt"
fi
$py "$fem/report.py" "$runs" doc/validation_fem.md
cat doc/validation_fem.md
