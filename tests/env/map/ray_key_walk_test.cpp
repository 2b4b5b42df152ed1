#include "env/map/ray_key_walk.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>

namespace peacock::env {
namespace {

std::set<std::tuple<int, int, int>> keysOf(const KeyBoxSet& set) {
  std::set<std::tuple<int, int, int>> out;
  set.forEach([&](const octomap::OcTreeKey& k) { out.insert({k[0], k[1], k[2]}); });
  return out;
}

// Against computeRayKeys on rays of every direction and length, from origins on and off voxel
// boundaries and from cell centres to cell centres (as discretized insertion casts them).
TEST(RayKeyWalk, SameKeysAsComputeRayKeys) {
  octomap::OcTree tree(0.5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> coordinate(-20.0F, 20.0F);
  std::uniform_int_distribution<int> cell(-40, 40);
  octomap::KeyRay ray;
  octomap::KeyRay scratch;
  KeyBoxSet walked;
  std::size_t keys = 0;
  for (int i = 0; i < 20000; ++i) {
    octomap::point3d origin(coordinate(rng), coordinate(rng), coordinate(rng));
    octomap::point3d end(coordinate(rng), coordinate(rng), coordinate(rng));
    if (i % 4 == 1) origin = octomap::point3d(0.5F * cell(rng), 0.5F * cell(rng), 1.0F);
    if (i % 4 == 2) end = tree.keyToCoord(tree.coordToKey(end));  // a cell centre
    if (i % 4 == 3)
      end = octomap::point3d(origin.x(), origin.y() + 7.3F, origin.z());  // on an axis
    // A box around the ray, one cell wider than its ends' cells (keys outside it would still
    // count, through the set's hash set).
    const octomap::OcTreeKey a = tree.coordToKey(origin);
    const octomap::OcTreeKey b = tree.coordToKey(end);
    octomap::OcTreeKey lo;
    octomap::OcTreeKey hi;
    for (unsigned j = 0; j < 3; ++j) {
      lo[j] = static_cast<octomap::key_type>(std::min(a[j], b[j]) - 1);
      hi[j] = static_cast<octomap::key_type>(std::max(a[j], b[j]) + 1);
    }
    ASSERT_TRUE(walked.reset(lo, hi));
    ASSERT_TRUE(tree.computeRayKeys(origin, end, ray));
    insertRayKeys(tree, origin, end, walked, scratch);
    std::set<std::tuple<int, int, int>> expected;
    for (const octomap::OcTreeKey& k : ray) expected.insert({k[0], k[1], k[2]});
    ASSERT_EQ(keysOf(walked), expected) << "ray " << i;
    keys += expected.size();
  }
  EXPECT_GT(keys, 500000u);
}

// The walk moves a bit index while the key is in the box; a ray that starts or ends outside
// it takes the key-by-key path, whose keys outside the box go to the set's hash set. Both must
// give computeRayKeys' keys: boxes here hold only the origin's or only the end's part of a ray.
TEST(RayKeyWalk, SameKeysWhenTheRayLeavesTheBox) {
  octomap::OcTree tree(0.5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coordinate(-20.0F, 20.0F);
  octomap::KeyRay ray;
  octomap::KeyRay scratch;
  KeyBoxSet walked;
  std::size_t outside = 0;
  for (int i = 0; i < 4000; ++i) {
    const octomap::point3d origin(coordinate(rng), coordinate(rng), coordinate(rng));
    const octomap::point3d end(coordinate(rng), coordinate(rng), coordinate(rng));
    const octomap::OcTreeKey a = tree.coordToKey(origin);
    const octomap::OcTreeKey b = tree.coordToKey(end);
    const octomap::OcTreeKey& kept = i % 2 == 0 ? a : b;  // the end of the ray the box holds
    octomap::OcTreeKey lo;
    octomap::OcTreeKey hi;
    for (unsigned j = 0; j < 3; ++j) {
      const int mid = (a[j] + b[j]) / 2;
      lo[j] = static_cast<octomap::key_type>(std::min<int>(kept[j], mid) - 1);
      hi[j] = static_cast<octomap::key_type>(std::max<int>(kept[j], mid) + 1);
    }
    ASSERT_TRUE(walked.reset(lo, hi));
    ASSERT_TRUE(tree.computeRayKeys(origin, end, ray));
    insertRayKeys(tree, origin, end, walked, scratch);
    std::set<std::tuple<int, int, int>> expected;
    for (const octomap::OcTreeKey& k : ray) {
      expected.insert({k[0], k[1], k[2]});
      if (walked.contains(k)) outside += walked.indexOf(k) == KeyBoxSet::npos ? 1 : 0;
    }
    ASSERT_EQ(keysOf(walked), expected) << "ray " << i;
  }
  EXPECT_GT(outside, 10000u);
}

TEST(RayKeyWalk, OutOfRangeEndYieldsNothing) {
  octomap::OcTree tree(0.5);
  KeyBoxSet walked;
  octomap::KeyRay scratch;
  ASSERT_TRUE(walked.reset(octomap::OcTreeKey(0, 0, 0), octomap::OcTreeKey(63, 63, 63)));
  insertRayKeys(tree, octomap::point3d(0, 0, 0), octomap::point3d(1e5F, 0, 0), walked, scratch);
  EXPECT_EQ(walked.size(), 0u);
  // One cell: no key either.
  insertRayKeys(tree, octomap::point3d(0.1F, 0.1F, 0.1F), octomap::point3d(0.2F, 0.2F, 0.2F),
                walked, scratch);
  EXPECT_EQ(walked.size(), 0u);
}

}  // namespace
}  // namespace peacock::env
