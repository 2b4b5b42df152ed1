#include "env/scenario/planning_latency.hpp"

#include <gtest/gtest.h>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

PlanningLatency fromYaml(const std::string& text) {
  YamlFields fields(YAML::Load(text), "scenario.yaml", "planning_latency");
  return readPlanningLatency(fields);
}

std::string fieldOf(const std::string& text) {
  try {
    fromYaml(text);
  } catch (const InputError& e) {
    return e.field();
  }
  return "accepted";
}

TEST(PlanningLatency, NoneByDefaultChargesNothing) {
  const PlanningLatency latency = fromYaml("{}");
  EXPECT_EQ(latency.mode, LatencyMode::none);
  EXPECT_EQ(latency.chargedSeconds("rrt", 0.25), 0.0);
}

TEST(PlanningLatency, MeasuredChargesTheCpuTime) {
  const PlanningLatency latency = fromYaml("mode: measured\n");
  EXPECT_EQ(latency.chargedSeconds("frontier", 0.125), 0.125);
  EXPECT_EQ(latency.chargedSeconds("frontier", -1.0), 0.0);
}

TEST(PlanningLatency, FixedIsOneTimeForAllOrOnePerPlanner) {
  const PlanningLatency all = fromYaml("mode: fixed\nfixed_s: 0.02\n");
  EXPECT_EQ(all.chargedSeconds("mbp", 5.0), 0.02);
  EXPECT_EQ(all.fixedFor("anything"), 0.02);
  const PlanningLatency each = fromYaml("mode: fixed\nfixed_s: {peacock: 0.0001, rrt: 0.002}\n");
  EXPECT_EQ(each.chargedSeconds("peacock", 1.0), 0.0001);
  EXPECT_EQ(each.chargedSeconds("rrt", 0.0), 0.002);
  EXPECT_FALSE(each.fixedFor("frontier"));
  EXPECT_STREQ(toString(each.mode), "fixed");
}

TEST(PlanningLatency, BadInputNamesTheField) {
  EXPECT_EQ(fieldOf("mode: sometimes\n"), "planning_latency.mode");
  EXPECT_EQ(fieldOf("mode: fixed\n"), "planning_latency.fixed_s");
  EXPECT_EQ(fieldOf("mode: measured\nfixed_s: 0.1\n"), "planning_latency.fixed_s");
  EXPECT_EQ(fieldOf("mode: fixed\nfixed_s: -0.1\n"), "planning_latency.fixed_s");
  EXPECT_EQ(fieldOf("mode: fixed\nfixed_s: 11\n"), "planning_latency.fixed_s");
  EXPECT_EQ(fieldOf("mode: fixed\nfixed_s: {rrt: .nan}\n"), "planning_latency.fixed_s.rrt");
  EXPECT_EQ(fieldOf("mode: fixed\nfixed_s: [1, 2]\n"), "planning_latency.fixed_s");
  EXPECT_EQ(fieldOf("mode: none\nlatency: 1\n"), "planning_latency.latency");
}

}  // namespace
}  // namespace peacock::env
