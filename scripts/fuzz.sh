#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang 14, ASan + UBSan, -DPEACOCK_FUZZ=ON) in
# BUILD_DIR, only they and the libraries they link, and runs each for SECONDS, one at a time,
# over its committed seed corpus and dictionary (docs/bad_input.md). New
# inputs go to BUILD_DIR/corpus_<target>, findings to BUILD_DIR/<target>_crash-* (or leak-,
# timeout-, oom-); the first finding stops the script with libFuzzer's non-zero status.
# Usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR] [TARGET...]   (default: every target)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
build_dir=${2:-"$root/build-fuzz"}
shift $(($# > 2 ? 2 : $#))
source "$root/scripts/fuzz_targets.sh"
# Leaks inside third-party libraries on their own error paths (the file says which).
export LSAN_OPTIONS="suppressions=$root/tests/lsan_suppressions.txt${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
targets=()
for pair in "${fuzz_targets[@]}"; do
  if (($# == 0)) || [[ " $* " == *" ${pair%%:*} "* ]]; then targets+=("$pair"); fi
done
compiler=$(command -v clang++-14 || command -v clang++)
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER="$compiler" -DPEACOCK_FUZZ=ON -DPEACOCK_WERROR=OFF >/dev/null
start=$(date +%s)
cmake --build "$build_dir" --parallel "$(nproc)" --target "${targets[@]/%:*/_fuzz}"
echo "fuzz.sh: built ${#targets[@]} targets in $(($(date +%s) - start)) s"
for pair in "${targets[@]}"; do
  target=${pair%%:*}
  corpus=${pair##*:}
  mkdir -p "$build_dir/corpus_$target"
  # -rss_limit_mb and -timeout turn a memory blow-up or a hang into a finding too.
  timeout=$(fuzz_timeout "$target")
  "$build_dir/${target}_fuzz" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 \
    -dict="$root/tests/fuzz/$target.dict" -print_final_stats=1 \
    -artifact_prefix="$build_dir/${target}_" \
    "$build_dir/corpus_$target" "$root/tests/fuzz/corpus/$corpus"
done
