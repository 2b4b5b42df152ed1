#include "planners/planner_registry.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "env/input_error.hpp"
#include "planners/peacock/peacock_planner.hpp"

namespace peacock::planners {
namespace {

TEST(PlannerRegistry, ListsPeacockRrtAndRrtStar) {
  EXPECT_EQ(plannerNames(), (std::vector<std::string>{"peacock", "rrt", "rrtstar"}));
}

TEST(PlannerRegistry, CreatesPeacockWithItsParameters) {
  env::YamlFields fields(YAML::Load("speed: 4.0\nsecond_step_occupied: branch_only\n"),
                         "scenario.yaml", "planner.params");
  const std::unique_ptr<Planner> planner = createPlanner("peacock", fields);
  ASSERT_NE(planner, nullptr);
  EXPECT_EQ(planner->name(), "peacock");
  const auto* peacock = dynamic_cast<const PeacockPlanner*>(planner.get());
  ASSERT_NE(peacock, nullptr);
  EXPECT_EQ(peacock->params().speed, 4.0);
  EXPECT_EQ(peacock->params().second_step_occupied, SecondStepOccupied::branch_only);
}

TEST(PlannerRegistry, EmptyParametersGiveDefaults) {
  env::YamlFields fields(YAML::Node(), "scenario.yaml", "planner.params");
  const auto planner = createPlanner("peacock", fields);
  EXPECT_EQ(dynamic_cast<const PeacockPlanner&>(*planner).params().speed, 5.0);
}

TEST(PlannerRegistry, UnknownNameListsTheKnownOnes) {
  env::YamlFields fields(YAML::Node(), "scenario.yaml", "planner.params");
  try {
    createPlanner("rrt_star_plus", fields);
    FAIL() << "expected InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.file(), "scenario.yaml");
    EXPECT_EQ(e.field(), "planner");
    const std::string what = e.what();
    EXPECT_NE(what.find("rrt_star_plus"), std::string::npos);
    EXPECT_NE(what.find("peacock"), std::string::npos);
  }
}

TEST(PlannerRegistry, UnknownParameterKeyIsAnInputError) {
  env::YamlFields fields(YAML::Load("speed: 4.0\nbranches: 7\n"), "scenario.yaml",
                         "planner.params");
  try {
    createPlanner("peacock", fields);
    FAIL() << "expected InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "planner.params.branches");
    EXPECT_EQ(e.line(), 2);
  }
}

}  // namespace
}  // namespace peacock::planners
