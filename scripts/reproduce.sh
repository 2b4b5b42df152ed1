#!/usr/bin/env bash
# Reproduces the paper's Table 3 "Ours" row on the embedded maze: installs, builds, runs
# Peacock in kinematic and dynamic mode (and the literal-paper variants), and writes
# results/paper_reproduction.md beside the paper's numbers; then the paper suite (30 starts),
# the Table 1 microbenchmarks and results/claims.md (docs/reproduction.md).
# Usage: scripts/reproduce.sh [--all] [OUT_DIR]   (--all also reruns paper_rrt, paper_mbp and
# across_worlds, about 75 minutes more)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
all=0
if [ "${1:-}" = --all ]; then
  all=1
  shift
fi
out=${1:-"$root/out/reproduction"}
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh" "$root/build"
bench="$root/build/peacock-bench"
scenario="$root/env/scenarios/paper_maze.yaml"
mkdir -p "$out"

# Planner variants (docs/reproduction.md "Reproduction"): our defaults; the defaults without the acceleration
# check (the paper's unfiltered bunch); the paper's literal Algorithm 1 (every addition that
# blocks candidates or changes the recovery off; the safety ball and flight volume stay); and
# the defaults with the other reading of an occupied second-step point.
printf '{}\n' >"$out/defaults.yaml"
printf 'acceleration_check: false\n' >"$out/no_acceleration_check.yaml"
printf '%s\n' 'speed: 5.0' 'period: 1.0' 'unknown_first_step_blocks: false' 'unknown_in_safety_ball_blocks: false' \
  'stopping_path_check: false' 'acceleration_check: false' 'speed_check: false' \
  'recovery_stop_first: false' 'recovery_toward_unknown: false' \
  'recovery_change_height: false' >"$out/literal.yaml"
printf 'second_step_occupied: branch_only\n' >"$out/branch_only.yaml"
# The defaults with the map's range measured along the optical axis (map.range_model: depth)
# instead of from the camera (euclidean, the paper's octomap_server): a scenario variant.
cp "$out/defaults.yaml" "$out/depth_range.yaml"
sed -e "s|^world: .*|world: $root/env/worlds/peacock_maze.world|" \
  -e 's|^  range_model: euclidean|  range_model: depth|' "$scenario" >"$out/paper_maze_depth_range.yaml"
grep -q '^  range_model: depth' "$out/paper_maze_depth_range.yaml"

rows=()
for variant in defaults no_acceleration_check literal branch_only depth_range; do
  variant_scenario=$scenario
  [ "$variant" = depth_range ] && variant_scenario="$out/paper_maze_depth_range.yaml"
  for mode in kinematic dynamic; do
    dir="$out/${variant}_${mode}"
    "$bench" run --scenario "$variant_scenario" --planner peacock \
      --planner-params "$out/$variant.yaml" --mode "$mode" --seed 0 --out "$dir" >"$dir.log"
    rows+=("$variant $mode $dir")
  done
done

table="$out/paper_reproduction.md"
{
  echo "# Peacock on the paper maze: reproduction of Table 3"
  echo
  echo "Made by \`scripts/reproduce.sh\` at commit $(git -C "$root" rev-parse --short=12 HEAD 2>/dev/null || echo unknown); seed 0 (Peacock is deterministic)."
  echo
  echo "| Run | Status | Duration (s) | Flight length (m) | Avg. velocity (m/s) | Mapped volume (m^3) | Avg. rate of mapping (m^3/s) | Mapping efficiency (m^3/m) | Volume at 140.24 s (m^3) | Coverage | Tracking RMS / max (m) |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
  echo "| Ours (paper), as printed | arrived | 140.24 | 467.327 | 3.33 | 27,712.125 (implied 21,712)* | 154.82 | 46.46 | 27,712.125 (implied 21,712)* | – | – |"
  echo "| MBP (paper) | arrived | 326.90 | 773.642 | 2.37 | 11,641.75 | 35.61 | 15.05 | – | – | – |"
  for row in "${rows[@]}"; do
    read -r variant mode dir <<<"$row"
    python3 - "$dir/episode.json" "$variant" "$mode" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t, e = r["table3"], r["extras"]
v = e["mapped_volume_at_reference_time_m3"]  # null when the episode ended before that time
at_ref = "– (ended earlier)" if v is None else f"{v:,.3f}"
print(f"| peacock {sys.argv[2]}, {sys.argv[3]} | {r['status']} at {r['end_time_s']:.2f} s | "
      f"{t['duration_s']:.2f} | {t['flight_length_m']:.3f} | {t['average_velocity_mps']:.2f} | "
      f"{t['mapped_volume_m3']:,.3f} | {t['average_rate_of_mapping_m3ps']:.2f} | "
      f"{t['mapping_efficiency_m3pm']:.2f} | {at_ref} | "
      f"{e['coverage']:.3f} | {e['tracking_error_rms_m']:.3f} / {e['tracking_error_max_m']:.3f} |")
PY
  done
  echo
  echo "* The paper's \"Ours\" row is inconsistent with itself: its rate of mapping and its efficiency"
  echo "both imply 21,712 m^3 (154.82 x 140.24 = 21,712.0; 46.46 x 467.327 = 21,712.0), not the"
  echo "printed 27,712.125. The MBP row is consistent (35.61 x 326.90 = 11,640.9)."
} >"$table.tmp"

