#!/usr/bin/env bash
# Installs what the FEM references need when it is missing (Debian's calculix-ccx, gmsh and
# python3-scipy), as the repository's scripts install what they need:
#   bash scripts/fem-tools.sh "[tag]"     (the tag prefixes its message)
set -euo pipefail
need=()
for p in calculix-ccx gmsh python3-scipy; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "${1:-[fem]} installing ${need[*]}" >&2
  apt-get update >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y "${need[@]}" >/dev/null
fi
