#include "metrics/report/claims.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "env/core/input_error.hpp"
#include "env/core/yaml_fields.hpp"
#include "metrics/io/episode_status.hpp"
#include "metrics/io/number_format.hpp"
#include "metrics/report/suite_tables.hpp"
#include "metrics/stats/paired_tests.hpp"
#include "metrics/stats/statistics.hpp"

namespace peacock::metrics {
namespace {

constexpr double kLevel = 0.05;
constexpr std::uint64_t kBootstrapSeed = 1;  // fixed, as the suite report's: deterministic
const std::string kGoalReached = toString(EpisodeStatus::goal_reached);
const std::string kTimeToGoal = "time_to_goal_s";

// Whether higher values of a metric are better, its title and how many decimals it is shown
// with; false when it is not a metric.
bool metricDirection(const std::string& metric, bool& higher_is_better, std::string& title,
                     int& digits) {
  digits = 2;
  if (metric == kGoalReached) {
    higher_is_better = true;
    title = "Goal reached";
    return true;
  }
  if (metric == kTimeToGoal) {
    higher_is_better = false;
    title = "Time to goal (s), censored";
    return true;
  }
  for (const SuiteMetric& m : suiteMetrics()) {
    if (metric == m.csv_name) {
      higher_is_better = m.higher_is_better;
      title = m.title;
      digits = m.digits;
      return true;
    }
  }
  if (metric == "end_time_s") {
    higher_is_better = false;
    title = "End time (s)";
    return true;
  }
  if (metric == "planning_cpu_median_ms" || metric == "planning_cpu_p99_ms") {
    higher_is_better = false;
    title = metric == "planning_cpu_median_ms" ? "Planning CPU per cycle, median (ms), measured"
                                               : "Planning CPU per cycle, p99 (ms), measured";
    digits = 3;
    return true;
  }
  return false;
}

std::string number(double value, int digits) {
  if (std::isnan(value)) return "–";
  if (std::isinf(value)) return value > 0 ? "∞" : "−∞";
  return fixedDigits(value, digits);
}

std::string pText(double p) {
  if (p < 1e-4) return "< 0.0001";
  return fixedDigits(p, 4);
}

double medianOf(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  return quantileOfSorted(values, 0.5);
}

std::optional<ComplexityCurve> curveNamed(const std::string& name) {
  if (name == "constant") return ComplexityCurve::constant;
  if (name == "log_n") return ComplexityCurve::log_n;
  if (name == "n") return ComplexityCurve::n;
  if (name == "n_log_n") return ComplexityCurve::n_log_n;
  if (name == "n_squared") return ComplexityCurve::n_squared;
  return std::nullopt;
}

ClaimGroup readGroup(env::YamlFields fields, const std::filesystem::path& base) {
  ClaimGroup g;
  std::string results;
  fields.require("results", results);
  if (results.empty()) fields.fail("results", "expected a results folder");
  g.results = base / results;
  fields.require("label", g.label);
  if (g.label.empty()) fields.fail("label", "expected a planner label of that folder");
  fields.read("scenario", g.scenario);
  fields.finish();
  return g;
}

// A folder's path as a reader finds it: relative to the claims file's folder, prefixed by it.
std::string shown(const std::filesystem::path& path) {
  const std::filesystem::path normal = path.lexically_normal();
  std::vector<std::string> parts;
  for (const auto& part : normal) parts.push_back(part.string());
  // Keep the last components from the first "results" folder on, when there is one.
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i] == "results") {
      std::string out;
      for (std::size_t k = i; k < parts.size(); ++k) out += (k > i ? "/" : "") + parts[k];
      return out;
    }
  }
  return normal.generic_string();
}

class EpisodeTables {
 public:
  const std::vector<EpisodeRow>& of(const std::filesystem::path& folder) {
    const std::string key = folder.lexically_normal().string();
    auto it = tables_.find(key);
    if (it == tables_.end())
      it = tables_.emplace(key, readEpisodeTableCsv(folder / "episodes.csv")).first;
    return it->second;
  }

