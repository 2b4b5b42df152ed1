#include "metrics/report/claims.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "env/core/input_error.hpp"
#include "tests/metrics/suite_test_episodes.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::metrics {
namespace {

namespace fs = std::filesystem;

// A results tree: <root>/results/<folder>/episodes.csv and <root>/results/claims.yaml.
class ClaimsTree {
 public:
  ClaimsTree() : root_(peacock::testing::uniqueTempPath("claims_test")) {
    fs::create_directories(root_ / "results");
  }
  ~ClaimsTree() { fs::remove_all(root_); }
  ClaimsTree(const ClaimsTree&) = delete;
  ClaimsTree& operator=(const ClaimsTree&) = delete;

  void folder(const std::string& name, const std::vector<SuiteEpisode>& episodes) const {
    fs::create_directories(root_ / "results" / name);
    std::ofstream(root_ / "results" / name / "episodes.csv") << episodeTableCsv(episodes);
  }
  void file(const std::string& name, const std::string& text) const {
    std::ofstream(root_ / "results" / name) << text;
  }
  fs::path claims(const std::string& yaml) const {
    file("claims.yaml", yaml);
    return root_ / "results" / "claims.yaml";
  }

 private:
  fs::path root_;
};

// Planner label's episode at seed: duration d (lower is better), goal reached unless arrived is
// false (then it ran out of time at 400 s).
SuiteEpisode flown(const std::string& label, std::uint64_t seed, double duration, bool arrived,
                   const std::string& mode = "kinematic") {
  SuiteEpisode e = testing::episode(label, seed, arrived ? "goal_reached" : "time_limit", duration,
                                    1000.0 + duration, mode);
  e.meta.scenario = "maze";
  e.record.end_time_s = arrived ? duration : 400.0;
  return e;
}

const char* kPairedClaim = R"(claims:
  - id: sooner
    source: paper
    claim: A completes the maze sooner than B
    tests:
      - kind: paired
        reading: as printed
        metric: duration_s
        a: {results: paper, label: a}
        b: {results: paper, label: b}
        modes: [kinematic]
)";

std::string verdictOf(const ClaimsTree& tree, const std::string& yaml, const std::string& id) {
  const std::vector<Claim> claims = readClaimsFile(tree.claims(yaml));
  return claimVerdict(evaluateClaims(claims), id);
}

// The verdict is computed from the data: the same claim holds, does not hold, or is not
// significant as the episodes say.
TEST(Claims, APairedVerdictFollowsTheDataAndFlipsWhenTheDataContradictIt) {
  ClaimsTree tree;
  std::vector<SuiteEpisode> better, worse, mixed;
  for (std::uint64_t s = 0; s < 12; ++s) {
    const double base = 100.0 + 7.0 * static_cast<double>(s);
    better.push_back(flown("a", s, base, true));
    better.push_back(flown("b", s, base + 20.0 + static_cast<double>(s), true));
    worse.push_back(flown("a", s, base + 20.0 + static_cast<double>(s), true));
    worse.push_back(flown("b", s, base, true));
    mixed.push_back(
        flown("a", s, base + (s % 2 ? 5.0 : -5.0) + 0.1 * static_cast<double>(s), true));
    mixed.push_back(flown("b", s, base, true));
  }
  tree.folder("paper", better);
  EXPECT_EQ(verdictOf(tree, kPairedClaim, "sooner"), "holds");
  tree.folder("paper", worse);
  EXPECT_EQ(verdictOf(tree, kPairedClaim, "sooner"), "does not hold");
  tree.folder("paper", mixed);
  EXPECT_EQ(verdictOf(tree, kPairedClaim, "sooner"), "not significant at these seeds");
  // Too few seeds cannot support a claim however consistent they are.
  tree.folder("paper", {flown("a", 0, 10.0, true), flown("b", 0, 50.0, true),
                        flown("a", 1, 10.0, true), flown("b", 1, 50.0, true)});
  EXPECT_EQ(verdictOf(tree, kPairedClaim, "sooner"), "not significant at these seeds");
}

