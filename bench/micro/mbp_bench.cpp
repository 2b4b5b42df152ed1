// MBP baseline and LiDAR microbenchmarks: one whole MBP planning cycle on the stored maze map
// that BM_PeacockScoreCycle replays (ratios side by side in one run), and the LiDAR's ray cast
// and cast-plus-insertion throughput on the maze.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>

#include "bench/sim/plan_snapshot.hpp"
#include "bench/sim/planner_context.hpp"
#include "env/map/occupancy_map.hpp"
#include "env/scenario/scenario.hpp"
#include "env/sensors/embree_scene.hpp"
#include "env/sensors/lidar.hpp"
#include "env/world/world_loader.hpp"
#include "planners/mbp/mbp_planner.hpp"

namespace peacock::planners {
namespace {

const bench::LoadedPlanSnapshot& mazeSnapshot() {
  static const bench::LoadedPlanSnapshot snap =
      bench::loadPlanSnapshot(PEACOCK_SOURCE_DIR "/bench/data/maze_t60/snapshot.yaml");
  return snap;
}

PlannerContext mazeContext(const char* scenario) {
  return bench::plannerContext(env::loadScenario(std::string(PEACOCK_SOURCE_DIR) + scenario), 0);
}

// A first cycle from the stored state (setup() included), default parameters: grow the tree,
// value every vertex, filter by braking, cut the first 10 m.
void cycle(benchmark::State& state, const PlannerContext& context) {
  const bench::LoadedPlanSnapshot& snap = mazeSnapshot();
  MbpPlanner planner{MbpParams{}};
  const PlanRequest request{snap.snapshot.state, snap.map, snap.snapshot.time_s,
                            snap.snapshot.has_reference ? &snap.snapshot.reference : nullptr};
  PlanResult result;
  for (auto _ : state) {
    planner.setup(context);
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

// The camera maze (the snapshot's own scenario): gain rays of the 60 x 45 deg camera.
void BM_MbpCycle(benchmark::State& state) {
  static const PlannerContext context = mazeContext("/env/scenarios/paper_maze.yaml");
  cycle(state, context);
}
BENCHMARK(BM_MbpCycle)->Unit(benchmark::kMicrosecond);

// The same stored map with paper_maze_mbp's context: 360 deg LiDAR gain rays, 20 m, 2.5 m/s.
void BM_MbpCycleLidarGain(benchmark::State& state) {
  static const PlannerContext context = mazeContext("/env/scenarios/paper_maze_mbp.yaml");
  cycle(state, context);
}
BENCHMARK(BM_MbpCycleLidarGain)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace peacock::planners

namespace peacock::env {
namespace {

const EmbreeScene& mazeScene() {
  static const EmbreeScene scene(loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world"));
  return scene;
}

// The i-th of 40 poses along the maze's first corridor (as camera_bench.cpp).
void corridorPose(int i, Eigen::Vector3d& position, Eigen::Matrix3d& rotation) {
  position = Eigen::Vector3d(-37.5 + 0.8 * i, -37.5 + 1.5 * std::sin(0.5 * i), 2.0);
  rotation =
      Eigen::AngleAxisd(0.6 * std::sin(0.35 * i), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Arg: azimuth step in hundredths of a degree (20 = the VLP-16's 0.2 deg, 40 = paper_maze_mbp).
void BM_LidarCast(benchmark::State& state) {
  LidarParams params;
  params.azimuth_step_deg = static_cast<double>(state.range(0)) / 100.0;
  const Lidar lidar(params, mazeScene());
  ScanFrame frame;
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
  int i = 0;
  for (auto _ : state) {
    corridorPose(i++ % 40, position, rotation);
    lidar.capture(position, rotation, frame);
    benchmark::DoNotOptimize(frame.hits.data());
  }
  const double rays = static_cast<double>(state.iterations()) * params.rayCount();
  state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
  state.counters["rays"] = params.rayCount();
}
BENCHMARK(BM_LidarCast)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

// Cast plus OctoMap insertion at 20 m, a fresh map per 40-pose pass (what an episode frame costs).
void BM_LidarFramePipeline(benchmark::State& state) {
  LidarParams params;
  params.azimuth_step_deg = static_cast<double>(state.range(0)) / 100.0;
  const Lidar lidar(params, mazeScene());
  MapParams map_params;
  map_params.max_range = 20.0;
  auto map = std::make_unique<OccupancyMap>(map_params);
  ScanFrame frame;
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
  int i = 0;
  for (auto _ : state) {
    if (i % 40 == 0) {
      state.PauseTiming();
      map = std::make_unique<OccupancyMap>(map_params);
      state.ResumeTiming();
    }
    corridorPose(i++ % 40, position, rotation);
    lidar.capture(position, rotation, frame);
    map->insert(frame);
  }
  state.counters["rays"] = params.rayCount();
}
BENCHMARK(BM_LidarFramePipeline)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace peacock::env