 private:
  std::map<std::string, std::vector<EpisodeRow>> tables_;
};

// The rows of group g in mode (seed order, one per seed). A label the folder lacks, a label
// spread over several scenarios with none named, or a repeated seed is an InputError.
std::vector<const EpisodeRow*> select(EpisodeTables& tables, const ClaimGroup& g,
                                      const std::string& mode, const std::string& claim_id) {
  const std::filesystem::path csv = g.results / "episodes.csv";
  const std::vector<EpisodeRow>& rows = tables.of(g.results);
  std::set<std::string> scenarios;
  for (const EpisodeRow& r : rows)
    if (r.label == g.label) scenarios.insert(r.scenario);
  if (scenarios.empty())
    throw env::InputError(csv.string(), 0, "label",
                          "claim " + claim_id + ": expected episodes of planner label '" + g.label +
                              "' in this results folder, found none");
  std::string scenario = g.scenario;
  if (scenario.empty()) {
    if (scenarios.size() > 1)
      throw env::InputError(csv.string(), 0, "scenario",
                            "claim " + claim_id + ": label '" + g.label +
                                "' flew several scenarios here; name one with scenario:");
    scenario = *scenarios.begin();
  }
  std::vector<const EpisodeRow*> out;
  std::set<std::uint64_t> seeds;
  for (const EpisodeRow& r : rows) {
    if (r.label != g.label || r.scenario != scenario || r.mode != mode) continue;
    if (!seeds.insert(r.seed).second)
      throw env::InputError(csv.string(), 0, "seed",
                            "claim " + claim_id + ": seed " + std::to_string(r.seed) +
                                " appears twice for " + g.label + " " + mode);
    out.push_back(&r);
  }
  if (out.empty())
    throw env::InputError(csv.string(), 0, "mode",
                          "claim " + claim_id + ": expected episodes of '" + g.label + "' on " +
                              scenario + " in mode " + mode + ", found none");
  return out;
}

std::string groupText(const ClaimGroup& g, const std::vector<const EpisodeRow*>& rows) {
  return "`" + g.label + "` (" + shown(g.results) + ", " + rows.front()->scenario + ")";
}