// Holm's family is one claim's rows: ten seeds that all agree support a claim however many
// other claims the file tests (over the whole file, 31 rows would leave 2/1024 no chance),
// while one claim tested many ways pays for every way.
TEST(Claims, EachClaimIsItsOwnFamilyForHolm) {
  ClaimsTree tree;
  std::vector<SuiteEpisode> episodes;
  for (std::uint64_t s = 0; s < 10; ++s) {
    episodes.push_back(flown("a", s, 100.0 + static_cast<double>(s), true));
    episodes.push_back(flown("b", s, 150.0 + 2.0 * static_cast<double>(s), true));
  }
  tree.folder("paper", episodes);
  std::string yaml = kPairedClaim;
  yaml += "  - id: many\n    source: README\n    claim: b is sooner, thirty times\n    tests:\n";
  for (int k = 0; k < 30; ++k)
    yaml +=
        "      - {kind: paired, metric: duration_s, a: {results: paper, label: b}, b: "
        "{results: paper, label: a}, modes: [kinematic]}\n";
  const std::vector<ClaimRow> rows = evaluateClaims(readClaimsFile(tree.claims(yaml)));
  ASSERT_EQ(rows.size(), 31u);
  EXPECT_NEAR(rows[0].p, 2.0 / 1024.0, 1e-12);  // exact: every one of 10 signs agrees
  EXPECT_EQ(rows[0].p_holm, rows[0].p);         // alone in its claim
  EXPECT_EQ(claimVerdict(rows, "sooner"), "holds");
  // Within a claim Holm does bite: the same ten seeds tested thirty times, each p 2/1024, are
  // 30 x 2/1024 = 0.059 after the correction.
  EXPECT_NEAR(rows[1].p_holm, 30.0 * 2.0 / 1024.0, 1e-12);
  EXPECT_EQ(claimVerdict(rows, "many"), "not significant at these seeds");
}

TEST(Claims, GoalsAreComparedByMcNemarAndANonArrivalNeverBeatsAnArrival) {
  ClaimsTree tree;
  std::vector<SuiteEpisode> episodes;
  for (std::uint64_t s = 0; s < 12; ++s) {
    // A arrives every time, slowly; B never arrives but its (time-limited) episodes end at 400 s.
    episodes.push_back(flown("a", s, 390.0, true));
    episodes.push_back(flown("b", s, 0.0, false));
  }
  tree.folder("paper", episodes);
  const std::string yaml = R"(claims:
  - id: goals
    source: README
    claim: A reaches the goal more often than B
    tests:
      - {kind: paired, metric: goal_reached, a: {results: paper, label: a}, b: {results: paper, label: b}, modes: [kinematic]}
  - id: arrival
    source: paper
    claim: A arrives sooner than B
    tests:
      - {kind: paired, metric: time_to_goal_s, a: {results: paper, label: a}, b: {results: paper, label: b}, modes: [kinematic]}
      - {kind: paired, metric: time_to_goal_s, a: {results: paper, label: b}, b: {results: paper, label: a}, modes: [kinematic]}
)";
  const std::vector<Claim> claims = readClaimsFile(tree.claims(yaml));
  const std::vector<ClaimRow> rows = evaluateClaims(claims);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].verdict, "holds");
  EXPECT_NE(rows[0].numbers.find("only A 12, only B 0"), std::string::npos) << rows[0].numbers;
  EXPECT_EQ(rows[1].verdict, "holds");  // 390 s beats never, though 390 < 400 only just
  EXPECT_EQ(rows[2].verdict, "does not hold");
  EXPECT_EQ(claimVerdict(rows, "arrival"), "holds in 1 of 2 rows; does not hold in 1 of 2 rows");
  const std::string md = claimsMarkdown(claims, rows, "results/claims.yaml");
  EXPECT_NE(md.find("| [goals](#goals) A reaches the goal more often than B | README | holds |"),
            std::string::npos);
  EXPECT_NE(md.find("`peacock-bench claims results/claims.yaml`"), std::string::npos);
  EXPECT_NE(md.find("`a` (results/paper, maze)"), std::string::npos) << md;
}

TEST(Claims, NeverRowsCountEveryEpisode) {
  ClaimsTree tree;
  std::vector<SuiteEpisode> episodes = {flown("a", 0, 100.0, true), flown("a", 1, 100.0, true)};
  tree.folder("paper", episodes);
  const std::string yaml = R"(claims:
  - id: safe
    source: paper
    claim: A never crashes
    tests:
      - {kind: never, metric: crashed, a: {results: paper, label: a}, modes: [kinematic]}
)";
  EXPECT_EQ(verdictOf(tree, yaml, "safe"), "holds");
  episodes[1].record.status = "crashed";
  tree.folder("paper", episodes);
  EXPECT_EQ(verdictOf(tree, yaml, "safe"), "does not hold");
}

