#include "env/map/occupancy_map.hpp"

#include <gtest/gtest.h>

#include <octomap/OcTree.h>
#include "tests/unique_temp_path.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>

#include "env/core/input_error.hpp"
#include "env/sensors/depth_camera.hpp"
#include "env/sensors/embree_scene.hpp"
#include "env/world/world_loader.hpp"

namespace peacock::env {
namespace {

// Cell centres at 0.5 m resolution lie at odd multiples of 0.25 m; putting the origin and the
// hits on centres keeps every expected cell away from voxel boundaries.
const Eigen::Vector3d kOrigin(0.25, 0.25, 0.25);

std::string fieldOfError(const MapParams& params) {
  try {
    OccupancyMap map(params);
  } catch (const InputError& error) {
    return error.field();
  }
  return "<no error>";
}

TEST(OccupancyMapParams, DefaultsAreTable2) {
  const MapParams params;
  EXPECT_EQ(params.resolution, 0.5);
  EXPECT_EQ(params.prob_hit, 0.65);
  EXPECT_EQ(params.prob_miss, 0.35);
  EXPECT_EQ(params.max_range, 15.0);
  EXPECT_EQ(params.range_model, RangeModel::euclidean);
  EXPECT_NO_THROW(OccupancyMap{params});
}

TEST(OccupancyMapParams, RejectsBadResolution) {
  MapParams p;
  p.resolution = 0.0;
  EXPECT_EQ(fieldOfError(p), "map.resolution");
  p.resolution = -0.5;
  EXPECT_EQ(fieldOfError(p), "map.resolution");
  p.resolution = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fieldOfError(p), "map.resolution");
  p.resolution = std::numeric_limits<double>::infinity();
  EXPECT_EQ(fieldOfError(p), "map.resolution");
}

TEST(OccupancyMapParams, RejectsHitNotAboveMiss) {
  MapParams p;
  p.prob_hit = 0.35;
  p.prob_miss = 0.35;
  EXPECT_EQ(fieldOfError(p), "map.prob_hit");
  p.prob_hit = 0.3;
  EXPECT_EQ(fieldOfError(p), "map.prob_hit");
}

TEST(OccupancyMapParams, RejectsHitOutsideUnitInterval) {
  MapParams p;
  p.prob_hit = 1.0;
  EXPECT_EQ(fieldOfError(p), "map.prob_hit");
  p.prob_hit = 1.5;
  EXPECT_EQ(fieldOfError(p), "map.prob_hit");
}

TEST(OccupancyMapParams, RejectsMissOutsideUnitInterval) {
  MapParams p;
  p.prob_miss = 0.0;
  EXPECT_EQ(fieldOfError(p), "map.prob_miss");
  p.prob_miss = -0.1;
  EXPECT_EQ(fieldOfError(p), "map.prob_miss");
}

TEST(OccupancyMapParams, RejectsBadClamping) {
  MapParams p;
  p.clamping_min = 0.0;
  EXPECT_EQ(fieldOfError(p), "map.clamping_min");
  p = MapParams{};
  p.clamping_max = 1.0;
  EXPECT_EQ(fieldOfError(p), "map.clamping_max");
  p = MapParams{};
  p.clamping_min = 0.9;
  p.clamping_max = 0.8;
  EXPECT_EQ(fieldOfError(p), "map.clamping_max");
}

TEST(OccupancyMapParams, RejectsBadOccupancyThreshold) {
  MapParams p;
  p.occupancy_threshold = 1.0;
  EXPECT_EQ(fieldOfError(p), "map.occupancy_threshold");
}

TEST(OccupancyMapParams, RejectsBadMaxRange) {
  MapParams p;
  p.max_range = 0.0;
  EXPECT_EQ(fieldOfError(p), "map.max_range");
  p.max_range = -1.0;
  EXPECT_EQ(fieldOfError(p), "map.max_range");
  p.max_range = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fieldOfError(p), "map.max_range");
}

