#!/usr/bin/env bash
# Validation: the 3d plate with a central through-hole (validation/in.plate_hole3d) at a = 3, 6,
# 12 d on packings of scripts/conforming_packing.py (at 12 d also on four more, gmsh's random
# seeds 2 to 5, and on the first with larger bonding tolerances), against CalculiX C3D20R of the
# same body (validation/fem/plate3d.py); writes doc/validation_hole3d.md (about 3 minutes of ccx
# and 10 of MCA on 2 cores). Runs in validation/runs/hole3d/ (fem/: the FEM meshes; mca/:
# packings, end shares, logs, dumps, CPU times).
#   bash scripts/validate-hole3d.sh
#   RESUME=1 bash scripts/validate-hole3d.sh        (keep the FEM and MCA runs already done)
#   ANALYSE_ONLY=1 bash scripts/validate-hole3d.sh  (redo the page from the runs there)
#   RADII="3 6" SEEDS="" bash scripts/validate-hole3d.sh  (MCA at these radii only, and no other
#                                                    packings at a = 12 d than the first)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
source scripts/build-dir.sh
py=/usr/bin/python3                      # the python3 on PATH may lack numpy
runs=$root/validation/runs/hole3d
fem=$runs/fem
mca=$runs/mca
# one thread: the machine is shared; the solver times in the page are single-core
export OMP_NUM_THREADS=1

bash "$root/scripts/fem-tools.sh" "[hole3d]"

# NAME A DATA ENDS TOL SKIN: the MCA run on a packing, as $mca/NAME.*; kept if done (RESUME)
lmp_run() {
  local name=$1 a=$2 data=$3 ends=$4 tol=$5 skin=$6
  [ -s "$mca/$name.txt" ] && return
  echo "[hole3d] MCA $name (tolerance $tol)" >&2
  (cd "$mca" && /usr/bin/time -o "$name.time" -f "%U %S %e" mpirun --bind-to none \
    --mca mpi_yield_when_idle 1 -np 2 "$MCA_BUILD_DIR/lmp" -in "$root/validation/in.plate_hole3d" \
    -var vdir "$root/validation" -var a "$a" -var data "$data" -var ends "$ends" \
    -var tol "$tol" -var skin "$skin" -var out "$name" -log "$name.log" -screen none) \
    || { tail -n 20 "$mca/$name.log" >&2; exit 1; }
  grep "^PLATE3D" "$mca/$name.log" >&2
}

# NAME A GEO: the packing of GEO at hole radius A d, its end shares and the MCA run with the
# tolerance and skin the packing tool prints, as $mca/NAME.*; kept if done (RESUME)
mca_run() {
  local name=$1 a=$2 geo=$3 made tol skin
  [ -s "$mca/$name.txt" ] && return
  # the packing through the tool's command line (as in.plate_hole_conforming makes it)
  made=$($py scripts/conforming_packing.py "$geo" "$mca/$name.data" 1e-3 \
    -setnumber a "$a"e-3 -setnumber d 1e-3 -setnumber X "$((3 * a))"e-3 \
    -setnumber Y "$((3 * a))"e-3 -setnumber T "$(awk -v a="$a" 'BEGIN {print a / 4}')"e-3)
  echo "$made" >"$mca/$name.packing.txt"
  tol=$(sed -n 's/.*needs tolerance \([0-9.]*\) .*/\1/p' <<<"$made")
  # the skin in d, 1% above the printed (rounded) value, which pair_style mca can refuse
  skin=$(sed -n 's/.*skin of at least \([0-9.e+-]*\).*/\1/p' <<<"$made" \
    | awk '{print 1.01 * $1 / 1e-3}')
  [ -n "$tol" ] && [ -n "$skin" ] \
    || { echo "[hole3d] no tolerance and skin in: $made" >&2; exit 1; }
  $py validation/fem/plate3d.py ends "$mca/$name.data" "$mca/$name.ends" "$a" 1e-3
  lmp_run "$name" "$a" "$name.data" "$name.ends" "$tol" "$skin"
}

if [ -z "${ANALYSE_ONLY:-}" ]; then
  [ -z "${RESUME:-}" ] && rm -rf "$runs"
  mkdir -p "$fem" "$mca"
  [ -s "$fem/plate3d_fem.txt" ] || $py validation/fem/plate3d.py fem "$fem"
  # the .frd of the meshes whose integration points the page does not read
  find "$fem" -name plate3d.frd -delete
  bash scripts/build.sh >/dev/null
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  for a in ${RADII:-3 6 12}; do
    mca_run "a$a" "$a" validation/plate_hole3d.geo
  done
  # other packings of the same body at a = 12 d: gmsh's random seed (1 by default) moves its
  # tetrahedra, and Kt with them
  for seed in ${SEEDS-2 3 4 5}; do
    printf 'Include "%s";\nMesh.RandomSeed = %s;\n' "$root/validation/plate_hole3d.geo" "$seed" \
      >"$mca/seed$seed.geo"
    mca_run "a12_seed$seed" 12 "$mca/seed$seed.geo"
  done
  # the first packing at a = 12 d bonded with larger tolerances than the tool prints (the skin
  # that each needs with the largest diameter, 1.62 d)
  for tol in ${TOLERANCES-0.75 0.85 0.95}; do
    lmp_run "a12_tol$tol" 12 a12.data a12.ends "$tol" \
      "$(awk -v t="$tol" 'BEGIN {print 1.01 * 1.62 * t}')"
  done
fi
$py validation/fem/plate3d.py page "$fem" "$mca" doc/validation_hole3d.md
cat doc/validation_hole3d.md
