#include "planners/frontier/frontier_params.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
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

FrontierParams fromYaml(const std::string& text) {
  env::YamlFields fields(YAML::Load(text), "planner.yaml", "planner.params");
  return frontierParamsFromYaml(fields);
}

TEST(FrontierParams, DefaultsAreFuelsScaledAndValid) {
  const FrontierParams p;
  EXPECT_EQ(p.cluster_min_cells, 4);  // 100 cells of 0.01 m^2 = 1 m^2 = 4 cells of 0.25 m^2
  EXPECT_EQ(p.cluster_split_distance, 2.0);
  EXPECT_EQ(p.viewpoint_radius_count, 4);
  EXPECT_EQ(p.viewpoint_angle_count, 24);
  EXPECT_EQ(p.viewpoints_per_cluster, 15);
  EXPECT_EQ(p.viewpoint_decay, 0.8);
  EXPECT_EQ(p.w_dir, 1.5);
  EXPECT_EQ(p.covered_fraction, 0.2);
  EXPECT_EQ(p.replan_time_to_end, 0.5);
  EXPECT_EQ(p.replan_period, 3.0);  // the tuning protocol's (FUEL: 1.5)
  EXPECT_EQ(p.target_choice, TargetChoice::fuel_cost);
  EXPECT_TRUE(validate(p).empty());
}

TEST(FrontierParams, ReadsEveryKeyByItsFieldName) {
  const FrontierParams p = fromYaml(
      "cluster_min_cells: 7\ncluster_split_distance: 3.5\nviewpoint_radius_min: 2\n"
      "viewpoint_radius_max: 4\nviewpoint_radius_count: 2\nviewpoint_angle_count: 12\n"
      "viewpoint_yaw_count: 8\nmin_visible_cells: 3\nviewpoints_per_cluster: 5\n"
      "viewpoint_decay: 0.5\nclearance: 0.2\nviewpoint_clearance: 0.3\n"
      "viewpoint_unknown_blocks: false\ntarget_choice: "
      "nearest\nw_dir: 0.5\n"
      "max_path_attempts: 3\npath_planner: rrtstar\npath_iterations: 500\n"
      "check_interval: 0.25\nreplan_time_to_end: 0.3\nreplan_period: 2\n"
      "covered_fraction: 0.5\ncovered_min_time: 0.1\nblacklist_duration: 10\n"
      "blacklist_radius: 2\nmax_failed_cycles: 4\nhold_duration: 1\n"
      "recovery_yaw_step_deg: -45\nmax_start_recoveries: 2\n");
  EXPECT_EQ(p.cluster_min_cells, 7);
  EXPECT_EQ(p.cluster_split_distance, 3.5);
  EXPECT_EQ(p.viewpoint_radius_min, 2.0);
  EXPECT_EQ(p.viewpoint_radius_max, 4.0);
  EXPECT_EQ(p.viewpoint_radius_count, 2);
  EXPECT_EQ(p.viewpoint_angle_count, 12);
  EXPECT_EQ(p.viewpoint_yaw_count, 8);
  EXPECT_EQ(p.min_visible_cells, 3);
  EXPECT_EQ(p.viewpoints_per_cluster, 5);
  EXPECT_EQ(p.viewpoint_decay, 0.5);
  EXPECT_EQ(p.clearance, 0.2);
  EXPECT_EQ(p.viewpoint_clearance, 0.3);
  EXPECT_FALSE(p.viewpoint_unknown_blocks);
  EXPECT_EQ(p.target_choice, TargetChoice::nearest);
  EXPECT_EQ(p.w_dir, 0.5);
  EXPECT_EQ(p.max_path_attempts, 3);
  EXPECT_EQ(p.path_planner, "rrtstar");
  EXPECT_EQ(p.path_iterations, 500);
  EXPECT_EQ(p.check_interval, 0.25);
  EXPECT_EQ(p.replan_time_to_end, 0.3);
  EXPECT_EQ(p.replan_period, 2.0);
  EXPECT_EQ(p.covered_fraction, 0.5);
  EXPECT_EQ(p.covered_min_time, 0.1);
  EXPECT_EQ(p.blacklist_duration, 10.0);
  EXPECT_EQ(p.blacklist_radius, 2.0);
  EXPECT_EQ(p.max_failed_cycles, 4);
  EXPECT_EQ(p.hold_duration, 1.0);
  EXPECT_EQ(p.recovery_yaw_step_deg, -45.0);
  EXPECT_EQ(p.max_start_recoveries, 2);
}

