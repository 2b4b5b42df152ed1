#include "metrics/report/suite_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "metrics/io/episode_status.hpp"
#include "metrics/io/number_format.hpp"
#include "metrics/report/table3_report.hpp"
#include "metrics/stats/paired_tests.hpp"
#include "metrics/stats/statistics.hpp"

namespace peacock::metrics {
namespace {

// A count with its sign ("+3", "0", "-2").
std::string signedCount(long long n) { return (n > 0 ? "+" : "") + std::to_string(n); }

// A p-value in 3 significant digits ("1" for 1).
std::string shortP(double p) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", p);
  return text;
}

// Episodes of one group, in readSuiteEpisodes order.
struct Group {
  std::string key;
  const SuiteEpisode* first = nullptr;
  std::vector<const SuiteEpisode*> members;

  // The metric's defined values: an episode with no metrics, or one whose value is undefined
  // (NaN: the volume at the reference time of an episode that ended earlier), adds none.
  std::vector<double> values(const SuiteMetric& metric) const {
    std::vector<double> out;
    for (const SuiteEpisode* e : members) {
      if (!e->has_metrics) continue;
      const double v = metric.value(e->record);
      if (!std::isnan(v)) out.push_back(v);
    }
    return out;
  }
  std::size_t withMetrics() const {
    return static_cast<std::size_t>(std::count_if(
        members.begin(), members.end(), [](const SuiteEpisode* e) { return e->has_metrics; }));
  }
  std::size_t count(const std::string& status) const {
    return static_cast<std::size_t>(
        std::count_if(members.begin(), members.end(),
                      [&](const SuiteEpisode* e) { return e->record.status == status; }));
  }
};

std::vector<Group> groupsOf(const std::vector<SuiteEpisode>& episodes) {
  std::vector<Group> groups;
  for (const SuiteEpisode& e : episodes) {
    const std::string key = e.group();
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.key == key; });
    if (it == groups.end()) {
      groups.push_back({key, &e, {}});
      it = groups.end() - 1;
    }
    it->members.push_back(&e);
  }
  return groups;
}

std::string rowLabel(const SuiteEpisode& e) {
  return e.meta.scenario + " | " + e.meta.label + " | " +
         (e.meta.variant.empty() ? "-" : e.meta.variant) + " | " + e.meta.mode;
}

std::string plannerLabel(const SuiteEpisode& e) {
  return e.meta.label + (e.meta.variant.empty() ? "" : " " + e.meta.variant);
}

std::size_t successes(const Group& g) { return g.count(toString(EpisodeStatus::goal_reached)); }

// Table 3's published value of a metric, when the paper gives one.
std::optional<double> published(const Table3Row& row, const std::string& csv_name) {
  const Table3Metrics& m = row.metrics;
  if (csv_name == "duration_s") return m.duration_s;
  if (csv_name == "flight_length_m") return m.flight_length_m;
  if (csv_name == "average_velocity_mps") return m.average_velocity_mps;
  if (csv_name == "mapped_volume_m3") return m.mapped_volume_m3;
  if (csv_name == "average_rate_of_mapping_m3ps") return m.average_rate_of_mapping_m3ps;
  if (csv_name == "mapping_efficiency_m3pm") return m.mapping_efficiency_m3pm;
  return std::nullopt;
}

// Scenarios named paper_maze* fly the paper's maze (env/scenarios/paper_maze*.yaml).
bool hasPaperMaze(const std::vector<Group>& groups) {
  return std::any_of(groups.begin(), groups.end(), [](const Group& g) {
    return g.first->meta.scenario.starts_with("paper_maze");
  });
}

