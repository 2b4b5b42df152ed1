#include "env/map/occupancy_map.hpp"

#include <octomap/OcTree.h>
#include <octomap/octomap.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "env/core/input_error.hpp"
#include "env/map/batched_tree_update.hpp"
#include "env/map/key_box_set.hpp"
#include "env/map/octree_file_check.hpp"
#include "env/map/ray_key_walk.hpp"

namespace peacock::env {
namespace {

void requireProbability(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0 || value >= 1.0) {
    throw InputError("", 0, field,
                     "expected a probability in (0, 1), got " + std::to_string(value));
  }
}

octomap::point3d toPoint(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// What computeDiscreteUpdate does, with the range measured along the optical axis: each end
// point is discretised to its cell (once per cell), a hit within max_range clears the ray to
// its cell centre and marks the cell occupied; any other ray is cleared up to depth max_range.
void depthUpdate(octomap::OcTree& tree, const ScanFrame& frame, double max_range,
                 octomap::KeySet& free_cells, octomap::KeySet& occupied_cells) {
  const Eigen::Vector3d axis = frame.axis.normalized();
  const octomap::point3d origin = toPoint(frame.origin);
  octomap::KeySet hit_cells;
  octomap::KeySet cleared_ends;
  octomap::KeyRay ray;
  const auto clearTo = [&](const octomap::point3d& end) {
    if (tree.computeRayKeys(origin, end, ray)) free_cells.insert(ray.begin(), ray.end());
  };
  // A ray beyond max_range: cleared to the cell holding its end at depth max_range.
  const auto clearTruncated = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d along = p - frame.origin;
    const double depth = along.dot(axis);
    if (!(depth > 0.0)) return;  // not in front of the camera: nothing to clear
    octomap::OcTreeKey key;
    if (!tree.coordToKeyChecked(toPoint(frame.origin + (max_range / depth) * along), key)) return;
    if (cleared_ends.insert(key).second) clearTo(tree.keyToCoord(key));
  };
  for (const Eigen::Vector3d& p : frame.hits) {
    if ((p - frame.origin).dot(axis) > max_range) {
      clearTruncated(p);
      continue;
    }
    octomap::OcTreeKey key;
    if (!tree.coordToKeyChecked(toPoint(p), key)) continue;
    if (!hit_cells.insert(key).second) continue;
    clearTo(tree.keyToCoord(key));
    occupied_cells.insert(key);
  }
  for (const Eigen::Vector3d& p : frame.free_ray_ends) clearTruncated(p);
}

// key moved by delta on every axis, saturated to the key range.
octomap::OcTreeKey shifted(const octomap::OcTreeKey& key, int delta) {
  octomap::OcTreeKey out;
  for (unsigned i = 0; i < 3; ++i) {
    out[i] = static_cast<octomap::key_type>(std::clamp(int{key[i]} + delta, 0, 0xFFFF));
  }
  return out;
}

// One frame's cells, reused across frames.
struct FrameCells {
  std::vector<octomap::OcTreeKey> end_keys;
  KeyBoxSet end_cells;  // the end points' cells, each cast once
  KeyBoxSet free_cells;
  KeyBoxSet occupied_cells;
  octomap::KeyRay ray;
  octomap::KeySet free_set;  // the depth range model's sets (depthUpdate)
  octomap::KeySet occupied_set;
};

// What computeDiscreteUpdate and computeUpdate (no bbx limit, maxrange > 0) compute, with the
// same expressions in the same precision so every ray gets the same keys, into bitsets: each
// end point is discretised to its cell centre, once per cell; a centre within max_range of
// the origin clears its ray and marks its cell occupied; any other is cleared up to max_range.
// Queues the updates (occupied wins over free) on batch. False, with nothing queued, when the
// frame's box of keys is too large for the bitsets.
bool collectEuclidean(const octomap::OcTree& tree, const ScanFrame& frame, double max_range,
                      FrameCells& c, BatchedTreeUpdate& batch) {
  const octomap::point3d origin = toPoint(frame.origin);
  c.end_keys.clear();
  c.end_keys.reserve(frame.hits.size() + frame.free_ray_ends.size());
  octomap::OcTreeKey lo = tree.coordToKey(origin);
  octomap::OcTreeKey hi = lo;
  const auto addEnd = [&](const Eigen::Vector3d& p) {
    const octomap::OcTreeKey key = tree.coordToKey(toPoint(p));
    for (unsigned i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], key[i]);
      hi[i] = std::max(hi[i], key[i]);
    }
    c.end_keys.push_back(key);
  };
  for (const Eigen::Vector3d& p : frame.hits) addEnd(p);
  for (const Eigen::Vector3d& p : frame.free_ray_ends) addEnd(p);
  // Every ray runs from the origin's cell towards its end's cell; one cell of margin covers a
  // truncated end rounding outwards (a key outside the box would still be kept, only slower).
  lo = shifted(lo, -1);
  hi = shifted(hi, 1);
  if (!c.end_cells.reset(lo, hi) || !c.free_cells.reset(lo, hi) ||
      !c.occupied_cells.reset(lo, hi)) {
    return false;
  }
  const auto clearRay = [&](const octomap::point3d& end) {
    insertRayKeys(tree, origin, end, c.free_cells, c.ray);
  };
  for (const octomap::OcTreeKey& end_key : c.end_keys) {
    if (!c.end_cells.insert(end_key)) continue;
    const octomap::point3d p = tree.keyToCoord(end_key);
    if ((p - origin).norm() <= max_range) {
      clearRay(p);
      octomap::OcTreeKey key;
      if (tree.coordToKeyChecked(p, key)) c.occupied_cells.insert(key);
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      clearRay(origin + direction * static_cast<float>(max_range));
    }
  }
  c.free_cells.forEachNotIn(c.occupied_cells,
                            [&](const octomap::OcTreeKey& key) { batch.add(key, false); });
  c.occupied_cells.forEach([&](const octomap::OcTreeKey& key) { batch.add(key, true); });
  return true;
}

}  // namespace