TEST(OccupancyMapParams, RejectsASurfaceOffsetOutsideHalfACell) {
  MapParams p;
  for (const double bad : {-0.001, 0.2501, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    p.surface_offset = bad;
    EXPECT_EQ(fieldOfError(p), "map.surface_offset") << bad;
  }
  p.surface_offset = 0.25;
  EXPECT_NO_THROW(p.validate());
}

// Hits exactly on the face y = -1.5 of a wall that lies below it, and on the face x = 4 of a
// wall beyond it, seen from y, x > 0. OctoMap's keys put a point on a face into the cell on its
// positive side: the -y wall's hits land in free space, the +x wall's in the wall.
ScanFrame gridFacesFrame() {
  ScanFrame frame;
  frame.origin = Eigen::Vector3d(0.25, 0.25, 0.25);
  frame.hits.emplace_back(0.25, -1.5, 0.25);
  frame.hits.emplace_back(4.0, 0.25, 0.25);
  return frame;
}

TEST(OccupancyMap, ASurfaceOffsetPutsHitsOnACellFaceIntoTheSurfacesCell) {
  for (const bool octomap_path : {false, true}) {
    OccupancyMap as_octomap{MapParams{}};
    MapParams p;
    p.surface_offset = 0.001;
    OccupancyMap offset{p};
    for (OccupancyMap* map : {&as_octomap, &offset}) {
      if (octomap_path) {
        map->insertWithOctomap(gridFacesFrame());
      } else {
        map->insert(gridFacesFrame());
      }
    }
    // The default: the -y face's hit marks the free cell [-1.5, -1] occupied.
    EXPECT_EQ(as_octomap.state(Eigen::Vector3d(0.25, -1.25, 0.25), 16), CellState::occupied);
    EXPECT_EQ(as_octomap.state(Eigen::Vector3d(0.25, -1.75, 0.25), 16), CellState::unknown);
    EXPECT_EQ(as_octomap.state(Eigen::Vector3d(4.25, 0.25, 0.25), 16), CellState::occupied);
    // With the offset, both walls' own cells, and the cells in front of them free.
    EXPECT_EQ(offset.state(Eigen::Vector3d(0.25, -1.75, 0.25), 16), CellState::occupied);
    EXPECT_EQ(offset.state(Eigen::Vector3d(0.25, -1.25, 0.25), 16), CellState::free);
    EXPECT_EQ(offset.state(Eigen::Vector3d(4.25, 0.25, 0.25), 16), CellState::occupied);
    EXPECT_EQ(offset.state(Eigen::Vector3d(3.75, 0.25, 0.25), 16), CellState::free);
  }
}

// A wall of hits at x = 5.25 in front of the origin, plus one no-hit ray along -y.
ScanFrame wallFrame() {
  ScanFrame frame;
  frame.origin = kOrigin;
  for (double y = -1.75; y <= 2.25; y += 0.5) {
    for (double z = -1.75; z <= 2.25; z += 0.5) frame.hits.emplace_back(5.25, y, z);
  }
  frame.free_ray_ends.emplace_back(0.25, -16.25, 0.25);  // beyond max range 15 m
  return frame;
}

TEST(OccupancyMap, UnknownFreeOccupiedAfterOneFrame) {
  OccupancyMap map{MapParams{}};
  EXPECT_EQ(map.state(Eigen::Vector3d(2.25, 0.25, 0.25), 16), CellState::unknown);
  map.insert(wallFrame());

  // On the wall, in front of it, behind it, and behind the camera.
  EXPECT_EQ(map.state(Eigen::Vector3d(5.25, 0.25, 0.25), 16), CellState::occupied);
  EXPECT_EQ(map.state(Eigen::Vector3d(5.25, 2.25, -1.75), 16), CellState::occupied);
  EXPECT_EQ(map.state(Eigen::Vector3d(2.25, 0.25, 0.25), 16), CellState::free);
  EXPECT_EQ(map.state(Eigen::Vector3d(4.75, 0.25, 0.25), 16), CellState::free);
  EXPECT_EQ(map.state(Eigen::Vector3d(5.75, 0.25, 0.25), 16), CellState::unknown);
  EXPECT_EQ(map.state(Eigen::Vector3d(8.25, 0.25, 0.25), 16), CellState::unknown);
  EXPECT_EQ(map.state(Eigen::Vector3d(-3.25, 0.25, 0.25), 16), CellState::unknown);

  // The no-hit ray is cleared up to max range and leaves no occupied endpoint: the ray is cut
  // at y = -14.75, which lies in cell [-15, -14.5].
  EXPECT_EQ(map.state(Eigen::Vector3d(0.25, -10.25, 0.25), 16), CellState::free);
  EXPECT_EQ(map.state(Eigen::Vector3d(0.25, -14.25, 0.25), 16), CellState::free);
  EXPECT_EQ(map.state(Eigen::Vector3d(0.25, -14.75, 0.25), 16), CellState::unknown);
  EXPECT_EQ(map.state(Eigen::Vector3d(0.25, -16.25, 0.25), 16), CellState::unknown);
  for (auto it = map.tree().begin_leafs(); it != map.tree().end_leafs(); ++it) {
    if (map.tree().isNodeOccupied(*it)) {
      EXPECT_DOUBLE_EQ(it.getX(), 5.25);
    }
  }
}

// One ray along +x: free cells centred at x = 0.25, 0.75, 1.25, 1.75, occupied at 2.25.
ScanFrame lineFrame() {
  ScanFrame frame;
  frame.origin = kOrigin;
  frame.hits.emplace_back(2.25, 0.25, 0.25);
  return frame;
}

TEST(OccupancyMap, StateAtDepth15And16) {
  OccupancyMap map{MapParams{}};
  map.insert(lineFrame());
  // Depth 16 is the 0.5 m voxel; depth 15 the 1 m parent, whose value is its children's max.
  const Eigen::Vector3d next_to_hit(2.75, 0.75, 0.75);  // unknown voxel, parent holds the hit
  EXPECT_EQ(map.state(next_to_hit, 16), CellState::unknown);
  EXPECT_EQ(map.state(next_to_hit, 15), CellState::occupied);
  EXPECT_EQ(map.state(next_to_hit), CellState::unknown);  // without a depth: the voxel
  const Eigen::Vector3d next_to_free(1.75, 0.75, 0.75);
  EXPECT_EQ(map.state(next_to_free, 16), CellState::unknown);
  EXPECT_EQ(map.state(next_to_free, 15), CellState::free);
  EXPECT_EQ(map.state(Eigen::Vector3d(2.25, 0.25, 0.25), 16), CellState::occupied);
  EXPECT_EQ(map.state(Eigen::Vector3d(3.25, 0.25, 0.25), 15), CellState::unknown);

  EXPECT_THROW(map.state(next_to_hit, 0), InputError);
  EXPECT_THROW(map.state(next_to_hit, 17), InputError);
}

// A flat wall 14 m ahead seen by the default camera geometry (60 x 45 deg): every ray's hit
// has z-depth 14 (within 15 m), but rays near the corners are up to 1.23 x longer.
ScanFrame flatWallFrame(double depth) {
  ScanFrame frame;
  frame.origin = Eigen::Vector3d(0.1, 0.1, 0.1);
  frame.axis = Eigen::Vector3d::UnitX();
  const double tan_h = std::tan(30.0 * std::numbers::pi / 180.0);
  const double tan_v = std::tan(22.5 * std::numbers::pi / 180.0);
  for (int row = 0; row < 120; ++row) {
    for (int col = 0; col < 160; ++col) {
      const double right = ((col + 0.5) / 80.0 - 1.0) * tan_h;
      const double down = ((row + 0.5) / 60.0 - 1.0) * tan_v;
      frame.hits.push_back(frame.origin + depth * Eigen::Vector3d(1.0, -right, -down));
    }
  }
  return frame;
}

int occupiedHits(const OccupancyMap& map, const ScanFrame& frame) {
  int n = 0;
  for (const Eigen::Vector3d& p : frame.hits) n += map.state(p, 16) == CellState::occupied;
  return n;
}

TEST(OccupancyMapRangeModel, EuclideanLosesCornerHitsOfAWallWithinDepthRange) {
  const ScanFrame frame = flatWallFrame(14.0);
  OccupancyMap map{MapParams{}};
  map.insert(frame);
  const int occupied = occupiedHits(map, frame);
  // The centre of the image is within 15 m, the corners are not (14 x 1.23 = 17.2 m).
  EXPECT_GT(occupied, 0);
  EXPECT_LT(occupied, static_cast<int>(frame.hits.size()) / 2);
  EXPECT_EQ(map.state(frame.hits.front(), 16), CellState::unknown);  // a corner: never occupied
}

TEST(OccupancyMapRangeModel, DepthMarksEveryHitWithinDepthRangeOccupied) {
  const ScanFrame frame = flatWallFrame(14.0);
  MapParams params;
  params.range_model = RangeModel::depth;
  OccupancyMap map{params};
  map.insert(frame);
  EXPECT_EQ(occupiedHits(map, frame), static_cast<int>(frame.hits.size()));
  // Rays are cleared in front of the wall, corners included.
  const Eigen::Vector3d before_corner = frame.origin + 0.9 * (frame.hits.front() - frame.origin);
  EXPECT_EQ(map.state(before_corner, 16), CellState::free);
  EXPECT_EQ(map.state(frame.origin + Eigen::Vector3d(14.5, 0.0, 0.0), 16), CellState::unknown);
}

TEST(OccupancyMapRangeModel, DepthClearsRaysBeyondRangeUpToTheDepthLimitOnly) {
  const ScanFrame frame = flatWallFrame(16.0);  // beyond 15 m everywhere
  MapParams params;
  params.range_model = RangeModel::depth;
  OccupancyMap map{params};
  map.insert(frame);
  EXPECT_EQ(occupiedHits(map, frame), 0);
  // Along a corner ray: free at depth 14, unknown at depth 15.6 (past the limit).
  const Eigen::Vector3d corner = (frame.hits.front() - frame.origin) / 16.0;
  EXPECT_EQ(map.state(frame.origin + 14.0 * corner, 16), CellState::free);
  EXPECT_EQ(map.state(frame.origin + 15.6 * corner, 16), CellState::unknown);
  // A free-ray end is treated the same way, whatever its distance.
  ScanFrame miss;
  miss.origin = frame.origin;
  miss.free_ray_ends.push_back(frame.origin + 40.0 * corner);
  OccupancyMap map2{params};
  map2.insert(miss);
  EXPECT_EQ(map2.state(frame.origin + 14.0 * corner, 16), CellState::free);
  EXPECT_EQ(map2.state(frame.origin + 15.6 * corner, 16), CellState::unknown);
  for (auto it = map2.tree().begin_leafs(); it != map2.tree().end_leafs(); ++it)
    EXPECT_FALSE(map2.tree().isNodeOccupied(*it));
}

TEST(OccupancyMapRangeModel, ModelsAgreeOnTheOpticalAxis) {
  // The straight-ahead line: depth and distance coincide, so both give the same map.
  MapParams depth;
  depth.range_model = RangeModel::depth;
  OccupancyMap a{MapParams{}};
  OccupancyMap b{depth};
  a.insert(lineFrame());
  b.insert(lineFrame());
  EXPECT_EQ(a.hash(), b.hash());
}

TEST(OccupancyMap, KnownVolumeOfALineOfCells) {
  OccupancyMap map{MapParams{}};
  EXPECT_EQ(map.knownVolume(), 0.0);
  map.insert(lineFrame());
  const double voxel = 0.125;  // 0.5^3
  EXPECT_DOUBLE_EQ(map.knownVolume(), 5 * voxel);

  const Aabb everything{Eigen::Vector3d(-10, -10, -10), Eigen::Vector3d(10, 10, 10)};
  EXPECT_DOUBLE_EQ(map.knownVolume(everything), 5 * voxel);
  // Aligned bounds holding the three cells x in [0.5, 2.0].
  const Aabb aligned{Eigen::Vector3d(0.5, 0.0, 0.0), Eigen::Vector3d(2.0, 0.5, 0.5)};
  EXPECT_DOUBLE_EQ(map.knownVolume(aligned), 3 * voxel);
  // Clipped on every axis: x covers 0.4 + 0.5 + 0.5 + 0.5 + 0.1 = 2.0 m of cells,
  // y [0.1, 0.3] and z [0.2, 0.5] leave 0.2 * 0.3 of each cell's cross-section.
  const Aabb clipped{Eigen::Vector3d(0.1, 0.1, 0.2), Eigen::Vector3d(2.1, 0.3, 0.7)};
  EXPECT_NEAR(map.knownVolume(clipped), 2.0 * 0.2 * 0.3, 1e-12);
  // Bounds outside the known cells, and empty bounds.
  EXPECT_EQ(map.knownVolume(Aabb{Eigen::Vector3d(3, 3, 3), Eigen::Vector3d(4, 4, 4)}), 0.0);
  EXPECT_EQ(map.knownVolume(Aabb{}), 0.0);
  // Bounds beyond the octree's key range still count everything.
  const Aabb huge{Eigen::Vector3d::Constant(-1e9), Eigen::Vector3d::Constant(1e9)};
  EXPECT_DOUBLE_EQ(map.knownVolume(huge), 5 * voxel);
}

TEST(OccupancyMap, KnownVolumeClipsPrunedLeaves) {
  // A dense fan of rays clears a pyramid; interior blocks are pruned to leaves above 0.5 m.
  OccupancyMap map{MapParams{}};
  ScanFrame frame;
  frame.origin = kOrigin;
  for (double y = -3.75; y <= 4.25; y += 0.05) {
    for (double z = -3.75; z <= 4.25; z += 0.05) frame.hits.emplace_back(6.25, y, z);
  }
  map.insert(frame);
  bool pruned = false;
  for (auto it = map.tree().begin_leafs(); it != map.tree().end_leafs(); ++it) {
    pruned = pruned || it.getSize() > 0.5;
  }
  ASSERT_TRUE(pruned);

  // Brute force over 0.5 m voxels: a voxel is known when a search at full depth finds a node
  // (possibly a pruned ancestor); it contributes its overlap with the bounds.
  const Aabb bounds{Eigen::Vector3d(-0.8, -1.3, -0.9), Eigen::Vector3d(4.7, 2.2, 1.6)};
  double expected = 0.0;
  double expected_unbounded = 0.0;
  for (int i = -40; i < 40; ++i) {
    for (int j = -40; j < 40; ++j) {
      for (int k = -40; k < 40; ++k) {
        const Eigen::Vector3d lo(0.5 * i, 0.5 * j, 0.5 * k);
        const Eigen::Vector3d hi = lo.array() + 0.5;
        if (map.state(lo.array() + 0.25, 16) == CellState::unknown) continue;
        expected_unbounded += 0.125;
        const Eigen::Vector3d a = lo.cwiseMax(bounds.min);
        const Eigen::Vector3d b = hi.cwiseMin(bounds.max);
        expected += (b - a).cwiseMax(0.0).prod();
      }
    }
  }
  ASSERT_GT(expected, 1.0);
  EXPECT_NEAR(map.knownVolume(bounds), expected, 1e-9);
  EXPECT_NEAR(map.knownVolume(), expected_unbounded, 1e-9);
}

TEST(OccupancyMap, WriteBinaryRoundTrip) {
  OccupancyMap map{MapParams{}};
  map.insert(wallFrame());
  const std::filesystem::path dir = testing::uniqueTempPath("peacock_occupancy_map_test");
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "map.bt";
  std::filesystem::remove(file);
  map.writeBinary(file);
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_FALSE(std::filesystem::exists(dir / "map.bt.tmp"));

  const octomap::OcTree loaded(file.string());
  EXPECT_EQ(loaded.size(), map.nodeCount());
  EXPECT_GT(loaded.size(), 0u);
  EXPECT_DOUBLE_EQ(loaded.getResolution(), 0.5);
  const octomap::OcTreeNode* node = loaded.search(5.25, 0.25, 0.25);
  ASSERT_NE(node, nullptr);
  EXPECT_TRUE(loaded.isNodeOccupied(node));
  std::filesystem::remove_all(dir);
}

TEST(OccupancyMap, SerializedMapReadsBackAsTheSameTree) {
  OccupancyMap map{MapParams{}};
  map.insert(wallFrame());
  const std::filesystem::path dir = testing::uniqueTempPath("peacock_occupancy_map_full");
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "map.ot";
  std::ofstream(file, std::ios::binary) << map.serialized();
  const OccupancyMap loaded = OccupancyMap::readFull(file, MapParams{});
  EXPECT_EQ(loaded.hash(), map.hash());
  EXPECT_EQ(loaded.nodeCount(), map.nodeCount());
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(5.25, 0.25, 0.25), Eigen::Vector3d(2.25, 0.25, 0.25),
        Eigen::Vector3d(-3.25, 4.25, 0.25)})
    for (const unsigned depth : {15u, 16u}) EXPECT_EQ(loaded.state(p, depth), map.state(p, depth));

  // Another resolution, a missing file and a file that is not an .ot are InputErrors.
  MapParams coarse;
  coarse.resolution = 1.0;
  try {
    OccupancyMap::readFull(file, coarse);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "resolution");
    EXPECT_EQ(e.file(), file.string());
  }
  EXPECT_THROW(OccupancyMap::readFull(dir / "missing.ot", MapParams{}), InputError);
  std::ofstream(dir / "junk.ot") << "not an octree\n";
  EXPECT_THROW(OccupancyMap::readFull(dir / "junk.ot", MapParams{}), InputError);
  std::filesystem::remove_all(dir);
}