std::string metricTable(const std::vector<Group>& groups, bool mean_std) {
  std::string out = "| Scenario | Planner | Variant | Mode | n |";
  std::string rule = "|---|---|---|---|---:|";
  for (const SuiteMetric& m : suiteMetrics()) {
    out += std::string(" ") + m.title + " |";
    rule += "---:|";
  }
  out += "\n" + rule + "\n";
  for (const Group& g : groups) {
    out += "| " + rowLabel(*g.first) + " | ";
    std::string cells;
    const std::size_t n = g.withMetrics();
    for (const SuiteMetric& m : suiteMetrics()) {
      const Distribution d = distributionOf(g.values(m));
      // Fewer defined values than episodes with metrics: say over how many.
      const std::string over = d.count < n ? " (n=" + std::to_string(d.count) + ")" : "";
      if (d.count == 0) {
        cells += " – |";
      } else if (mean_std) {
        cells += " " + fixedDigits(d.mean, m.digits) + " ± " + fixedDigits(d.stddev, m.digits) +
                 over + " |";
      } else {
        cells += " " + fixedDigits(d.median, m.digits) + " [" + fixedDigits(d.q1, m.digits) + ", " +
                 fixedDigits(d.q3, m.digits) + "]" + over + " |";
      }
    }
    out += std::to_string(n) + " |" + cells + "\n";
  }
  // The paper's figures belong beside the paper's maze only (issue 27: they appeared in the
  // tables of every world).
  if (!hasPaperMaze(groups)) return out;
  for (const Table3Row& row : {paperPeacockRow(), paperMbpRow()}) {
    out += "| maze (published) | " + row.label + " | published figure | one flight | 1 |";
    for (const SuiteMetric& m : suiteMetrics()) {
      const auto value = published(row, m.csv_name);
      out += value ? " " + fixedDigits(*value, m.digits) + " |" : " – |";
    }
    out += "\n";
  }
  return out;
}

std::string outcomeTable(const std::vector<Group>& groups) {
  std::string out = "| Scenario | Planner | Variant | Mode | Episodes | Success rate [95% CI] |";
  std::string rule = "|---|---|---|---|---:|---:|";
  for (const std::string& outcome : suiteOutcomes()) {
    out += " " + outcome + " |";
    rule += "---:|";
  }
  out += " Over speed limit: episodes (cycles) | Over acceleration limit: episodes (cycles) |\n";
  rule += "---:|---:|\n";
  out += rule;
  for (const Group& g : groups) {
    const std::size_t n = g.members.size();
    const Interval ci = wilsonInterval(successes(g), n);
    out += "| " + rowLabel(*g.first) + " | " + std::to_string(n) + " | " +
           fixedDigits(100.0 * static_cast<double>(successes(g)) / static_cast<double>(n), 0) +
           "% [" + fixedDigits(100.0 * ci.low, 0) + ", " + fixedDigits(100.0 * ci.high, 0) + "] |";
    for (const std::string& outcome : suiteOutcomes())
      out += " " + std::to_string(g.count(outcome)) + " |";
    std::size_t speed_episodes = 0, speed_cycles = 0, accel_episodes = 0, accel_cycles = 0;
    for (const SuiteEpisode* e : g.members) {
      speed_episodes += e->record.speed_limit_violations > 0 ? 1 : 0;
      speed_cycles += e->record.speed_limit_violations;
      accel_episodes += e->record.acceleration_limit_violations > 0 ? 1 : 0;
      accel_cycles += e->record.acceleration_limit_violations;
    }
    out += " " + std::to_string(speed_episodes) + " (" + std::to_string(speed_cycles) + ") | " +
           std::to_string(accel_episodes) + " (" + std::to_string(accel_cycles) + ") |\n";
  }
  return out;
}

// One paired comparison row of the pairwise table, before Holm's adjustment.
struct PairRow {
  std::string family;  // scenario | mode | metric: the rows Holm's correction runs over
  std::string cells;   // scenario .. ties, already formatted
  double p = 1.0;
  int direction = 0;  // +1 A better, -1 B better, 0 neither (by the paired wins)
};

