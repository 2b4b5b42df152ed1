#!/usr/bin/env bash
# Installs dependencies, builds, and runs every test twice: a plain Release build and an
# ASan + UBSan build. Between the two, the regression suite is compared with
# results/baseline.json (docs/ci.md) and the host emulation test runs
# (docs/determinism.md). Last, a short fuzz pass: every
# libFuzzer target (clang 14) for 40 s (docs/bad_input.md); a finding
# fails. Usage: scripts/test.sh  (from anywhere)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# ccache (when installed) hashes paths below the clone relative to it, so another clone of the
# same commit reuses the objects.
export CCACHE_BASEDIR="$root"
# Tests that need an installed tool or ../shared fail instead of skipping (tests/skip_unless_ci.hpp).
export PEACOCK_CI=1
timings=()
# Runs one step and keeps its wall time for the summary at the end.
phase() {
  local name=$1 start=$SECONDS
  shift
  "$@"
  timings+=("$(printf '%-22s %5d s' "$name" $((SECONDS - start)))")
}

phase install "$root/scripts/install_deps.sh"
phase release-build "$root/scripts/build.sh" "$root/build"
phase release-ctest ctest --test-dir "$root/build" --output-on-failure --parallel "$(nproc)"
# Planner results against the committed baseline (docs/ci.md).
phase regression "$root/scripts/regression.sh" "$root/build"
# The same results under other hosts' Embree kernels and libm variants (docs/determinism.md).
phase host-emulation "$root/scripts/host_emulation.sh" "$root/build"

phase sanitizer-build "$root/scripts/build.sh" "$root/build-sanitize" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPEACOCK_SANITIZE=ON
phase sanitizer-ctest env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$root/tests/lsan_suppressions.txt" \
  ctest --test-dir "$root/build-sanitize" --output-on-failure --parallel "$(nproc)"

# 40 s per target, one at a time, over the committed corpora: a crash, sanitizer report, hang
# (-timeout) or memory blow-up (-rss_limit_mb) fails CI, its input in build-fuzz/.
phase fuzz "$root/scripts/fuzz.sh" 40 "$root/build-fuzz"

echo "test.sh: every step passed; wall time per step:"
printf '  %s\n' "${timings[@]}"
if command -v ccache >/dev/null; then ccache --show-stats | grep -iE "hits|misses" | head -4; fi
