// Peacock planner microbenchmarks: bunch precomputation (paper: ~1 ms on an i5-9600K), one
// Algorithm 1 scoring cycle on a realistic maze map, and scoring cost versus map size (the
// paper's O(log N) claim for octree search).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "bench/sim/plan_snapshot.hpp"
#include "bench/sim/planner_context.hpp"
#include "env/map/occupancy_map.hpp"
#include "env/scenario/scenario.hpp"
#include "env/trajectory/min_snap.hpp"
#include "planners/peacock/peacock_bunch.hpp"
#include "planners/peacock/peacock_params.hpp"
#include "planners/peacock/peacock_planner.hpp"
#include "planners/peacock/peacock_scorer.hpp"

namespace peacock::planners {
namespace {

constexpr double kVehicleRadius = 0.35;  // PlannerContext default

void setCounters(benchmark::State& state, const ScoreResult& r) {
  state.counters["lookups"] = static_cast<double>(r.lookups);
  state.counters["cell_queries"] = static_cast<double>(r.cell_queries);
  state.counters["points"] = static_cast<double>(r.points);
  state.counters["max_score"] = r.max_score;
}

// The whole bunch at Table 2 settings: 2 x 81 first steps + 567 second steps, solved and sampled.
void BM_PeacockPrecompute(benchmark::State& state) {
  const PeacockParams params;
  for (auto _ : state) {
    const PeacockBunch bunch(params, 0.5);
    benchmark::DoNotOptimize(bunch.pointCount());
  }
  state.counters["trajectories"] = 2 * 81 + 81 * 7;
}
BENCHMARK(BM_PeacockPrecompute)->Unit(benchmark::kMicrosecond);

// One minimum-snap boundary solve with a prefactored solver (the bunch's inner step).
void BM_MinSnapSolve(benchmark::State& state) {
  const env::MinSnapBoundarySolver solver(1.0);
  env::BoundaryState from, to;
  from.velocity = Eigen::Vector3d(5, 0, 0);
  to.position = Eigen::Vector3d(4, 2, 1);
  to.velocity = Eigen::Vector3d(4, 3, 0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(from);
    benchmark::DoNotOptimize(solver.solve(from, to));
  }
}
BENCHMARK(BM_MinSnapSolve);

// One real planning cycle: the stored snapshot of the default dynamic maze episode at 60 s
// (bench/data/maze_t60, made by scripts/make_bench_assets.sh), replayed through the planner
// with the maze scenario's context. Cruise bunch, the map as the planner saw it then.
void BM_PeacockScoreCycle(benchmark::State& state) {
  const bench::LoadedPlanSnapshot snap =
      bench::loadPlanSnapshot(PEACOCK_SOURCE_DIR "/bench/data/maze_t60/snapshot.yaml");
  const env::Scenario maze = env::loadScenario(PEACOCK_SOURCE_DIR "/env/scenarios/paper_maze.yaml");
  PeacockPlanner planner{PeacockParams{}};  // paper settings plus our default additions
  planner.setup(bench::plannerContext(maze, 0));
  const PlanRequest request{snap.snapshot.state, snap.map, snap.snapshot.time_s,
                            snap.snapshot.has_reference ? &snap.snapshot.reference : nullptr};
  PlanResult result;
  for (auto _ : state) {
    result = planner.plan(request);
    benchmark::DoNotOptimize(result.trajectory);
  }
  if (result.status != PlanStatus::ok) state.SkipWithError("the stored cycle did not plan a move");
  setCounters(state, planner.lastScore());
  state.counters["infeasible"] = static_cast<double>(planner.lastScore().infeasible);
  state.counters["map_nodes"] = static_cast<double>(snap.map.nodeCount());
}
BENCHMARK(BM_PeacockScoreCycle)->Unit(benchmark::kMicrosecond);

// Synthetic maps of growing extent at a fixed density: seeded random scans (48 free rays of
// 3 m each, one scan per 64 m^3) in a 10 m slab of side `side` m around the vehicle. Free
// space only, so no candidate is cut short and every size evaluates the same points: the
// cycle cost then isolates the octree search cost as N grows.
const env::OccupancyMap& syntheticMap(int side) {
  static std::map<int, std::unique_ptr<env::OccupancyMap>> cache;
  auto& slot = cache[side];
  if (!slot) {
    env::MapParams p;
    p.max_range = 3.0;
    slot = std::make_unique<env::OccupancyMap>(p);
    std::mt19937_64 rng(20240601u + static_cast<unsigned>(side));
    std::uniform_real_distribution<double> xy(-0.5 * side, 0.5 * side), z(-1.0, 9.0),
        unit(-1.0, 1.0);
    auto direction = [&] {
      Eigen::Vector3d d;
      do d = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      while (d.squaredNorm() > 1.0 || d.squaredNorm() < 1e-6);
      return d.normalized();
    };
    const auto scans = static_cast<long>(std::ceil(double(side) * side * 10.0 / 64.0));
    env::ScanFrame frame;
    for (long s = 0; s < scans; ++s) {
      frame.origin = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
      frame.hits.clear();
      frame.free_ray_ends.clear();
      for (int k = 0; k < 48; ++k) frame.free_ray_ends.push_back(frame.origin + 10.0 * direction());
      slot->insert(frame);
    }
  }
  return *slot;
}

void BM_PeacockScoreVsMapSize(benchmark::State& state) {
  const env::OccupancyMap& map = syntheticMap(static_cast<int>(state.range(0)));
  // Algorithm 1 as printed (Table 2 settings, safety ball on): the additions that block on
  // unknown space would cut candidates short on this sparse map, and how many points each
  // size scores would then swamp the search cost the benchmark is after.
  const PeacockParams params = literalAlgorithm1Params();
  const PeacockBunch bunch(params, 0.5);
  PeacockScorer scorer(params, kVehicleRadius, {});
  const Eigen::Vector3d position(0.0, 0.0, 4.0);
  ScoreResult r;
  for (auto _ : state) {
    r = scorer.score(bunch, BunchStart::cruise, map, position, 0.0);
    benchmark::DoNotOptimize(r.best_row);
  }
  setCounters(state, r);
  state.counters["map_nodes"] = static_cast<double>(map.nodeCount());
  state.SetComplexityN(static_cast<benchmark::IterationCount>(map.nodeCount()));
}
BENCHMARK(BM_PeacockScoreVsMapSize)
    ->Arg(4)
    ->Arg(13)
    ->Arg(42)
    ->Arg(135)
    ->Arg(430)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oLogN);

}  // namespace
}  // namespace peacock::planners