// Every two planner variants of one scenario x mode, over the seeds both have metrics for:
// each metric's paired differences (median with a 95 % bootstrap interval, Wilcoxon
// signed-rank p) and the goal-reached rate (McNemar's exact p), with Holm's correction over
// the pairs of one scenario x mode x metric and a verdict at 5 %.
std::string pairwiseTable(const std::vector<Group>& groups) {
  constexpr std::uint64_t kBootstrapSeed = 1;  // fixed: the report is deterministic
  constexpr double kLevel = 0.05;
  std::vector<PairRow> rows;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    for (std::size_t j = i + 1; j < groups.size(); ++j) {
      const SuiteEpisode& a0 = *groups[i].first;
      const SuiteEpisode& b0 = *groups[j].first;
      if (a0.meta.scenario != b0.meta.scenario || a0.meta.mode != b0.meta.mode) continue;
      const std::string head = "| " + a0.meta.scenario + " | " + a0.meta.mode + " | " +
                               plannerLabel(a0) + " | " + plannerLabel(b0) + " | ";
      std::map<std::uint64_t, const SuiteEpisode*> b_by_seed;
      for (const SuiteEpisode* e : groups[j].members) b_by_seed[e->meta.seed] = e;
      // Goal reached (with no crash), over every common seed, metrics or not.
      std::size_t common = 0, a_only = 0, b_only = 0;
      for (const SuiteEpisode* e : groups[i].members) {
        const auto it = b_by_seed.find(e->meta.seed);
        if (it == b_by_seed.end()) continue;
        ++common;
        const bool a =
            isStatus(e->record.status, EpisodeStatus::goal_reached) && e->record.collisions == 0;
        const bool b = isStatus(it->second->record.status, EpisodeStatus::goal_reached) &&
                       it->second->record.collisions == 0;
        a_only += a && !b ? 1 : 0;
        b_only += b && !a ? 1 : 0;
      }
      if (common > 0) {
        PairRow row;
        row.family = a0.meta.scenario + "|" + a0.meta.mode + "|goal";
        row.p = mcnemarExactP(a_only, b_only);
        row.direction = a_only > b_only ? 1 : (b_only > a_only ? -1 : 0);
        row.cells = head + "Goal reached | " + std::to_string(common) + " | " +
                    signedCount(static_cast<long long>(a_only) - static_cast<long long>(b_only)) +
                    " goals | " + std::to_string(a_only) + " | " + std::to_string(b_only) + " | " +
                    std::to_string(common - a_only - b_only) + " | ";
        rows.push_back(row);
      }
      for (const SuiteMetric& m : suiteMetrics()) {
        std::vector<double> a_values, b_values;
        for (const SuiteEpisode* e : groups[i].members) {
          const auto it = b_by_seed.find(e->meta.seed);
          if (!e->has_metrics || it == b_by_seed.end() || !it->second->has_metrics) continue;
          const double a = m.value(e->record), b = m.value(it->second->record);
          if (std::isnan(a) || std::isnan(b)) continue;  // undefined for one of the pair
          a_values.push_back(a);
          b_values.push_back(b);
        }
        if (a_values.empty()) continue;
        const PairedComparison c = pairedComparison(a_values, b_values, m.higher_is_better);
        std::vector<double> differences(a_values.size());
        for (std::size_t k = 0; k < a_values.size(); ++k)
          differences[k] = a_values[k] - b_values[k];
        const Interval ci = bootstrapMedianInterval(differences, kBootstrapSeed);
        PairRow row;
        row.family = a0.meta.scenario + "|" + a0.meta.mode + "|" + m.title;
        row.p = wilcoxonSignedRankP(differences);
        row.direction = c.a_better > c.b_better ? 1 : (c.b_better > c.a_better ? -1 : 0);
        row.cells = head + m.title + " | " + std::to_string(c.pairs) + " | " +
                    fixedDigits(c.median_difference, m.digits) + " [" +
                    fixedDigits(ci.low, m.digits) + ", " + fixedDigits(ci.high, m.digits) + "] | " +
                    std::to_string(c.a_better) + " | " + std::to_string(c.b_better) + " | " +
                    std::to_string(c.ties) + " | ";
        rows.push_back(row);
      }
    }
  }
  if (rows.empty()) return "No two planner variants share a scenario, mode and seed.\n";
  // Holm's correction within each family.
  std::map<std::string, std::vector<std::size_t>> families;
  for (std::size_t r = 0; r < rows.size(); ++r) families[rows[r].family].push_back(r);
  std::vector<double> adjusted(rows.size(), 1.0);
  for (const auto& [family, members] : families) {
    std::vector<double> p;
    for (const std::size_t r : members) p.push_back(rows[r].p);
    const std::vector<double> holm = holmAdjusted(p);
    for (std::size_t k = 0; k < members.size(); ++k) adjusted[members[k]] = holm[k];
  }
  std::string out =
      "| Scenario | Mode | A | B | Metric | Seeds | Median of A − B [95% bootstrap] | A better | "
      "B better | Ties | p | p (Holm) | Verdict |\n"
      "|---|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const bool significant = adjusted[r] < kLevel && rows[r].direction != 0;
    const std::string verdict = !significant            ? "no significant difference"
                                : rows[r].direction > 0 ? "**A better**"
                                                        : "**B better**";
    out +=
        rows[r].cells + shortP(rows[r].p) + " | " + shortP(adjusted[r]) + " | " + verdict + " |\n";
  }
  return out;
}

}  // namespace

