#!/usr/bin/env bash
# Validation: the surface layers of a packing in uniaxial stress, relaxed (validation/in.surface_bar):
# a 3d bar and a 2d strip on lattices and on three packings each of scripts/conforming_packing.py
# (validation/surface_bar.geo, surface_strip.geo; gmsh's random seeds 1 to 3), and the 8 mm cube
# of the unit tests (unittest/data/conforming_cube.data); the 3d ones also with pair_style mca
# surface_balance yes; writes
# doc/validation_surfaces.md (about 3 minutes on one core). Runs in validation/runs/surfaces/.
#   bash scripts/validate-surfaces.sh
#   ANALYSE_ONLY=1 bash scripts/validate-surfaces.sh   (redo the page from the runs there)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
source scripts/build-dir.sh
py=/usr/bin/python3                      # the python3 on PATH may lack numpy
runs=$root/validation/runs/surfaces

# TAG DIM KIND [DATA TOL SKIN]: one run on the lattice (KIND lattice) or on the packing DATA
# (KIND conforming:..., with surface_balance yes if it ends in :balanced), its CPU time
# (user + sys) in runs.txt
bar_run() {
  local tag=$1 dim=$2 kind=$3 data=${4:-none} tol=${5:-0.01} skin=${6:-2e-5} balance=no
  [[ $kind == *:balanced ]] && balance=yes
  echo "[surfaces] $tag" >&2
  (cd "$runs" && /usr/bin/time -o "$tag.time" -f "%U %S" "$MCA_BUILD_DIR/lmp" \
    -in "$root/validation/in.surface_bar" -var vdir "$root/validation" -var dim "$dim" \
    -var packing "${kind%%:*}" -var data "$data" -var tol "$tol" -var skin "$skin" \
    -var balance $balance -var out "$tag" \
    -log "$tag.log" -screen none) || { tail -n 20 "$runs/$tag.log" >&2; exit 1; }
  echo "$tag $dim $kind $(awk '{print $1 + $2}' "$runs/$tag.time")" >>"$runs/runs.txt"
}

# TAG DIM GEO SEED: a packing of GEO (gmsh's random seed SEED) and its run with the tolerance
# and the skin (1% above the printed, rounded value) that the tool prints
conforming_run() {
  local tag=$1 dim=$2 geo=$3 seed=$4 made tol skin
  printf 'Include "%s";\nMesh.RandomSeed = %s;\n' "$root/validation/$geo" "$seed" >"$runs/$tag.geo"
  made=$($py scripts/conforming_packing.py "$runs/$tag.geo" "$runs/$tag.data" 1e-3)
  echo "$made" >"$runs/$tag.packing.txt"
  tol=$(sed -n 's/.*needs tolerance \([0-9.]*\) .*/\1/p' <<<"$made")
  skin=$(sed -n 's/.*skin of at least \([0-9.e+-]*\).*/\1/p' <<<"$made" | awk '{print 1.01 * $1}')
  [ -n "$tol" ] && [ -n "$skin" ] || { echo "[surfaces] no tolerance and skin in: $made" >&2; exit 1; }
  bar_run "$tag" "$dim" "conforming:$seed" "$tag.data" "$tol" "$skin"
  # 3d: again with the face cells balanced (pair_style mca surface_balance yes)
  [ "$dim" = 3 ] && bar_run "${tag}_balanced" "$dim" "conforming:$seed:balanced" "$tag.data" \
    "$tol" "$skin"
  return 0
}

if [ -z "${ANALYSE_ONLY:-}" ]; then
  rm -rf "$runs"
  mkdir -p "$runs"
  bash scripts/build.sh >/dev/null
  bar_run lattice3d 3 lattice
  for seed in 1 2 3; do conforming_run "conforming3d_seed$seed" 3 surface_bar.geo "$seed"; done
  # the 8 mm cube of unittest ElasticSurfaces.ConformingTetrahedralPackingFillsItsBodyAndCarriesUniaxialStress,
  # with the tolerance that test gives
  bar_run cube3d 3 conforming:cube "$root/unittest/data/conforming_cube.data" 0.66 1e-3
  bar_run cube3d_balanced 3 conforming:cube:balanced "$root/unittest/data/conforming_cube.data" \
    0.66 1e-3
  bar_run lattice2d 2 lattice
  for seed in 1 2 3; do conforming_run "conforming2d_seed$seed" 2 surface_strip.geo "$seed"; done
fi
$py validation/surface_bar.py "$runs" >doc/validation_surfaces.md
cat doc/validation_surfaces.md
