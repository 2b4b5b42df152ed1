// OctoMap insertion cost per depth frame on the paper's maze (discretized insertion), with the
// known-volume bookkeeping on: OccupancyMap::insert() beside OctoMap's own insertion.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <vector>

#include <octomap/OcTree.h>

#include <sstream>

#include "env/map/occupancy_map.hpp"
#include "env/sensors/depth_camera.hpp"
#include "env/sensors/embree_scene.hpp"
#include "env/world/world_loader.hpp"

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

// Issue 12's other candidate, measured rather than assumed: OctoMap's own key sets, then
// updateNode(..., lazy_eval = true) per key and, per frame, updateInnerOccupancy() and prune()
// (lazy updates neither prune nor set inner values). No known-volume tracking, so it is timed
// without the new-voxel searches the other Octomap benchmarks pay for. Counter same_tree: 1 when
// the tree after the flight serializes to the same bytes as insertWithOctomap()'s.
void BM_MapInsertDefaultStrideLazyOctomap(benchmark::State& state) {
  const std::vector<ScanFrame> frames = corridorFrames(DepthCameraParams{}.pixel_stride);
  const MapParams p;
  const auto fresh = [&] {
    auto tree = std::make_unique<octomap::OcTree>(p.resolution);
    tree->setProbHit(p.prob_hit);
    tree->setProbMiss(p.prob_miss);
    tree->setClampingThresMin(p.clamping_min);
    tree->setClampingThresMax(p.clamping_max);
    tree->setOccupancyThres(p.occupancy_threshold);
    return tree;
  };
  const auto toPoint = [](const Eigen::Vector3d& v) {
    return octomap::point3d(static_cast<float>(v.x()), static_cast<float>(v.y()),
                            static_cast<float>(v.z()));
  };
  auto tree = fresh();
  octomap::Pointcloud cloud;
  std::size_t i = 0;
  for (auto _ : state) {
    if (i % frames.size() == 0 && i > 0) {
      state.PauseTiming();
      tree = fresh();
      state.ResumeTiming();
    }
    const ScanFrame& frame = frames[i++ % frames.size()];
    cloud.clear();
    for (const auto& q : frame.hits) cloud.push_back(toPoint(q));
    for (const auto& q : frame.free_ray_ends) cloud.push_back(toPoint(q));
    octomap::KeySet free_cells;
    octomap::KeySet occupied_cells;
    tree->computeDiscreteUpdate(cloud, toPoint(frame.origin), free_cells, occupied_cells,
                                p.max_range);
    for (const auto& key : free_cells) tree->updateNode(key, false, true);
    for (const auto& key : occupied_cells) tree->updateNode(key, true, true);
    tree->updateInnerOccupancy();
    tree->prune();
  }
  // The same frames, as many as the last (partial) flight had, the reference way.
  OccupancyMap reference{p};
  const std::size_t last = (i - 1) % frames.size() + 1;
  for (std::size_t f = 0; f < last; ++f) reference.insertWithOctomap(frames[f]);
  std::stringstream bytes;
  tree->write(bytes);
  state.counters["same_tree"] = bytes.str() == reference.serialized() ? 1.0 : 0.0;
}
BENCHMARK(BM_MapInsertDefaultStrideLazyOctomap)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace peacock::env