ClaimRow pairedRow(const Claim& claim, const EpisodeClaimTest& t, const std::string& mode,
                   EpisodeTables& tables) {
  bool higher_is_better = true;
  std::string title;
  int digits = 2;
  metricDirection(t.metric, higher_is_better, title, digits);
  const std::vector<const EpisodeRow*> a = select(tables, t.a, mode, claim.id);
  const std::vector<const EpisodeRow*> b = select(tables, t.b, mode, claim.id);
  ClaimRow row;
  row.claim_id = claim.id;
  row.reading = t.reading;
  row.mode = mode;
  row.measurement =
      groupText(t.a, a) + " against " + groupText(t.b, b) + ", " + mode + ": " + title;
  std::map<std::uint64_t, const EpisodeRow*> b_by_seed;
  for (const EpisodeRow* r : b) b_by_seed[r->seed] = r;
  std::vector<std::pair<const EpisodeRow*, const EpisodeRow*>> pairs;
  for (const EpisodeRow* r : a) {
    const auto it = b_by_seed.find(r->seed);
    if (it != b_by_seed.end()) pairs.emplace_back(r, it->second);
  }
  if (pairs.empty()) {
    row.verdict = "not measured";
    row.numbers = "no seed flown by both";
    return row;
  }
  if (t.metric == kGoalReached) {
    std::size_t a_goals = 0, b_goals = 0, a_only = 0, b_only = 0;
    for (const auto& [x, y] : pairs) {
      a_goals += x->succeeded() ? 1 : 0;
      b_goals += y->succeeded() ? 1 : 0;
      a_only += x->succeeded() && !y->succeeded() ? 1 : 0;
      b_only += y->succeeded() && !x->succeeded() ? 1 : 0;
    }
    row.tested = true;
    row.p = mcnemarExactP(a_only, b_only);
    row.direction = a_only > b_only ? 1 : (b_only > a_only ? -1 : 0);
    row.numbers = "seeds " + std::to_string(pairs.size()) + "; goals A " + std::to_string(a_goals) +
                  ", B " + std::to_string(b_goals) + "; only A " + std::to_string(a_only) +
                  ", only B " + std::to_string(b_only) + " (McNemar exact)";
    return row;
  }
  // An episode that did not reach the goal counts as arriving at the latest end time of any
  // episode of the two groups: censored, so a non-arrival never beats an arrival, and two
  // non-arrivals tie.
  double censor = 0.0;
  for (const auto* side : {&a, &b})
    for (const EpisodeRow* r : *side)
      if (std::isfinite(r->value("end_time_s"))) censor = std::max(censor, r->value("end_time_s"));
  const auto valueOf = [&](const EpisodeRow& r) {
    if (t.metric != kTimeToGoal) return r.value(t.metric);
    return r.succeeded() ? r.value("end_time_s") : censor;
  };
  std::vector<double> a_values, b_values;
  std::size_t a_arrived = 0, b_arrived = 0;
  for (const auto& [x, y] : pairs) {
    const double u = valueOf(*x), v = valueOf(*y);
    if (!std::isfinite(u) || !std::isfinite(v)) continue;  // undefined for one of the pair
    a_values.push_back(u);
    b_values.push_back(v);
    a_arrived += x->succeeded() ? 1 : 0;
    b_arrived += y->succeeded() ? 1 : 0;
  }
  if (a_values.empty()) {
    row.verdict = "not measured";
    row.numbers = "the metric is undefined for every pair";
    return row;
  }
  const PairedComparison c = pairedComparison(a_values, b_values, higher_is_better);
  std::vector<double> differences(a_values.size());
  for (std::size_t k = 0; k < a_values.size(); ++k) differences[k] = a_values[k] - b_values[k];
  const Interval ci = bootstrapMedianInterval(differences, kBootstrapSeed);
  row.tested = true;
  row.p = wilcoxonSignedRankP(differences);
  row.direction = c.a_better > c.b_better ? 1 : (c.b_better > c.a_better ? -1 : 0);
  row.numbers = "pairs " + std::to_string(c.pairs) + "; median A " +
                number(medianOf(a_values), digits) + ", B " + number(medianOf(b_values), digits) +
                "; median A − B " + number(c.median_difference, digits) + " [" +
                number(ci.low, digits) + ", " + number(ci.high, digits) + "]; A better " +
                std::to_string(c.a_better) + ", B better " + std::to_string(c.b_better) +
                ", ties " + std::to_string(c.ties);
  if (t.metric == kTimeToGoal)
    row.numbers += "; arrived A " + std::to_string(a_arrived) + ", B " + std::to_string(b_arrived) +
                   " (others count as " + number(censor, 2) + " s)";
  return row;
}

ClaimRow neverRow(const Claim& claim, const EpisodeClaimTest& t, const std::string& mode,
                  EpisodeTables& tables) {
  const std::vector<const EpisodeRow*> a = select(tables, t.a, mode, claim.id);
  std::size_t events = 0;
  for (const EpisodeRow* r : a) events += r->status == t.metric ? 1 : 0;
  ClaimRow row;
  row.claim_id = claim.id;
  row.reading = t.reading;
  row.mode = mode;
  row.measurement = groupText(t.a, a) + ", " + mode + ": episodes that ended " + t.metric;
  row.numbers = std::to_string(events) + " of " + std::to_string(a.size()) + " episodes";
  row.direction = events == 0 ? 1 : -1;
  row.verdict = events == 0 ? "holds" : "does not hold";
  return row;
}

