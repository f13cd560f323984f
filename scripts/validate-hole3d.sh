#!/usr/bin/env bash
# Validation: the 3d plate with a central through-hole (validation/in.plate_hole3d) at a = 3, 6,
# 12 d on packings of scripts/conforming_packing.py, against CalculiX C3D20R of the same body
# (validation/fem/plate3d.py); writes doc/validation_hole3d.md. Runs in validation/runs/hole3d/
# (fem/: the FEM meshes; mca/: packings, end shares, logs, dumps, CPU times).
#   bash scripts/validate-hole3d.sh
#   RESUME=1 bash scripts/validate-hole3d.sh        (keep the FEM and MCA runs already done)
#   ANALYSE_ONLY=1 bash scripts/validate-hole3d.sh  (redo the page from the runs there)
#   RADII="3 6" bash scripts/validate-hole3d.sh     (MCA at these radii only)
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

need=()
for p in calculix-ccx gmsh python3-scipy; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "[hole3d] installing ${need[*]}" >&2
  apt-get update >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y "${need[@]}" >/dev/null
fi

if [ -z "${ANALYSE_ONLY:-}" ]; then
  [ -z "${RESUME:-}" ] && rm -rf "$runs"
  mkdir -p "$fem" "$mca"
  [ -s "$fem/plate3d_fem.txt" ] || $py validation/fem/plate3d.py fem "$fem"
  # the .frd of the meshes whose integration points the page does not read
  find "$fem" -name plate3d.frd -delete
  bash scripts/build.sh >/dev/null
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  for a in ${RADII:-3 6 12}; do
    [ -s "$mca/a$a.txt" ] && continue
    echo "[hole3d] MCA a = $a d" >&2
    # the packing through the tool's command line (as in.plate_hole_conforming makes it)
    made=$($py scripts/conforming_packing.py validation/plate_hole3d.geo "$mca/a$a.data" 1e-3 \
      -setnumber a "$a"e-3 -setnumber d 1e-3 -setnumber X "$((3 * a))"e-3 \
      -setnumber Y "$((3 * a))"e-3 -setnumber T "$(awk -v a="$a" 'BEGIN {print a / 4}')"e-3)
    echo "$made" >"$mca/a$a.packing.txt"
    tol=$(sed -n 's/.*needs tolerance \([0-9.]*\) .*/\1/p' <<<"$made")
    # the skin in d, 1% above the printed (rounded) value, which pair_style mca can refuse
    skin=$(sed -n 's/.*skin of at least \([0-9.e+-]*\).*/\1/p' <<<"$made" | awk '{print 1.01 * $1 / 1e-3}')
    [ -n "$tol" ] && [ -n "$skin" ] || { echo "[hole3d] no tolerance and skin in: $made" >&2; exit 1; }
    $py validation/fem/plate3d.py ends "$mca/a$a.data" "$mca/a$a.ends" "$a" 1e-3
    (cd "$mca" && /usr/bin/time -o "a$a.time" -f "%U %S %e" mpirun --bind-to none \
      --mca mpi_yield_when_idle 1 -np 2 "$MCA_BUILD_DIR/lmp" -in "$root/validation/in.plate_hole3d" \
      -var vdir "$root/validation" -var a "$a" -var data "a$a.data" -var ends "a$a.ends" \
      -var tol "$tol" -var skin "$skin" -var out "a$a" -log "a$a.log" -screen none) \
      || { tail -n 20 "$mca/a$a.log" >&2; exit 1; }
    grep "^PLATE3D" "$mca/a$a.log" >&2
  done
fi
$py validation/fem/plate3d.py page "$fem" "$mca" doc/validation_hole3d.md
cat doc/validation_hole3d.md