TEST(OccupancyMap, WriteBinaryToMissingDirectoryThrows) {
  OccupancyMap map{MapParams{}};
  EXPECT_THROW(map.writeBinary("/nonexistent_peacock_dir/map.bt"), InputError);
}

TEST(OccupancyMap, HashIsEqualForIdenticalInsertionsOnly) {
  OccupancyMap a{MapParams{}};
  OccupancyMap b{MapParams{}};
  EXPECT_EQ(a.hash(), b.hash());
  a.insert(wallFrame());
  b.insert(wallFrame());
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(a.nodeCount(), b.nodeCount());

  OccupancyMap c{MapParams{}};
  ScanFrame shifted = wallFrame();
  shifted.hits.front().x() = 6.25;
  c.insert(shifted);
  EXPECT_NE(a.hash(), c.hash());

  OccupancyMap empty{MapParams{}};
  EXPECT_NE(a.hash(), empty.hash());
}

TEST(OccupancyMap, MoveKeepsTheTree) {
  OccupancyMap a{MapParams{}};
  a.insert(lineFrame());
  const std::uint64_t h = a.hash();
  OccupancyMap b = std::move(a);
  EXPECT_EQ(b.hash(), h);
  EXPECT_EQ(b.state(Eigen::Vector3d(2.25, 0.25, 0.25), 16), CellState::occupied);
}

}  // namespace
}  // namespace peacock::env

