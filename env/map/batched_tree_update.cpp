#include "env/map/batched_tree_update.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <stdexcept>

namespace peacock::env {
namespace {

constexpr unsigned kTreeDepth = 16;  // OctoMap's fixed depth: 16-bit keys

// Spreads the 16 bits of v to every third bit (bit b to bit 3 b).
std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0xFFFFULL;
  v = (v | (v << 16)) & 0x0000FF0000FFULL;
  v = (v | (v << 8)) & 0x00F00F00F00FULL;
  v = (v | (v << 4)) & 0x0C30C30C30C3ULL;
  v = (v | (v << 2)) & 0x249249249249ULL;
  return v;
}

// The inverse of spreadBits.
std::uint64_t gatherBits(std::uint64_t v) {
  v &= 0x249249249249ULL;
  v = (v | (v >> 2)) & 0x0C30C30C30C3ULL;
  v = (v | (v >> 4)) & 0x00F00F00F00FULL;
  v = (v | (v >> 8)) & 0x0000FF0000FFULL;
  v = (v | (v >> 16)) & 0xFFFFULL;
  return v;
}

}  // namespace

std::uint64_t BatchedTreeUpdate::mortonCode(const octomap::OcTreeKey& key) {
  return spreadBits(key[0]) | (spreadBits(key[1]) << 1) | (spreadBits(key[2]) << 2);
}

octomap::OcTreeKey BatchedTreeUpdate::keyOfMorton(std::uint64_t code) {
  return {static_cast<octomap::key_type>(gatherBits(code)),
          static_cast<octomap::key_type>(gatherBits(code >> 1)),
          static_cast<octomap::key_type>(gatherBits(code >> 2))};
}

void BatchedTreeUpdate::add(const octomap::OcTreeKey& key, bool occupied) {
  codes_.push_back((mortonCode(key) << 1) | (occupied ? 1 : 0));
}

// LSD radix sort by bytes, skipping the bytes every code shares (most of them: one frame's
// keys lie in a box a few tens of cells wide). Faster than std::sort on ~10^4 codes.
void BatchedTreeUpdate::sortCodes() {
  if (codes_.size() < 2) return;
  std::uint64_t all_or = 0;
  std::uint64_t all_and = ~std::uint64_t{0};
  for (const std::uint64_t c : codes_) {
    all_or |= c;
    all_and &= c;
  }
  const std::uint64_t varying = all_or & ~all_and;
  scratch_.resize(codes_.size());
  for (unsigned shift = 0; shift < 64; shift += 8) {
    if (((varying >> shift) & 0xFF) == 0) continue;
    std::array<std::size_t, 257> start{};
    for (const std::uint64_t c : codes_) ++start[((c >> shift) & 0xFF) + 1];
    for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
    for (const std::uint64_t c : codes_) scratch_[start[(c >> shift) & 0xFF]++] = c;
    codes_.swap(scratch_);
  }
}

bool BatchedTreeUpdate::unchanged(const octomap::OcTreeNode& node, bool occupied) const {
  // updateNode's early abort: a node at the clamping bound its update pushes towards stays.
  const float update = occupied ? hit_log_ : miss_log_;
  const float value = node.getLogOdds();
  return (update >= 0.0F && value >= clamp_max_log_) || (update <= 0.0F && value <= clamp_min_log_);
}

void BatchedTreeUpdate::apply(octomap::OcTree& tree) {
  newly_known_.clear();
  if (tree.isChangeDetectionEnabled() || tree.bbxSet()) {
    throw std::logic_error("BatchedTreeUpdate needs change detection and the bbx limit off");
  }
  hit_log_ = tree.getProbHitLog();
  miss_log_ = tree.getProbMissLog();
  clamp_min_log_ = tree.getClampingThresMinLog();
  clamp_max_log_ = tree.getClampingThresMaxLog();
  sortCodes();
  const std::uint64_t* begin = codes_.data();
  const std::uint64_t* end = begin + codes_.size();
  if (begin != end && tree.getRoot() == nullptr) {
    // The root is OctoMap's to create: the first update goes through updateNode itself.
    const octomap::OcTreeKey key = keyOfMorton(*begin >> 1);
    tree.updateNode(key, (*begin & 1) != 0);
    newly_known_.push_back(key);
    ++begin;
  }
  if (begin != end) descend(tree, tree.getRoot(), 0, begin, end, false);
  codes_.clear();
}

// What updateNodeRecurs does for one key, done for all keys below node at once. created: node
// was created by this pass (so it is not a pruned leaf, and every voxel below it is new).
void BatchedTreeUpdate::descend(octomap::OcTree& tree, octomap::OcTreeNode* node, unsigned depth,
                                const std::uint64_t* begin, const std::uint64_t* end,
                                bool created) {
  if (depth == kTreeDepth) {  // a voxel: exactly one update, keys being unique
    const bool occupied = (*begin & 1) != 0;
    if (created) newly_known_.push_back(keyOfMorton(*begin >> 1));
    if (created || !unchanged(*node, occupied)) {
      tree.updateNodeLogOdds(node, occupied ? hit_log_ : miss_log_);
    }
    return;
  }
  if (!created && !tree.nodeHasChildren(node)) {
    // A pruned leaf: updates that all leave it as it is do not split it (updateNode's early
    // abort); otherwise it is expanded into 8 children of its value, as updateNodeRecurs does.
    if (std::all_of(begin, end, [&](std::uint64_t c) { return unchanged(*node, (c & 1) != 0); })) {
      return;
    }
    tree.expandNode(node);
  }
  const unsigned shift = 3 * (kTreeDepth - 1 - depth) + 1;  // this level's child bits
  for (const std::uint64_t* run = begin; run != end;) {
    const unsigned child = static_cast<unsigned>(*run >> shift) & 7U;
    const std::uint64_t* run_end = run + 1;
    while (run_end != end && (static_cast<unsigned>(*run_end >> shift) & 7U) == child) ++run_end;
    bool child_created = false;
    if (!tree.nodeChildExists(node, child)) {
      tree.createNodeChild(node, child);
      child_created = true;
    }
    descend(tree, tree.getNodeChild(node, child), depth + 1, run, run_end, child_created);
    run = run_end;
  }
  if (!tree.pruneNode(node)) node->updateOccupancyChildren();
}

}  // namespace peacock::env
