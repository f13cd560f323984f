#!/usr/bin/env bash
# Validation: thick-walled cylinder under internal pressure (plane strain, elastic-perfectly
# plastic) at three resolutions, against Hill's solution; error and run time of each. Writes
# doc/validation_cylinder.md and examples/thick_cylinder/cylinder.png. ANALYSE_ONLY=1 redoes the
# report from the runs already there.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/build-dir.sh
bash scripts/build.sh >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd examples/thick_cylinder
[ -n "${ANALYSE_ONLY:-}" ] || rm -f times.txt cyl_ra*_*.dump
for ra in ${RESOLUTIONS:-5 10 20}; do
  [ -n "${ANALYSE_ONLY:-}" ] && break
  echo "[mca] thick cylinder, inner radius $ra elements" >&2
  start=$(date +%s.%N)
  mpirun -np 2 "$MCA_BUILD_DIR/lmp" -in in.cylinder -var ra "$ra" -log log.cylinder_ra$ra -screen none
  end=$(date +%s.%N)
  n=$(awk '/^CYLINDER/ {print $5}' log.cylinder_ra$ra)
  echo "$ra $n $(awk -v s="$start" -v e="$end" 'BEGIN {print e - s}')" >>times.txt
done
{
  echo "# Validation: thick-walled cylinder"
  echo
  echo "Produced by \`bash scripts/validate-cylinder.sh\` (examples/thick_cylinder). Plane strain,"
  echo "E = 200 GPa, nu = 0.3, von Mises yield 100 MPa without hardening, outer radius b = 2a, hexagonally"
  echo "packed discs of diameter d, internal pressure raised to 75 MPa in 40 steps, each relaxed"
  echo "over 200 a/d time steps with viscous damping critical for the ring's breathing mode (on the"
  echo "first level the energy is static to 5 digits by then at a = 5 d and 10 d). Reference: Hill's"
  echo "solution, first yield at k (1 - a^2/b^2), front at c when p = k (1 - c^2/b^2 + 2 ln(c/a)),"
  echo "k = yield/sqrt(3) (exact for the von Mises cylinder when"
  echo "szz is the mean of the in-plane stresses in the plastic zone). How first yield and the"
  echo "front are read from the elements: examples/thick_cylinder/analyse.py. Yielding in the ring is"
  echo "patchy (the hexagonal packing is not radially symmetric), so the front is the radius of the"
  echo "annulus the yielded elements would fill; elements inside it that have not yielded make it lag,"
  echo "and p(c) comes out high. The elements of the inner surface lack their inner bonds; the error of"
  echo "the first yield (read from the single most stressed element) scatters with the surface"
  echo "geometry: it does not fall steadily with resolution. The error of p(c) falls from a = 10 d to"
  echo "20 d; a = 40 d (some 17 000 elements, about 8 times the run time of a = 20 d) was not run."
  echo
  echo "Why the first yield misses (second table): the bore the lattice cuts is a staircase, and"
  echo "the pressure is applied by \`fix addforce\` in equal shares to the elements within 0.75 d of"
  echo "it. The loaded row carries only 0.67-0.78 of the exact stress intensity on average: the"
  echo "applied force is not part of its averaged stress (eq. 4 sums the bonds, and the loaded face"
  echo "has none), so the radial compression -p is missing from it. The staircase concentrates the"
  echo "load on the second row (1.04-1.08 of the exact value on average, up to 1.27) and perturbs"
  echo "the stresses in a six-fold pattern two to three rows deep (0.7 to 1.2 of the exact value at"
  echo "a = 20 d); at a = 10 and 20 d the most stressed element of the second row sets the first"
  echo "yield (at 5 d one of the loaded row, which is why that error is positive). A packing that"
  echo "follows the bore (scripts/conforming_packing.py) would remove the staircase, but its bore"
  echo "row would still lack the applied traction in its averaged stress and the second row would"
  echo "yield first, late: both are needed."
  echo
  /usr/bin/python3 analyse.py
  echo
  echo "![pressure against plastic front](../examples/thick_cylinder/cylinder.png)"
} >../../doc/validation_cylinder.md
cat ../../doc/validation_cylinder.md