// Google Benchmark JSON: the "iteration" runs (not aggregates) by run name, cpu_time in ms.
struct BenchmarkRun {
  std::string run_name;
  double cpu_ms = 0.0;
  nlohmann::json entry;
};

class BenchmarkFiles {
 public:
  const std::vector<BenchmarkRun>& of(const std::filesystem::path& file) {
    const std::string key = file.lexically_normal().string();
    auto it = files_.find(key);
    if (it == files_.end()) it = files_.emplace(key, read(file)).first;
    return it->second;
  }
  const nlohmann::json& context(const std::filesystem::path& file) {
    of(file);
    return contexts_.at(file.lexically_normal().string());
  }

 private:
  std::vector<BenchmarkRun> read(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw env::InputError(file.string(), 0, "file", "expected a Google Benchmark JSON file");
    nlohmann::json root;
    try {
      root = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw env::InputError(file.string(), 0, "file",
                            std::string("expected Google Benchmark JSON: ") + e.what());
    }
    if (!root.is_object() || !root.contains("benchmarks") || !root["benchmarks"].is_array())
      throw env::InputError(file.string(), 0, "benchmarks", "expected an array of benchmarks");
    contexts_[file.lexically_normal().string()] =
        root.contains("context") ? root["context"] : nlohmann::json::object();
    std::vector<BenchmarkRun> runs;
    for (const nlohmann::json& b : root["benchmarks"]) {
      if (!b.is_object() || b.value("run_type", "iteration") != "iteration") continue;
      if (!b.contains("run_name") || !b.contains("cpu_time") || !b["cpu_time"].is_number() ||
          !b.contains("time_unit"))
        throw env::InputError(file.string(), 0, "benchmarks",
                              "expected run_name, cpu_time and time_unit in every run");
      const std::string unit = b["time_unit"].get<std::string>();
      const double scale = unit == "ns"   ? 1e-6
                           : unit == "us" ? 1e-3
                           : unit == "ms" ? 1.0
                           : unit == "s"  ? 1e3
                                          : -1.0;
      if (scale < 0)
        throw env::InputError(file.string(), 0, "time_unit", "expected ns, us, ms or s");
      runs.push_back({b["run_name"].get<std::string>(), b["cpu_time"].get<double>() * scale, b});
    }
    return runs;
  }
  std::map<std::string, std::vector<BenchmarkRun>> files_;
  std::map<std::string, nlohmann::json> contexts_;
};

std::string hostOf(const nlohmann::json& context) {
  std::string out;
  if (context.contains("host_name") && context["host_name"].is_string())
    out += context["host_name"].get<std::string>();
  if (context.contains("num_cpus") && context["num_cpus"].is_number())
    out += ", " + std::to_string(context["num_cpus"].get<int>()) + " CPUs";
  if (context.contains("date") && context["date"].is_string())
    out += ", " + context["date"].get<std::string>();
  return out.empty() ? "host not recorded" : out;
}