struct OccupancyMap::InsertionBuffers {
  FrameCells cells;
  BatchedTreeUpdate batch;
  ScanFrame offset_frame;  // the frame with map.surface_offset applied to its hits
};

const char* toString(RangeModel model) {
  return model == RangeModel::depth ? "depth" : "euclidean";
}

void MapParams::validate() const {
  const MapParams& p = *this;
  if (!std::isfinite(p.resolution) || p.resolution <= 0.0) {
    throw InputError("", 0, "map.resolution",
                     "expected a finite number > 0, got " + std::to_string(p.resolution));
  }
  requireProbability(p.prob_hit, "map.prob_hit");
  requireProbability(p.prob_miss, "map.prob_miss");
  if (p.prob_hit <= p.prob_miss) {
    throw InputError("", 0, "map.prob_hit",
                     "expected prob_hit > prob_miss (" + std::to_string(p.prob_miss) + "), got " +
                         std::to_string(p.prob_hit));
  }
  requireProbability(p.clamping_min, "map.clamping_min");
  requireProbability(p.clamping_max, "map.clamping_max");
  if (p.clamping_min >= p.clamping_max) {
    throw InputError("", 0, "map.clamping_max", "expected clamping_max > clamping_min");
  }
  requireProbability(p.occupancy_threshold, "map.occupancy_threshold");
  if (!std::isfinite(p.max_range) || p.max_range <= 0.0) {
    throw InputError("", 0, "map.max_range",
                     "expected a finite number > 0, got " + std::to_string(p.max_range));
  }
  if (!std::isfinite(p.surface_offset) || p.surface_offset < 0.0 ||
      p.surface_offset > 0.5 * p.resolution) {
    throw InputError(
        "", 0, "map.surface_offset",
        "expected a number in [0, resolution / 2 = " + std::to_string(0.5 * p.resolution) +
            "], got " + std::to_string(p.surface_offset));
  }
}

OccupancyMap::OccupancyMap(const MapParams& params) : params_(params) {
  params_.validate();
  tree_ = std::make_unique<octomap::OcTree>(params_.resolution);
  tree_->setProbHit(params_.prob_hit);
  tree_->setProbMiss(params_.prob_miss);
  tree_->setClampingThresMin(params_.clamping_min);
  tree_->setClampingThresMax(params_.clamping_max);
  tree_->setOccupancyThres(params_.occupancy_threshold);
  cloud_ = std::make_unique<octomap::Pointcloud>();
  buffers_ = std::make_unique<InsertionBuffers>();
}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

