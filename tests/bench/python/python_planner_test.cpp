// bench/python/python_planner.cpp needs a Python interpreter: test_planners.py drives it
// through the module's run_episode.
#include <sys/wait.h>

#include <utility>
#include <vector>

#include "tests/bench/python/run_python_test.hpp"

namespace peacock::testing {
namespace {

TEST(PythonPlanner, FliesThroughTheRunnerAndFailsCleanlyOnExceptions) {
  runPythonTest("test_planners");
}

}  // namespace
}  // namespace peacock::testing

// A suite naming a Python planner (docs/python.md "Suites"): its episodes run in child
// processes like any other, the same table under `suite run -j 2` and `suite plan | parallel`,
// and bad `python:` entries are the suite file's input errors (exit status 2).
namespace peacock::testing {
namespace {

namespace fs = std::filesystem;

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class PythonSuite : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(PEACOCK_PYTHON_PATH).empty())
      PEACOCK_SKIP_UNLESS_CI("the Python module was not built");
    dir_ = uniqueTempPath("peacock_python_suite");
    fs::create_directories(dir_);
    fs::copy_file(fs::path(PEACOCK_SOURCE_DIR) / "examples/python/greedy_frontier.py",
                  dir_ / "greedy_frontier.py");
    std::ofstream(dir_ / "raising.py") << "class Raising:\n"
                                          "    def setup(self, context):\n"
                                          "        pass\n"
                                          "    def plan(self, request):\n"
                                          "        raise KeyError('no such cell')\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A suite of Peacock and the given Python entries on l_corridor, 10 s, two seeds.
  fs::path suite(const std::string& python_entries) {
    const fs::path file = dir_ / "suite.yaml";
    std::ofstream(file) << "name: python_test\n"
                        << "scenarios: [" << PEACOCK_SOURCE_DIR
                        << "/env/scenarios/l_corridor.yaml]\n"
                        << "planners:\n  - name: peacock\n"
                        << python_entries << "modes: [kinematic]\nseeds: 2\n"
                        << "start_jitter: {position: 0.5, yaw_deg: 5}\ntime_limit: 10\n";
    return file;
  }

  std::string bench(const std::string& args, const std::string& log) {
    return std::string("'") + PEACOCK_BENCH_EXE + "' " + args + " >" + (dir_ / log).string() +
           " 2>&1";
  }

  fs::path dir_;
};

TEST_F(PythonSuite, RunAndParallelGiveTheSameTableAndARaisingPlannerIsPlannerFailed) {
  const fs::path file = suite(
      "  - python: greedy_frontier:GreedyFrontier\n    params: {leg: [2.0, 3.0]}\n"
      "  - python: raising:Raising\n");
  ASSERT_EQ(
      shell(bench("suite run " + file.string() + " --out " + (dir_ / "run").string() + " -j 2",
                  "run.log")),
      0)
      << readText(dir_ / "run.log");
  if (shell("command -v parallel >/dev/null") != 0)
    PEACOCK_SKIP_UNLESS_CI("GNU parallel not installed");
  const fs::path plan = dir_ / "plan.txt";
  ASSERT_EQ(shell(std::string("'") + PEACOCK_BENCH_EXE + "' suite plan " + file.string() +
                  " --out " + (dir_ / "plan").string() + " >" + plan.string()),
            0);
  ASSERT_EQ(shell("parallel -j 2 --will-cite < " + plan.string() + " >/dev/null 2>&1"), 0);
  ASSERT_EQ(shell(bench("suite report " + (dir_ / "plan").string(), "report.log")), 0);
  for (const char* table : {"table.md", "table.csv"}) {
    const std::string text = readText(dir_ / "run" / table);
    EXPECT_NE(text.find("GreedyFrontier"), std::string::npos) << table;  // the default label
    EXPECT_EQ(text, readText(dir_ / "plan" / table)) << table;
  }
  const std::string raised =
      readText(dir_ / "run/episodes/l_corridor__Raising__kinematic__seed0/episode.json");
  EXPECT_NE(raised.find("\"status\": \"planner_failed\""), std::string::npos) << raised;
  EXPECT_NE(raised.find("Traceback (most recent call last)"), std::string::npos) << raised;
  EXPECT_NE(raised.find("KeyError: 'no such cell'"), std::string::npos) << raised;
  EXPECT_NE(raised.find("module_sha256"), std::string::npos) << raised;
}

TEST_F(PythonSuite, BadPythonEntriesAreInputErrorsNamingTheFileAndField) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"greedy_frontier.GreedyFrontier", "expected package.module:Class"},
      {"no_such_module:Planner", "ModuleNotFoundError"},
      {"greedy_frontier:NoSuchClass", "no class NoSuchClass in module greedy_frontier"},
  };
  for (const auto& [spec, expected] : cases) {
    const fs::path file = suite("  - python: " + spec + "\n");
    EXPECT_EQ(shell(bench("suite plan " + file.string() + " --out " + (dir_ / "bad").string(),
                          "bad.log")),
              2)
        << spec;
    const std::string err = readText(dir_ / "bad.log");
    EXPECT_NE(err.find(file.string()), std::string::npos) << err;
    EXPECT_NE(err.find("python"), std::string::npos) << err;
    EXPECT_NE(err.find(expected), std::string::npos) << spec << ": " << err;
  }
}

}  // namespace
}  // namespace peacock::testing
