#!/usr/bin/env bash
# The CI regression check (README "CI regression check"): runs bench/suites/regression.yaml with
# the given build and compares it with the committed results/baseline.json. Exits non-zero on a
# regression (1) or bad input (2). Usage: scripts/regression.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-"$root/build"}
out="$build_dir/regression"
"$build_dir/peacock-bench" suite run "$root/bench/suites/regression.yaml" --out "$out" -j "$(nproc)" --overwrite
"$build_dir/peacock-bench" suite compare "$out" "$root/results/baseline.json"
