#!/usr/bin/env bash
# The main job: the default example scene, end to end, with its plot.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "[mca] no example scene exists yet: the elastic core (pair_style mca) has not landed." >&2
exit 1
