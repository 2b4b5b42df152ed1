#include "bench/cli/cli.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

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

// Issue 27: --version prints the build an episode.json records.
TEST(Cli, VersionPrintsTheBuild) {
  const CliResult r = cli({"--version"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("peacock-bench ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("gcc"), std::string::npos) << r.out;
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

// The older in-process form (suite --scenario ... --out) is gone: every suite is a suite file.
TEST(Cli, SuiteNeedsASubcommand) {
  const TempScenario scenario("time_limit: 15\n");
  const auto out_dir = scenario.dir() / "suite";
  CliResult r = cli({"suite"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("field 'suite': expected a subcommand: run, plan"), std::string::npos)
      << r.err;
  r = cli({"suite", "--scenario", scenario.path().string(), "--out", out_dir.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--scenario"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out_dir));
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
  EXPECT_NE(json.find("\"resolved_parameters_yaml\": \"speed: 3\\nperiod: 1.5\\n"),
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
  EXPECT_EQ(r.status, 2);  // bad input, as baseline and compare (issue 27)
  EXPECT_NE(r.err.find("found none: nothing written"), std::string::npos) << r.err;
}

// Issue 14, the contract as a table: every bad input below exits 2 with one message naming the
// option or field (and the file when there is one), before anything flies, and leaves the
// output folder as it was. In the arguments, {S} is the scenario, {D} its folder, {O} the
// output folder.
struct BadInputCase {
  const char* name;
  std::vector<std::string> args;
  std::string expected;  // a part of the message
};

std::vector<BadInputCase> badInputCases() {
  const std::vector<std::string> run = {"run", "--scenario", "{S}", "--out", "{O}"};
  const std::vector<std::string> fly = {"fly", "--scenario", "{S}", "--out", "{O}"};
  const auto with = [](std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
  };
  const std::vector<std::string> line = {"--waypoints", "{D}/line.csv"};
  return {
      {"SeedMinusOne", with(run, {"--seed", "-1"}), "--seed"},
      {"SeedBeyondUint64", with(run, {"--seed", "18446744073709551616"}), "--seed"},
      {"SeedEmpty", with(run, {"--seed", ""}), "--seed"},
      {"YawJitterNan", with(run, {"--yaw-jitter", "nan"}), "--yaw-jitter"},
      {"TimeLimitInf", with(run, {"--time-limit", "inf"}), "--time-limit"},
      // Issue 27: a negative limit was blamed on a scenario field of "<input>".
      {"TimeLimitNegative", with(run, {"--time-limit", "-1"}), "field '--time-limit'"},
      {"CameraNoiseNegative", with(run, {"--camera-noise", "-0.5"}), "field '--camera-noise'"},
      {"SpeedInf", with(fly, with(line, {"--speed", "inf"})), "--speed"},
      {"SpeedHuge", with(fly, with(line, {"--speed", "1e300"})), "--speed"},
      {"SpeedTiny", with(fly, with(line, {"--speed", "1e-300"})), "--speed"},
      {"WaypointFarAway", with(fly, {"--waypoints", "{D}/far.csv"}), "far.csv:2: field 'waypoint'"},
      {"WaypointsFromDevZero", with(fly, {"--waypoints", "/dev/zero"}), "not a regular file"},
      {"WaypointsIsAFolder", with(fly, {"--waypoints", "{D}"}), "not a regular file"},
      {"ScenarioEmpty", {"run", "--scenario", "", "--out", "{O}"}, "field '--scenario'"},
      {"OutEmpty", {"run", "--scenario", "{S}", "--out", ""}, "field '--out'"},
      {"OutIsAFile", {"run", "--scenario", "{S}", "--out", "{D}/line.csv"}, "field '--out'"},
      {"OutNameTooLong",
       {"run", "--scenario", "{S}", "--out", "{D}/" + std::string(300, 'x')},
       "255 bytes"},
      {"OutHoldsAFolderNamedLikeAResult",
       {"run", "--scenario", "{S}", "--out", "{D}/taken"},
       "trace.csv' exists and is not a file"},
      {"UnknownCommand", {"flyy", "--scenario", "{S}"}, "unknown command 'flyy'"},
      {"UnknownPlanner", with(run, {"--planner", "rrrt"}), "field '--planner'"},
      {"PlannerParamsDoNotFitTheScenario", with(run, {"--planner-params", "{D}/fast.yaml"}),
       "fast.yaml: field 'speed'"},
      {"ClaimsFileMissing",
       {"claims", "{D}/no_claims.yaml", "--out", "{D}/claims.md"},
       "no_claims.yaml"},
      {"ClaimsOverAFolderWithoutEpisodes",
       {"claims", "{D}/claims.yaml", "--out", "{D}/claims.md"},
       "episodes.csv"},
      {"RankAFolderWithoutEpisodes", {"rank", "{D}", "--out", "{D}/ranking.md"}, "episodes.csv"},
      // Issue 27: a report of a missing folder exited 1 where baseline and compare exit 2.
      {"ReportOfAMissingFolder", {"suite", "report", "{D}/no_results"}, "field 'episodes'"},
      // Issue 27 item 11: a mistyped --episode-exe recorded every episode as process_failed.
      {"EpisodeExeMissing",
       {"suite", "run", "{D}/small_suite.yaml", "--out", "{D}/s_out", "--episode-exe",
        "{D}/no_such_exe"},
       "field '--episode-exe'"},
      {"EpisodeExeNotExecutable",
       {"suite", "run", "{D}/small_suite.yaml", "--out", "{D}/s_out", "--episode-exe",
        "{D}/line.csv"},
       "field '--episode-exe'"},
      {"SuiteEpisodeExeMissing",
       {"suite",
        "episode",
        "--out",
        "{D}/s_out/e",
        "--suite",
        "s",
        "--spec-hash",
        "0",
        "--scenario-name",
        "x",
        "--label",
        "peacock",
        "--variant",
        "-",
        "--episode-exe",
        "no-such-program-xyz",
        "--",
        "--planner",
        "peacock",
        "--mode",
        "kinematic",
        "--seed",
        "0"},
       "field '--episode-exe'"},
      {"SuiteOutIsAFile",
       {"suite", "run", "{D}/small_suite.yaml", "--out", "{D}/line.csv"},
       "exists and is not a folder"},
      // Issue 27 item 4: --overwrite emptied any folder.
      {"SuiteOverwriteOfAFolderNoSuiteWrote",
       {"suite", "run", "{D}/small_suite.yaml", "--out", "{D}/taken", "--overwrite"},
       "holds files no suite wrote (trace.csv)"},
      // Issue 27 item 10: these failed only after the episode had flown.
      {"OutUnderProc",
       {"run", "--scenario", "{S}", "--out", "/proc/peacock_out"},
       "cannot write in '/proc'"},
      {"OutOverPathMax",
       {"run", "--scenario", "{S}", "--out",
        "{D}/" +
            [] {
              std::string deep;
              for (int i = 0; i < 25; ++i) deep += std::string(200, 'd') + "/";
              return deep;
            }()},
       "PATH_MAX"},
      {"SuiteOutUnderProc",
       {"suite", "run", "{D}/small_suite.yaml", "--out", "/proc/peacock_s"},
       "cannot write in '/proc'"},
      {"SuiteLabelTooLongForAFolderName",
       {"suite", "run", "{D}/long_label.yaml", "--out", "{D}/s_out"},
       "is 3"},
      {"SuiteRepeatedParameterValue",
       {"suite", "run", "{D}/repeated.yaml", "--out", "{D}/s_out"},
       "parameter 'speed' lists 3 twice"},
      // Issue 27 item 12: a suite's own values were blamed on the scenario file.
      {"SuiteTimeLimitHuge",
       {"suite", "run", "{D}/huge_time.yaml", "--out", "{D}/s_out"},
       "huge_time.yaml:6: field 'time_limit': expected at most 86400 s, got 1e+09 s"},
      {"SuiteStartJitterLeavesTheFlightVolume",
       {"suite", "run", "{D}/far_jitter.yaml", "--out", "{D}/s_out"},
       "far_jitter.yaml: field 'start_jitter'"},
      // Issue 27 item 7: a 10^5 grid ran silently for minutes and then estimated 21 hours.
      {"SuiteAbove10000EpisodesWithoutLarge",
       {"suite", "plan", "{D}/many.yaml", "--out", "{D}/s_out"},
       "expands to 10001 episodes, more than 10000"},
      {"InlineParamsNestedTooDeep",
       with(run, {"--planner-params-yaml",
                  "{a: " + std::string(3000, '[') + std::string(3000, ']') + "}"}),
       "expected YAML nested less deeply"},
  };
}

// Names and sizes of everything under dir, to see that nothing was written.
std::string listing(const std::filesystem::path& dir) {
  std::string out;
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    out += entry.path().string() + "\n";
  return out;
}

std::string substituted(std::string arg, const TempScenario& scenario,
                        const std::filesystem::path& out) {
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"{S}", scenario.path().string()},
        {"{D}", scenario.dir().string()},
        {"{O}", out.string()}}) {
    for (auto at = arg.find(key); at != std::string::npos; at = arg.find(key))
      arg.replace(at, key.size(), value);
  }
  return arg;
}

TEST(CliContract, EveryBadInputExitsTwoNamingTheFieldAndWritesNothing) {
  for (const BadInputCase& c : badInputCases()) {
    const TempScenario scenario("time_limit: 5\n");
    writeFile(scenario.dir(), "line.csv", "0,0,2\n0,-5,2\n");
    writeFile(scenario.dir(), "far.csv", "0,0,2\n1e300,0,2\n");
    writeFile(scenario.dir(), "fast.yaml", "speed: 10\n");  // above vehicle.max_speed 5
    writeFile(scenario.dir(), "claims.yaml",
              "claims:\n  - id: c\n    source: paper\n    claim: x\n    tests:\n      - {kind: "
              "never, metric: crashed, a: {results: suite_out, label: peacock}}\n");
    std::filesystem::create_directories(scenario.dir() / "taken" / "trace.csv");
    writeFile(scenario.dir(), "long_label.yaml",
              "name: s\nscenarios: [scenario.yaml]\nplanners: [{name: peacock, label: " +
                  std::string(300, 'l') + "}]\nmodes: [kinematic]\nseeds: 1\n");
    writeFile(scenario.dir(), "repeated.yaml",
              "name: s\nscenarios: [scenario.yaml]\nplanners: [{name: peacock, params: {speed: "
              "[3, 3]}}]\nmodes: [kinematic]\nseeds: 1\n");
    const std::string small =
        "name: s\nscenarios: [scenario.yaml]\nplanners: [{name: peacock}]\n"
        "modes: [kinematic]\nseeds: 1\n";
    writeFile(scenario.dir(), "huge_time.yaml", small + "time_limit: 1e9\n");
    writeFile(scenario.dir(), "many.yaml",
              "name: s\nscenarios: [scenario.yaml]\nplanners: [{name: peacock}]\n"
              "modes: [kinematic]\nseeds: 10001\n");
    writeFile(scenario.dir(), "far_jitter.yaml",
              small + "start_jitter: {position: 1000, yaw_deg: 0}\n");
    writeFile(scenario.dir(), "small_suite.yaml",
              "name: s\nscenarios: [scenario.yaml]\nplanners: [{name: peacock}]\n"
              "modes: [kinematic]\nseeds: 1\n");
    std::filesystem::create_directories(scenario.dir() / "suite_out");
    const auto out = scenario.dir() / "out";
    std::vector<std::string> args;
    for (const std::string& arg : c.args) args.push_back(substituted(arg, scenario, out));
    const std::string before = listing(scenario.dir());
    const CliResult r = cli(args);
    EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.find("<input>:"), std::string::npos) << c.name << ": " << r.err;
    std::size_t messages = 0;
    for (auto at = r.err.find("peacock-bench:"); at != std::string::npos;
         at = r.err.find("peacock-bench:", at + 1))
      ++messages;
    EXPECT_EQ(messages, 1u) << c.name << ": " << r.err;
    EXPECT_EQ(listing(scenario.dir()), before) << c.name;
  }
}

TEST(CliContract, ValidSeedsAreReadExactly) {
  const TempScenario scenario("time_limit: 1\n");
  const auto out = scenario.dir() / "out";
  writeFile(scenario.dir(), "line.csv", "0,0,2\n0,-1,2\n");
  const CliResult r = cli({"fly", "--scenario", scenario.path().string(), "--waypoints",
                           (scenario.dir() / "line.csv").string(), "--seed", "18446744073709551615",
                           "--out", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out / "episode.json");
  std::stringstream json;
  json << in.rdbuf();
  EXPECT_NE(json.str().find("18446744073709551615"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out / ".writing"));
}

// Issue 27 item 10: a full disk left DIR/.writing/ with partial files. A file-size limit makes
// every write past 1 KiB fail as a full disk does (EFBIG, with SIGXFSZ ignored).
TEST(Cli, AFailedWriteLeavesNothingHalfWritten) {
  const TempScenario scenario("time_limit: 1\n");
  const auto out = scenario.dir() / "full";
  const std::string command = "bash -c 'trap \"\" XFSZ; ulimit -f 1; exec " +
                              std::string(PEACOCK_BENCH_EXE) + " run --scenario " +
                              scenario.path().string() + " --out " + out.string() +
                              "' >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 0);
  EXPECT_FALSE(std::filesystem::exists(out / ".writing"));
  EXPECT_FALSE(std::filesystem::exists(out / "episode.json"));
}

// Issue 27 item 18: no list of planners and their defaults.
TEST(Cli, PlannersListsEveryPlannerWithItsDefaults) {
  const CliResult r = cli({"planners"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"frontier:\n", "mbp:\n", "peacock:\n", "rrt:\n", "rrtstar:\n"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  EXPECT_NE(r.out.find("peacock:\n  speed: 4\n  period: 1.5\n"), std::string::npos) << r.out;
}

// Issue 27 item 18: nothing said that seeds without jitter or noise give Peacock one episode.
TEST(Cli, ASuiteWithoutJitterSaysPeacockFliesOneEpisodePerSeed) {
  const TempScenario scenario("time_limit: 1\n");
  const auto suite =
      writeFile(scenario.dir(), "plain.yaml",
                "name: plain\nscenarios: [scenario.yaml]\nplanners: [{name: peacock}]\n"
                "modes: [kinematic]\nseeds: 3\n");
  const CliResult r =
      cli({"suite", "plan", suite.string(), "--out", (scenario.dir() / "plan_out").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("Peacock flies the same episode from each of its 3 seeds"),
            std::string::npos)
      << r.err;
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

namespace peacock::bench {
namespace {

// Issue 26: every bad mesh exits 2 with one message naming the SDF file, the line and the mesh
// file, and writes nothing.
TEST(CliContract, BadMeshesExitTwoNamingTheWorldAndTheMeshFile) {
  const std::string data = PEACOCK_SOURCE_DIR "/tests/env/data/";
  const TempScenario probe;
  // A truncated binary STL and a mesh without one triangle of area, beside a world naming each.
  std::string stl(80, ' ');
  const std::uint32_t faces = 12;
  stl.append(reinterpret_cast<const char*>(&faces), 4);
  stl.append(100, '\0');  // 2 of the 12 faces
  writeFile(probe.dir(), "short.stl", stl);
  std::ifstream degenerate(data + "meshes/degenerate.stl");
  std::stringstream degenerate_text;
  degenerate_text << degenerate.rdbuf();
  writeFile(probe.dir(), "flat.stl", degenerate_text.str());
  const auto meshWorld = [&](const std::string& name, const std::string& mesh) {
    return writeFile(probe.dir(), name,
                     "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\">\n<world name=\"w\">\n"
                     "<model name=\"m\"><static>true</static><link name=\"l\">\n"
                     "<collision name=\"c\"><geometry><mesh>\n<uri>" +
                         mesh +
                         "</uri>\n</mesh></geometry></collision></link></model>\n"
                         "</world>\n</sdf>\n");
  };
  struct Case {
    std::string world, mesh, expected;
  };
  const std::vector<Case> cases = {
      {data + "mesh.world", "statue.dae", "mesh file does not exist"},
      {data + "bad_mesh_scale.world", "box_binary.stl", "<scale> component"},
      {data + "bad_mesh_format.world", "box.ply", "unsupported mesh format"},
      {meshWorld("short.world", "short.stl").string(), "short.stl", "assimp cannot read it"},
      {meshWorld("flat.world", "flat.stl").string(), "flat.stl", "no triangle with area"},
      {meshWorld("scheme.world", "https://example.com/a.stl").string(), "https://example.com",
       "unsupported scheme"},
  };
  for (const Case& c : cases) {
    const auto scenario = writeFile(probe.dir(), "mesh_scenario.yaml",
                                    "name: mesh_test\nworld: " + c.world +
                                        "\nmap_bounds: {min: [-5, -10, 0], max: [15, 10, 8]}\n"
                                        "goal_region: {min: [-5, 8, 0], max: [15, 10, 8]}\n"
                                        "start: {position: [0, 0, 0.5], yaw_deg: 0}\n");
    const auto out = probe.dir() / "out";
    const CliResult r = cli(
        {"run", "--scenario", scenario.string(), "--planner", "peacock", "--out", out.string()});
    EXPECT_EQ(r.status, 2) << c.world << ": " << r.err;
    const std::size_t at = r.err.find(c.world + ":");  // file:line:
    ASSERT_NE(at, std::string::npos) << r.err;
    EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(r.err[at + c.world.size() + 1]))) << r.err;
    EXPECT_NE(r.err.find(c.mesh), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("$$$"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.world;
  }
}

}  // namespace
}  // namespace peacock::bench
