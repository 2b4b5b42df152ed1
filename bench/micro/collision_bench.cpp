// Cost of one vehicle-sphere collision query (called every 500 Hz physics step) and of the
// true-free-volume computation, on the paper's maze.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "env/core/aabb.hpp"
#include "env/world/collision_checker.hpp"
#include "env/world/free_volume.hpp"
#include "env/world/world_loader.hpp"

namespace peacock::env {
namespace {

const World& maze() {
  static const World world = loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world");
  return world;
}

// A fixed lattice of query centres over the maze's flight volume (deterministic).
std::vector<Eigen::Vector3d> queryPoints() {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j)
      points.emplace_back(-44.0 + 2.77 * i, -44.0 + 2.77 * j, 0.5 + 0.23 * ((i + j) % 32));
  return points;
}

// Mixed hits and misses, vehicle radius 0.35 m.
void BM_CollisionSphereQuery(benchmark::State& state) {
  const CollisionChecker checker(maze());
  const std::vector<Eigen::Vector3d> points = queryPoints();
  std::size_t i = 0;
  std::size_t hits = 0;
  for (auto _ : state) {
    const auto hit = checker.sphereCollides(points[i++ % points.size()], 0.35);
    hits += hit.has_value() ? 1 : 0;
    benchmark::DoNotOptimize(hit);
  }
  state.counters["hit_fraction"] =
      benchmark::Counter(static_cast<double>(hits) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_CollisionSphereQuery);

// The common case in flight: a point in a corridor, clear of everything.
void BM_CollisionSphereQueryClear(benchmark::State& state) {
  const CollisionChecker checker(maze());
  const Eigen::Vector3d corridor(-37.5, -37.5, 2.0);
  for (auto _ : state) benchmark::DoNotOptimize(checker.sphereCollides(corridor, 0.35));
}
BENCHMARK(BM_CollisionSphereQueryClear);

void BM_DistanceToNearest(benchmark::State& state) {
  const CollisionChecker checker(maze());
  const std::vector<Eigen::Vector3d> points = queryPoints();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(checker.distanceToNearest(points[i++ % points.size()], 0.35));
}
BENCHMARK(BM_DistanceToNearest);

// 90 x 90 x 8 m at 0.5 m cells: 518,400 centre tests, once per episode.
void BM_TrueFreeVolumeMaze(benchmark::State& state) {
  Aabb bounds;
  bounds.min = Eigen::Vector3d(-45, -45, 0);
  bounds.max = Eigen::Vector3d(45, 45, 8);
  for (auto _ : state) benchmark::DoNotOptimize(trueFreeVolume(maze(), bounds, 0.5));
}
BENCHMARK(BM_TrueFreeVolumeMaze)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace peacock::env
