#!/usr/bin/env bash
# The test suite: installs and builds what it needs (LAMMPS is cached outside the clone), then
# runs every unit test, serial and under mpirun, through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j 1 "$@"
