#!/usr/bin/env bash
# Builds LAMMPS with the MCA styles compiled in (no plugin) and runs a smoke test with it.
# For users who do not use plugins: the same steps work on any LAMMPS source tree.
#
#   1. put src/MCA/*.cpp and *.h, except mcaplugin.cpp, into the LAMMPS src/ folder; leave out
#      pair_mca_omp.* when LAMMPS is built without its OPENMP package (they need its ThrOMP);
#   2. configure LAMMPS with cmake, -D PKG_VORONOI=on (voro++, for the cell geometry), the Eigen
#      headers on the include path and the packages you use (here also -D PKG_OPENMP=on for
#      pair_style mca/omp); the style macros in the headers register the styles;
#   3. build as usual.
#
# Here the LAMMPS tree of scripts/lammps.sh is not touched: an overlay of links to it gets the
# MCA files, and the build goes to $MCA_CACHE/compiled-in-<hash of the MCA sources and of the
# LAMMPS tree's path>: the path names the LAMMPS version, so builds against both versions coexist.
set -euo pipefail
cd "$(dirname "$0")/.."
settings=$(bash scripts/lammps.sh | tail -n 1)
eval "export $settings"
CACHE=${MCA_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mca-lammps}
key=$({ cat src/MCA/*.cpp src/MCA/*.h; echo "$LAMMPS_SOURCE"; } | sha1sum | cut -c1-10)
overlay=$CACHE/compiled-in-$key/lammps
build=$CACHE/compiled-in-$key/build
if [ ! -x "$build/lmp" ]; then
  echo "[mca] overlay of $LAMMPS_SOURCE with the MCA styles in src/" >&2
  rm -rf "$CACHE/compiled-in-$key"
  mkdir -p "$overlay"
  cp -as "$LAMMPS_SOURCE/cmake" "$LAMMPS_SOURCE/src" "$LAMMPS_SOURCE/lib" "$overlay/"
  for f in src/MCA/*.cpp src/MCA/*.h; do
    [ "$(basename "$f")" = mcaplugin.cpp ] || cp "$f" "$overlay/src/"
  done
  echo "[mca] building LAMMPS with MCA compiled in (several minutes; log: $build/build.log)" >&2
  mkdir -p "$build"
  cmake -S "$overlay/cmake" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_MPI=on \
    -DPKG_VORONOI=on -DPKG_GRANULAR=on -DPKG_OPENMP=on -DBUILD_OMP=on -DBUILD_TOOLS=off \
    -DCMAKE_CXX_FLAGS="$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)" >"$build/configure.log" 2>&1 \
    || { tail -n 30 "$build/configure.log"; exit 1; }
  cmake --build "$build" -j "${MCA_JOBS:-$(nproc)}" >"$build/build.log" 2>&1 \
    || { tail -n 30 "$build/build.log"; exit 1; }
fi
echo "[mca] smoke test of the compiled-in build" >&2
out=$(cd unittest && "$build/lmp" -log none -in in.compiled_in_smoke)
echo "$out" | grep -E "^(styles|bonds|K/K0)"
echo "$out" | grep -q "^K/K0 1.000" && echo "$out" | grep -q "compute mca/bonds 1 fix mca/pressure 1" || { echo "$out" | tail -n 20; echo "[mca] smoke test FAILED"; exit 1; }
# the same with 2 OpenMP threads (pair_style mca/omp through the suffix)
out=$(cd unittest && "$build/lmp" -log none -sf omp -pk omp 2 -in in.compiled_in_smoke)
echo "$out" | grep -E "^K/K0|OpenMP thread" | sed 's/^/[omp] /'
echo "$out" | grep -q "^K/K0 1.000" && echo "$out" | grep -q "pair mca/omp" || { echo "$out" | tail -n 20; echo "[mca] smoke test with mca/omp FAILED"; exit 1; }
echo "[mca] compiled-in build passed its smoke test ($build/lmp)"