ClaimRow benchmarkRow(const Claim& claim, const BenchmarkClaimTest& t, BenchmarkFiles& files) {
  const std::vector<BenchmarkRun>& runs = files.of(t.results);
  ClaimRow row;
  row.claim_id = claim.id;
  row.reading = t.reading;
  const std::string where = shown(t.results) + " (" + hostOf(files.context(t.results)) + ")";
  if (t.kind == "at_most") {
    std::vector<double> ms;
    for (const BenchmarkRun& r : runs)
      if (r.run_name == t.name) ms.push_back(r.cpu_ms);
    if (ms.empty())
      throw env::InputError(t.results.string(), 0, "benchmarks",
                            "claim " + claim.id + ": expected runs of " + t.name + ", found none");
    const double median = medianOf(ms);
    row.measurement = "`" + t.name + "` CPU time, " + where;
    row.numbers = "median " + number(median, 4) + " ms over " + std::to_string(ms.size()) +
                  " repetition(s); claim read as at most " + number(t.at_most_ms, 2) + " ms";
    row.direction = median <= t.at_most_ms ? 1 : -1;
    row.verdict = median <= t.at_most_ms ? "holds" : "does not hold";
    return row;
  }
  // complexity: one point per run name (the median over its repetitions).
  std::map<std::string, std::vector<double>> costs;
  std::map<std::string, double> sizes;
  for (const BenchmarkRun& r : runs) {
    if (r.run_name.rfind(t.name + "/", 0) != 0) continue;
    if (!r.entry.contains(t.size_counter) || !r.entry[t.size_counter].is_number())
      throw env::InputError(t.results.string(), 0, t.size_counter,
                            "claim " + claim.id + ": expected the counter " + t.size_counter +
                                " in every run of " + t.name);
    costs[r.run_name].push_back(r.cpu_ms);
    sizes[r.run_name] = r.entry[t.size_counter].get<double>();
  }
  std::vector<ComplexityPoint> points;
  for (const auto& [name, c] : costs) points.push_back({sizes[name], medianOf(c)});
  std::sort(points.begin(), points.end(),
            [](const ComplexityPoint& x, const ComplexityPoint& y) { return x.n < y.n; });
  if (points.size() < 3)
    throw env::InputError(t.results.string(), 0, "benchmarks",
                          "claim " + claim.id + ": expected runs of " + t.name +
                              "/<arg> at three sizes or more, found " +
                              std::to_string(points.size()));
  const std::vector<CurveFit> fits = fitComplexities(points);
  const CurveFit best = bestComplexityFit(points);
  row.measurement =
      "`" + t.name + "` CPU time against the counter `" + t.size_counter + "`, " + where;
  row.numbers = "sizes " + number(points.front().n, 0) + " to " + number(points.back().n, 0) +
                ", cost " + number(points.front().cost * 1e3, 2) + " to " +
                number(points.back().cost * 1e3, 2) + " µs; best fit " +
                complexityName(best.curve) + " (relative RMS";
  for (const CurveFit& f : fits)
    row.numbers +=
        (&f == &fits.front() ? " " : ", ") + complexityName(f.curve) + " " + number(f.rms, 3);
  row.numbers += "); claimed " + complexityName(t.claimed);
  const bool holds = static_cast<int>(best.curve) <= static_cast<int>(t.claimed);
  row.direction = holds ? 1 : -1;
  row.verdict = holds ? "holds" : "does not hold";
  return row;
}

}  // namespace

