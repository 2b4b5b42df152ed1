#!/usr/bin/env bash
# Regenerates results/baseline.json after an intended change of planner, map, camera or vehicle
# behaviour: runs bench/suites/regression.yaml with the Release build and records every episode.
# Commit the new file with a message that says why the numbers moved.
# Usage: scripts/refresh_baseline.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-"$root/build"}
out="$build_dir/regression"
# A fresh folder: a suite skips episodes already complete, and its spec hash does not cover the
# build, so results of an older binary must not be reused.
rm -rf "$out"
"$build_dir/peacock-bench" suite run "$root/bench/suites/regression.yaml" --out "$out" -j "$(nproc)"
"$build_dir/peacock-bench" suite baseline "$out" --out "$root/results/baseline.json"
