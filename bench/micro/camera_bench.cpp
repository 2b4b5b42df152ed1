// Depth-camera ray-casting throughput on the paper's maze (Embree, one core).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "bench/micro/camera_frame_loop.hpp"
#include "env/map/occupancy_map.hpp"
#include "env/sensors/depth_camera.hpp"
#include "env/sensors/embree_scene.hpp"
#include "env/world/world_loader.hpp"

namespace peacock::env {
namespace {

const EmbreeScene& mazeScene() {
  static const EmbreeScene scene(loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world"));
  return scene;
}

// The maze's first corridor.
const Eigen::Vector2d kCorridorStart(-37.5, -37.5);

void castBench(benchmark::State& state, int stride) {
  cameraCastLoop(state, mazeScene(), stride, kCorridorStart);
}

void BM_CameraCastFullResolution(benchmark::State& state) { castBench(state, 1); }
void BM_CameraCastDefaultStride(benchmark::State& state) {
  castBench(state, DepthCameraParams{}.pixel_stride);
}
BENCHMARK(BM_CameraCastFullResolution)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CameraCastDefaultStride)->Unit(benchmark::kMillisecond);

void framePipeline(benchmark::State& state, bool octomap) {
  framePipelineLoop(state, mazeScene(), Aabb{{-45, -45, 0}, {45, 45, 8}}, kCorridorStart, octomap);
}
void BM_FramePipelineDefault(benchmark::State& state) { framePipeline(state, false); }
void BM_FramePipelineDefaultOctomap(benchmark::State& state) { framePipeline(state, true); }
BENCHMARK(BM_FramePipelineDefault)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FramePipelineDefaultOctomap)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace peacock::env
