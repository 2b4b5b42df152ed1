#pragma once

// The camera benchmarks' loops, shared by the maze (camera_bench.cpp) and the mesh tunnel
// (mesh_world_bench.cpp) so their figures are measured the same way.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "env/core/aabb.hpp"
#include "env/map/occupancy_map.hpp"
#include "env/sensors/depth_camera.hpp"
#include "env/sensors/embree_scene.hpp"

namespace peacock::env {

/// The i-th of 40 poses along a corridor that starts at `start` (x, y) at z = 2 and runs +x,
/// weaving 1.5 m sideways and turning up to 0.6 rad (as in the stride fidelity test).
inline void corridorPose(const Eigen::Vector2d& start, int i, Eigen::Vector3d& position,
                         Eigen::Matrix3d& rotation) {
  position = Eigen::Vector3d(start.x() + 0.8 * i, start.y() + 1.5 * std::sin(0.5 * i), 2.0);
  rotation =
      Eigen::AngleAxisd(0.6 * std::sin(0.35 * i), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

/// Casts one frame per iteration at the corridor poses; reports rays_per_s.
inline void cameraCastLoop(benchmark::State& state, const EmbreeScene& scene, int stride,
                           const Eigen::Vector2d& start) {
  DepthCameraParams params;
  params.pixel_stride = stride;
  DepthCamera camera(params, scene);
  DepthFrame frame;
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
  int i = 0;
  for (auto _ : state) {
    corridorPose(start, i++ % 40, position, rotation);
    camera.capture(position, rotation, frame);
    benchmark::DoNotOptimize(frame.depth.data());
  }
  const double rays =
      static_cast<double>(state.iterations()) * params.imageWidth() * params.imageHeight();
  state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
}

/// One frame of the episode loop per iteration: cast at the default stride, insert into the
/// map and update its known volume in `bounds`. The map is rebuilt (untimed) every 40 frames,
/// so this is the mean over one corridor flight. octomap: with OctoMap's own insertion (what
/// insert() was before issue 12), for the ratio.
inline void framePipelineLoop(benchmark::State& state, const EmbreeScene& scene, const Aabb& bounds,
                              const Eigen::Vector2d& start, bool octomap) {
  DepthCamera camera(DepthCameraParams{}, scene);
  DepthFrame frame;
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
    corridorPose(start, i++ % 40, position, rotation);
    camera.capture(position, rotation, frame);
    if (octomap) {
      map->insertWithOctomap(frame.scan);
    } else {
      map->insert(frame.scan);
    }
    benchmark::DoNotOptimize(map->trackedKnownVolume());
  }
}

}  // namespace peacock::env
