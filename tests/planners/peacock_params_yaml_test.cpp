#include "planners/peacock/peacock_params_yaml.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "planners/peacock/peacock_planner.hpp"

namespace peacock::planners {
namespace {

TEST(PeacockParamsYaml, ListsEveryKeyTheReaderAccepts) {
  const YAML::Node node = YAML::Load(peacockParamsYaml(PeacockParams{}));
  // Every key the parameter reader knows (peacock_params.cpp), in the struct's order.
  const std::vector<std::string> keys = {"speed",
                                         "period",
                                         "yaw_count",
                                         "yaw_min_deg",
                                         "yaw_max_deg",
                                         "pitch_count",
                                         "pitch_min_deg",
                                         "pitch_max_deg",
                                         "rest_start_period_factor",
                                         "branch_count",
                                         "branch_min_deg",
                                         "branch_max_deg",
                                         "sample_spacing",
                                         "search_depth",
                                         "score_free",
                                         "score_unknown",
                                         "second_step_occupied",
                                         "safety_check",
                                         "safety_margin",
                                         "safety_search_depth",
                                         "unknown_first_step_blocks",
                                         "unknown_in_safety_ball_blocks",
                                         "flight_volume_check",
                                         "acceleration_check",
                                         "stopping_path_check",
                                         "anchor_at_reference",
                                         "replan_lead_time",
                                         "recovery_yaw_step_deg",
                                         "recovery_stop_first",
                                         "recovery_toward_unknown",
                                         "recovery_probe_range",
                                         "recovery_yaw_duration",
                                         "recovery_brake_duration",
                                         "max_consecutive_recoveries"};
  ASSERT_EQ(node.size(), keys.size());
  std::size_t i = 0;
  for (const auto& kv : node) EXPECT_EQ(kv.first.Scalar(), keys[i++]);
}

TEST(PeacockParamsYaml, ReadsBackToTheSameValues) {
  PeacockParams p = literalAlgorithm1Params();
  p.speed = 0.1 + 0.2;  // needs 17 digits
  p.yaw_count = 5;
  p.search_depth = 14;
  p.second_step_occupied = SecondStepOccupied::branch_only;
  p.max_consecutive_recoveries = 3;
  const std::string text = peacockParamsYaml(p);
  env::YamlFields fields(YAML::Load(text), "resolved");
  const PeacockParams back = peacockParamsFromYaml(fields);  // unknown keys would throw
  EXPECT_EQ(peacockParamsYaml(back), text);
  EXPECT_EQ(back.speed, 0.1 + 0.2);
  EXPECT_EQ(back.second_step_occupied, SecondStepOccupied::branch_only);
  EXPECT_FALSE(back.stopping_path_check);
}

TEST(PeacockParamsYaml, ThePlannerReportsItsResolvedParameters) {
  PeacockParams p;
  p.speed = 3.0;
  const PeacockPlanner planner(p);
  EXPECT_EQ(planner.resolvedParametersYaml(), peacockParamsYaml(p));
  EXPECT_NE(planner.resolvedParametersYaml().find("speed: 3\n"), std::string::npos);
}

}  // namespace
}  // namespace peacock::planners
