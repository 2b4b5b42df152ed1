#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan, -DPEACOCK_FUZZ=ON) in
# BUILD_DIR and runs each for SECONDS over its committed seed corpus and dictionary (README
# "Bad input and resource limits"). New inputs go to BUILD_DIR/corpus_<target>, findings to
# BUILD_DIR/<target>_crash-*. Usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
build_dir=${2:-"$root/build-fuzz"}
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DPEACOCK_FUZZ=ON -DPEACOCK_WERROR=OFF
cmake --build "$build_dir" --parallel "$(nproc)" --target scenario_yaml_fuzz sdf_world_fuzz
for pair in scenario_yaml:scenario sdf_world:sdf; do
  target=${pair%%:*}
  corpus=${pair##*:}
  mkdir -p "$build_dir/corpus_$target"
  # -rss_limit_mb and -timeout turn a memory blow-up or a hang into a finding too.
  "$build_dir/${target}_fuzz" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
    -dict="$root/tests/fuzz/$target.dict" -print_final_stats=1 \
    -artifact_prefix="$build_dir/${target}_" \
    "$build_dir/corpus_$target" "$root/tests/fuzz/corpus/$corpus"
done
