#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "env/core/aabb.hpp"

namespace octomap {
class OcTree;
class OcTreeKey;
class Pointcloud;
}  // namespace octomap

namespace peacock::env {

enum class CellState { unknown, free, occupied };

/// How the map measures a ray's range against MapParams::max_range.
enum class RangeModel {
  // Distance from the sensor origin, as OctoMap's insertPointCloud(maxrange) and the paper's
  // octomap_server do: a camera hit near the image corners (its ray up to 1.23 x longer than
  // its depth at 60 x 45 deg) can lie beyond max_range although its depth is within it; it
  // then only clears its ray and its cell is never marked occupied.
  euclidean,
  // Depth along the camera's optical axis (ScanFrame::axis), as a depth camera clips: every
  // hit whose depth is within max_range marks its cell occupied, and rays are cleared up to
  // that depth.
  depth,
};

const char* toString(RangeModel model);

/// OctoMap settings; defaults are the paper's Table 2.
struct MapParams {
  double resolution = 0.5;       // m (Table 2)
  double prob_hit = 0.65;        // Table 2
  double prob_miss = 0.35;       // Table 2
  double clamping_min = 0.1192;  // OctoMap's default clamping thresholds
  double clamping_max = 0.971;
  double occupancy_threshold = 0.5;
  double max_range = 15.0;  // m, insertion range (Table 2), measured as range_model says
  // euclidean: the paper's pipeline (a depth camera into octomap_server), see RangeModel.
  RangeModel range_model = RangeModel::euclidean;
  // m each hit is moved along its ray, into the surface, before it is discretised. 0 (the
  // default, OctoMap's own insertion): a hit exactly on a cell face goes to the cell on that
  // face's positive side, so a wall whose face lies on the grid and faces -x, -y or -z grows one
  // cell into free space (docs/scenarios.md "A narrow corridor"). An addition, at most resolution
  // / 2.
  double surface_offset = 0.0;

  /// Throws InputError (field "map.<name>") for resolution <= 0, hit <= miss, ...
  void validate() const;
};

/// One depth frame in the world frame, ready for insertion: hits are obstacle surface points
/// the sensor measured; free_ray_ends are points beyond max_range on rays that hit nothing (the
/// map clears such a ray up to max_range and marks no endpoint occupied).
struct ScanFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  // Unit optical axis in the world frame: the direction RangeModel::depth measures along.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  std::vector<Eigen::Vector3d> hits;
  std::vector<Eigen::Vector3d> free_ray_ends;
};

/// The vehicle's occupancy map: an octomap::OcTree with Table 2 settings.
class OccupancyMap {
 public:
  /// Throws InputError (field named) on invalid params (resolution <= 0, hit <= miss, ...).
  explicit OccupancyMap(const MapParams& params);
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;

  const MapParams& params() const { return params_; }

  /// Inserts one frame (discretized insertion, see README for why): each end point stands for
  /// its cell centre; a hit marks its cell occupied if within max_range by range_model, and
  /// otherwise, like a free-ray end, only clears its ray up to max_range.
  /// Gives the same tree as insertWithOctomap() (tests compare them node by node), faster:
  /// cells are deduplicated in bitsets over the frame's box of keys instead of hash sets, and
  /// applied in one ordered pass over the tree (BatchedTreeUpdate) instead of one root-to-leaf
  /// update, search and pruning pass per cell.
  void insert(const ScanFrame& frame);
  /// The same insertion the way OctoMap's insertPointCloud(..., discretize = true) does it
  /// (hash sets of keys, then updateNode per cell): the reference insert() is tested and
  /// benchmarked against, and what insert() falls back to for a frame whose box of keys is
  /// too large for its bitsets.
  void insertWithOctomap(const ScanFrame& frame);

  /// State of the cell containing p at the finest depth (16: one voxel).
  CellState state(const Eigen::Vector3d& p) const;
  /// State of the cell containing p at the given octree depth (1..16).
  CellState state(const Eigen::Vector3d& p, unsigned depth) const;

  /// Volume (m^3) of known (free + occupied) leaves, clipped to bounds.
  double knownVolume(const Aabb& bounds) const;
  /// Volume (m^3) of all known leaves, unbounded.
  double knownVolume() const;

  /// Starts keeping the known volume inside bounds (and unbounded) up to date on every
  /// insert(), so per-frame volume needs no tree traversal: a voxel is counted when an update
  /// first creates it (OctoMap never forgets a known voxel). Starts from one full traversal.
  void trackKnownVolume(const Aabb& bounds);
  /// Equal to knownVolume(tracked bounds) and knownVolume() (tests check it), in O(1).
  double trackedKnownVolume() const { return tracked_volume_; }
  double trackedKnownVolumeUnbounded() const { return tracked_volume_unbounded_; }

  /// Number of nodes in the octree.
  std::size_t nodeCount() const;
  /// FNV-1a hash of the tree's full serialization (log-odds included), for determinism tests.
  std::uint64_t hash() const;
  /// hash() of a map from its serialized() bytes, for a caller that already has them.
  static std::uint64_t hashOf(std::string_view serialized);
  /// Writes a .bt file that octovis opens; written to a temporary name and renamed.
  void writeBinary(const std::filesystem::path& file) const;
  /// The tree's full serialization (an OctoMap .ot stream, log-odds included): what hash()
  /// hashes and readFull() reads back exactly.
  std::string serialized() const;
  /// A map read from an .ot file written from serialized(): the same tree (equal hash()), with
  /// params for later inserts and lookups. Known-volume tracking is off. Throws InputError
  /// naming the file when it cannot be read, is not an OcTree, or its resolution differs
  /// from params.resolution (field "resolution").
  static OccupancyMap readFull(const std::filesystem::path& file, const MapParams& params);

  const octomap::OcTree& tree() const { return *tree_; }

 private:
  struct InsertionBuffers;  // insert()'s key sets and update queue, reused across frames

  // The frame itself, or a copy whose hits are moved surface_offset along their rays.
  const ScanFrame& withSurfaceOffset(const ScanFrame& frame);
  // insertWithOctomap() of a frame whose offset is already applied.
  void insertPointsWithOctomap(const ScanFrame& frame);
  // Adds a voxel that no node covered before to the tracked volumes.
  void countNewlyKnown(const octomap::OcTreeKey& key);

  MapParams params_;
  std::unique_ptr<octomap::OcTree> tree_;
  std::unique_ptr<octomap::Pointcloud> cloud_;  // insertion buffer, reused across frames
  std::unique_ptr<InsertionBuffers> buffers_;
  bool tracking_ = false;
  Aabb tracked_bounds_;
  double tracked_volume_ = 0.0;
  double tracked_volume_unbounded_ = 0.0;
};

}  // namespace peacock::env
