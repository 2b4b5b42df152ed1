// OctoMap insertion cost per depth frame on the paper's maze (discretized insertion), with the
// known-volume bookkeeping on: OccupancyMap::insert() beside OctoMap's own insertion.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <vector>

#include "env/depth_camera.hpp"
#include "env/embree_scene.hpp"
#include "env/occupancy_map.hpp"
#include "env/world_loader.hpp"

namespace peacock::env {
namespace {

// The 40 frames of the maze's first corridor flight (as in the stride fidelity test).
std::vector<ScanFrame> corridorFrames(int stride) {
  const EmbreeScene scene(loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world"));
  DepthCameraParams params;
  params.pixel_stride = stride;
  DepthCamera camera(params, scene);
  std::vector<ScanFrame> frames;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d position(-37.5 + 0.8 * i, -37.5 + 1.5 * std::sin(0.5 * i), 2.0);
    const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(0.6 * std::sin(0.35 * i), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    frames.push_back(camera.capture(position, rotation).scan);
  }
  return frames;
}

// Which insertion a benchmark times: OccupancyMap::insert() or OctoMap's own
// (insertWithOctomap, what insert() was before issue 12), on the same frames.
enum class Insertion { batched, octomap };

// A fresh map that keeps its known volume in the maze's bounds, as the episode loop's does.
std::unique_ptr<OccupancyMap> trackedMap() {
  auto map = std::make_unique<OccupancyMap>(MapParams{});
  map->trackKnownVolume(Aabb{{-45, -45, 0}, {45, 45, 8}});
  return map;
}

// Inserts the flight's frames in order; the map is rebuilt (untimed) after each flight.
void insertBench(benchmark::State& state, int stride, Insertion insertion) {
  const std::vector<ScanFrame> frames = corridorFrames(stride);
  auto map = trackedMap();
  std::size_t i = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    if (i % frames.size() == 0 && i > 0) {
      state.PauseTiming();
      map = trackedMap();
      state.ResumeTiming();
    }
    const ScanFrame& frame = frames[i++ % frames.size()];
    if (insertion == Insertion::batched) {
      map->insert(frame);
    } else {
      map->insertWithOctomap(frame);
    }
    points += frame.hits.size() + frame.free_ray_ends.size();
  }
  benchmark::DoNotOptimize(map->trackedKnownVolume());
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
}

void BM_MapInsertFullResolution(benchmark::State& state) {
  insertBench(state, 1, Insertion::batched);
}
void BM_MapInsertFullResolutionOctomap(benchmark::State& state) {
  insertBench(state, 1, Insertion::octomap);
}
void BM_MapInsertDefaultStride(benchmark::State& state) {
  insertBench(state, DepthCameraParams{}.pixel_stride, Insertion::batched);
}
void BM_MapInsertDefaultStrideOctomap(benchmark::State& state) {
  insertBench(state, DepthCameraParams{}.pixel_stride, Insertion::octomap);
}
BENCHMARK(BM_MapInsertFullResolution)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapInsertFullResolutionOctomap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapInsertDefaultStride)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapInsertDefaultStrideOctomap)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace peacock::env
