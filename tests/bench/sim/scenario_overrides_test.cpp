#include "bench/sim/scenario_overrides.hpp"

#include <gtest/gtest.h>

#include "env/core/input_error.hpp"

namespace peacock::bench {
namespace {

TEST(ScenarioOverrides, AppliesOnlyWhatIsSetAndSpellsTheRunOptions) {
  ScenarioOverrides o;
  o.time_limit_s = 30.0;
  o.yaw_jitter_deg = 90.0;
  env::Scenario s;
  s.start_jitter_position = 0.25;
  o.applyTo(s);
  EXPECT_EQ(s.time_limit, 30.0);
  EXPECT_DOUBLE_EQ(s.start_jitter_yaw, M_PI / 2.0);
  EXPECT_EQ(s.start_jitter_position, 0.25);
  EXPECT_EQ(o.runArgs(), (std::vector<std::string>{"--time-limit", "30", "--yaw-jitter", "90"}));
  EXPECT_TRUE(ScenarioOverrides{}.runArgs().empty());
}

TEST(ScenarioOverrides, RefusesValuesOutOfRange) {
  ScenarioOverrides o;
  o.time_limit_s = 0.0;
  EXPECT_THROW(o.validate("f"), env::InputError);
  o = {};
  o.yaw_jitter_deg = 181.0;
  EXPECT_THROW(o.validate("f"), env::InputError);
  o = {};
  o.camera_noise_m = -0.1;
  EXPECT_THROW(o.validate("f"), env::InputError);
  o = {};
  o.start_jitter_m = 0.5;
  EXPECT_NO_THROW(o.validate("f"));
}

}  // namespace
}  // namespace peacock::bench
