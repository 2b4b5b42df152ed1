// Depth-camera ray-casting throughput on the paper's maze (Embree, one core).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "env/depth_camera.hpp"
#include "env/embree_scene.hpp"
#include "env/occupancy_map.hpp"
#include "env/world_loader.hpp"

namespace peacock::env {
namespace {

const EmbreeScene& mazeScene() {
  static const EmbreeScene scene(loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world"));
  return scene;
}

// The i-th of 40 poses along the maze's first corridor (as in the stride fidelity test).
void corridorPose(int i, Eigen::Vector3d& position, Eigen::Matrix3d& rotation) {
  position = Eigen::Vector3d(-37.5 + 0.8 * i, -37.5 + 1.5 * std::sin(0.5 * i), 2.0);
  rotation =
      Eigen::AngleAxisd(0.6 * std::sin(0.35 * i), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

void castBench(benchmark::State& state, int stride) {
  DepthCameraParams params;
  params.pixel_stride = stride;
  DepthCamera camera(params, mazeScene());
  DepthFrame frame;
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
  int i = 0;
  for (auto _ : state) {
    corridorPose(i++ % 40, position, rotation);
    camera.capture(position, rotation, frame);
    benchmark::DoNotOptimize(frame.depth.data());
  }
  const double rays =
      static_cast<double>(state.iterations()) * params.imageWidth() * params.imageHeight();
  state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
}

void BM_CameraCastFullResolution(benchmark::State& state) { castBench(state, 1); }
void BM_CameraCastDefaultStride(benchmark::State& state) {
  castBench(state, DepthCameraParams{}.pixel_stride);
}
BENCHMARK(BM_CameraCastFullResolution)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CameraCastDefaultStride)->Unit(benchmark::kMillisecond);

// One frame of the episode loop: cast at the default stride, insert into the map and update
// its known volume in the maze's bounds. The map is rebuilt (untimed) every 40 frames, so this
// is the mean over one corridor flight. octomap: with OctoMap's own insertion (what insert()
// was before issue 12), for the ratio.
void framePipeline(benchmark::State& state, bool octomap) {
  DepthCamera camera(DepthCameraParams{}, mazeScene());
  DepthFrame frame;
  const Aabb bounds{{-45, -45, 0}, {45, 45, 8}};
  auto map = std::make_unique<OccupancyMap>(MapParams{});
  map->trackKnownVolume(bounds);
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
  int i = 0;
  for (auto _ : state) {
    if (i % 40 == 0 && i > 0) {
      state.PauseTiming();
      map = std::make_unique<OccupancyMap>(MapParams{});
      map->trackKnownVolume(bounds);
      state.ResumeTiming();
    }
    corridorPose(i++ % 40, position, rotation);
    camera.capture(position, rotation, frame);
    if (octomap) {
      map->insertWithOctomap(frame.scan);
    } else {
      map->insert(frame.scan);
    }
    benchmark::DoNotOptimize(map->trackedKnownVolume());
  }
}
void BM_FramePipelineDefault(benchmark::State& state) { framePipeline(state, false); }
void BM_FramePipelineDefaultOctomap(benchmark::State& state) { framePipeline(state, true); }
BENCHMARK(BM_FramePipelineDefault)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FramePipelineDefaultOctomap)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace peacock::env