std::vector<Claim> readClaimsFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::filesystem::path base = std::filesystem::absolute(path).parent_path();
  const YAML::Node root_node = env::loadYamlFile(file);
  env::YamlFields root(root_node, file);
  if (!root.has("claims")) root.fail("claims", "required key is missing");
  std::vector<Claim> claims;
  std::set<std::string> ids;
  for (env::YamlFields c : root.children("claims")) {
    Claim claim;
    c.require("id", claim.id);
    if (claim.id.empty() || !ids.insert(claim.id).second)
      c.fail("id", "expected a non-empty id that no other claim has");
    c.require("source", claim.source);
    if (claim.source != "paper" && claim.source != "README")
      c.fail("source", "expected paper or README");
    c.require("claim", claim.text);
    c.read("note", claim.note);
    if (!c.has("tests")) c.fail("tests", "required key is missing");
    for (env::YamlFields t : c.children("tests")) {
      std::string kind;
      t.require("kind", kind);
      std::string reading;
      t.read("reading", reading);
      if (kind == "paired" || kind == "never") {
        EpisodeClaimTest test;
        test.kind = kind;
        test.reading = reading;
        t.require("metric", test.metric);
        bool higher = true;
        std::string title;
        int digits = 2;
        if (kind == "paired" && !metricDirection(test.metric, higher, title, digits))
          t.fail("metric", "expected goal_reached, time_to_goal_s or an episodes.csv value column");
        if (kind == "never" && std::find(suiteOutcomes().begin(), suiteOutcomes().end(),
                                         test.metric) == suiteOutcomes().end())
          t.fail("metric", "expected an episode status (crashed, time_limit, ...)");
        test.a = readGroup(t.child("a"), base);
        if (kind == "paired") test.b = readGroup(t.child("b"), base);
        if (t.has("modes")) t.read("modes", test.modes);
        if (test.modes.empty()) t.fail("modes", "expected kinematic and/or dynamic");
        for (const std::string& m : test.modes)
          if (m != "kinematic" && m != "dynamic") t.fail("modes", "expected kinematic or dynamic");
        claim.episode_tests.push_back(test);
      } else if (kind == "at_most" || kind == "complexity") {
        BenchmarkClaimTest test;
        test.kind = kind;
        test.reading = reading;
        std::string results;
        t.require("results", results);
        test.results = base / results;
        t.require("name", test.name);
        if (kind == "at_most") {
          t.require("at_most_ms", test.at_most_ms);
          if (!(test.at_most_ms > 0.0)) t.fail("at_most_ms", "expected a time > 0 ms");
        } else {
          t.require("size_counter", test.size_counter);
          std::string claimed;
          t.require("claimed", claimed);
          const auto curve = curveNamed(claimed);
          if (!curve) t.fail("claimed", "expected constant, log_n, n, n_log_n or n_squared");
          test.claimed = *curve;
        }
        claim.benchmark_tests.push_back(test);
      } else {
        t.fail("kind", "expected paired, never, at_most or complexity");
      }
      t.finish();
    }
    if (claim.episode_tests.empty() && claim.benchmark_tests.empty())
      c.fail("tests", "expected at least one test");
    c.finish();
    claims.push_back(claim);
  }
  root.finish();
  if (claims.empty()) root.fail("claims", "expected at least one claim");
  return claims;
}

std::vector<ClaimRow> evaluateClaims(const std::vector<Claim>& claims) {
  EpisodeTables tables;
  BenchmarkFiles benchmarks;
  std::vector<ClaimRow> rows;
  for (const Claim& claim : claims) {
    for (const EpisodeClaimTest& t : claim.episode_tests)
      for (const std::string& mode : t.modes)
        rows.push_back(t.kind == "never" ? neverRow(claim, t, mode, tables)
                                         : pairedRow(claim, t, mode, tables));
    for (const BenchmarkClaimTest& t : claim.benchmark_tests)
      rows.push_back(benchmarkRow(claim, t, benchmarks));
  }
  // Holm's correction within each claim: its rows (readings x modes x groups) are one family,
  // so a claim tested many ways does not hold by the chance of one row; separate claims are
  // separate questions, as the suite report's families are separate tables.
  std::map<std::string, std::vector<std::size_t>> families;
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (rows[r].tested) families[rows[r].claim_id].push_back(r);
  for (const auto& [claim_id, members] : families) {
    std::vector<double> p;
    for (const std::size_t r : members) p.push_back(rows[r].p);
    const std::vector<double> holm = holmAdjusted(p);
    for (std::size_t k = 0; k < members.size(); ++k) {
      ClaimRow& r = rows[members[k]];
      r.p_holm = holm[k];
      const bool significant = r.p_holm < kLevel && r.direction != 0;
      r.verdict = !significant      ? "not significant at these seeds"
                  : r.direction > 0 ? "holds"
                                    : "does not hold";
    }
  }
  return rows;
}