mv "$table.tmp" "$table"
cat "$table"

# --- The paper suite (bench/suites/paper.yaml): Peacock's readings, frontier and mbp on the
# maze, both modes, 30 perturbed starts, as separate processes (docs/suites.md). Resumable: a
# rerun skips the episodes already complete. Writes table.md, table.csv, episodes.csv, the OMPL
# logs and the plots to "$out/paper" (committed as results/paper/).
run_suite() {  # run_suite NAME: bench/suites/NAME.yaml into $out/NAME, timed
  local start
  start=$(date +%s)
  "$bench" suite run "$root/bench/suites/$1.yaml" --out "$out/$1" -j 2 --plots >"$out/$1.log"
  echo "$1 suite: $(($(date +%s) - start)) s with -j 2; $out/$1/table.md" | tee -a "$out/$1.log"
  printf '%s\n' "build/peacock-bench suite run bench/suites/$1.yaml --out results/$1 -j 2 --plots" \
    >"$out/$1/command.txt"
}
run_suite paper

# --- rrt and rrtstar (paper_rrt, 10 starts: about 14 more minutes) and MBP as the paper ran it
# (paper_mbp, LiDAR at 2.5 m/s: about 12 more) run with --all; otherwise results/claims.md's
# rows about them are recomputed from the committed results/paper_rrt and results/paper_mbp.
for suite in paper_rrt paper_mbp; do
  if [ "$all" = 1 ]; then
    run_suite "$suite"
  else
    mkdir -p "$out/$suite"
    cp "$root/results/$suite/episodes.csv" "$root/results/$suite/command.txt" \
      "$root/results/$suite/build.txt" "$out/$suite/"
    echo "$suite: the committed results/$suite (rerun with --all)"
  fi
done

# --- With --all, the across-worlds suite (every planner on every world of our own, 20 starts:
# about 50 minutes with -j 2) and its ranking beside the maze's rows.
if [ "$all" = 1 ]; then
  run_suite across_worlds
  "$bench" rank "$out/across_worlds" "$out/paper" "$out/paper_rrt" \
    --labels peacock,rrt,rrtstar,frontier,mbp --out "$out/across_worlds/ranking.md"
fi

# --- The microbenchmarks the paper's Table 1 claims rest on: precomputation and scoring
# against the map size (docs/performance.md), 5 repetitions, as Google Benchmark JSON.
mkdir -p "$out/microbench"
"$root/build/peacock_microbench" --benchmark_filter='^BM_PeacockPrecompute$|^BM_PeacockScoreVsMapSize/' \
  --benchmark_repetitions=5 --benchmark_format=json --benchmark_out_format=json \
  --benchmark_out="$out/microbench/peacock.json" >/dev/null

# --- Every claim re-tested (results/claims.yaml) on what this run made.
cp "$root/results/claims.yaml" "$out/claims.yaml"
"$bench" claims "$out/claims.yaml" --out "$out/claims.md"
echo "claims: $out/claims.md"
