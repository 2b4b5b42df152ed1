// The paper's Table 1 (octree search O(log N)), measured so that the octree actually holds
// more levels of nodes: the same world extent mapped at halving resolutions (each halving
// multiplies the leaf count by up to 8), and the same Peacock bunch scored on each.
// BM_PeacockScoreVsMapSize (peacock_bench.cpp) grows the extent at a fixed resolution instead.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "env/map/occupancy_map.hpp"
#include "planners/peacock/peacock_bunch.hpp"
#include "planners/peacock/peacock_params.hpp"
#include "planners/peacock/peacock_scorer.hpp"

namespace peacock::planners {
namespace {

constexpr double kExtent = 32.0;  // m, side of the mapped slab (10 m tall)

// Seeded random free scans (48 rays of 3 m, one scan per 16 m^3) of the same slab, inserted at
// the given resolution: the same space, finer cells. Cached per resolution.
const env::OccupancyMap& mapAt(double resolution) {
  static std::map<double, std::unique_ptr<env::OccupancyMap>> cache;
  auto& slot = cache[resolution];
  if (!slot) {
    env::MapParams p;
    p.resolution = resolution;
    p.max_range = 3.0;
    slot = std::make_unique<env::OccupancyMap>(p);
    std::mt19937_64 rng(20240602u);
    std::uniform_real_distribution<double> xy(-0.5 * kExtent, 0.5 * kExtent), z(-1.0, 9.0),
        unit(-1.0, 1.0);
    auto direction = [&] {
      Eigen::Vector3d d;
      do d = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      while (d.squaredNorm() > 1.0 || d.squaredNorm() < 1e-6);
      return d.normalized();
    };
    const auto scans = static_cast<long>(std::ceil(kExtent * kExtent * 10.0 / 16.0));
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

// Argument: k, the resolution is 2 / 2^k m (2, 1, 0.5, 0.25, 0.125 m).
void BM_PeacockScoreVsTreeDepth(benchmark::State& state) {
  const double resolution = 2.0 / std::pow(2.0, static_cast<double>(state.range(0)));
  const env::OccupancyMap& map = mapAt(resolution);
  // Algorithm 1 as printed, the map's own leaves queried (search depth 16) and no safety ball,
  // so every resolution scores the same points with one query each: the cost per query is what
  // changes with the tree.
  PeacockParams params = literalAlgorithm1Params();
  params.search_depth = 16;
  params.safety_check = false;
  const PeacockBunch bunch(params, 0.5);  // the same sample points at every resolution
  PeacockScorer scorer(params, 0.35, {});
  const Eigen::Vector3d position(0.0, 0.0, 4.0);
  ScoreResult r;
  for (auto _ : state) {
    r = scorer.score(bunch, BunchStart::cruise, map, position, 0.0);
    benchmark::DoNotOptimize(r.best_row);
  }
  state.counters["lookups"] = static_cast<double>(r.lookups);
  state.counters["points"] = static_cast<double>(r.points);
  state.counters["map_nodes"] = static_cast<double>(map.nodeCount());
  state.counters["resolution_mm"] = resolution * 1000.0;
  state.SetComplexityN(static_cast<benchmark::IterationCount>(map.nodeCount()));
}
BENCHMARK(BM_PeacockScoreVsTreeDepth)
    ->DenseRange(0, 4)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oLogN);

// The octree search alone, without the scorer's per-cell cache (which makes coarser maps need
// fewer queries above): the same 4,096 seeded points in the slab, each looked up once at the
// map's own leaf depth, at each resolution.
void BM_OctreeSearchVsTreeDepth(benchmark::State& state) {
  const double resolution = 2.0 / std::pow(2.0, static_cast<double>(state.range(0)));
  const env::OccupancyMap& map = mapAt(resolution);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> xy(-0.5 * kExtent, 0.5 * kExtent), z(-1.0, 9.0);
  std::vector<Eigen::Vector3d> points(4096);
  for (Eigen::Vector3d& p : points) p = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
  std::size_t known = 0;
  for (auto _ : state) {
    known = 0;
    for (const Eigen::Vector3d& p : points) {
      known += map.state(p, 16) != env::CellState::unknown ? 1 : 0;
    }
    benchmark::DoNotOptimize(known);
  }
  state.counters["known_fraction"] = static_cast<double>(known) / 4096.0;
  state.counters["map_nodes"] = static_cast<double>(map.nodeCount());
  state.counters["resolution_mm"] = resolution * 1000.0;
  state.SetComplexityN(static_cast<benchmark::IterationCount>(map.nodeCount()));
}
BENCHMARK(BM_OctreeSearchVsTreeDepth)
    ->DenseRange(0, 4)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oLogN);

}  // namespace
}  // namespace peacock::planners
