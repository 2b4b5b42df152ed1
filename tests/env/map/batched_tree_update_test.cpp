#include "env/map/batched_tree_update.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace peacock::env {
namespace {

using Key = octomap::OcTreeKey;

// FNV-1a of the tree's full serialization (every node's value and children): equal trees, equal
// hashes; a failure prints two numbers, not megabytes.
std::uint64_t treeHash(const octomap::OcTree& tree) {
  std::stringstream s;
  tree.write(s);
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : s.str()) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

// An empty tree with the paper's Table 2 sensor model.
struct Table2Tree : octomap::OcTree {
  Table2Tree() : octomap::OcTree(0.5) {
    setProbHit(0.65);
    setProbMiss(0.35);
    setClampingThresMin(0.1192);
    setClampingThresMax(0.971);
  }
};

struct Update {
  Key key;
  bool occupied;
};

// Applies updates one by one to reference (updateNode, as OctoMap's insertion does) and as one
// batch to batched; checks the trees are equal byte for byte (every node, inner values and
// pruning included) and that newlyKnown() lists exactly the keys unknown before.
void applyBoth(octomap::OcTree& reference, octomap::OcTree& batched,
               const std::vector<Update>& updates, BatchedTreeUpdate& batch) {
  std::vector<std::uint64_t> unknown;
  for (const Update& u : updates) {
    if (reference.search(u.key) == nullptr) unknown.push_back(BatchedTreeUpdate::mortonCode(u.key));
  }
  for (const Update& u : updates) reference.updateNode(u.key, u.occupied);
  for (const Update& u : updates) batch.add(u.key, u.occupied);
  batch.apply(batched);
  EXPECT_EQ(batch.size(), 0u);
  EXPECT_EQ(reference.size(), batched.size());
  EXPECT_EQ(treeHash(reference), treeHash(batched));
  std::vector<std::uint64_t> reported;
  for (const Key& k : batch.newlyKnown()) reported.push_back(BatchedTreeUpdate::mortonCode(k));
  std::sort(unknown.begin(), unknown.end());
  EXPECT_EQ(reported, unknown);  // Morton order
}

TEST(BatchedTreeUpdate, MortonCodeRoundTripsAndHoldsTheChildIndex) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> any(0, 0xFFFF);
  for (int i = 0; i < 1000; ++i) {
    const Key key(static_cast<octomap::key_type>(any(rng)),
                  static_cast<octomap::key_type>(any(rng)),
                  static_cast<octomap::key_type>(any(rng)));
    const std::uint64_t code = BatchedTreeUpdate::mortonCode(key);
    EXPECT_LT(code, std::uint64_t{1} << 48);
    EXPECT_EQ(BatchedTreeUpdate::keyOfMorton(code), key);
    for (unsigned level = 0; level < 16; ++level) {
      EXPECT_EQ((code >> (3 * level)) & 7,
                std::uint64_t{octomap::computeChildIdx(key, static_cast<int>(level))});
    }
  }
}

TEST(BatchedTreeUpdate, EmptyTreeAndEmptyBatch) {
  Table2Tree reference;
  Table2Tree batched;
  BatchedTreeUpdate batch;
  batch.apply(batched);
  EXPECT_EQ(batched.getRoot(), nullptr);
  EXPECT_TRUE(batch.newlyKnown().empty());
  applyBoth(reference, batched, {{Key(32768, 32768, 32768), true}}, batch);
  applyBoth(reference, batched, {}, batch);
  EXPECT_EQ(reference.size(), 17u);  // the root and one path of 16
}

TEST(BatchedTreeUpdate, AWholeBlockIsPrunedAsByOneByOneUpdates) {
  Table2Tree reference;
  Table2Tree batched;
  BatchedTreeUpdate batch;
  // A 4 x 4 x 4 aligned block of free cells, four times: it clamps and prunes to one leaf.
  std::vector<Update> block;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y)
      for (int z = 0; z < 4; ++z) block.push_back({Key(32768 + x, 32768 + y, 32768 + z), false});
  for (int round = 0; round < 5; ++round) applyBoth(reference, batched, block, batch);
  EXPECT_LT(reference.size(), 20u);
  // One hit in the pruned block splits it again, in both.
  applyBoth(reference, batched, {{Key(32769, 32770, 32771), true}}, batch);
  // Free updates on the clamped pruned block leave it whole (updateNode's early abort).
  applyBoth(reference, batched, {{Key(32770, 32768, 32768), false}}, batch);
}

// Random frames over a box across the key space's centre (where all 8 top-level children
// meet): mostly free updates, so cells clamp and blocks prune, with hits splitting them again.
TEST(BatchedTreeUpdate, RandomFramesGiveTheSameTreeAsOneByOneUpdates) {
  Table2Tree reference;
  Table2Tree batched;
  BatchedTreeUpdate batch;
  std::mt19937 rng(12);
  std::vector<Key> box;
  for (int x = 32760; x < 32776; ++x)
    for (int y = 32762; y < 32774; ++y)
      for (int z = 32764; z < 32772; ++z)
        box.push_back(Key(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                          static_cast<octomap::key_type>(z)));
  std::bernoulli_distribution hit(0.1);
  for (int frame = 0; frame < 40; ++frame) {
    std::shuffle(box.begin(), box.end(), rng);
    const std::size_t n = 200 + (static_cast<std::size_t>(frame) * 97) % (box.size() - 200);
    std::vector<Update> updates;
    for (std::size_t i = 0; i < n; ++i) updates.push_back({box[i], hit(rng)});
    applyBoth(reference, batched, updates, batch);
    if (HasFailure()) FAIL() << "frame " << frame;
  }
  std::size_t pruned = 0;
  for (auto it = reference.begin_leafs(); it != reference.end_leafs(); ++it) {
    pruned += it.getDepth() < 16 ? 1 : 0;
  }
  EXPECT_GT(pruned, 0u);  // the test did exercise pruning
}

}  // namespace
}  // namespace peacock::env
