#include "metrics/io/scenario_yaml.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/bench/test_scenarios.hpp"

namespace peacock::metrics {
namespace {

TEST(ScenarioYaml, LoadsBackToTheSameValues) {
  const bench::testing::TempScenario file(
      "time_limit: 12.5\nvehicle: {max_speed: 4}\ncamera: {noise_stddev: 0.01}\n"
      "flight_volume: [{min: [-5, -10, 0], max: [15, 10, 6]}]\n");
  const env::Scenario scenario = env::loadScenario(file.path());
  const std::string text = scenarioYaml(scenario);
  EXPECT_NE(text.find("time_limit: 12.5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  max_speed: 4\n"), std::string::npos);
  EXPECT_NE(text.find("  noise_stddev: 0.01\n"), std::string::npos);
  EXPECT_NE(text.find("  prob_hit: 0.65\n"), std::string::npos);  // a default, recorded too
  const std::filesystem::path again = file.dir() / "again.yaml";
  std::ofstream(again) << text;
  const env::Scenario back = env::loadScenario(again);
  EXPECT_EQ(scenarioYaml(back), text);
}

}  // namespace
}  // namespace peacock::metrics
