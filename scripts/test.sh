#!/usr/bin/env bash
# Installs dependencies, builds, and runs every test twice: a plain Release build and an
# ASan + UBSan build. Between the two, the regression suite is compared with
# results/baseline.json (docs/ci.md) and the host emulation test runs
# (docs/determinism.md). Last, a short fuzz pass: every
# libFuzzer target (clang 14) for 40 s (docs/bad_input.md); a finding
# fails. Usage: scripts/test.sh  (from anywhere)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"

"$root/scripts/build.sh" "$root/build"
ctest --test-dir "$root/build" --output-on-failure --parallel "$(nproc)"
# Planner results against the committed baseline (docs/ci.md).
"$root/scripts/regression.sh" "$root/build"
# The same results under other hosts' Embree kernels and libm variants (docs/determinism.md).
"$root/scripts/host_emulation.sh" "$root/build"

"$root/scripts/build.sh" "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPEACOCK_SANITIZE=ON
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$root/tests/lsan_suppressions.txt" \
  ctest --test-dir "$root/build-sanitize" --output-on-failure --parallel "$(nproc)"

# 40 s per target, one at a time, over the committed corpora: a crash, sanitizer report, hang
# (-timeout) or memory blow-up (-rss_limit_mb) fails CI, its input in build-fuzz/.
"$root/scripts/fuzz.sh" 40 "$root/build-fuzz"
