#include "bench/cli.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tests/bench/test_scenarios.hpp"

namespace peacock::bench {
namespace {

using testing::TempScenario;

struct CliResult {
  int status;
  std::string out;
  std::string err;
};

CliResult cli(const std::vector<std::string>& args) {
  std::ostringstream out;
  std::ostringstream err;
  const int status = runCli(args, out, err);
  return {status, out.str(), err.str()};
}

std::filesystem::path writeFile(const std::filesystem::path& dir, const std::string& name,
                                const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(Cli, FlyWritesResultsAndPrintsTheRow) {
  const TempScenario scenario;
  const auto waypoints = writeFile(scenario.dir(), "w.csv", "0,0,2\n0,-5,2\n3,-5,2\n");
  const auto out_dir = scenario.dir() / "out";
  const CliResult r = cli({"fly", "--scenario", scenario.path().string(), "--waypoints",
                           waypoints.string(), "--out", out_dir.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| scripted flight |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("status: exploration_complete"), std::string::npos) << r.out;
  for (const char* name : {"episode.json", "timing.json", "volume.csv", "trace.csv", "map.bt"}) {
    EXPECT_TRUE(std::filesystem::exists(out_dir / name)) << name;
  }
}

TEST(Cli, MissingScenarioExitsTwoAndWritesNothing) {
  const TempScenario scenario;
  const auto out_dir = scenario.dir() / "out";
  const CliResult r = cli(
      {"run", "--scenario", (scenario.dir() / "missing.yaml").string(), "--out", out_dir.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.yaml: file not found"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out_dir));
}

TEST(Cli, BadScenarioValueExitsTwoNamingLineAndField) {
  const TempScenario scenario("map: {resolution: -1}\n");
  const auto out_dir = scenario.dir() / "out";
  const CliResult r =
      cli({"run", "--scenario", scenario.path().string(), "--out", out_dir.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("scenario.yaml:6: field 'map.resolution'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out_dir));
}

TEST(Cli, MissingWorldFileExitsTwo) {
  const TempScenario scenario;
  const auto yaml = writeFile(scenario.dir(), "s.yaml",
                              "world: nowhere.world\nmap_bounds: {min: [0,0,0], max: [1,1,1]}\n"
                              "goal_region: {min: [0,0,0], max: [1,1,1]}\n"
                              "start: {position: [0.5, 0.5, 0.5]}\ntakeoff_altitude: 0.8\n");
  const CliResult r =
      cli({"run", "--scenario", yaml.string(), "--out", (scenario.dir() / "out").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nowhere.world"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(scenario.dir() / "out"));
}

TEST(Cli, UnknownPlannerAndUnknownParameterExitTwo) {
  const TempScenario scenario;
  const auto out_dir = scenario.dir() / "out";
  CliResult r = cli({"run", "--scenario", scenario.path().string(), "--planner", "astar", "--out",
                     out_dir.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown planner 'astar'"), std::string::npos) << r.err;
  const auto params = writeFile(scenario.dir(), "p.yaml", "speeed: 3\n");
  r = cli({"run", "--scenario", scenario.path().string(), "--planner-params", params.string(),
           "--out", out_dir.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("p.yaml:1: field 'speeed': unknown key"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out_dir));
}

TEST(Cli, BadWaypointsAndBadOptionsExitTwo) {
  const TempScenario scenario;
  const auto waypoints = writeFile(scenario.dir(), "w.csv", "0,0,2\n1,x,2\n");
  const auto out_dir = scenario.dir() / "out";
  CliResult r = cli({"fly", "--scenario", scenario.path().string(), "--waypoints",
                     waypoints.string(), "--out", out_dir.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("w.csv:2: field 'waypoint'"), std::string::npos) << r.err;
  r = cli(
      {"run", "--scenario", scenario.path().string(), "--mode", "fast", "--out", out_dir.string()});
  EXPECT_EQ(r.status, 2);
  r = cli({"run", "--scenario", scenario.path().string(), "--snapshot-at", "-5", "--out",
           out_dir.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--snapshot-at"), std::string::npos) << r.err;
  r = cli({"run", "--bogus"});
  EXPECT_EQ(r.status, 2);
  r = cli({});
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(std::filesystem::exists(out_dir));
}

TEST(Cli, SuiteRunsSeedsAndModesAndRejectsBadOptions) {
  const TempScenario scenario("time_limit: 15\n");
  const auto out_dir = scenario.dir() / "suite";
  CliResult r = cli(
      {"suite", "--scenario", scenario.path().string(), "--seeds", "0", "--out", out_dir.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--seeds"), std::string::npos) << r.err;
  const auto params = writeFile(scenario.dir(), "p.yaml", "speeed: 3\n");
  r = cli({"suite", "--scenario", scenario.path().string(), "--planner-params", params.string(),
           "--out", out_dir.string()});
  EXPECT_EQ(r.status, 2);  // before any flight
  EXPECT_NE(r.err.find("speeed"), std::string::npos) << r.err;
  r = cli({"suite", "--scenario", scenario.path().string(), "--modes", "kinematic,fast", "--out",
           out_dir.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(std::filesystem::exists(out_dir));

  // A short real suite (at most 15 s of flight per episode).
  r = cli({"suite", "--scenario", scenario.path().string(), "--modes", "kinematic", "--seeds", "2",
           "--start-jitter", "0.3", "--out", out_dir.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| peacock, kinematic | 2 |"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out_dir / "suite.md"));
  EXPECT_TRUE(std::filesystem::exists(out_dir / "kinematic" / "seed_1" / "episode.json"));
}

TEST(Cli, RunTakesInlineParametersAndSuiteOverridesAndRecordsWhatRan) {
  const TempScenario scenario;
  const auto out_dir = scenario.dir() / "out";
  CliResult r = cli({"run", "--scenario", scenario.path().string(), "--planner-params-yaml",
                     "{speed: 3}", "--time-limit", "1.5", "--start-jitter", "0.2", "--yaw-jitter",
                     "5", "--camera-noise", "0.01", "--seed", "4", "--out", out_dir.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no library chatter (OctoMap's " done.")
  std::ifstream in(out_dir / "episode.json");
  std::stringstream text;
  text << in.rdbuf();
  const std::string json = text.str();
  EXPECT_NE(json.find("\"parameters_yaml\": \"{speed: 3}\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"resolved_parameters_yaml\": \"speed: 3\\nperiod: 1\\n"),
            std::string::npos);
  EXPECT_NE(json.find("time_limit: 1.5\\n"), std::string::npos);
  EXPECT_NE(json.find("noise_stddev: 0.01\\n"), std::string::npos);
  EXPECT_NE(json.find("\"peak_reference_speed_mps\": "), std::string::npos);
  r = cli({"run", "--scenario", scenario.path().string(), "--planner-params-yaml", "{speed: [",
           "--out", out_dir.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--planner-params-yaml"), std::string::npos) << r.err;
  r = cli({"run", "--scenario", scenario.path().string(), "--time-limit", "-1", "--out",
           out_dir.string()});
  EXPECT_EQ(r.status, 2);
}

TEST(Cli, BadSuiteFilesExitTwoAndRunNothing) {
  const TempScenario scenario;
  const auto out_dir = scenario.dir() / "results";
  const std::string head = "name: s\nscenarios: [scenario.yaml]\nmodes: [kinematic]\n";
  for (const std::string& text :
       {head + "planners: []\nseeds: 2\n", head + "planners: [{name: rrt9}]\nseeds: 2\n",
        head + "planners: [{name: peacock}]\nseeds: 0\n",
        head + "planners: [{name: peacock, params: {speeed: 3}}]\nseeds: 2\n",
        head + "planners: [{name: peacock}]\nseeds: 2\nextra: 1\n",
        std::string("name: s\nscenarios: [nope.yaml]\nplanners: [{name: peacock}]\nseeds: 1\n")}) {
    const auto file = writeFile(scenario.dir(), "suite.yaml", text);
    for (const char* command : {"run", "plan"}) {
      const CliResult r = cli({"suite", command, file.string(), "--out", out_dir.string()});
      EXPECT_EQ(r.status, 2) << text;
      EXPECT_NE(r.err.find("suite.yaml"), std::string::npos) << r.err;
      EXPECT_FALSE(std::filesystem::exists(out_dir)) << text;
    }
  }
  const CliResult r = cli({"suite", "report", (scenario.dir() / "none").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no episode folders"), std::string::npos) << r.err;
}

TEST(Cli, ExecutableExitsTwoOnBadInput) {
  const std::string command =
      std::string(PEACOCK_BENCH_EXE) +
      " run --scenario /nonexistent.yaml --out /tmp/peacock_none 2>/dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

}  // namespace
}  // namespace peacock::bench
