#!/usr/bin/env bash
# The test suite on a build of the plugin and its tests with AddressSanitizer and
# UndefinedBehaviorSanitizer (-fsanitize=address,undefined), in build-sanitized/: memory
# errors and undefined behaviour of the package stop the test that meets them. LAMMPS itself is
# not instrumented (its own lmp and liblammps load the sanitizer runtime by LD_PRELOAD).
#   bash scripts/test-sanitized.sh [ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
export MCA_BUILD_DIR=${MCA_BUILD_DIR:-$PWD/build-sanitized}
settings=$(bash scripts/lammps.sh | tail -n 1)
eval "export $settings"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B "$MCA_BUILD_DIR" -DLAMMPS_SOURCE="$LAMMPS_SOURCE" -DLAMMPS_BUILD="$LAMMPS_BUILD" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$MCA_BUILD_DIR" -j "${MCA_JOBS:-$(nproc)}" -- --no-print-directory >/dev/null
# the runtime first in every process (lmp, python and mpirun's ranks); Open MPI's own
# allocations at exit are no leak of the package
export LD_PRELOAD="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
ctest --test-dir "$MCA_BUILD_DIR" --output-on-failure -j 1 -E 'python_module_example' "$@"
