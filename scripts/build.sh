#!/usr/bin/env bash
# Provision LAMMPS (scripts/lammps.sh) and build the MCA plugin and tests into ./build.
set -euo pipefail
cd "$(dirname "$0")/.."
settings=$(bash scripts/lammps.sh | tail -n 1)
eval "export $settings"
echo "[mca] building the MCA plugin against $LAMMPS_BUILD"
cmake -S . -B build -DLAMMPS_SOURCE="$LAMMPS_SOURCE" -DLAMMPS_BUILD="$LAMMPS_BUILD" >build.configure.log 2>&1 \
  || { cat build.configure.log; exit 1; }
rm -f build.configure.log
cmake --build build -j "${MCA_JOBS:-$(nproc)}" -- --no-print-directory
