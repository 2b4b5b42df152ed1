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

}  // namespace
}  // namespace peacock::planners
