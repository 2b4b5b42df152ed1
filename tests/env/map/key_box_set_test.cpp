#include "env/map/key_box_set.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace peacock::env {
namespace {

using Key = octomap::OcTreeKey;

std::tuple<int, int, int> asTuple(const Key& k) { return {k[0], k[1], k[2]}; }

std::set<std::tuple<int, int, int>> contents(const KeyBoxSet& set) {
  std::set<std::tuple<int, int, int>> out;
  set.forEach([&](const Key& k) { EXPECT_TRUE(out.insert(asTuple(k)).second); });
  return out;
}

TEST(KeyBoxSet, InsertsEachKeyOnceInsideAndOutsideTheBox) {
  KeyBoxSet set;
  ASSERT_TRUE(set.reset(Key(100, 200, 300), Key(109, 204, 302)));
  EXPECT_TRUE(set.insert(Key(100, 200, 300)));   // a corner
  EXPECT_TRUE(set.insert(Key(109, 204, 302)));   // the other corner
  EXPECT_TRUE(set.insert(Key(105, 201, 301)));   // inside
  EXPECT_FALSE(set.insert(Key(105, 201, 301)));  // again
  EXPECT_TRUE(set.insert(Key(99, 200, 300)));    // just below the box on x
  EXPECT_TRUE(set.insert(Key(100, 205, 300)));   // just above on y
  EXPECT_FALSE(set.insert(Key(99, 200, 300)));
  EXPECT_EQ(set.size(), 5u);
  EXPECT_TRUE(set.contains(Key(105, 201, 301)));
  EXPECT_TRUE(set.contains(Key(99, 200, 300)));
  EXPECT_FALSE(set.contains(Key(105, 201, 302)));
  EXPECT_FALSE(set.contains(Key(0, 0, 0)));
  const std::set<std::tuple<int, int, int>> expected{
      {100, 200, 300}, {109, 204, 302}, {105, 201, 301}, {99, 200, 300}, {100, 205, 300}};
  EXPECT_EQ(contents(set), expected);
}

TEST(KeyBoxSet, ResetEmptiesTheSetForANewBox) {
  KeyBoxSet set;
  ASSERT_TRUE(set.reset(Key(0, 0, 0), Key(63, 63, 63)));
  for (int i = 0; i < 64; ++i) set.insert(Key(i, 63 - i, i / 2));
  set.insert(Key(1000, 0, 0));
  EXPECT_EQ(set.size(), 65u);
  // A smaller box that overlaps the old one: nothing of the old contents remains.
  ASSERT_TRUE(set.reset(Key(10, 10, 10), Key(20, 20, 20)));
  EXPECT_EQ(set.size(), 0u);
  EXPECT_TRUE(contents(set).empty());
  EXPECT_FALSE(set.contains(Key(10, 53, 5)));
  EXPECT_FALSE(set.contains(Key(1000, 0, 0)));
  EXPECT_TRUE(set.insert(Key(20, 20, 20)));
  EXPECT_EQ(contents(set), (std::set<std::tuple<int, int, int>>{{20, 20, 20}}));
}

TEST(KeyBoxSet, ForEachVisitsBoxKeysInBoxOrder) {
  KeyBoxSet set;
  ASSERT_TRUE(set.reset(Key(5, 5, 5), Key(8, 7, 6)));
  const std::vector<Key> keys{Key(8, 7, 6), Key(5, 5, 5), Key(6, 5, 6), Key(7, 6, 5)};
  for (const Key& k : keys) set.insert(k);
  std::vector<std::tuple<int, int, int>> order;
  set.forEach([&](const Key& k) { order.push_back(asTuple(k)); });
  // x fastest, then y, then z.
  const std::vector<std::tuple<int, int, int>> expected{{5, 5, 5}, {7, 6, 5}, {6, 5, 6}, {8, 7, 6}};
  EXPECT_EQ(order, expected);
}

TEST(KeyBoxSet, RefusesBoxesTooLargeOrInverted) {
  KeyBoxSet set;
  EXPECT_FALSE(set.reset(Key(0, 0, 0), Key(0xFFFF, 0xFFFF, 0)));  // 2^32 cells
  EXPECT_FALSE(set.reset(Key(5, 0, 0), Key(4, 0, 0)));
  EXPECT_TRUE(set.reset(Key(0, 0, 0), Key(255, 255, 255)));  // 2^24 cells: the limit
  EXPECT_TRUE(set.insert(Key(255, 255, 255)));
  EXPECT_TRUE(set.contains(Key(255, 255, 255)));
}

}  // namespace
}  // namespace peacock::env

namespace peacock::env {
namespace {

TEST(KeyBoxSet, ForEachNotInSkipsTheOtherSetsKeys) {
  KeyBoxSet a;
  KeyBoxSet b;
  const Key lo(1000, 2000, 3000);
  const Key hi(1070, 2003, 3001);  // rows of 71 keys: two words each
  ASSERT_TRUE(a.reset(lo, hi));
  ASSERT_TRUE(b.reset(lo, hi));
  for (int x = 1000; x <= 1070; x += 3) a.insert(Key(x, 2002, 3001));
  for (int x = 1000; x <= 1070; x += 2) b.insert(Key(x, 2002, 3001));
  a.insert(Key(5, 5, 5));  // outside, not in b
  a.insert(Key(6, 6, 6));  // outside, in b
  b.insert(Key(6, 6, 6));
  std::set<std::tuple<int, int, int>> expected;
  for (int x = 1000; x <= 1070; x += 3) {
    if (x % 2 != 0) expected.insert({x, 2002, 3001});
  }
  expected.insert({5, 5, 5});
  std::set<std::tuple<int, int, int>> got;
  a.forEachNotIn(b, [&](const Key& k) { got.insert(asTuple(k)); });
  EXPECT_EQ(got, expected);

  KeyBoxSet other_box;
  ASSERT_TRUE(other_box.reset(lo, Key(1070, 2003, 3002)));
  EXPECT_THROW(a.forEachNotIn(other_box, [](const Key&) {}), std::logic_error);
}

}  // namespace
}  // namespace peacock::env
