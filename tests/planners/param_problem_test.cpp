#include "planners/param_problem.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "env/core/input_error.hpp"

namespace peacock::planners {
namespace {

TEST(ParamProblem, RequireAtMostNamesTheBoundAndTheValue) {
  std::vector<ParamProblem> out;
  requireAtMost(out, "cutoff_nodes", 10000, 10000);
  EXPECT_TRUE(out.empty());
  requireAtMost(out, "cutoff_nodes", 2147483647, 10000);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].field, "cutoff_nodes");
  EXPECT_EQ(out[0].message, "expected at most 10000, got 2147483647");
}

TEST(ParamProblem, DescribeJoinsEveryProblem) {
  EXPECT_EQ(describe({}), "");
  EXPECT_EQ(describe({{"speed", "expected > 0"}, {"period", "expected > 0"}}),
            "speed: expected > 0; period: expected > 0");
}

TEST(ParamProblem, FailOnProblemsNamesTheFileLineAndEveryDottedField) {
  const env::YamlFields fields(YAML::Load("speed: -1\nperiod: 0\n"), "params.yaml", "planner");
  EXPECT_NO_THROW(failOnProblems(fields, {}));
  try {
    failOnProblems(fields, {{"period", "expected > 0"}, {"speed", "expected > 0"}});
    FAIL() << "expected InputError";
  } catch (const env::InputError& e) {
    EXPECT_EQ(e.file(), "params.yaml");
    EXPECT_EQ(e.line(), 2);  // the first problem's key
    EXPECT_EQ(e.field(), "planner.period");
    const std::string what = e.what();
    EXPECT_NE(what.find("planner.period: expected > 0; planner.speed: expected > 0"),
              std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace peacock::planners
