#include "planners/planner_registry.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bench/sim/planner_context.hpp"
#include "env/core/input_error.hpp"
#include "env/scenario/scenario.hpp"
#include "planners/frontier/frontier_planner.hpp"
#include "planners/peacock/peacock_planner.hpp"
#include "tests/planners/common/hand_map.hpp"

namespace peacock::planners {
namespace {

TEST(PlannerRegistry, ListsPeacockRrtRrtStarAndFrontier) {
  EXPECT_EQ(plannerNames(),
            (std::vector<std::string>{"peacock", "rrt", "rrtstar", "frontier", "mbp"}));
}

// Each planner's doc page holds the Markdown its parameter table generates, so the docs cannot
// drift from the reader: regenerate with `peacock-bench planners --table NAME`.
TEST(PlannerRegistry, EveryDocPageHoldsItsGeneratedParameterTable) {
  const std::string begin = "<!-- parameter table: begin -->\n";
  const std::string end = "<!-- parameter table: end -->";
  for (const std::string& name : plannerNames()) {
    ASSERT_FALSE(plannerDoc(name).empty()) << name;
    const std::filesystem::path page = std::filesystem::path(PEACOCK_SOURCE_DIR) / plannerDoc(name);
    std::ifstream in(page);
    ASSERT_TRUE(in) << page;
    std::stringstream text;
    text << in.rdbuf();
    const std::string doc = text.str();
    const auto from = doc.find(begin);
    const auto to = doc.find(end);
    ASSERT_NE(from, std::string::npos) << page;
    ASSERT_NE(to, std::string::npos) << page;
    EXPECT_EQ(doc.substr(from + begin.size(), to - from - begin.size()),
              plannerParameterTable(name))
        << page << " is stale: paste `peacock-bench planners --table " << name << "` between its "
        << "parameter table markers";
  }
  EXPECT_THROW(plannerParameterTable("rrrt"), env::InputError);
}

// The reader is the table: reading the defaults resolves exactly the table's keys, once each and
// in its order, so the record of a run lists every parameter the docs list.
TEST(PlannerRegistry, EveryPlannerReadsExactlyItsTableKeys) {
  for (const std::string& name : plannerNames()) {
    env::YamlFields fields(YAML::Node(YAML::NodeType::Map), "defaults");
    createPlanner(name, fields);
    std::vector<std::string> resolved;
    std::istringstream lines(fields.resolvedYaml());
    for (std::string line; std::getline(lines, line);)
      resolved.push_back(line.substr(0, line.find(':')));
    std::vector<std::string> documented;
    std::istringstream rows(plannerParameterTable(name));
    for (std::string row; std::getline(rows, row);) {
      if (row.rfind("| `", 0) != 0) continue;
      documented.push_back(row.substr(3, row.find('`', 3) - 3));
    }
    EXPECT_EQ(resolved, documented) << name;
    std::vector<std::string> unique = documented;
    std::sort(unique.begin(), unique.end());
    EXPECT_EQ(std::adjacent_find(unique.begin(), unique.end()), unique.end()) << name;
  }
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
  EXPECT_EQ(dynamic_cast<const PeacockPlanner&>(*planner).params().speed, 4.0);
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

// The harness's rule (docs/fair_baselines.md): at its defaults every registered
// planner plans with the scenario's speed and acceleration limits, or refuses the scenario at setup
// with a named field; it never plans with lower limits of its own.
TEST(PlannerLimits, EveryPlannerAtItsDefaultsPlansWithTheScenariosLimits) {
  int checked = 0;
  int scenarios = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(PEACOCK_SOURCE_DIR) + "/env/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const env::Scenario scenario = env::loadScenario(entry.path());
    ++scenarios;
    for (const std::string& name : plannerNames()) {
      env::YamlFields defaults(YAML::Node(), "params.yaml");
      const std::unique_ptr<Planner> planner = createPlanner(name, defaults);
      const std::string where = name + " on " + entry.path().filename().string();
      try {
        planner->setup(bench::plannerContext(scenario, 0));
      } catch (const env::InputError& e) {
        // Peacock's nominal 4 m/s above a slower scenario's limit: refused, named.
        EXPECT_EQ(name, "peacock") << where << ": " << e.what();
        EXPECT_EQ(e.field(), "speed") << where;
        EXPECT_LT(scenario.max_speed, 4.0) << where;
        continue;
      }
      const PlannerLimits limits = planner->effectiveLimits();
      EXPECT_EQ(limits.max_speed, scenario.max_speed) << where;
      EXPECT_EQ(limits.max_acceleration, scenario.max_acceleration) << where;
      ++checked;
    }
  }
  // Every planner on every committed scenario but peacock on the 2.5 m/s one.
  EXPECT_GE(scenarios, 7);
  EXPECT_EQ(checked, 5 * scenarios - 1);
}

// A lower limit is a labelled variant's parameter, reported as such; a higher one is refused.
TEST(PlannerLimits, AParameterMayOnlyLowerALimit) {
  const env::Scenario maze =
      env::loadScenario(std::string(PEACOCK_SOURCE_DIR) + "/env/scenarios/paper_maze.yaml");
  env::YamlFields lower(YAML::Load("max_acceleration: 2.0\nmax_speed: 1.75\n"), "params.yaml");
  const std::unique_ptr<Planner> mbp = createPlanner("mbp", lower);
  mbp->setup(bench::plannerContext(maze, 0));
  EXPECT_EQ(mbp->effectiveLimits().max_acceleration, 2.0);
  EXPECT_EQ(mbp->effectiveLimits().max_speed, 1.75);
  env::YamlFields higher(YAML::Load("max_acceleration: 12.0\n"), "params.yaml");
  const std::unique_ptr<Planner> fast = createPlanner("mbp", higher);
  try {
    fast->setup(bench::plannerContext(maze, 0));
    ADD_FAILURE() << "a max_acceleration above the scenario's was accepted";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "max_acceleration");
  }
  // Peacock with its checks off keeps neither limit, and says so.
  env::YamlFields unchecked(YAML::Load("speed_check: false\nacceleration_check: false\n"),
                            "params.yaml");
  const std::unique_ptr<Planner> peacock = createPlanner("peacock", unchecked);
  peacock->setup(bench::plannerContext(maze, 0));
  EXPECT_TRUE(std::isinf(peacock->effectiveLimits().max_speed));
  EXPECT_TRUE(std::isinf(peacock->effectiveLimits().max_acceleration));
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

// The fuzz target planner_params' findings that are too slow for the fuzz build's pass
// (tests/fuzz/findings/planner_params/<planner>_<what>.yaml) fly here, in the build under test:
// parameters, setup and one plan on the target's small room end in a plan or an InputError.
TEST(PlannerRegistry, FuzzFindingsReplayInRelease) {
  const std::filesystem::path folder =
      std::filesystem::path(PEACOCK_SOURCE_DIR) / "tests/fuzz/findings/planner_params";
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string file = entry.path().filename().string();
    const std::string planner = file.substr(0, file.find('_'));
    SCOPED_TRACE(file);
    env::OccupancyMap map(common::testing::handMapParams());
    common::testing::markFreeBox(map, {4.0, 1.0, 0.5}, {8.0, 5.0, 2.5});
    PlannerContext context;
    context.map_bounds = {{0, 0, 0}, {12, 6, 3}};
    context.flight_volume = {context.map_bounds};
    context.goal_region = {{100, 100, 100}, {101, 101, 101}};
    context.camera.max_range = 5.0;
    context.seed = 7;
    try {
      env::YamlFields params(YAML::LoadFile(entry.path().string()), entry.path().string());
      const std::unique_ptr<Planner> created = createPlanner(planner, params);
      created->setup(context);
      env::VehicleState state;
      state.position = {6.0, 3.0, 1.5};
      created->plan({state, map, 0.0, nullptr});
    } catch (const env::InputError&) {
      // refused with a message: as good an outcome as a plan
    }
    ++replayed;
  }
  EXPECT_GE(replayed, 1);
}

}  // namespace
}  // namespace peacock::planners
