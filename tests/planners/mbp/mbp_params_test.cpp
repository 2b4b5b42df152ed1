#include "planners/mbp/mbp_params.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <string>

#include "env/core/input_error.hpp"

namespace peacock::planners {
namespace {

TEST(MbpParams, DefaultsAreMbplannerConfigAndValid) {
  const MbpParams p;
  EXPECT_EQ(p.levels, 7);
  EXPECT_EQ(p.primitive_time, 1.5);
  EXPECT_EQ(p.step_time, 0.25);
  EXPECT_EQ(p.first_level_samples, 15);
  EXPECT_EQ(p.later_level_samples, 2);
  EXPECT_EQ(p.branch_limit, 4);
  EXPECT_EQ(p.max_acceleration, 0.0);  // the scenario's (docs/fair_baselines.md)
  EXPECT_EQ(p.acceleration_cone, 1.7);
  EXPECT_EQ(p.gain_unknown, 50.0);
  EXPECT_EQ(p.gain_free, 1.0);
  EXPECT_EQ(p.gain_occupied, 0.0);
  EXPECT_EQ(p.max_traverse_length, 5.0);  // the tuning protocol's (mbplanner_ros: 10)
  EXPECT_EQ(p.global_trigger_cycles, 6);  // the tuning protocol's
  EXPECT_TRUE(validate(p).empty());
}

TEST(MbpParams, YamlReadsEveryKeyAndRejectsUnknownOnes) {
  env::YamlFields fields(YAML::Load("levels: 5\ngain_unknown: 10\nx_bias: false\n"), "p.yaml");
  const MbpParams p = mbpParamsFromYaml(fields);
  EXPECT_EQ(p.levels, 5);
  EXPECT_EQ(p.gain_unknown, 10.0);
  EXPECT_FALSE(p.x_bias);
  env::YamlFields bad(YAML::Load("levles: 5\n"), "p.yaml");
  EXPECT_THROW(mbpParamsFromYaml(bad), env::InputError);
}

// Every field validate() names for the defaults changed by mutate, as "a;b;".
template <typename Mutate>
std::string fieldsOf(Mutate mutate) {
  MbpParams p;
  mutate(p);
  std::string out;
  for (const ParamProblem& problem : validate(p)) out += problem.field + ";";
  return out;
}

TEST(MbpParams, ValidateNamesEachBadField) {
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.levels = 0; }), "levels;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.step_time = 2.0; }), "step_time;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.max_acceleration = -1.0; }), "max_acceleration;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.gain_unknown = p.gain_free = 0.0; }), "gain_unknown;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.max_traverse_length = -1.0; }), "max_traverse_length;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.braking_step = 0.0; }), "braking_step;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.global_trigger_cycles = 0; }), "global_trigger_cycles;");
  env::YamlFields bad(YAML::Load("levels: 0\n"), "p.yaml");
  EXPECT_THROW(mbpParamsFromYaml(bad), env::InputError);
}

TEST(MbpParams, SizesOfAPlanningCycleAreBounded) {
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.levels = 1000000; }), "levels;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.first_level_samples = 2147483647; }),
            "first_level_samples;");
  // Each count within its own bound, but 500 x 500^4 vertices.
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.first_level_samples = p.later_level_samples = 500; }),
            "later_level_samples;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.max_sampling_iters = 1000000000; }),
            "max_sampling_iters;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.step_time = 1e-6; }), "step_time;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.gain_azimuth_step_deg = 1e-4; }),
            "gain_azimuth_step_deg;");
  // The published configuration stays well inside: 15 x 2^4 x 3 = 720 vertices at most.
  EXPECT_EQ(fieldsOf([](MbpParams&) {}), "");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.clearance = 1.0; }), "");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.clearance = 1.01; }), "clearance;");
  // Gain rays and graph links walk their length; the local box only clips.
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.gain_range = 100.0; }), "");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.gain_range = 1e6; }), "gain_range;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.graph_link_range = 1e300; }), "graph_link_range;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.local_box_xy = 1e9; }), "local_box_xy;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.local_box_z = 1e9; }), "local_box_z;");
  // A braking test checks (speed / deceleration) / braking_step states until rest.
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.braking_step = 1e-9; }), "braking_step;");
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.braking_deceleration = 1e-300; }),
            "braking_deceleration;");
  // braking_deceleration 0 brakes at max_acceleration, so that one is named.
  EXPECT_EQ(fieldsOf([](MbpParams& p) { p.max_acceleration = 1e-3; }), "max_acceleration;");
}

// planner_params_fuzz's timeout (tests/fuzz/corpus/planner_params/timeout_mbp_clearance.yaml,
// committed as found: the first byte picks mbp): clearance 5.35 m made one planning cycle take
// minutes. It is refused now, naming the field.
TEST(MbpParams, TheFuzzedClearanceTimeoutIsRefused) {
  std::ifstream in(PEACOCK_SOURCE_DIR
                   "/tests/fuzz/corpus/planner_params/timeout_mbp_clearance.yaml",
                   std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_EQ(text.str().front(), '\x04');  // mbp in planner_params_fuzz's registry order
  env::YamlFields fields(YAML::Load(text.str().substr(1)), "timeout_mbp_clearance.yaml");
  try {
    mbpParamsFromYaml(fields);
    ADD_FAILURE() << "accepted";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "clearance") << e.what();
  }
}

}  // namespace
}  // namespace peacock::planners
