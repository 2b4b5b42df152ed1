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

#include "env/depth_camera.hpp"
#include "env/embree_scene.hpp"
#include "env/occupancy_map.hpp"
#include "env/world_loader.hpp"
#include "planners/min_snap.hpp"
#include "planners/peacock/peacock_bunch.hpp"
#include "planners/peacock/peacock_params.hpp"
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
  const MinSnapBoundarySolver solver(1.0);
  BoundaryState from, to;
  from.velocity = Eigen::Vector3d(5, 0, 0);
  to.position = Eigen::Vector3d(4, 2, 1);
  to.velocity = Eigen::Vector3d(4, 3, 0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(from);
    benchmark::DoNotOptimize(solver.solve(from, to));
  }
}
BENCHMARK(BM_MinSnapSolve);

// Realistic map: the paper maze seen by the depth camera (default stride) along 40 frames of the
// first corridor (the same deterministic flight as the occupancy-map benchmark).
struct MazeMap {
  env::OccupancyMap map{env::MapParams{}};
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

const MazeMap& mazeMap() {
  static const std::unique_ptr<MazeMap> maze = [] {
    auto m = std::make_unique<MazeMap>();
    const env::EmbreeScene scene(
        env::loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world"));
    env::DepthCamera camera(env::DepthCameraParams{}, scene);
    for (int i = 0; i < 40; ++i) {
      m->position = Eigen::Vector3d(-37.5 + 0.8 * i, -37.5 + 1.5 * std::sin(0.5 * i), 2.0);
      m->yaw = 0.6 * std::sin(0.35 * i);
      const Eigen::Matrix3d rotation =
          Eigen::AngleAxisd(m->yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      m->map.insert(camera.capture(m->position, rotation).scan);
    }
    return m;
  }();
  return *maze;
}

void BM_PeacockScoreCycle(benchmark::State& state) {
  const MazeMap& maze = mazeMap();
  const PeacockParams params;  // paper settings: depth 15, safety ball on
  const PeacockBunch bunch(params, 0.5);
  PeacockScorer scorer(params, kVehicleRadius, {});
  ScoreResult r;
  for (auto _ : state) {
    r = scorer.score(bunch, BunchStart::cruise, maze.map, maze.position, maze.yaw);
    benchmark::DoNotOptimize(r.best_row);
  }
  setCounters(state, r);
  state.counters["map_nodes"] = static_cast<double>(maze.map.nodeCount());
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
  const PeacockParams params;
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
