#!/usr/bin/env bash
# Provision the LAMMPS that MCA builds against.
#
# Two LAMMPS versions are tested, each fetched as Debian's source package and built with cmake
# into a versioned cache outside the clone (both builds coexist there):
#   MCA_LAMMPS=20250204  LAMMPS 4 Feb 2025, lammps 20250204+dfsg.1-2 from trixie (the default)
#   MCA_LAMMPS=20260704  LAMMPS 4 Jul 2026, lammps 20260704+dfsg-2 from sid
# The cache directory name carries the version and a hash of the build settings, so a change of
# settings rebuilds and an unchanged one is reused.
#
# Variables a user may set (e.g. on a cluster with LAMMPS already built):
#   MCA_LAMMPS       which of the tested LAMMPS versions to fetch and build (default: 20250204);
#                    scripts/build-dir.sh also derives the plugin's build folder from it
#   MCA_CACHE        cache root (default: $XDG_CACHE_HOME or ~/.cache, then /mca-lammps)
#   LAMMPS_SOURCE    an existing LAMMPS source tree (the folder holding src/ and cmake/)
#   LAMMPS_BUILD     an existing cmake build of that tree (holding liblammps.so and lmp);
#                    given both, nothing is downloaded or built (MCA_LAMMPS is then ignored)
#   MCA_JOBS         parallel compile jobs (default: nproc)
# Prints, as its last line, "LAMMPS_SOURCE=... LAMMPS_BUILD=..." for the caller to eval.
set -euo pipefail

log() { printf '[mca-lammps] %s\n' "$*" >&2; }
die() { printf '[mca-lammps] ERROR: %s\n' "$*" >&2; exit 1; }

# Each tested version: the Debian suite whose source package carries it, the package version,
# and the version string its src/version.h must hold (checks that the right tarball was unpacked).
MCA_LAMMPS=${MCA_LAMMPS:-20250204}
case $MCA_LAMMPS in
  20250204) SUITE=trixie; DEB_VERSION=20250204+dfsg.1-2; EXPECTED_VERSION="4 Feb 2025" ;;
  20260704) SUITE=sid;    DEB_VERSION=20260704+dfsg-2;   EXPECTED_VERSION="4 Jul 2026" ;;
  *) die "MCA_LAMMPS=$MCA_LAMMPS is not a tested LAMMPS version (20250204 or 20260704)" ;;
esac
JOBS=${MCA_JOBS:-$(nproc)}
CACHE=${MCA_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mca-lammps}

# Packages LAMMPS and MCA need to build, test and plot (libyaml: the YAML reader of LAMMPS'
# force-style tests, unittest/force-styles). Installed only when missing.
DEB_PACKAGES=(build-essential cmake dpkg-dev xz-utils openmpi-bin libopenmpi-dev
              libeigen3-dev voro++-dev libgtest-dev libgmock-dev libyaml-dev python3-numpy
              python3-matplotlib)

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

apt_updated=0
apt_update_once() {
  [ "$apt_updated" = 1 ] && return 0
  log "apt-get update"
  as_root apt-get update -qq >/dev/null 2>&1 || die "apt-get update failed"
  apt_updated=1
}

install_missing_packages() {
  local missing=()
  for p in "${DEB_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} = 0 ] && return 0
  log "installing Debian packages: ${missing[*]}"
  apt_update_once
  local aptlog; aptlog=$(mktemp)
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq "${missing[@]}" >"$aptlog" 2>&1 \
    || { tail -n 20 "$aptlog" >&2; die "apt-get install ${missing[*]} failed"; }
  rm -f "$aptlog"
}

# A deb-src entry for $SUITE, built from the machine's own Debian archive entry, so that no
# archive host is written into this repository. One file per suite: the trixie entry stays as
# it was, and a sid entry is added only when the sid version is asked for.
add_suite_sources() {
  local list=/etc/apt/sources.list.d/mca-$SUITE-src.sources
  [ -f "$list" ] && return 0
  local uri=""
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    # deb822: the URIs line of the stanza whose Suites has the plain release (not -security)
    uri=$(awk '/^URIs:/{u=$2} /^Suites:/{for(i=2;i<=NF;i++) if($i !~ /-/){print u; exit}}' \
          /etc/apt/sources.list.d/debian.sources)
  fi
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri=$(awk '$1=="deb" && $3 !~ /-/ {for(i=2;i<=NF;i++) if($i ~ /^[a-z]+:\/\//){print $i; exit}}' \
          /etc/apt/sources.list)
  fi
  [ -n "$uri" ] || die "no Debian archive entry found in the apt sources to derive a $SUITE deb-src entry from"
  log "adding a $SUITE deb-src entry derived from the machine's apt sources"
  local keyring=/usr/share/keyrings/debian-archive-keyring.gpg
  printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: %s\n' \
    "$uri" "$SUITE" "$keyring" | as_root tee "$list" >/dev/null
  apt_updated=0
}

