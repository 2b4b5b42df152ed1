#include "planners/planner.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace peacock::planners {
namespace {

// The names episode records and tables use: one per status, none "unknown".
TEST(PlanStatus, EveryStatusHasItsOwnName) {
  const PlanStatus all[] = {PlanStatus::ok, PlanStatus::recovery, PlanStatus::no_informative_move,
                            PlanStatus::no_feasible_move, PlanStatus::failed};
  std::set<std::string> names;
  for (const PlanStatus status : all) names.insert(toString(status));
  EXPECT_EQ(names, (std::set<std::string>{"ok", "recovery", "no_informative_move",
                                          "no_feasible_move", "failed"}));
}

TEST(Planner, LimitsComeFromTheContext) {
  PlannerContext c;
  c.max_speed = 2.0;
  c.max_acceleration = 3.0;
  c.max_yaw_rate = 0.7;
  const env::MotionLimits l = limitsOf(c);
  EXPECT_EQ(l.max_speed, 2.0);
  EXPECT_EQ(l.max_acceleration, 3.0);
  EXPECT_EQ(l.max_yaw_rate, 0.7);
}

}  // namespace
}  // namespace peacock::planners
