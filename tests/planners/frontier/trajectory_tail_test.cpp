#include "planners/frontier/trajectory_tail.hpp"

#include <gtest/gtest.h>

#include "planners/min_snap.hpp"

namespace peacock::planners {
namespace {

env::Trajectory twoSegments() {
  BoundaryState a, b, c;
  b.position = {3.0, 1.0, 0.5};
  b.velocity = {1.0, 0.5, 0.0};
  c.position = {5.0, -2.0, 1.0};
  env::PolynomialSegment first = minSnapSegment(a, b, 2.0);
  env::PolynomialSegment second = minSnapSegment(b, c, 1.5);
  second.explicit_yaw = true;
  second.yaw_coefficients << 0.2, 0.3, -0.1, 0.05, 0.0, 0.0, 0.0, 0.0;
  return env::Trajectory({first, second});
}

void expectSame(const env::ReferenceSample& a, const env::ReferenceSample& b) {
  EXPECT_LT((a.position - b.position).norm(), 1e-9);
  EXPECT_LT((a.velocity - b.velocity).norm(), 1e-9);
  EXPECT_LT((a.acceleration - b.acceleration).norm(), 1e-8);
  EXPECT_LT((a.jerk - b.jerk).norm(), 1e-7);
  EXPECT_EQ(a.explicit_yaw, b.explicit_yaw);
  if (a.explicit_yaw) {
    EXPECT_NEAR(a.yaw, b.yaw, 1e-9);
    EXPECT_NEAR(a.yaw_rate, b.yaw_rate, 1e-9);
  }
}

TEST(TrajectoryTail, FollowsTheOriginalFromTheCutOn) {
  const env::Trajectory whole = twoSegments();
  for (double from : {0.0, 0.7, 2.0, 2.6}) {
    const env::Trajectory tail = trajectoryTail(whole, from);
    ASSERT_FALSE(tail.empty());
    EXPECT_NEAR(tail.duration(), whole.duration() - from, 1e-12);
    for (double s = 0.0; s <= tail.duration(); s += 0.05) {
      expectSame(tail.sample(s), whole.sample(from + s));
    }
  }
  EXPECT_EQ(trajectoryTail(whole, 0.7).segments().size(), 2u);
  EXPECT_EQ(trajectoryTail(whole, 2.6).segments().size(), 1u);
}

TEST(TrajectoryTail, NothingRemainsAtTheEnd) {
  const env::Trajectory whole = twoSegments();
  EXPECT_TRUE(trajectoryTail(whole, whole.duration()).empty());
  EXPECT_TRUE(trajectoryTail(whole, whole.duration() + 1.0).empty());
  EXPECT_TRUE(trajectoryTail(env::Trajectory(), 0.0).empty());
}

}  // namespace
}  // namespace peacock::planners