const ScanFrame& OccupancyMap::withSurfaceOffset(const ScanFrame& frame) {
  if (params_.surface_offset == 0.0) return frame;
  ScanFrame& out = buffers_->offset_frame;
  out.origin = frame.origin;
  out.axis = frame.axis;
  out.free_ray_ends = frame.free_ray_ends;
  out.hits.resize(frame.hits.size());
  for (std::size_t i = 0; i < frame.hits.size(); ++i) {
    const Eigen::Vector3d ray = frame.hits[i] - frame.origin;
    const double length = ray.norm();
    out.hits[i] =
        length > 0.0 ? frame.hits[i] + (params_.surface_offset / length) * ray : frame.hits[i];
  }
  return out;
}

void OccupancyMap::insert(const ScanFrame& input) {
  const ScanFrame& frame = withSurfaceOffset(input);
  FrameCells& cells = buffers_->cells;
  BatchedTreeUpdate& batch = buffers_->batch;
  if (params_.range_model == RangeModel::depth) {
    cells.free_set.clear();
    cells.occupied_set.clear();
    depthUpdate(*tree_, frame, params_.max_range, cells.free_set, cells.occupied_set);
    for (const auto& key : cells.free_set) {
      if (cells.occupied_set.find(key) == cells.occupied_set.end()) batch.add(key, false);
    }
    for (const auto& key : cells.occupied_set) batch.add(key, true);
  } else if (!collectEuclidean(*tree_, frame, params_.max_range, cells, batch)) {
    insertPointsWithOctomap(frame);
    return;
  }
  batch.apply(*tree_);
  if (tracking_) {
    for (const octomap::OcTreeKey& key : batch.newlyKnown()) countNewlyKnown(key);
  }
}

void OccupancyMap::countNewlyKnown(const octomap::OcTreeKey& key) {
  const double voxel = params_.resolution;
  tracked_volume_unbounded_ += voxel * voxel * voxel;
  const octomap::point3d c = tree_->keyToCoord(key);
  const Eigen::Vector3d centre(static_cast<double>(c.x()), static_cast<double>(c.y()),
                               static_cast<double>(c.z()));
  const Eigen::Vector3d lo = (centre.array() - 0.5 * voxel).max(tracked_bounds_.min.array());
  const Eigen::Vector3d hi = (centre.array() + 0.5 * voxel).min(tracked_bounds_.max.array());
  tracked_volume_ += (hi - lo).cwiseMax(0.0).prod();
}

void OccupancyMap::insertWithOctomap(const ScanFrame& frame) {
  insertPointsWithOctomap(withSurfaceOffset(frame));
}

void OccupancyMap::insertPointsWithOctomap(const ScanFrame& frame) {
  octomap::KeySet free_cells;
  octomap::KeySet occupied_cells;
  if (params_.range_model == RangeModel::depth) {
    depthUpdate(*tree_, frame, params_.max_range, free_cells, occupied_cells);
  } else {
    // Free-ray ends lie beyond max_range, so OctoMap truncates those rays at max_range and
    // marks no endpoint occupied. A hit marks its cell occupied only if the cell centre lies
    // within max_range of the origin: hits near the image corners can be within the camera's
    // depth range and still beyond it (RangeModel::euclidean).
    cloud_->clear();
    cloud_->reserve(frame.hits.size() + frame.free_ray_ends.size());
    for (const auto& p : frame.hits) cloud_->push_back(toPoint(p));
    for (const auto& p : frame.free_ray_ends) cloud_->push_back(toPoint(p));
    // What insertPointCloud(..., discretize = true) does (one ray per end cell instead of per
    // point: 24-36x faster, design.md), with the newly known voxels counted below.
    tree_->computeDiscreteUpdate(*cloud_, toPoint(frame.origin), free_cells, occupied_cells,
                                 params_.max_range);
  }
  // Count in a pass of its own, before any update: updating one key creates inner nodes that
  // would make a neighbouring, still unknown key look known to search().
  if (tracking_) {
    const auto count = [&](const octomap::OcTreeKey& key) {
      if (tree_->search(key) == nullptr) countNewlyKnown(key);
    };
    for (const auto& key : free_cells) {
      if (occupied_cells.find(key) == occupied_cells.end()) count(key);
    }
    for (const auto& key : occupied_cells) count(key);
  }
  for (const auto& key : free_cells) {
    if (occupied_cells.find(key) == occupied_cells.end()) tree_->updateNode(key, false);
  }
  for (const auto& key : occupied_cells) tree_->updateNode(key, true);
}

