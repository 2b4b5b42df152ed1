#!/usr/bin/env bash
# Installs dependencies, builds, and runs every test twice: a plain Release build and an
# ASan + UBSan build. Between the two, the regression suite is compared with
# results/baseline.json (README "CI regression check"). Usage: scripts/test.sh  (from anywhere)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"

"$root/scripts/build.sh" "$root/build"
ctest --test-dir "$root/build" --output-on-failure --parallel "$(nproc)"
# Planner results against the committed baseline (README "CI regression check").
"$root/scripts/regression.sh" "$root/build"

"$root/scripts/build.sh" "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPEACOCK_SANITIZE=ON
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$root/build-sanitize" --output-on-failure --parallel "$(nproc)"
