#!/usr/bin/env bash
# Regenerates the stored benchmark inputs in bench/data/ from a maze episode (nothing is
# downloaded): maze_t60/ is the first Peacock planning cycle at or after 60 s of the default
# dynamic maze episode, read by BM_PeacockScoreCycle. Rerun after changing Peacock or the
# simulation if the benchmark should follow; the recorded hash keeps a stale pair of files from
# loading. Usage: scripts/make_bench_assets.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/peacock-bench" run --scenario "$root/env/scenarios/paper_maze.yaml" --planner peacock \
  --mode dynamic --seed 0 --snapshot-at 60 --out "$tmp/episode" >"$tmp/log"
mkdir -p "$root/bench/data/maze_t60"
cp "$tmp/episode/snapshot.ot" "$tmp/episode/snapshot.yaml" "$root/bench/data/maze_t60/"
echo "wrote $root/bench/data/maze_t60/ ($(du -k "$root/bench/data/maze_t60/snapshot.ot" | cut -f1) KB map)"
