#include "metrics/report/ompl_benchmark_log.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "tests/metrics/suite_test_episodes.hpp"

namespace peacock::metrics {
namespace {

using testing::crashedProcess;
using testing::episode;

// A checker of OMPL's benchmark log grammar (doc/markdown/benchmark.md, "The benchmark logfile
// format", the EBNF), line by line; "ENUM" is accepted as a property type as OMPL's own
// Benchmark writer emits it for status. Fails the test at the first line that does not fit.
class OmplLogChecker {
 public:
  explicit OmplLogChecker(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines_.push_back(line);
  }

  void check() {
    const std::string num = R"([-+]?([0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?|inf|nan))";
    optional(R"(\S+ version \S+)");
    expect(R"(Experiment \S+)");
    if (const auto n = optionalCount(R"((\d+) experiment properties)"))
      for (int i = 0; i < *n; ++i) expect(R"(.+ (BOOLEAN|INTEGER|REAL)\s*=\s*.*)");
    expect(R"(Running on \S+)");
    expect(R"(Starting at .+)");
    multiLine(true);
    multiLine(false);
    expect(R"(\d+ is the random seed)");
    expect(num + " seconds per run");
    expect(num + " MB per run");
    optional(R"(\d+ runs per planner)");
    expect(num + " seconds spent to collect the data");
    if (const auto n = optionalCount(R"((\d+) enum types?)")) {
      for (int i = 0; i < *n; ++i) {
        const std::string enum_line = next();
        ASSERT_TRUE(std::regex_match(enum_line, std::regex(R"([^|]+(\|[^|]+)+)"))) << enum_line;
        enum_sizes_.push_back(
            static_cast<int>(std::count(enum_line.begin(), enum_line.end(), '|')));
      }
    }
    const int planners = count(R"((\d+) planners)");
    ASSERT_GT(planners, 0);
    for (int p = 0; p < planners; ++p) planner(num);
    EXPECT_EQ(at_, lines_.size()) << "text after the last planner";
  }

  std::size_t runs_seen = 0;
  std::size_t progress_samples_seen = 0;

 private:
  void planner(const std::string& num) {
    ASSERT_FALSE(next().empty()) << "planner name";
    const int common = count(R"((\d+) common properties)");
    for (int i = 0; i < common; ++i) expect(R"(.+ = .*)");
    const int properties = count(R"((\d+) properties for each run)");
    std::vector<std::string> types;
    for (int i = 0; i < properties; ++i) {
      std::smatch m;
      const std::string line = next();
      ASSERT_TRUE(std::regex_match(line, m, std::regex(R"(\S+ (BOOLEAN|INTEGER|REAL|ENUM))")))
          << line;
      types.push_back(m[1]);
    }
    const int runs = count(R"((\d+) runs)");
    const std::regex datum("(" + num + ")?");
    for (int r = 0; r < runs; ++r) {
      const std::string line = next();
      ASSERT_GE(line.size(), 2u);
      ASSERT_EQ(line.substr(line.size() - 2), "; ") << line;
      std::vector<std::string> values;
      std::size_t start = 0, end = 0;
      while ((end = line.find("; ", start)) != std::string::npos) {
        values.push_back(line.substr(start, end - start));
        start = end + 2;
      }
      ASSERT_EQ(values.size(), types.size()) << line;
      for (std::size_t i = 0; i < values.size(); ++i) {
        EXPECT_TRUE(std::regex_match(values[i], datum)) << values[i];
        if (types[i] == "BOOLEAN" && !values[i].empty()) {
          EXPECT_TRUE(values[i] == "0" || values[i] == "1") << values[i];
        }
        if (types[i] == "ENUM" && !values[i].empty()) {
          ASSERT_FALSE(enum_sizes_.empty());
          EXPECT_LT(std::stoi(values[i]), enum_sizes_.front());
        }
      }
      ++runs_seen;
    }
    if (peek() == ".") {
      next();
      return;
    }
    const int progress = count(R"((\d+) progress properties for each run)");
    for (int i = 0; i < progress; ++i) expect(R"(\S+ (BOOLEAN|INTEGER|REAL))");
    const int progress_runs = count(R"((\d+) runs)");
    EXPECT_EQ(progress_runs, runs);
    std::string sample = "(";
    for (int i = 0; i < progress; ++i) sample += "(" + num + ")?,";
    const std::regex samples("(" + sample + ");)*");
    for (int r = 0; r < progress_runs; ++r) {
      const std::string line = next();
      EXPECT_TRUE(std::regex_match(line, samples)) << line.substr(0, 80);
      progress_samples_seen += static_cast<std::size_t>(std::count(line.begin(), line.end(), ';'));
    }
    expect(R"(\.)");
  }

