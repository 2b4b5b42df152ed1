#!/usr/bin/env bash
# Runs one libFuzzer target of BUILD_DIR (built by scripts/fuzz.sh) until the fuzzer's own CPU
# time (user + system, from /proc/PID/stat, read every 5 s) reaches CPU_SECONDS, then sends
# SIGINT: libFuzzer prints its final stats and exits 72. The wall time does not count, so a run
# on a shared machine still gets its full budget (docs/bad_input.md: the 30 CPU-minute runs).
# New inputs go to BUILD_DIR/corpus_<target>, findings to BUILD_DIR/<target>_*.
# Usage: scripts/fuzz_cpu_budget.sh TARGET CPU_SECONDS [BUILD_DIR]
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
target=${1:?target, e.g. waypoint_csv}
budget=${2:?CPU seconds, e.g. 1800}
build_dir=${3:-"$root/build-fuzz"}
source "$root/scripts/fuzz_targets.sh"
# Leaks inside third-party libraries on their own error paths (the file says which).
export LSAN_OPTIONS="suppressions=$root/tests/lsan_suppressions.txt${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
corpus=""
for pair in "${fuzz_targets[@]}"; do
  [[ ${pair%%:*} == "$target" ]] && corpus=${pair##*:}
done
if [[ -z $corpus || ! -x $build_dir/${target}_fuzz ]]; then
  echo "fuzz_cpu_budget.sh: no target '$target' in $build_dir (run scripts/fuzz.sh first)" >&2
  exit 2
fi
timeout=$(fuzz_timeout "$target")
mkdir -p "$build_dir/corpus_$target"
"$build_dir/${target}_fuzz" -max_total_time=86400 -timeout="$timeout" -rss_limit_mb=2048 \
  -dict="$root/tests/fuzz/$target.dict" -print_final_stats=1 \
  -artifact_prefix="$build_dir/${target}_" \
  "$build_dir/corpus_$target" "$root/tests/fuzz/corpus/$corpus" &
pid=$!
ticks=$(getconf CLK_TCK)
while kill -0 "$pid" 2>/dev/null; do
  sleep 5
  read -r -a stat <"/proc/$pid/stat" 2>/dev/null || break
  cpu=$(((stat[13] + stat[14]) / ticks))
  if ((cpu >= budget)); then
    kill -INT "$pid"
    break
  fi
done
wait "$pid"
