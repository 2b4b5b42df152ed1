#include "planners/rrt/rrt_params.hpp"

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>
#include <fstream>
#include <sstream>
#include <string>

#include "env/core/input_error.hpp"

namespace peacock::planners {
namespace {

RrtParams fromYaml(const std::string& text) {
  env::YamlFields fields(YAML::Load(text), "scenario.yaml", "planner.params");
  return rrtParamsFromYaml(fields);
}

TEST(RrtParams, DefaultsAreValidAndFollowNbvp) {
  const RrtParams p;
  EXPECT_TRUE(validate(p).empty());
  EXPECT_EQ(p.initial_nodes, 15);          // NBVP tree/initial_iterations
  EXPECT_EQ(p.cutoff_nodes, 200);          // NBVP tree/cuttoff_iterations
  EXPECT_EQ(p.lambda_per_extension, 0.5);  // NBVP gain/degressive_coeff x its 1 m extension
  EXPECT_EQ(p.gain_range, 0.0);            // the sensor's range, as frontier and mbp
  EXPECT_EQ(p.execution, common::ExecutionPattern::continuous);
  EXPECT_EQ(p.gain_unknown, 1.0);  // NBVP gain/unmapped
  EXPECT_EQ(p.gain_free, 0.0);
  EXPECT_EQ(p.gain_occupied, 0.0);
  EXPECT_EQ(p.replan_lead_time, 0.3);  // tuned on the maze (README)
}

TEST(RrtParams, EveryKeyIsReadAndEmptyGivesDefaults) {
  const RrtParams p = fromYaml(
      "extension_range: 2.0\ninitial_nodes: 20\ncutoff_nodes: 300\nmax_samples: 100\n"
      "clearance: 0.2\nmotion_step: 0.1\ngain_range: 6\ngain_unknown: 2\ngain_free: 0.5\n"
      "gain_occupied: 0.25\nlambda_per_extension: 0.1\nexecute_length: 4\nreplan_lead_time: 0.3\n"
      "execution: stop_and_go\nyaw_samples: 3\nvalue_rewiring: false\nrewire_neighbours: 5\n"
      "anchor_at_reference: false\nrewire_factor: 1.5\nmax_infeasible_cycles: 3\n"
      "hold_duration: 0.25\nrecovery_yaw_step_deg: -45\n");
  EXPECT_EQ(p.extension_range, 2.0);
  EXPECT_EQ(p.initial_nodes, 20);
  EXPECT_EQ(p.cutoff_nodes, 300);
  EXPECT_EQ(p.max_samples, 100);
  EXPECT_EQ(p.clearance, 0.2);
  EXPECT_EQ(p.motion_step, 0.1);
  EXPECT_EQ(p.gain_range, 6.0);
  EXPECT_EQ(p.gain_unknown, 2.0);
  EXPECT_EQ(p.gain_free, 0.5);
  EXPECT_EQ(p.gain_occupied, 0.25);
  EXPECT_EQ(p.lambda_per_extension, 0.1);
  EXPECT_EQ(p.execution, common::ExecutionPattern::stop_and_go);
  EXPECT_EQ(p.yaw_samples, 3);
  EXPECT_FALSE(p.value_rewiring);
  EXPECT_EQ(p.rewire_neighbours, 5);
  EXPECT_EQ(p.execute_length, 4.0);
  EXPECT_EQ(p.replan_lead_time, 0.3);
  EXPECT_FALSE(p.anchor_at_reference);
  EXPECT_EQ(p.rewire_factor, 1.5);
  EXPECT_EQ(p.max_infeasible_cycles, 3);
  EXPECT_EQ(p.hold_duration, 0.25);
  EXPECT_EQ(p.recovery_yaw_step_deg, -45.0);
  EXPECT_EQ(fromYaml("{}").extension_range, RrtParams{}.extension_range);
}

TEST(RrtParams, UnknownKeyNamesItsLine) {
  try {
    fromYaml("lambda_per_extension: 0.5\nextension: 2\n");
    FAIL() << "expected InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "planner.params.extension");
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(RrtParams, SizesOfAPlanningCycleAreBounded) {
  const auto fieldsOf = [](auto change) {
    RrtParams p;
    change(p);
    std::string out;
    for (const ParamProblem& problem : validate(p)) out += problem.field + ";";
    return out;
  };
  EXPECT_EQ(fieldsOf([](RrtParams&) {}), "");
  EXPECT_EQ(fieldsOf([](RrtParams& p) { p.cutoff_nodes = 2147483647; }), "cutoff_nodes;");
  EXPECT_EQ(fieldsOf([](RrtParams& p) { p.max_samples = 2147483647; }), "max_samples;");
  EXPECT_EQ(fieldsOf([](RrtParams& p) { p.gain_range = 1e6; }), "gain_range;");
  EXPECT_EQ(fieldsOf([](RrtParams& p) { p.motion_step = 1e-9; }), "motion_step;");
  EXPECT_EQ(fieldsOf([](RrtParams& p) { p.hold_duration = 1e6; }), "hold_duration;");
  EXPECT_EQ(fieldsOf([](RrtParams& p) { p.clearance = 1.01; }), "clearance;");
  EXPECT_EQ(fieldsOf([](RrtParams& p) { p.recovery_yaw_step_deg = 181.0; }),
            "recovery_yaw_step_deg;");
  EXPECT_EQ(fieldsOf([](RrtParams& p) { p.recovery_yaw_step_deg = 0.0; }), "");
}

// planner_params_fuzz's timeout (tests/fuzz/corpus/planner_params/timeout_rrt_clearance.yaml,
// committed as found: the first byte picks rrt): clearance 5.1 m made one cycle take minutes.
TEST(RrtParams, TheFuzzedClearanceTimeoutIsRefused) {
  std::ifstream in(PEACOCK_SOURCE_DIR
                   "/tests/fuzz/corpus/planner_params/timeout_rrt_clearance.yaml",
                   std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_EQ(text.str().front(), '\x01');  // rrt in planner_params_fuzz's registry order
  env::YamlFields fields(YAML::Load(text.str().substr(1)), "timeout_rrt_clearance.yaml");
  try {
    rrtParamsFromYaml(fields);
    ADD_FAILURE() << "accepted";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "clearance") << e.what();
  }
}

TEST(RrtParams, NonPositiveRangesAndBudgetsAreInputErrors) {
  for (const char* bad :
       {"extension_range: 0", "gain_range: -1", "initial_nodes: 0", "cutoff_nodes: 10",
        "max_samples: 0", "lambda_per_extension: -0.1", "execution: stop", "lambda: 0.5",
        "yaw_samples: -1", "yaw_samples: 37", "rewire_neighbours: 0", "execute_length: .nan",
        "rewire_factor: 0", "max_infeasible_cycles: 0", "hold_duration: 0",
        "gain_unknown: 0\ngain_free: 0\ngain_occupied: 0"}) {
    EXPECT_THROW(fromYaml(bad), env::InputError) << bad;
  }
  try {
    fromYaml("cutoff_nodes: 10");
    FAIL();
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "planner.params.cutoff_nodes");
    EXPECT_NE(std::string(e.what()).find("initial_nodes"), std::string::npos);
  }
}

}  // namespace
}  // namespace peacock::planners