  std::string peek() const { return at_ < lines_.size() ? lines_[at_] : ""; }
  std::string next() {
    EXPECT_LT(at_, lines_.size()) << "the log ends early";
    return at_ < lines_.size() ? lines_[at_++] : "";
  }
  void expect(const std::string& pattern) {
    const std::string line = next();
    EXPECT_TRUE(std::regex_match(line, std::regex(pattern)))
        << "line " << at_ << ": '" << line << "' is not " << pattern;
  }
  void optional(const std::string& pattern) {
    if (std::regex_match(peek(), std::regex(pattern))) ++at_;
  }
  std::optional<int> optionalCount(const std::string& pattern) {
    std::smatch m;
    const std::string line = peek();
    if (!std::regex_match(line, m, std::regex(pattern))) return std::nullopt;
    ++at_;
    return std::stoi(m[1]);
  }
  int count(const std::string& pattern) {
    const auto n = optionalCount(pattern);
    EXPECT_TRUE(n.has_value()) << "line " << at_ + 1 << ": '" << peek() << "' is not " << pattern;
    return n.value_or(0);
  }
  void multiLine(bool required) {
    if (peek() != "<<<|") {
      EXPECT_FALSE(required) << "expected <<<|";
      return;
    }
    ++at_;
    while (at_ < lines_.size() && lines_[at_] != "|>>>") ++at_;
    expect(R"(\|>>>)");
  }

  std::vector<std::string> lines_;
  std::size_t at_ = 0;
  std::vector<int> enum_sizes_;
};

const OmplLogHeader kHeader{"peacock-bench version abc", "testhost", "2026-01-02 03:04:05"};

TEST(OmplBenchmarkLog, OneExperimentPerScenarioAndModeFollowsTheGrammar) {
  const std::vector<SuiteEpisode> episodes = {
      episode("A", 0, "goal_reached", 10, 100), episode("A", 1, "crashed", 3.5, 50),
      crashedProcess("A", 2), episode("B", 0, "time_limit", 60, 300),
      episode("A", 0, "goal_reached", 12, 90, "dynamic")};
  const std::vector<OmplExperimentLog> logs = omplBenchmarkLogs(episodes, kHeader);
  ASSERT_EQ(logs.size(), 2u);
  EXPECT_EQ(logs[0].name, "wall_test.kinematic");
  EXPECT_EQ(logs[1].name, "wall_test.dynamic");
  OmplLogChecker kinematic(logs[0].text);
  kinematic.check();
  EXPECT_EQ(kinematic.runs_seen, 4u);
  OmplLogChecker dynamic(logs[1].text);
  dynamic.check();
  EXPECT_EQ(dynamic.runs_seen, 1u);
}

TEST(OmplBenchmarkLog, RunsCarryTheMetricsAndVolumeProgressEverySecond) {
  const std::vector<OmplExperimentLog> logs =
      omplBenchmarkLogs({episode("A", 0, "goal_reached", 3, 100), crashedProcess("A", 1)}, kHeader);
  const std::string& t = logs.at(0).text;
  EXPECT_NE(
      t.find("peacock-bench version abc\nExperiment wall_test.kinematic\nRunning on testhost\n"
             "Starting at 2026-01-02 03:04:05\n<<<|\nname: \"wall_test\"\ntime_limit: 60\n|>>>\n"
             "0 is the random seed\n60 seconds per run\n"),
      std::string::npos)
      << t;
  EXPECT_NE(t.find("\n1 enum type\nstatus|goal_reached|crashed|"), std::string::npos);
  EXPECT_NE(t.find("\nA\n3 common properties\nplanner = peacock\nspeed = 5\nperiod = 1\n"),
            std::string::npos);
  EXPECT_NE(t.find("\ntime REAL\nsolved BOOLEAN\nstatus ENUM\nseed INTEGER\n"), std::string::npos);
  // time, solved, status (index 0), seed, duration, flight length (2 x duration), ...
  EXPECT_NE(t.find("\n3; 1; 0; 0; 3; 6; "), std::string::npos) << t;
  // the crashed process: status process_crashed (index 7), no metrics
  EXPECT_NE(t.find("\n; 0; 7; 1; ; ; "), std::string::npos) << t;
  // frames at 0, 0.5, 1 and 3 s: volume at 0, 1, 2, 3 s
  EXPECT_NE(t.find("\n0,0,;1,20,;2,20,;3,100,;\n\n.\n"), std::string::npos) << t;
}

}  // namespace
}  // namespace peacock::metrics
