#include "planners/planner_registry.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>

#include "env/input_error.hpp"
#include "planners/frontier/frontier_planner.hpp"
#include "planners/peacock/peacock_planner.hpp"

namespace peacock::planners {
namespace {

TEST(PlannerRegistry, ListsPeacockRrtRrtStarAndFrontier) {
  EXPECT_EQ(plannerNames(),
            (std::vector<std::string>{"peacock", "rrt", "rrtstar", "frontier", "mbp"}));
}

TEST(PlannerRegistry, CreatesFrontierWithItsParameters) {
  env::YamlFields fields(YAML::Load("target_choice: nearest\ncluster_min_cells: 8\n"),
                         "scenario.yaml", "planner.params");
  const std::unique_ptr<Planner> planner = createPlanner("frontier", fields);
  ASSERT_NE(planner, nullptr);
  EXPECT_EQ(planner->name(), "frontier");
  const auto* frontier = dynamic_cast<const FrontierPlanner*>(planner.get());
  ASSERT_NE(frontier, nullptr);
  EXPECT_EQ(frontier->params().target_choice, TargetChoice::nearest);
  EXPECT_EQ(frontier->params().cluster_min_cells, 8);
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

// episode.json records the resolved parameters: every key with its value, defaults included.
// For every planner, that text must read back strictly (no unknown key) to the same text.
TEST(PlannerRegistry, EveryPlannersResolvedParametersReadBackToThemselves) {
  for (const std::string& name : plannerNames()) {
    env::YamlFields defaults(YAML::Node(), "params.yaml");
    createPlanner(name, defaults);
    const std::string resolved = defaults.resolvedYaml();
    EXPECT_GE(std::count(resolved.begin(), resolved.end(), '\n'), 5) << name << ": " << resolved;
    env::YamlFields back(YAML::Load(resolved), "resolved.yaml");
    EXPECT_NO_THROW(createPlanner(name, back)) << name;
    EXPECT_EQ(back.resolvedYaml(), resolved) << name;
  }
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