std::string claimVerdict(const std::vector<ClaimRow>& rows, const std::string& claim_id) {
  std::map<std::string, std::size_t> counts;
  std::size_t n = 0;
  for (const ClaimRow& r : rows) {
    if (r.claim_id != claim_id) continue;
    ++counts[r.verdict];
    ++n;
  }
  if (n == 0) return "not measured";
  if (counts.size() == 1) return counts.begin()->first;
  std::string out;
  for (const std::string v :
       {"holds", "does not hold", "not significant at these seeds", "not measured"}) {
    if (!counts.count(v)) continue;
    out += (out.empty() ? "" : "; ") + v + " in " + std::to_string(counts[v]) + " of " +
           std::to_string(n) + " rows";
  }
  return out;
}

std::string claimsMarkdown(const std::vector<Claim>& claims, const std::vector<ClaimRow>& rows,
                           const std::string& claims_file) {
  std::string out =
      "# Claims, re-tested\n\n"
      "Generated by `peacock-bench claims " +
      claims_file +
      "` from the committed results it names; never edit it by hand (edit the claims file and "
      "rerun). Every verdict below is computed from the numbers beside it.\n\n"
      "How to read it: a paired row compares A with B over the seeds both flew (the same "
      "perturbed starts), with the two-sided Wilcoxon signed-rank test on the paired "
      "differences (McNemar's exact test for goal reached), the median difference with a 95 % "
      "percentile bootstrap interval (2,000 resamples, fixed seed), and Holm's correction over "
      "the paired rows of each claim. It **holds** when the adjusted p is below 0.05 in the "
      "claim's direction, **does not hold** when it is below 0.05 the other way, and is **not "
      "significant at these seeds** otherwise. Time to goal is censored: an episode that did "
      "not reach the goal counts as arriving at the latest end time of the two groups. A "
      "`never` row holds when no episode ended that way; a benchmark row compares a measured "
      "figure (host-dependent: the host is named) with the claim as read. \"Reading\" separates "
      "the paper's algorithm as printed from this project's additions.\n\n"
      "## Summary\n\n| Claim | Source | Verdict |\n|---|---|---|\n";
  for (const Claim& c : claims)
    out += "| [" + c.id + "](#" + c.id + ") " + c.text + " | " + c.source + " | " +
           claimVerdict(rows, c.id) + " |\n";
  for (const Claim& c : claims) {
    out += "\n## " + c.id + "\n\n";
    out += "**Claim** (" + c.source + "): " + c.text + "\n\n";
    if (!c.note.empty()) out += c.note + "\n\n";
    out += "**Verdict**: " + claimVerdict(rows, c.id) + "\n\n";
    out +=
        "| Reading | Measurement | Numbers | p | p (Holm) | Verdict "
        "|\n|---|---|---|---:|---:|---|\n";
    for (const ClaimRow& r : rows) {
      if (r.claim_id != c.id) continue;
      out += "| " + (r.reading.empty() ? std::string("–") : r.reading) + " | " + r.measurement +
             " | " + r.numbers + " | " + (r.tested ? pText(r.p) : "–") + " | " +
             (r.tested ? pText(r.p_holm) : "–") + " | " + r.verdict + " |\n";
    }
  }
  // Where the numbers come from: each results folder's command and build.
  std::set<std::string> folders;
  for (const Claim& c : claims)
    for (const EpisodeClaimTest& t : c.episode_tests) {
      folders.insert(t.a.results.lexically_normal().string());
      if (t.kind == "paired") folders.insert(t.b.results.lexically_normal().string());
    }
  out += "\n## Sources\n\n";
  for (const std::string& f : folders) {
    const auto firstLine = [](const std::filesystem::path& p) {
      std::ifstream in(p);
      std::string line;
      std::getline(in, line);
      return line;
    };
    const std::string command = firstLine(std::filesystem::path(f) / "command.txt");
    const std::string build = firstLine(std::filesystem::path(f) / "build.txt");
    out += "- `" + shown(f) + "`: " + (command.empty() ? "(no command.txt)" : "`" + command + "`") +
           (build.empty() ? "" : "; " + build) + "\n";
  }
  return out;
}

}  // namespace peacock::metrics
