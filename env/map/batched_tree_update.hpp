#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

// OcTreeKey.h uses size_t, uint16_t and std::vector without including them.
#include <octomap/OcTreeKey.h>

namespace octomap {
class OcTree;
class OcTreeNode;
}  // namespace octomap

namespace peacock::env {

/// One frame's cell updates applied to an octree in a single depth-first pass, giving the
/// same tree (every node, value and pruned leaf) as calling tree.updateNode(key, occupied)
/// for each of them in any order: keys are sorted in octree (Morton) order, so each touched
/// node is visited once, and each inner node is pruned or given its children's maximum once,
/// after all its children are final. Why that equals one-by-one updates: those keep the tree
/// fully pruned with every inner node holding its children's maximum, so the tree is fixed by
/// the voxels' values, and each voxel gets the same single clamped update either way (keys are
/// unique). Tests compare both trees exactly.
/// Needs change detection and the bbx limit off (they are, unless a caller enables them).
class BatchedTreeUpdate {
 public:
  /// Queues one update; a key must be added at most once per apply().
  void add(const octomap::OcTreeKey& key, bool occupied);
  std::size_t size() const { return codes_.size(); }

  /// Applies the queued updates to tree and empties the queue. newlyKnown() then lists the
  /// keys that no node covered before (the voxels this frame made known), in Morton order.
  void apply(octomap::OcTree& tree);
  const std::vector<octomap::OcTreeKey>& newlyKnown() const { return newly_known_; }

  /// The key's 48-bit Morton code: bit 3 b + i is bit b of key[i], so the octree child index at
  /// each level is 3 consecutive bits.
  static std::uint64_t mortonCode(const octomap::OcTreeKey& key);
  static octomap::OcTreeKey keyOfMorton(std::uint64_t code);

 private:
  void sortCodes();
  void descend(octomap::OcTree& tree, octomap::OcTreeNode* node, unsigned depth,
               const std::uint64_t* begin, const std::uint64_t* end, bool created);
  bool unchanged(const octomap::OcTreeNode& node, bool occupied) const;

  // Morton code << 1 | occupied, for every queued update.
  std::vector<std::uint64_t> codes_;
  std::vector<std::uint64_t> scratch_;  // radix sort buffer
  std::vector<octomap::OcTreeKey> newly_known_;
  float hit_log_ = 0.0F;
  float miss_log_ = 0.0F;
  float clamp_min_log_ = 0.0F;
  float clamp_max_log_ = 0.0F;
};

}  // namespace peacock::env
