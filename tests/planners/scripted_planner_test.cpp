#include "planners/scripted_planner.hpp"

#include <gtest/gtest.h>

namespace peacock::planners {
namespace {

TEST(ScriptedPlanner, ReturnsThePathOnceThenNothingInformative) {
  env::PolynomialSegment segment;
  segment.duration = 3.0;
  segment.coefficients.col(1) = Eigen::Vector3d(1, 0, 0);
  const env::Trajectory path({segment});
  ScriptedPlanner planner(path);
  planner.setup({});
  env::VehicleState state;
  const env::OccupancyMap map{env::MapParams{}};
  const PlanResult first = planner.plan({state, map, 0.0});
  EXPECT_EQ(first.status, PlanStatus::ok);
  EXPECT_EQ(first.replan_after, 3.0);
  EXPECT_EQ(first.trajectory.sample(2.0).position, Eigen::Vector3d(2, 0, 0));
  const PlanResult second = planner.plan({state, map, 3.0});
  EXPECT_EQ(second.status, PlanStatus::no_informative_move);
  planner.setup({});  // a new episode starts over
  EXPECT_EQ(planner.plan({state, map, 0.0}).status, PlanStatus::ok);
}

}  // namespace
}  // namespace peacock::planners
