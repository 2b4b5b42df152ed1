#include "planners/peacock/peacock_params.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "env/core/input_error.hpp"
#include "env/core/yaml_fields.hpp"

namespace peacock::planners {
namespace {

bool hasProblem(const std::vector<ParamProblem>& problems, const std::string& field) {
  return std::any_of(problems.begin(), problems.end(),
                     [&](const ParamProblem& p) { return p.field == field; });
}

PeacockParams fromYaml(const std::string& text) {
  env::YamlFields fields(YAML::Load(text), "planner.yaml", "planner.params");
  return peacockParamsFromYaml(fields);
}

TEST(PeacockParams, DefaultsAreTable2AndValid) {
  const PeacockParams p;
  EXPECT_EQ(p.speed, 4.0);   // the tuning protocol's (Table 2: max velocity 5 m/s)
  EXPECT_EQ(p.period, 1.5);  // the tuning protocol's (the paper gives no T)
  EXPECT_EQ(p.yaw_count, 9);
  EXPECT_EQ(p.yaw_min_deg, -60.0);
  EXPECT_EQ(p.yaw_max_deg, 60.0);
  EXPECT_EQ(p.pitch_count, 9);
  EXPECT_EQ(p.pitch_min_deg, -40.0);
  EXPECT_EQ(p.pitch_max_deg, 40.0);
  EXPECT_EQ(p.branch_count, 7);
  EXPECT_EQ(p.branch_min_deg, -27.0);
  EXPECT_EQ(p.branch_max_deg, 27.0);
  EXPECT_EQ(p.search_depth, 15u);
  EXPECT_GT(p.score_unknown, p.score_free);
  EXPECT_EQ(p.second_step_occupied, SecondStepOccupied::whole_candidate);
  EXPECT_TRUE(p.safety_check);
  EXPECT_TRUE(p.anchor_at_reference);
  EXPECT_TRUE(p.unknown_first_step_blocks);
  EXPECT_TRUE(p.flight_volume_check);
  EXPECT_TRUE(p.acceleration_check);
  EXPECT_TRUE(p.speed_check);
  EXPECT_EQ(p.max_consecutive_recoveries, 8);
  EXPECT_EQ(p.limit_rule, LimitRule::time_scale);
  EXPECT_EQ(p.speed_is, SpeedIs::nominal);
  EXPECT_EQ(p.speed_levels, 5);
  EXPECT_EQ(p.time_scale_max, 3.0);
  EXPECT_TRUE(p.recovery_change_height);
  EXPECT_EQ(p.recovery_height_step, 0.5);
  EXPECT_TRUE(validate(p).empty());
}

TEST(PeacockParams, LiteralAlgorithm1SwitchesOffTheAdditionsOnly) {
  const PeacockParams literal = literalAlgorithm1Params();
  EXPECT_FALSE(literal.unknown_first_step_blocks);
  EXPECT_FALSE(literal.unknown_in_safety_ball_blocks);
  EXPECT_FALSE(literal.stopping_path_check);
  EXPECT_FALSE(literal.acceleration_check);
  EXPECT_FALSE(literal.speed_check);
  EXPECT_FALSE(literal.recovery_stop_first);
  EXPECT_FALSE(literal.recovery_toward_unknown);
  EXPECT_FALSE(literal.recovery_change_height);
  EXPECT_TRUE(literal.safety_check);
  EXPECT_TRUE(literal.flight_volume_check);
  const PeacockParams defaults;
  EXPECT_EQ(literal.speed, 5.0);  // Table 2's v as the nominal speed
  EXPECT_EQ(literal.period, 1.0);
  EXPECT_EQ(literal.search_depth, defaults.search_depth);
  EXPECT_EQ(literal.second_step_occupied, defaults.second_step_occupied);
  EXPECT_TRUE(validate(literal).empty());
}

TEST(PeacockParams, ValidateReportsEveryProblem) {
  PeacockParams p;
  p.speed = 0.0;
  p.period = -1.0;
  p.yaw_count = 0;
  p.pitch_min_deg = 95.0;
  p.branch_min_deg = 10.0;
  p.branch_max_deg = -10.0;
  p.sample_spacing = -0.5;
  p.search_depth = 17;
  p.score_free = 2.0;
  p.score_unknown = 2.0;
  p.safety_margin = std::numeric_limits<double>::quiet_NaN();
  p.recovery_yaw_step_deg = 0.0;
  p.recovery_yaw_duration = 0.0;
  p.recovery_brake_duration = -1.0;
  p.max_consecutive_recoveries = -1;
  const std::vector<ParamProblem> problems = validate(p);
  for (const char* field :
       {"speed", "period", "yaw_count", "pitch_min_deg", "branch_min_deg", "sample_spacing",
        "search_depth", "score_unknown", "safety_margin", "recovery_yaw_step_deg",
        "recovery_yaw_duration", "recovery_brake_duration", "max_consecutive_recoveries"}) {
    EXPECT_TRUE(hasProblem(problems, field)) << field;
  }
  EXPECT_EQ(problems.size(), 13u);
}

TEST(PeacockParams, ReplanLeadTimeIsNoLongerAnOption) {
  // It made the reference jump at every switch (the next step started from the old step's
  // end state, not from where the reference was): removed, so the key is unknown.
  EXPECT_THROW(fromYaml("replan_lead_time: 0.2\n"), env::InputError);
}

TEST(PeacockParams, ReadsEveryKeyFromYaml) {
  const PeacockParams p = fromYaml(R"(
speed: 4.0
period: 1.5
yaw_count: 7
yaw_min_deg: -45
yaw_max_deg: 45
pitch_count: 5
pitch_min_deg: -20
pitch_max_deg: 30
branch_count: 3
branch_min_deg: -10
branch_max_deg: 10
sample_spacing: 0.25
search_depth: 16
score_free: 0.5
score_unknown: 3
second_step_occupied: branch_only
safety_check: false
safety_margin: 0.2
safety_search_depth: 15
unknown_first_step_blocks: false
flight_volume_check: false
speed_check: false
anchor_at_reference: false
recovery_yaw_step_deg: -30
recovery_yaw_duration: 2
recovery_brake_duration: 1.5
max_consecutive_recoveries: 12
limit_rule: kill
speed_is: peak
speed_levels: 3
time_scale_max: 2.5
recovery_change_height: false
recovery_height_step: 1.0
)");
  EXPECT_EQ(p.speed, 4.0);
  EXPECT_EQ(p.period, 1.5);
  EXPECT_EQ(p.yaw_count, 7);
  EXPECT_EQ(p.yaw_min_deg, -45.0);
  EXPECT_EQ(p.yaw_max_deg, 45.0);
  EXPECT_EQ(p.pitch_count, 5);
  EXPECT_EQ(p.pitch_min_deg, -20.0);
  EXPECT_EQ(p.pitch_max_deg, 30.0);
  EXPECT_EQ(p.branch_count, 3);
  EXPECT_EQ(p.branch_min_deg, -10.0);
  EXPECT_EQ(p.branch_max_deg, 10.0);
  EXPECT_EQ(p.sample_spacing, 0.25);
  EXPECT_EQ(p.search_depth, 16u);
  EXPECT_EQ(p.score_free, 0.5);
  EXPECT_EQ(p.score_unknown, 3.0);
  EXPECT_EQ(p.second_step_occupied, SecondStepOccupied::branch_only);
  EXPECT_FALSE(p.safety_check);
  EXPECT_EQ(p.safety_search_depth, 15u);
  EXPECT_EQ(p.safety_margin, 0.2);
  EXPECT_FALSE(p.unknown_first_step_blocks);
  EXPECT_FALSE(p.flight_volume_check);
  EXPECT_FALSE(p.speed_check);
  EXPECT_FALSE(p.anchor_at_reference);
  EXPECT_EQ(p.recovery_yaw_step_deg, -30.0);
  EXPECT_EQ(p.recovery_yaw_duration, 2.0);
  EXPECT_EQ(p.recovery_brake_duration, 1.5);
  EXPECT_EQ(p.max_consecutive_recoveries, 12);
  EXPECT_EQ(p.limit_rule, LimitRule::kill);
  EXPECT_EQ(p.speed_is, SpeedIs::peak);
  EXPECT_EQ(p.speed_levels, 3);
  EXPECT_EQ(p.time_scale_max, 2.5);
  EXPECT_FALSE(p.recovery_change_height);
  EXPECT_EQ(p.recovery_height_step, 1.0);
}

TEST(PeacockParams, EmptyYamlKeepsDefaults) {
  const PeacockParams p = fromYaml("{}");
  EXPECT_EQ(p.speed, PeacockParams{}.speed);
  EXPECT_EQ(p.second_step_occupied, SecondStepOccupied::whole_candidate);
}

TEST(PeacockParams, UnknownKeyIsAnInputError) {
  try {
    fromYaml("speed: 5\nsped: 4\n");
    FAIL() << "expected InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.file(), "planner.yaml");
    EXPECT_EQ(e.field(), "planner.params.sped");
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(PeacockParams, BadEnumIsAnInputError) {
  try {
    fromYaml("second_step_occupied: everything\n");
    FAIL() << "expected InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "planner.params.second_step_occupied");
    EXPECT_NE(std::string(e.what()).find("branch_only"), std::string::npos);
  }
}

TEST(PeacockParams, InvalidValuesAreAnInputErrorListingEveryProblem) {
  try {
    fromYaml("score_free: 3\nscore_unknown: 2\nspeed: -1\n");
    FAIL() << "expected InputError";
  } catch (const env::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.field(), "planner.params.speed");  // validate() reports speed first
    EXPECT_NE(what.find("planner.params.score_unknown"), std::string::npos);
    EXPECT_NE(what.find("planner.params.speed"), std::string::npos);
  }
}

TEST(PeacockParams, WrongTypeIsAnInputError) {
  EXPECT_THROW(fromYaml("yaw_count: 8.5\n"), env::InputError);
  EXPECT_THROW(fromYaml("safety_check: maybe\n"), env::InputError);
  EXPECT_THROW(fromYaml("search_depth: -3\n"), env::InputError);
}

// Issue 14: period 1e6 hung at 3.4 GB, counts of 1e6 or 2^31-1 ended in std::bad_alloc and
// sample_spacing 0.0001 took 1.7 GB for a 3 s episode.
TEST(PeacockParams, SizesOfAPlanningCycleAreBounded) {
  const auto problemsWith = [](auto change) {
    PeacockParams p;
    change(p);
    return validate(p);
  };
  EXPECT_TRUE(hasProblem(problemsWith([](PeacockParams& p) { p.period = 1e6; }), "period"));
  EXPECT_TRUE(validate(PeacockParams{}).empty());
  EXPECT_TRUE(
      hasProblem(problemsWith([](PeacockParams& p) { p.yaw_count = 1000000; }), "yaw_count"));
  EXPECT_TRUE(hasProblem(
      problemsWith([](PeacockParams& p) { p.pitch_count = std::numeric_limits<int>::max(); }),
      "pitch_count"));
  EXPECT_TRUE(
      hasProblem(problemsWith([](PeacockParams& p) { p.branch_count = 1000000; }), "branch_count"));
  // Each count within its own bound, but 500 x 500 x 7 branches per cycle.
  EXPECT_TRUE(hasProblem(problemsWith([](PeacockParams& p) { p.yaw_count = p.pitch_count = 500; }),
                         "branch_count"));
  EXPECT_TRUE(hasProblem(problemsWith([](PeacockParams& p) { p.sample_spacing = 0.0001; }),
                         "sample_spacing"));
  EXPECT_TRUE(problemsWith([](PeacockParams& p) { p.sample_spacing = 0.05; }).empty());
  EXPECT_TRUE(hasProblem(problemsWith([](PeacockParams& p) { p.rest_start_period_factor = 1e6; }),
                         "rest_start_period_factor"));
}

TEST(PeacockParams, LimitRuleKeysAreValidated) {
  EXPECT_THROW(fromYaml("limit_rule: stretch\n"), env::InputError);
  EXPECT_THROW(fromYaml("speed_is: average\n"), env::InputError);
  const auto problemsWith = [](auto change) {
    PeacockParams p;
    change(p);
    return validate(p);
  };
  EXPECT_TRUE(
      hasProblem(problemsWith([](PeacockParams& p) { p.speed_levels = 0; }), "speed_levels"));
  EXPECT_TRUE(
      hasProblem(problemsWith([](PeacockParams& p) { p.speed_levels = 21; }), "speed_levels"));
  EXPECT_TRUE(
      hasProblem(problemsWith([](PeacockParams& p) { p.time_scale_max = 0.9; }), "time_scale_max"));
  EXPECT_TRUE(
      hasProblem(problemsWith([](PeacockParams& p) { p.time_scale_max = 11; }), "time_scale_max"));
  EXPECT_TRUE(hasProblem(problemsWith([](PeacockParams& p) { p.time_scale_max = std::nan(""); }),
                         "time_scale_max"));
  EXPECT_TRUE(hasProblem(problemsWith([](PeacockParams& p) { p.recovery_height_step = 0; }),
                         "recovery_height_step"));
  EXPECT_TRUE(problemsWith([](PeacockParams& p) { p.time_scale_max = 1.0; }).empty());
}

// Issue 27: values inside the old checks that cost gigabytes or minutes (the safety cache grows
// with the cube of the margin; the probes step along their range) or failed later with an
// internal error (a yaw segment of 1e300 s) are refused, naming the field and the bound.
TEST(PeacockParams, ValuesThatWouldCostGigabytesOrMinutesAreRefused) {
  const auto problemsWith = [](auto change) {
    PeacockParams p;
    change(p);
    return validate(p);
  };
  const std::vector<ParamProblem> margin =
      problemsWith([](PeacockParams& p) { p.safety_margin = 500.0; });
  ASSERT_TRUE(hasProblem(margin, "safety_margin"));
  EXPECT_NE(describe(margin).find("at most 2"), std::string::npos) << describe(margin);
  EXPECT_TRUE(hasProblem(problemsWith([](PeacockParams& p) { p.recovery_probe_range = 1e6; }),
                         "recovery_probe_range"));
  EXPECT_TRUE(hasProblem(problemsWith([](PeacockParams& p) { p.recovery_yaw_duration = 1e300; }),
                         "recovery_yaw_duration"));
  EXPECT_TRUE(problemsWith([](PeacockParams& p) {
                p.safety_margin = 2.0;
                p.recovery_probe_range = 1000.0;
                p.recovery_yaw_duration = 60.0;
              }).empty());
}

TEST(PeacockParams, ModeNames) {
  EXPECT_STREQ(toString(LimitRule::time_scale), "time_scale");
  EXPECT_STREQ(toString(LimitRule::kill), "kill");
  EXPECT_STREQ(toString(SpeedIs::nominal), "nominal");
  EXPECT_STREQ(toString(SpeedIs::peak), "peak");
  EXPECT_STREQ(toString(SecondStepOccupied::whole_candidate), "whole_candidate");
  EXPECT_STREQ(toString(SecondStepOccupied::branch_only), "branch_only");
}

}  // namespace
}  // namespace peacock::planners