namespace peacock::env {
namespace {

// Incremental volume tracking must equal the full traversal after every frame, bounded
// (with bounds that cut voxels) and unbounded.
TEST(OccupancyMapTracking, TrackedVolumeEqualsTraversalFrameByFrame) {
  OccupancyMap map{MapParams{}};
  const Aabb bounds{{-3.3, -2.0, 0.0}, {6.1, 4.2, 3.0}};
  map.trackKnownVolume(bounds);
  EXPECT_EQ(map.trackedKnownVolume(), 0.0);
  for (int frame = 0; frame < 6; ++frame) {
    ScanFrame scan;
    scan.origin = {0.3 * frame, 0.1, 1.5};
    for (int i = -20; i <= 20; ++i) {
      for (int j = -5; j <= 5; ++j) {
        const Eigen::Vector3d direction(1.0, 0.05 * i, 0.05 * j);
        if ((i + j + frame) % 3 == 0) {
          scan.free_ray_ends.push_back(scan.origin + direction.normalized() * 16.0);
        } else {
          scan.hits.push_back(scan.origin + direction * (4.0 + 0.1 * frame));
        }
      }
    }
    map.insert(scan);
    EXPECT_NEAR(map.trackedKnownVolume(), map.knownVolume(bounds), 1e-9) << "frame " << frame;
    EXPECT_EQ(map.trackedKnownVolumeUnbounded(), map.knownVolume()) << "frame " << frame;
  }
  EXPECT_GT(map.trackedKnownVolume(), 10.0);
}

}  // namespace
}  // namespace peacock::env

