// RRT / RRT* baseline microbenchmarks: one whole NBVP planning cycle on the stored maze map that
// BM_PeacockScoreCycle replays (so the ratio is measured side by side in one run), and tree
// growth cost versus tree size (the paper's Table 1 row for RRT).
#include <benchmark/benchmark.h>

#include <string>

#include "bench/sim/plan_snapshot.hpp"
#include "bench/sim/planner_context.hpp"
#include "env/scenario/scenario.hpp"
#include "planners/common/ompl_space.hpp"
#include "planners/common/vehicle_validity.hpp"
#include "planners/rrt/exploration_tree.hpp"
#include "planners/rrt/rrt_params.hpp"
#include "planners/rrt/rrt_planner.hpp"

namespace peacock::planners {
namespace {

const bench::LoadedPlanSnapshot& mazeSnapshot() {
  static const bench::LoadedPlanSnapshot snap =
      bench::loadPlanSnapshot(PEACOCK_SOURCE_DIR "/bench/data/maze_t60/snapshot.yaml");
  return snap;
}

const PlannerContext& mazeContext() {
  static const PlannerContext context = bench::plannerContext(
      env::loadScenario(PEACOCK_SOURCE_DIR "/env/scenarios/paper_maze.yaml"), 0);
  return context;
}

// One first cycle (setup() included: it only copies the context and builds the frustum), with
// the default parameters: grow to initial_nodes with a positive value, value every vertex,
// smooth the first edge.
void cycle(benchmark::State& state, TreeKind kind) {
  const bench::LoadedPlanSnapshot& snap = mazeSnapshot();
  RrtPlanner planner(RrtParams{}, kind);
  const PlanRequest request{snap.snapshot.state, snap.map, snap.snapshot.time_s,
                            snap.snapshot.has_reference ? &snap.snapshot.reference : nullptr};
  PlanResult result;
  for (auto _ : state) {
    planner.setup(mazeContext());
    result = planner.plan(request);
    benchmark::DoNotOptimize(result.trajectory);
  }
  if (result.status != PlanStatus::ok) {
    state.SkipWithError(("the stored cycle did not plan a move: " + result.message).c_str());
    return;
  }
  for (const auto& [name, value] : result.stats.counters) state.counters[name] = value;
  state.counters["map_lookups"] = static_cast<double>(result.stats.map_lookups);
}

void BM_RrtCycle(benchmark::State& state) { cycle(state, TreeKind::rrt); }
BENCHMARK(BM_RrtCycle)->Unit(benchmark::kMicrosecond);

void BM_RrtStarCycle(benchmark::State& state) { cycle(state, TreeKind::rrtstar); }
BENCHMARK(BM_RrtStarCycle)->Unit(benchmark::kMicrosecond);

// Growth alone (no gains): OMPL's RRT loop on the stored maze map from the snapshot's position,
// to N vertices. Nearest neighbours are NearestNeighborsLinear (deterministic, O(N) per query),
// so O(N^2) is what this code should show; the paper's O(N log N) assumes a k-d tree.
void growVsNodes(benchmark::State& state) {
  const bench::LoadedPlanSnapshot& snap = mazeSnapshot();
  common::VehicleValidity validity(mazeContext(), {});
  validity.treatAsFreeAround(snap.snapshot.state.position);
  const auto nodes = static_cast<std::size_t>(state.range(0));
  std::size_t grown = 0;
  for (auto _ : state) {
    const auto si = common::makeSpaceInformation(mazeContext(), validity, snap.map, 1);
    ExplorationTree tree(TreeKind::rrt, si, RrtParams{}.extension_range, 1.1);
    tree.start(snap.snapshot.state.position);
    tree.grow(nodes, 100 * nodes);
    grown = tree.size();
  }
  if (grown != nodes) state.SkipWithError("the tree did not reach its size");
  state.counters["nodes"] = static_cast<double>(grown);
  state.SetComplexityN(static_cast<benchmark::IterationCount>(nodes));
}

void BM_RrtGrowVsNodes(benchmark::State& state) { growVsNodes(state); }
BENCHMARK(BM_RrtGrowVsNodes)
    ->RangeMultiplier(4)
    ->Range(64, 4096)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oNLogN);

// The same runs fitted to N^2 (the linear nearest-neighbour search), for the README's RMS
// comparison.
void BM_RrtGrowVsNodesSquared(benchmark::State& state) { growVsNodes(state); }
BENCHMARK(BM_RrtGrowVsNodesSquared)
    ->RangeMultiplier(4)
    ->Range(64, 4096)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oNSquared);

}  // namespace
}  // namespace peacock::planners