fetch_source() {
  local dir=$1
  [ -f "$dir/src/version.h" ] && return 0
  add_suite_sources
  apt_update_once
  local dl; dl=$(mktemp -d); chmod 755 "$dl"
  log "downloading Debian source package lammps=$DEB_VERSION"
  # apt checks every file it fetches against the signed Sources index. Only the upstream
  # tarball is used (unpacked as is, without Debian's packaging patches), so a missing .dsc,
  # which some mirrors lack, is not fatal: the tarball and its version are checked instead.
  (cd "$dl" && apt-get source --download-only "lammps=$DEB_VERSION" >"$dl/apt.log" 2>&1) \
    || log "apt-get source reported: $(grep -E '^(E|W):' "$dl/apt.log" | head -n 3 | sed -E 's#[a-z]+://[^ ]+#<archive>#g' | tr '\n' ' ')"
  local orig; orig=$(ls "$dl"/lammps_*.orig.tar.* 2>/dev/null | head -n1)
  [ -n "$orig" ] || { cat "$dl/apt.log" >&2; die "could not download the upstream tarball of lammps=$DEB_VERSION"; }
  log "unpacking $(basename "$orig")"
  local tmp="$dir.unpack"; rm -rf "$tmp"; mkdir -p "$tmp"
  # The trixie tarball holds one top folder (lammps-<version>/src, ...), the sid one holds src/,
  # cmake/, ... at its top: strip the top folder only when there is one.
  local strip=1
  # (grep without -q reads the whole listing: an early exit would fail tar under pipefail)
  tar -tf "$orig" | grep -x 'src/version.h' >/dev/null && strip=0
  tar -xf "$orig" -C "$tmp" --strip-components=$strip
  rm -rf "$dir"; mv "$tmp" "$dir"; rm -rf "$dl"
}

check_version() {
  local src=$1
  grep -q "\"$EXPECTED_VERSION\"" "$src/src/version.h" \
    || die "$src/src/version.h is not LAMMPS $EXPECTED_VERSION: $(grep LAMMPS_VERSION "$src/src/version.h")"
}

CMAKE_SETTINGS=(-DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=on -DBUILD_MPI=on -DBUILD_OMP=on
  -DLAMMPS_EXCEPTIONS=on -DPKG_PLUGIN=on -DPKG_GRANULAR=on -DPKG_BPM=on -DPKG_PERI=on
  -DPKG_MOLECULE=on -DPKG_OPENMP=on -DPKG_EXTRA-FIX=on -DWITH_JPEG=off -DWITH_PNG=on
  -DWITH_FFMPEG=off -DWITH_GZIP=on -DBUILD_TOOLS=off -DBUILD_DOC=off)

build_lammps() {
  local src=$1 bld=$2
  if [ -f "$bld/.mca-complete" ]; then return 0; fi
  log "configuring LAMMPS in $bld"
  mkdir -p "$bld"
  cmake -S "$src/cmake" -B "$bld" "${CMAKE_SETTINGS[@]}" >"$bld/configure.log" 2>&1 \
    || { tail -n 30 "$bld/configure.log" >&2; die "LAMMPS cmake configure failed (log: $bld/configure.log)"; }
  log "building LAMMPS with $JOBS jobs (several minutes; log: $bld/build.log)"
  local start=$SECONDS
  cmake --build "$bld" -j "$JOBS" >"$bld/build.log" 2>&1 &
  local pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    sleep 30
    local pct; pct=$(grep -o '^\[ *[0-9]*%\]' "$bld/build.log" | tail -n1 || true)
    log "  ... $((SECONDS-start)) s ${pct}"
  done
  wait "$pid" || { tail -n 30 "$bld/build.log" >&2; die "LAMMPS build failed (log: $bld/build.log)"; }
  [ -f "$bld/liblammps.so" ] && [ -x "$bld/lmp" ] || die "LAMMPS build did not produce liblammps.so and lmp"
  touch "$bld/.mca-complete"
  log "LAMMPS built in $((SECONDS-start)) s"
}

main() {
  install_missing_packages
  if [ -n "${LAMMPS_SOURCE:-}" ] && [ -n "${LAMMPS_BUILD:-}" ]; then
    [ -f "$LAMMPS_SOURCE/src/lammps.h" ] || die "LAMMPS_SOURCE=$LAMMPS_SOURCE has no src/lammps.h"
    [ -f "$LAMMPS_BUILD/liblammps.so" ] || die "LAMMPS_BUILD=$LAMMPS_BUILD has no liblammps.so"
    log "using the given LAMMPS: source $LAMMPS_SOURCE, build $LAMMPS_BUILD"
  else
    local src=${LAMMPS_SOURCE:-$CACHE/lammps-$DEB_VERSION}
    if [ -z "${LAMMPS_SOURCE:-}" ]; then mkdir -p "$CACHE"; fetch_source "$src"; fi
    check_version "$src"
    local key; key=$(printf '%s\n' "$src" "${CMAKE_SETTINGS[@]}" "$(g++ -dumpfullversion)" | sha1sum | cut -c1-10)
    local bld=$CACHE/build-$MCA_LAMMPS-$key
    build_lammps "$src" "$bld"
    LAMMPS_SOURCE=$src; LAMMPS_BUILD=$bld
  fi
  echo "LAMMPS_SOURCE=$LAMMPS_SOURCE LAMMPS_BUILD=$LAMMPS_BUILD"
}
main "$@"