const std::vector<std::string>& suiteOutcomes() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> names;
    for (const EpisodeStatus status : kEpisodeStatuses) names.emplace_back(toString(status));
    return names;
  }();
  return all;
}

const std::vector<SuiteMetric>& suiteMetrics() {
  static const std::vector<SuiteMetric> all = {
      {"Duration (s)", "duration_s", 2, false,
       [](const EpisodeRecord& r) { return r.table3.duration_s; }},
      {"Flight length (m)", "flight_length_m", 1, false,
       [](const EpisodeRecord& r) { return r.table3.flight_length_m; }},
      {"Avg. velocity (m/s)", "average_velocity_mps", 2, true,
       [](const EpisodeRecord& r) { return r.table3.average_velocity_mps; }},
      {"Mapped volume (m^3)", "mapped_volume_m3", 0, true,
       [](const EpisodeRecord& r) { return r.table3.mapped_volume_m3; }},
      {"Avg. rate of mapping (m^3/s)", "average_rate_of_mapping_m3ps", 1, true,
       [](const EpisodeRecord& r) { return r.table3.average_rate_of_mapping_m3ps; }},
      {"Mapping efficiency (m^3/m)", "mapping_efficiency_m3pm", 1, true,
       [](const EpisodeRecord& r) { return r.table3.mapping_efficiency_m3pm; }},
      {"Volume at reference time (m^3)", "mapped_volume_at_reference_time_m3", 0, true,
       [](const EpisodeRecord& r) { return r.mapped_volume_at_reference_time_m3; }},
      {"Coverage", "coverage", 3, true, [](const EpisodeRecord& r) { return r.coverage; }},
      {"Time to 50% coverage (s)", "time_to_coverage_50_s", 1, false,
       [](const EpisodeRecord& r) { return r.time_to_coverage_s[0]; }},
      {"Time to 90% coverage (s)", "time_to_coverage_90_s", 1, false,
       [](const EpisodeRecord& r) { return r.time_to_coverage_s[1]; }},
      {"Time to 99% coverage (s)", "time_to_coverage_99_s", 1, false,
       [](const EpisodeRecord& r) { return r.time_to_coverage_s[2]; }},
      {"Peak ref. speed (m/s)", "peak_reference_speed_mps", 2, false,
       [](const EpisodeRecord& r) { return r.peak_reference_speed_mps; }},
      {"Peak ref. acceleration (m/s^2)", "peak_reference_acceleration_mps2", 2, false,
       [](const EpisodeRecord& r) { return r.peak_reference_acceleration_mps2; }},
      {"Tracking error max (m)", "tracking_error_max_m", 3, false,
       [](const EpisodeRecord& r) { return r.tracking_error_max_m; }},
  };
  return all;
}

std::string suiteTableMarkdown(const std::vector<SuiteEpisode>& episodes) {
  const std::vector<Group> groups = groupsOf(episodes);
  std::string out = "## Outcomes\n\n" + outcomeTable(groups);
  out +=
      "\nSuccess: goal reached with no crash. Limit columns: episodes whose tracked reference "
      "exceeded vehicle.max_speed or vehicle.max_acceleration by more than 1 % in some cycle "
      "(in brackets: how many cycles).\n\n";
  out += "## Metrics: mean ± std\n\n" + metricTable(groups, true);
  out += "\n## Metrics: median [IQR]\n\n" + metricTable(groups, false);
  out +=
      "\nOver the episodes with metrics (n; a crashed process or a wall-limit kill has none); "
      "(n=K): the value is defined for K of them only (the volume at the reference time of an "
      "episode that ended earlier is undefined, not zero)." +
      std::string(hasPaperMaze(groups) ? " Published rows: the paper's Table 3 figures (one "
                                         "flight each), not measured here."
                                       : "") +
      "\n\n";
  out += "## Pairwise: A vs B over the same seeds\n\n" + pairwiseTable(groups) +
         "\nEach row pairs the two groups' episodes by seed. p: two-sided Wilcoxon signed-rank "
         "(exact up to 60 non-zero differences) on the metric, McNemar's exact test on goal "
         "reached; p (Holm): adjusted over every pair of groups of that scenario, mode and "
         "metric. Verdict at 5 % after the adjustment; the median's interval is a percentile "
         "bootstrap (2,000 resamples, fixed seed).\n";
  out +=
      "\n## Episodes\n\n| Scenario | Planner | Variant | Mode | Seed | Status | End time (s) | "
      "Mapped volume (m^3) | Coverage |\n|---|---|---|---|---:|---|---:|---:|---:|\n";
  for (const SuiteEpisode& e : episodes) {
    out +=
        "| " + rowLabel(e) + " | " + std::to_string(e.meta.seed) + " | " + e.record.status + " | ";
    out += e.has_metrics ? fixedDigits(e.record.end_time_s, 2) + " | " +
                               fixedDigits(e.record.table3.mapped_volume_m3, 0) + " | " +
                               fixedDigits(e.record.coverage, 3) + " |\n"
                         : "– | – | – |\n";
  }
  return out;
}