void OccupancyMap::trackKnownVolume(const Aabb& bounds) {
  tracking_ = true;
  tracked_bounds_ = bounds;
  tracked_volume_ = knownVolume(bounds);
  tracked_volume_unbounded_ = knownVolume();
}

CellState OccupancyMap::state(const Eigen::Vector3d& p) const { return state(p, 16); }

CellState OccupancyMap::state(const Eigen::Vector3d& p, unsigned depth) const {
  if (depth < 1 || depth > 16) {
    throw InputError("", 0, "depth",
                     "expected an octree depth in 1..16, got " + std::to_string(depth));
  }
  const octomap::OcTreeNode* node = tree_->search(toPoint(p), depth);
  if (node == nullptr) return CellState::unknown;
  return tree_->isNodeOccupied(node) ? CellState::occupied : CellState::free;
}

double OccupancyMap::knownVolume(const Aabb& bounds) const {
  // Leaves can be pruned (larger than one voxel), so each leaf contributes the part of its cube
  // that lies inside the bounds, not all or nothing.
  if (!bounds.valid()) return 0.0;
  double volume = 0.0;
  // The bbx iterator yields nothing if a corner lies outside the key range, so clamp to it.
  const double limit = params_.resolution * 32767.0;
  const octomap::point3d bbx_min = toPoint(bounds.min.cwiseMax(-limit));
  const octomap::point3d bbx_max = toPoint(bounds.max.cwiseMin(limit));
  for (auto it = tree_->begin_leafs_bbx(bbx_min, bbx_max), end = tree_->end_leafs_bbx(); it != end;
       ++it) {
    const double half = 0.5 * it.getSize();
    const Eigen::Vector3d centre(it.getX(), it.getY(), it.getZ());
    const Eigen::Vector3d lo = (centre.array() - half).max(bounds.min.array());
    const Eigen::Vector3d hi = (centre.array() + half).min(bounds.max.array());
    volume += (hi - lo).cwiseMax(0.0).prod();
  }
  return volume;
}

double OccupancyMap::knownVolume() const {
  double volume = 0.0;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    const double size = it.getSize();
    volume += size * size * size;
  }
  return volume;
}

std::size_t OccupancyMap::nodeCount() const { return tree_->size(); }

std::string OccupancyMap::serialized() const {
  std::stringstream stream;
  tree_->write(stream);
  return stream.str();
}

OccupancyMap OccupancyMap::readFull(const std::filesystem::path& file, const MapParams& params) {
  checkOctreeFile(
      file, OctreeFormat::full);  // OctoMap trusts its input; a corrupt file must not reach it
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot open the map file");
  std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(in));
  auto* tree = dynamic_cast<octomap::OcTree*>(read.get());
  if (tree == nullptr) {
    throw InputError(file.string(), 0, "",
                     "expected an OctoMap .ot file holding an OcTree (as written by serialized())");
  }
  OccupancyMap map(params);
  if (tree->getResolution() != map.params_.resolution) {
    throw InputError(file.string(), 0, "resolution",
                     "the map's resolution " + std::to_string(tree->getResolution()) +
                         " m differs from the expected " + std::to_string(map.params_.resolution) +
                         " m");
  }
  read.release();
  map.tree_.reset(tree);
  // The file carries the tree's own sensor model; the params' one governs from now on.
  map.tree_->setProbHit(map.params_.prob_hit);
  map.tree_->setProbMiss(map.params_.prob_miss);
  map.tree_->setClampingThresMin(map.params_.clamping_min);
  map.tree_->setClampingThresMax(map.params_.clamping_max);
  map.tree_->setOccupancyThres(map.params_.occupancy_threshold);
  return map;
}

std::uint64_t OccupancyMap::hash() const { return hashOf(serialized()); }

std::uint64_t OccupancyMap::hashOf(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a 64 offset basis
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;  // FNV-1a 64 prime
  }
  return h;
}

void OccupancyMap::writeBinary(const std::filesystem::path& file) const {
  // Write then rename, so a reader never sees a half-written map.
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  if (!tree_->writeBinaryConst(tmp.string())) {
    throw InputError(file.string(), 0, "", "cannot write octree to " + tmp.string());
  }
  std::error_code error;
  std::filesystem::rename(tmp, file, error);
  if (error) {
    std::filesystem::remove(tmp, error);
    throw InputError(file.string(), 0, "",
                     "cannot rename " + tmp.string() + ": " + error.message());
  }
}

}  // namespace peacock::env
