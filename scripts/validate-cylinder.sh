#!/usr/bin/env bash
# Validation: thick-walled cylinder under internal pressure (plane strain, elastic-perfectly
# plastic) at three resolutions, against Hill's solution; error and run time of each. Writes
# doc/validation_cylinder.md and examples/thick_cylinder/cylinder.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd examples/thick_cylinder
rm -f times.txt cylinder_ra*.txt
for ra in ${RESOLUTIONS:-5 10 20}; do
  echo "[mca] thick cylinder, inner radius $ra elements" >&2
  start=$(date +%s.%N)
  mpirun -np 2 ../../build/lmp -in in.cylinder -var ra "$ra" -log log.cylinder_ra$ra -screen none
  end=$(date +%s.%N)
  n=$(awk '/^CYLINDER/ {print $5}' log.cylinder_ra$ra)
  echo "$ra $n $(awk -v s="$start" -v e="$end" 'BEGIN {print e - s}')" >>times.txt
done
{
  echo "# Validation: thick-walled cylinder"
  echo
  echo "Produced by \`bash scripts/validate-cylinder.sh\` (examples/thick_cylinder). Plane strain,"
  echo "E = 200 GPa, nu = 0.3, von Mises yield 100 MPa without hardening, outer radius b = 2a, hexagonally"
  echo "packed discs of diameter d, internal pressure raised linearly to 75 MPa over 5000 a/d steps"
  echo "with Cundall damping. Reference: Hill's solution, first yield at k (1 - a^2/b^2), front at c"
  echo "when p = k (1 - c^2/b^2 + 2 ln(c/a)), k = yield/sqrt(3) (exact for the von Mises cylinder when"
  echo "szz is the mean of the in-plane stresses in the plastic zone). The front is the largest radius"
  echo "of a yielded element centre, so it advances one element layer at a time."
  echo
  /usr/bin/python3 analyse.py
  echo
  echo "![pressure against plastic front](../examples/thick_cylinder/cylinder.png)"
} >../../doc/validation_cylinder.md
cat ../../doc/validation_cylinder.md
