#include "planners/frontier/frontier_target_cost.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace peacock::planners {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(FrontierTargetCost, NearestIsThePathLength) {
  TargetCostInput in;
  in.to = {3, 4, 0};
  EXPECT_EQ(targetCost(TargetChoice::nearest, in, 7.5, 5.0, kPi, 1.5), 7.5);
}

TEST(FrontierTargetCost, FuelCostIsTheLargerOfTravelAndTurnTimes) {
  TargetCostInput in;
  in.to = {10, 0, 0};
  // At rest, no heading term: 10 m at 5 m/s = 2 s against a 90 deg turn at 180 deg/s = 0.5 s.
  in.target_yaw = kPi / 2;
  EXPECT_NEAR(targetCost(TargetChoice::fuel_cost, in, 10.0, 5.0, kPi, 1.5), 2.0, 1e-12);
  // A slow yaw-rate limit makes the turn dominate: 90 deg at 30 deg/s = 3 s.
  EXPECT_NEAR(targetCost(TargetChoice::fuel_cost, in, 10.0, 5.0, kPi / 6, 1.5), 3.0, 1e-12);
  // Moving away from the target adds w_dir * pi.
  in.velocity = {-2, 0, 0};
  EXPECT_NEAR(targetCost(TargetChoice::fuel_cost, in, 10.0, 5.0, kPi, 1.5), 2.0 + 1.5 * kPi, 1e-9);
  // The path length enters, not the straight distance.
  in.velocity = {2, 0, 0};
  EXPECT_NEAR(targetCost(TargetChoice::fuel_cost, in, 15.0, 5.0, kPi, 1.5), 3.0, 1e-12);
}

TEST(FrontierTargetCost, YawDifferenceTakesTheShortWay) {
  EXPECT_NEAR(yawDifference(0.1, -0.1), 0.2, 1e-12);
  EXPECT_NEAR(yawDifference(kPi - 0.1, -kPi + 0.1), 0.2, 1e-12);
  EXPECT_NEAR(yawDifference(0.0, 3 * kPi), kPi, 1e-12);
}

}  // namespace
}  // namespace peacock::planners
