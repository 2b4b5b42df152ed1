#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/report/episode_table.hpp"
#include "metrics/stats/complexity_fit.hpp"

namespace peacock::metrics {

/// results/claims.md: every claim the paper and the README make about the comparison, each
/// re-tested on committed results with a verdict computed here, never written by hand. A claims
/// file (bench/claims.yaml) says what each claim is and which measurement tests it; the numbers
/// come from results folders' episodes.csv and from Google Benchmark JSON files.

/// One side of a paired test: a results folder's episodes of one planner label (and scenario,
/// when the folder holds several).
struct ClaimGroup {
  std::filesystem::path results;  // a results folder holding episodes.csv
  std::string label;
  std::string scenario;  // "" = the folder's only scenario
};

/// A test over suite episodes.
///  kind "paired": A against B over the seeds both groups flew in a mode (Wilcoxon signed-rank on
///    the metric's paired differences; McNemar's exact test when metric is goal_reached); the
///    claim is that A is better.
///  kind "never": no episode of A ends with the event (metric names a status, e.g. "crashed").
struct EpisodeClaimTest {
  std::string kind = "paired";
  std::string reading;  // which reading of the method this row tests (paper as printed, ours..)
  std::string metric;   // goal_reached | time_to_goal_s | an episodes.csv value column | status
  ClaimGroup a, b;
  std::vector<std::string> modes = {"kinematic", "dynamic"};
};

/// A figure from Google Benchmark JSON (--benchmark_format=json / --benchmark_out).
///  kind "at_most": the median cpu_time over the named benchmark's repetitions, in ms, is at
///    most at_most_ms.
///  kind "complexity": the runs of family/<arg> (cost cpu_time, size the counter size_counter),
///    fitted as Google Benchmark does; the claim holds when the best fit grows no faster than
///    `claimed`.
struct BenchmarkClaimTest {
  std::string kind = "at_most";
  std::string reading;
  std::filesystem::path results;  // the JSON file
  std::string name;               // benchmark name (at_most) or family (complexity)
  double at_most_ms = 0.0;
  std::string size_counter;
  ComplexityCurve claimed = ComplexityCurve::log_n;
};

struct Claim {
  std::string id;
  std::string source;  // "paper" or "README"
  std::string text;    // the claim as stated
  std::string note;    // optional: what a reader should know about the test
  std::vector<EpisodeClaimTest> episode_tests;
  std::vector<BenchmarkClaimTest> benchmark_tests;
};

/// Reads a claims file strictly (env::YamlFields: unknown keys, missing fields, unknown metrics,
/// kinds and modes are InputErrors with file, line and field). Paths are relative to the file.
std::vector<Claim> readClaimsFile(const std::filesystem::path& file);

/// One tested row of the report.
struct ClaimRow {
  std::string claim_id;
  std::string reading;
  std::string measurement;  // what was compared, where
  std::string numbers;      // the figures behind the verdict
  std::string mode;         // "" for benchmark rows
  double p = 1.0;           // raw p (paired rows), 0 for rows decided without a test
  double p_holm = 1.0;
  bool tested = false;  // a paired row with a p-value (Holm's family)
  int direction = 0;    // +1 the claim's direction, -1 the opposite, 0 neither
  std::string verdict;  // holds | does not hold | not significant at these seeds | not measured
};

/// Evaluates every claim's tests (episodes.csv and JSON files read once each; a missing or
/// malformed one is an InputError naming it). Holm's correction runs over the paired rows of
/// each claim; a row holds when its adjusted p < 0.05 in the claim's direction, does not hold when
/// it is significant the other way, and is "not significant at these seeds" otherwise.
std::vector<ClaimRow> evaluateClaims(const std::vector<Claim>& claims);

/// The claim's verdict from its rows: "holds" (every row holds), "does not hold" (every row
/// does not), else a count of each ("holds in 2 of 4 rows; not significant in 2").
std::string claimVerdict(const std::vector<ClaimRow>& rows, const std::string& claim_id);

/// claims.md text: how to read it, a summary (one line per claim), then each claim's rows.
/// claims_file is named in the header as the command that made it.
std::string claimsMarkdown(const std::vector<Claim>& claims, const std::vector<ClaimRow>& rows,
                           const std::string& claims_file);

}  // namespace peacock::metrics
