#include "env/core/aabb.hpp"

#include <gtest/gtest.h>

namespace peacock::env {
namespace {

TEST(Aabb, ContainsIsClosedAndVolumeClampsEmptyBoxes) {
  const Aabb b = Aabb{{0, 0, 0}, {2, 3, 4}};
  EXPECT_TRUE(b.contains({0, 3, 4}));  // on the boundary
  EXPECT_FALSE(b.contains({2.0001, 1, 1}));
  EXPECT_EQ(b.volume(), 24.0);
  EXPECT_TRUE(b.valid());
  const Aabb flat = Aabb{{0, 0, 0}, {2, 0, 4}};
  EXPECT_FALSE(flat.valid());
  EXPECT_EQ((Aabb{{1, 1, 1}, {0, 2, 2}}.volume()), 0.0);
}

TEST(Aabb, UnionsAndTheUnlimitedEmptyFlightVolume) {
  const std::vector<Aabb> two = {Aabb{{0, 0, 0}, {1, 1, 1}}, Aabb{{5, 5, 5}, {6, 6, 6}}};
  EXPECT_TRUE(insideAny(two, {5.5, 5.5, 5.5}));
  EXPECT_FALSE(insideAny(two, {3, 3, 3}));
  EXPECT_FALSE(insideAny({}, {0, 0, 0}));  // an empty union holds nothing
  EXPECT_TRUE(withinFlightVolume(two, {0.5, 0.5, 0.5}));
  EXPECT_FALSE(withinFlightVolume(two, {3, 3, 3}));
  EXPECT_TRUE(withinFlightVolume({}, {1e6, -1e6, 3}));  // an empty flight volume: no limit
}

}  // namespace
}  // namespace peacock::env
