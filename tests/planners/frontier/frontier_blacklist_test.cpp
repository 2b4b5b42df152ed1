#include "planners/frontier/frontier_blacklist.hpp"

#include <gtest/gtest.h>

namespace peacock::planners {
namespace {

TEST(FrontierBlacklist, ExcludesABallUntilItExpires) {
  FrontierBlacklist blacklist(1.0, 30.0);
  EXPECT_FALSE(blacklist.contains({0, 0, 0}, 0.0));
  blacklist.add({1.0, 2.0, 3.0}, 10.0);
  EXPECT_TRUE(blacklist.contains({1.0, 2.0, 3.0}, 10.0));
  EXPECT_TRUE(blacklist.contains({1.0, 2.9, 3.0}, 39.9));
  EXPECT_FALSE(blacklist.contains({1.0, 3.1, 3.0}, 11.0));  // outside the radius
  EXPECT_FALSE(blacklist.contains({1.0, 2.0, 3.0}, 40.0));  // expired
  EXPECT_EQ(blacklist.size(), 1u);
  blacklist.expire(39.0);
  EXPECT_EQ(blacklist.size(), 1u);
  blacklist.expire(40.0);
  EXPECT_EQ(blacklist.size(), 0u);
}

}  // namespace
}  // namespace peacock::planners