TEST(Claims, BenchmarkFiguresAreReadFromGoogleBenchmarkJson) {
  ClaimsTree tree;
  tree.file("bench.json", R"({"context": {"host_name": "h", "num_cpus": 2, "date": "d"},
 "benchmarks": [
  {"name": "BM_P", "run_name": "BM_P", "run_type": "iteration", "cpu_time": 900.0, "time_unit": "us"},
  {"name": "BM_P", "run_name": "BM_P", "run_type": "iteration", "cpu_time": 1100.0, "time_unit": "us"},
  {"name": "BM_P", "run_name": "BM_P", "run_type": "iteration", "cpu_time": 3000.0, "time_unit": "us"},
  {"name": "BM_P_mean", "run_name": "BM_P", "run_type": "aggregate", "cpu_time": 1e9, "time_unit": "us"},
  {"name": "BM_S/1", "run_name": "BM_S/1", "run_type": "iteration", "cpu_time": 10.0, "time_unit": "ns", "nodes": 1000},
  {"name": "BM_S/2", "run_name": "BM_S/2", "run_type": "iteration", "cpu_time": 100.0, "time_unit": "ns", "nodes": 10000},
  {"name": "BM_S/3", "run_name": "BM_S/3", "run_type": "iteration", "cpu_time": 1000.0, "time_unit": "ns", "nodes": 100000}
 ]})");
  const auto yaml = [](const std::string& test) {
    return "claims:\n  - id: c\n    source: paper\n    claim: x\n    tests:\n      - " + test +
           "\n";
  };
  // The median of the repetitions (1.1 ms), not the mean aggregate.
  EXPECT_EQ(
      verdictOf(tree, yaml("{kind: at_most, results: bench.json, name: BM_P, at_most_ms: 2}"), "c"),
      "holds");
  EXPECT_EQ(
      verdictOf(tree, yaml("{kind: at_most, results: bench.json, name: BM_P, at_most_ms: 1}"), "c"),
      "does not hold");
  // A linear cost does not support an O(log N) claim; it does support O(N log N).
  EXPECT_EQ(verdictOf(tree,
                      yaml("{kind: complexity, results: bench.json, name: BM_S, size_counter: "
                           "nodes, claimed: log_n}"),
                      "c"),
            "does not hold");
  EXPECT_EQ(verdictOf(tree,
                      yaml("{kind: complexity, results: bench.json, name: BM_S, size_counter: "
                           "nodes, claimed: n_log_n}"),
                      "c"),
            "holds");
}

TEST(Claims, BadClaimsFilesAreRefusedWithFileLineAndField) {
  ClaimsTree tree;
  tree.folder("paper", {flown("a", 0, 100.0, true), flown("b", 0, 100.0, true)});
  const auto errorOf = [&](const std::string& yaml) {
    try {
      evaluateClaims(readClaimsFile(tree.claims(yaml)));
    } catch (const env::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string misspelt = kPairedClaim;
  misspelt.replace(misspelt.find("metric:"), 7, "metrc:");
  EXPECT_NE(errorOf(misspelt).find("claims.yaml:"), std::string::npos) << errorOf(misspelt);
  std::string unknown_metric = kPairedClaim;
  unknown_metric.replace(unknown_metric.find("duration_s"), 10, "durations");
  EXPECT_NE(errorOf(unknown_metric).find("metric"), std::string::npos);
  std::string no_label = kPairedClaim;
  no_label.replace(no_label.find("label: b"), 8, "label: c");
  EXPECT_NE(errorOf(no_label).find("planner label 'c'"), std::string::npos) << errorOf(no_label);
  std::string no_folder = kPairedClaim;
  no_folder.replace(no_folder.find("results: paper"), 14, "results: gone");
  EXPECT_NE(errorOf(no_folder).find("episodes.csv"), std::string::npos);
  std::string bad_mode = kPairedClaim;
  bad_mode.replace(bad_mode.find("[kinematic]"), 11, "[kinematc]");
  EXPECT_NE(errorOf(bad_mode).find("modes"), std::string::npos);
  EXPECT_NE(errorOf("claims: []\n").find("at least one claim"), std::string::npos);
}

}  // namespace
}  // namespace peacock::metrics