namespace peacock::env {
namespace {

// Every node of both trees, in the same traversal order: key, depth, log-odds and whether it
// is a leaf (pruned or not). The serialization compared besides holds the same, but a failure
// here names the first node that differs.
void expectSameNodes(const octomap::OcTree& a, const octomap::OcTree& b) {
  ASSERT_EQ(a.size(), b.size());
  auto ia = a.begin_tree();
  auto ib = b.begin_tree();
  std::size_t n = 0;
  for (; ia != a.end_tree() && ib != b.end_tree(); ++ia, ++ib, ++n) {
    ASSERT_EQ(ia.getKey(), ib.getKey()) << "node " << n;
    ASSERT_EQ(ia.getDepth(), ib.getDepth()) << "node " << n;
    ASSERT_EQ(ia->getLogOdds(), ib->getLogOdds()) << "node " << n;
    ASSERT_EQ(ia.isLeaf(), ib.isLeaf()) << "node " << n;
  }
  EXPECT_TRUE(ia == a.end_tree() && ib == b.end_tree());
  EXPECT_EQ(n, a.size());
}

// Frames of the maze's first corridor (as in the map benchmarks), flown low, then high and
// turned back, then with depth noise at stride 2: overlapping views, so cells clamp, blocks
// prune and later hits split them again.
std::vector<ScanFrame> mazeFrames() {
  const EmbreeScene scene(loadWorld(PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world"));
  DepthCamera camera(DepthCameraParams{}, scene);
  DepthCameraParams noisy_params;
  noisy_params.pixel_stride = 2;
  noisy_params.noise_stddev = 0.05;
  noisy_params.seed = 3;
  DepthCamera noisy(noisy_params, scene);
  std::vector<ScanFrame> frames;
  for (int pass = 0; pass < 3; ++pass) {
    for (int i = 0; i < 40; ++i) {
      const Eigen::Vector3d position(-37.5 + 0.8 * i, -37.5 + 1.5 * std::sin(0.5 * i),
                                     pass == 1 ? 6.3 : 2.0);
      const double yaw = 0.6 * std::sin(0.35 * i) + (pass == 1 ? std::numbers::pi : 0.0);
      const Eigen::Matrix3d rotation =
          Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      frames.push_back((pass == 2 ? noisy : camera).capture(position, rotation).scan);
    }
  }
  return frames;
}

// insert() against OctoMap's own insertion (insertWithOctomap) on the same frames: the same
// tree after every frame (hash of the full serialization), the same tracked volumes, and at
// the end the same nodes one by one.
void expectBothPathsAgree(const MapParams& params, const std::vector<ScanFrame>& frames,
                          std::size_t min_nodes) {
  OccupancyMap fast{params};
  OccupancyMap reference{params};
  const Aabb bounds{{-45, -45, 0}, {45, 45, 8}};
  fast.trackKnownVolume(bounds);
  reference.trackKnownVolume(bounds);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    fast.insert(frames[i]);
    reference.insertWithOctomap(frames[i]);
    ASSERT_EQ(fast.hash(), reference.hash()) << "frame " << i;
    ASSERT_EQ(fast.trackedKnownVolume(), reference.trackedKnownVolume()) << "frame " << i;
    ASSERT_EQ(fast.trackedKnownVolumeUnbounded(), reference.trackedKnownVolumeUnbounded())
        << "frame " << i;
  }
  EXPECT_EQ(fast.serialized(), reference.serialized());
  expectSameNodes(fast.tree(), reference.tree());
  EXPECT_GT(fast.nodeCount(), min_nodes);
}

TEST(OccupancyMapInsertion, SameTreeAsOctomapInsertionOnMazeFrames) {
  expectBothPathsAgree(MapParams{}, mazeFrames(), 20000);
}

TEST(OccupancyMapInsertion, SameTreeAsOctomapInsertionWithTheDepthRangeModel) {
  MapParams params;
  params.range_model = RangeModel::depth;
  expectBothPathsAgree(params, mazeFrames(), 20000);
}

TEST(OccupancyMapInsertion, SameTreeForAFrameTooLargeForTheBitsets) {
  // A far end point makes the frame's box of keys exceed KeyBoxSet::kMaxCells: insert() then
  // falls back to OctoMap's insertion; the next, ordinary frame updates the map it built.
  std::vector<ScanFrame> frames{wallFrame(), wallFrame(), lineFrame()};
  frames[1].free_ray_ends.emplace_back(3000.0, 3000.0, 3000.0);
  frames[2].origin = Eigen::Vector3d(0.3, -0.2, 0.1);
  expectBothPathsAgree(MapParams{}, frames, 100);
}

}  // namespace
}  // namespace peacock::env
