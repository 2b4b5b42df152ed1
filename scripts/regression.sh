#!/usr/bin/env bash
# The CI regression check (docs/ci.md): runs bench/suites/regression.yaml with
# the given build and compares it with the committed results/baseline.json. Exits non-zero on a
# regression (1) or bad input (2). Usage: scripts/regression.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-"$root/build"}
out="$build_dir/regression"
# A fresh folder: a suite skips episodes already complete, and its spec hash does not cover the
# build, so results of an older binary must not be reused.
rm -rf "$out"
"$build_dir/peacock-bench" suite run "$root/bench/suites/regression.yaml" --out "$out" -j "$(nproc)"
"$build_dir/peacock-bench" suite compare "$out" "$root/results/baseline.json"
