// Frontier baseline microbenchmarks on the stored maze cycle
// (bench/data/maze_t60, the state BM_PeacockScoreCycle replays): frontier
// detection and clustering alone (a full pass over the map bounds; no
// incremental variant exists: docs/planners/frontier.md says why), and one
// whole planning cycle from a fresh planner (detection, every cluster's
// viewpoints, OMPL paths, smoothing), the cost of a replan with nothing cached.
#include <benchmark/benchmark.h>

#include "bench/sim/plan_snapshot.hpp"
#include "bench/sim/planner_context.hpp"
#include "env/scenario/scenario.hpp"
#include "planners/frontier/frontier_clusters.hpp"
#include "planners/frontier/frontier_grid.hpp"
#include "planners/frontier/frontier_params.hpp"
#include "planners/frontier/frontier_planner.hpp"

namespace peacock::planners {
namespace {

struct MazeCycle {
  bench::LoadedPlanSnapshot snap =
      bench::loadPlanSnapshot(PEACOCK_SOURCE_DIR "/bench/data/maze_t60/snapshot.yaml");
  env::Scenario maze = env::loadScenario(PEACOCK_SOURCE_DIR "/env/scenarios/paper_maze.yaml");
  PlannerContext context = bench::plannerContext(maze, 0);
};

void BM_FrontierDetect(benchmark::State& state) {
  const MazeCycle maze;
  const FrontierParams params;
  FrontierGrid grid(maze.context.map_bounds, maze.context.flight_volume,
                    maze.context.map_resolution);
  std::size_t clusters = 0;
  for (auto _ : state) {
    grid.update(maze.snap.map);
    clusters =
        clusterFrontiers(grid, params.cluster_min_cells, params.cluster_split_distance).size();
    benchmark::DoNotOptimize(clusters);
  }
  state.counters["frontier_cells"] = static_cast<double>(grid.frontierCells().size());
  state.counters["clusters"] = static_cast<double>(clusters);
  state.counters["leaves"] = static_cast<double>(grid.leavesRead());
  state.counters["grid_cells"] = static_cast<double>(grid.cellCount());
}
BENCHMARK(BM_FrontierDetect)->Unit(benchmark::kMicrosecond);

// The snapshot's map and position, but at rest: the stored state (Peacock at 5 m/s over
// w105, heading into unknown space) leaves no smooth stop in known free space, so from it the
// planner rightly plans no move (it holds); from rest it does the whole replan.
void BM_FrontierCycle(benchmark::State& state) {
  const MazeCycle maze;
  env::VehicleState at_rest = maze.snap.snapshot.state;
  at_rest.velocity.setZero();
  at_rest.acceleration.setZero();
  const PlanRequest request{at_rest, maze.snap.map, maze.snap.snapshot.time_s, nullptr};
  PlanResult result;
  for (auto _ : state) {
    FrontierPlanner planner{FrontierParams{}};
    planner.setup(maze.context);
    result = planner.plan(request);
    benchmark::DoNotOptimize(result.trajectory);
  }
  if (result.status != PlanStatus::ok) {
    state.SkipWithError(("the stored cycle did not plan a move: " + result.message).c_str());
  }
  for (const auto& [name, value] : result.stats.counters) state.counters[name] = value;
  state.counters["map_lookups"] = static_cast<double>(result.stats.map_lookups);
}
BENCHMARK(BM_FrontierCycle)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace peacock::planners