std::string suiteTableCsv(const std::vector<SuiteEpisode>& episodes) {
  std::string out =
      "scenario,planner,variant,mode,episodes,successes,success_ci_low,success_ci_high";
  for (const std::string& outcome : suiteOutcomes()) out += "," + outcome;
  out += ",speed_limit_violations,acceleration_limit_violations";
  for (const SuiteMetric& m : suiteMetrics())
    for (const char* stat : {"n", "mean", "std", "median", "q1", "q3"})
      out += std::string(",") + m.csv_name + "_" + stat;
  out += "\n";
  for (const Group& g : groupsOf(episodes)) {
    const SuiteEpisode& e = *g.first;
    const Interval ci = wilsonInterval(successes(g), g.members.size());
    // Labels are quoted only if they hold a comma or a quote.
    const auto field = [](const std::string& text) {
      if (text.find_first_of(",\"") == std::string::npos) return text;
      std::string quoted = "\"";
      for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
      return quoted + "\"";
    };
    out += field(e.meta.scenario) + "," + field(e.meta.label) + "," + field(e.meta.variant) + "," +
           e.meta.mode + "," + std::to_string(g.members.size()) + "," +
           std::to_string(successes(g)) + "," + shortestText(ci.low) + "," + shortestText(ci.high);
    for (const std::string& outcome : suiteOutcomes())
      out += "," + std::to_string(g.count(outcome));
    std::uint64_t speed = 0, accel = 0;
    for (const SuiteEpisode* m : g.members) {
      speed += m->record.speed_limit_violations;
      accel += m->record.acceleration_limit_violations;
    }
    out += "," + std::to_string(speed) + "," + std::to_string(accel);
    for (const SuiteMetric& m : suiteMetrics()) {
      const Distribution d = distributionOf(g.values(m));
      out += "," + std::to_string(d.count);
      for (const double v : {d.mean, d.stddev, d.median, d.q1, d.q3}) out += "," + shortestText(v);
    }
    out += "\n";
  }
  return out;
}

std::string suiteTimingMarkdown(const std::vector<SuiteEpisode>& episodes) {
  std::string out =
      "| Scenario | Planner | Variant | Mode | n | Planning CPU per cycle, median (ms) | "
      "Planning CPU per cycle, p99 (ms) | Episode wall time (s) |\n"
      "|---|---|---|---|---:|---:|---:|---:|\n";
  for (const Group& g : groupsOf(episodes)) {
    std::vector<double> p50, p99, wall;
    for (const SuiteEpisode* e : g.members) {
      if (!e->timing) continue;
      p50.push_back(e->timing->planning_cpu_ms.p50);
      p99.push_back(e->timing->planning_cpu_ms.p99);
      wall.push_back(e->timing->wall_time_s);
    }
    const Distribution a = distributionOf(p50), b = distributionOf(p99), c = distributionOf(wall);
    out += "| " + rowLabel(*g.first) + " | " + std::to_string(a.count) + " | " +
           fixedDigits(a.median, 3) + " [" + fixedDigits(a.min, 3) + ", " + fixedDigits(a.max, 3) +
           "] | " + fixedDigits(b.median, 3) + " [" + fixedDigits(b.min, 3) + ", " +
           fixedDigits(b.max, 3) + "] | " + fixedDigits(c.median, 1) + " [" +
           fixedDigits(c.min, 1) + ", " + fixedDigits(c.max, 1) + "] |\n";
  }
  out +=
      "\nCells: median [min, max] over the group's episodes of each episode's own median (p99) "
      "thread CPU time per planning cycle, and of its wall time. Measured on the machine that "
      "ran the episode, so these numbers vary from run to run (table.md does not).\n";
  return out;
}

}  // namespace peacock::metrics