TEST(FrontierParams, UnknownKeyIsAnInputErrorWithItsLine) {
  try {
    fromYaml("w_dir: 1.0\ncluster_size: 2\n");
    FAIL() << "expected InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.file(), "planner.yaml");
    EXPECT_EQ(e.field(), "planner.params.cluster_size");
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(FrontierParams, NonPositiveSizesAndRadiiAreErrors) {
  FrontierParams p;
  p.cluster_min_cells = 0;
  p.cluster_split_distance = 0.0;
  p.viewpoint_radius_min = -1.0;
  p.viewpoint_radius_max = std::numeric_limits<double>::quiet_NaN();
  p.viewpoint_angle_count = 0;
  p.covered_fraction = 1.5;
  p.path_planner = "prm";
  p.max_failed_cycles = 0;
  const auto problems = validate(p);
  for (const char* field : {"cluster_min_cells", "cluster_split_distance", "viewpoint_radius_min",
                            "viewpoint_radius_max", "viewpoint_angle_count", "covered_fraction",
                            "path_planner", "max_failed_cycles"}) {
    EXPECT_TRUE(hasProblem(problems, field)) << field;
  }
  FrontierParams inverted;
  inverted.viewpoint_radius_min = 9.0;
  inverted.viewpoint_radius_max = 5.0;
  EXPECT_TRUE(hasProblem(validate(inverted), "viewpoint_radius_min"));
}

TEST(FrontierParams, FallbackRingsAreFuelsOwnReadAndCheckedAndZeroSwitchesThemOff) {
  const FrontierParams defaults;
  EXPECT_EQ(defaults.viewpoint_fallback_radius_min, 1.5);  // FUEL candidate_rmin, unscaled
  EXPECT_EQ(defaults.viewpoint_fallback_radius_max, 2.5);  // FUEL candidate_rmax
  const FrontierParams read =
      fromYaml("viewpoint_fallback_radius_min: 1\nviewpoint_fallback_radius_max: 2\n");
  EXPECT_EQ(read.viewpoint_fallback_radius_min, 1.0);
  EXPECT_EQ(read.viewpoint_fallback_radius_max, 2.0);
  FrontierParams off;
  off.viewpoint_fallback_radius_min = -7.0;  // ignored: no fallback
  off.viewpoint_fallback_radius_max = 0.0;
  EXPECT_TRUE(validate(off).empty());
  FrontierParams inverted;
  inverted.viewpoint_fallback_radius_min = 3.0;
  EXPECT_TRUE(hasProblem(validate(inverted), "viewpoint_fallback_radius_min"));
  FrontierParams bad;
  bad.viewpoint_fallback_radius_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(hasProblem(validate(bad), "viewpoint_fallback_radius_max"));
  bad.viewpoint_fallback_radius_max = 1000.0;
  EXPECT_TRUE(hasProblem(validate(bad), "viewpoint_fallback_radius_max"));
}

TEST(FrontierParams, SizesOfAPlanningCycleAreBounded) {
  const auto problemsWith = [](auto change) {
    FrontierParams p;
    change(p);
    return validate(p);
  };
  EXPECT_TRUE(problemsWith([](FrontierParams&) {}).empty());
  EXPECT_TRUE(hasProblem(problemsWith([](FrontierParams& p) { p.viewpoint_angle_count = 1000000; }),
                         "viewpoint_angle_count"));
  // Each count within its own bound, but 100 x 100 x 100 viewpoint poses per cluster.
  EXPECT_TRUE(hasProblem(problemsWith([](FrontierParams& p) {
                           p.viewpoint_radius_count = p.viewpoint_angle_count =
                               p.viewpoint_yaw_count = 100;
                         }),
                         "viewpoint_yaw_count"));
  EXPECT_TRUE(hasProblem(problemsWith([](FrontierParams& p) { p.path_iterations = 2147483647; }),
                         "path_iterations"));
  EXPECT_TRUE(
      hasProblem(problemsWith([](FrontierParams& p) { p.replan_period = 1e-9; }), "replan_period"));
  EXPECT_TRUE(hasProblem(problemsWith([](FrontierParams& p) { p.check_interval = 1e-9; }),
                         "check_interval"));
  // Every path and viewpoint check visits the vehicle sphere's cells (rrt's and mbp's bound).
  EXPECT_TRUE(
      problemsWith([](FrontierParams& p) { p.clearance = p.viewpoint_clearance = 1.0; }).empty());
  EXPECT_TRUE(hasProblem(problemsWith([](FrontierParams& p) { p.clearance = 5.1; }), "clearance"));
  EXPECT_TRUE(hasProblem(problemsWith([](FrontierParams& p) { p.viewpoint_clearance = 5.35; }),
                         "viewpoint_clearance"));
}

TEST(FrontierParams, InvalidValueFromYamlNamesTheField) {
  try {
    fromYaml("viewpoint_radius_min: 0\n");
    FAIL() << "expected InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.field(), "planner.params.viewpoint_radius_min");
    EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos);
  }
  EXPECT_THROW(fromYaml("target_choice: tsp\n"), env::InputError);
}

}  // namespace
}  // namespace peacock::planners
