#!/usr/bin/env bash
# Validation: thick-walled cylinder under internal pressure (plane strain, elastic-perfectly
# plastic) at three resolutions on the lattice packing and on the conforming one, against Hill's
# solution; error and run time of each (the conforming runs include making the packing). Writes
# doc/validation_cylinder.md and examples/thick_cylinder/cylinder.png. ANALYSE_ONLY=1 redoes the
# report from the runs already there.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/build-dir.sh
bash scripts/build.sh >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd examples/thick_cylinder
[ -n "${ANALYSE_ONLY:-}" ] || rm -f times.txt cyl_*_*.dump
# packing, load, resolutions: the pressure on both packings, and fix addforce for comparison
cases=("lattice pressure ${RESOLUTIONS:-5 10 20}" "conforming pressure ${RESOLUTIONS:-5 10 20}"
       "lattice addforce 10" "conforming addforce 10")
for case in "${cases[@]}"; do
  [ -n "${ANALYSE_ONLY:-}" ] && break
  read -r packing load resolutions <<<"$case"
  for ra in $resolutions; do
    echo "[mca] thick cylinder, $packing packing, $load, inner radius $ra elements" >&2
    log=log.cylinder_${packing}_${load}_ra$ra
    start=$(date +%s.%N)
    mpirun -np 2 "$MCA_BUILD_DIR/lmp" -in in.cylinder -var ra "$ra" -var packing $packing \
      -var load $load -log $log -screen none
    end=$(date +%s.%N)
    n=$(awk '/^CYLINDER/ {print $9}' $log)
    echo "$packing $ra $load $n $(awk -v s="$start" -v e="$end" 'BEGIN {print e - s}')" >>times.txt
  done
done
# the example's own run (its README) replaces the suite's runs: a report from those would lose
# the other rows, so the page is kept as it is
runs_expected=0
for case in "${cases[@]}"; do
  read -r _ _ resolutions <<<"$case"
  runs_expected=$((runs_expected + $(wc -w <<<"$resolutions")))
done
if [ "$( (cat times.txt 2>/dev/null || true) | wc -l)" -ne "$runs_expected" ]; then
  echo "[mca] examples/thick_cylinder holds no complete set of this suite's runs (the example's own" \
       "run replaces them): doc/validation_cylinder.md is kept as it is; run without ANALYSE_ONLY" >&2
  exit 0
fi
{
  echo "# Validation: thick-walled cylinder"
  echo
  echo "Produced by \`bash scripts/validate-cylinder.sh\` (examples/thick_cylinder). Plane strain,"
  echo "E = 200 GPa, nu = 0.3, von Mises yield 100 MPa without hardening, outer radius b = 2a, discs of"
  echo "diameter d, internal pressure raised to 75 MPa in 40 steps, each relaxed over 200 a/d time"
  echo "steps with viscous damping critical for the ring's breathing mode (on the first level the"
  echo "energy is static to 5 digits by then at a = 5 d and 10 d). Two packings: the hexagonal"
  echo "lattice, which cuts a staircase bore, and a packing whose surface layers follow both circles"
  echo "(\`-var packing conforming\`: scripts/conforming_packing.py meshes"
  echo "examples/thick_cylinder/cylinder_conforming.geo with gmsh; its run time includes that). The"
  echo "pressure is applied by [fix mca/pressure](fix_mca_pressure.md) on the open sides of the"
  echo "elements within 2 d of the bore, and enters their averaged stress and strain trace."
  echo
  echo "Reference: Hill's solution, first yield at k (1 - a^2/b^2) at the bore, front at c when"
  echo "p = k (1 - c^2/b^2 + 2 ln(c/a)), k = yield/sqrt(3) (exact for the von Mises cylinder when szz is"
  echo "the mean of the in-plane stresses in the plastic zone). MCA's stresses are averages over the"
  echo "elements' cells, and the centres of the bore row lie half a layer (0.43 d) inside the body,"
  echo "where the exact stress intensity is lower by about 0.87 d/a: the element-averaged reference"
  echo "of the first yield is the exact solution at the element centres (the pressure at which the"
  echo "most stressed centre yields), and the table gives both, and the bore value extrapolated from"
  echo "the elements within 3 d of the bore by the form of the exact solution. How first yield and"
  echo "the front are read from the elements: examples/thick_cylinder/analyse.py. Yielding is patchy"
  echo "(no packing is radially symmetric), so the front is the radius of the annulus the yielded"
  echo "elements would fill."
  echo
  echo "On the conforming packing the first yield is within 1.2% of the element-averaged reference at"
  echo "every resolution, the extrapolated bore value within 0.4% of Hill's, and the error of p(c)"
  echo "falls with resolution. The bore row carries 0.98-1.01 of the exact stress intensity at its"
  echo "centres (second table). With \`fix addforce\` instead (the same forces in equal shares on the"
  echo "bore row), whose force is not in the averaged stress"
  echo "(eq. 4 sums the bonds, and the loaded side has none), the bore row carries 0.87 of the exact"
  echo "value on the conforming packing and 0.78 on the lattice, and the conforming packing yields 14%"
  echo "late (rows \`fix addforce\`). The lattice's staircase bore is another body: it"
  echo "concentrates the load on its second row (1.08-1.11 of the exact value on average, up to 1.28)"
  echo "and perturbs the stresses in a six-fold pattern two to three rows deep, and that row's most"
  echo "stressed element sets its first yield at a = 10 and 20 d."
  echo
  /usr/bin/python3 analyse.py
  echo
  echo "![pressure against plastic front](../examples/thick_cylinder/cylinder.png)"
} >../../doc/validation_cylinder.md
cat ../../doc/validation_cylinder.md
