#include "metrics/report/suite_compare.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "env/core/input_error.hpp"
#include "metrics/io/json_writer.hpp"

namespace peacock::metrics {
namespace {

using nlohmann::json;

// Baseline entry: status, metric values, map hash.
struct Entry {
  std::string status;
  std::map<std::string, double> values;
  std::uint64_t map_hash = 0;
  bool has_metrics = false;
};

// The baseline's host record, or nullopt for a baseline written before hosts were recorded.
std::optional<HostInfo> readHost(const json& doc) {
  if (!doc.contains("host")) return std::nullopt;
  const json& h = doc.at("host");
  HostInfo host;
  host.cpu_model = h.at("cpu_model").get<std::string>();
  host.isa_level = h.at("isa_level").get<std::string>();
  host.embree_isa = h.at("embree_isa").get<std::string>();
  host.glibc_tunables = h.at("glibc_tunables").get<std::string>();
  host.libm = h.at("libm").get<std::string>();
  return host;
}

// The report's first line: which hosts made the baseline and this run.
std::string hostLine(const std::optional<HostInfo>& baseline_host, const HostInfo& now) {
  if (!baseline_host)
    return "Host: the baseline records none; this run: " + hostSummary(now) + ".\n";
  const HostInfo& b = *baseline_host;
  if (b == now) return "Host: the same as the baseline's (" + hostSummary(now) + ").\n";
  return "Host: DIFFERENT from the baseline's; results must still be identical "
         "(docs/determinism.md). Baseline: " +
         hostSummary(b) + ". This run: " + hostSummary(now) + ".\n";
}

struct Baseline {
  std::map<std::string, Entry> entries;
  std::optional<HostInfo> host;
  std::string suite;  // "" in baselines written before the suite was recorded
};

Baseline readBaseline(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw env::InputError(file.string(), 0, "baseline", "file not found");
  std::stringstream text;
  text << in.rdbuf();
  Baseline baseline;
  std::map<std::string, Entry>& entries = baseline.entries;
  try {
    const json doc = json::parse(text.str());
    if (doc.at("schema").get<std::string>() != "peacock-bench/baseline/1")
      throw env::InputError(file.string(), 0, "schema", "expected peacock-bench/baseline/1");
    for (const json& e : doc.at("episodes")) {
      Entry entry;
      entry.status = e.at("status").get<std::string>();
      entry.has_metrics = e.contains("metrics");
      if (entry.has_metrics) {
        for (const BaselineMetric& m : baselineMetrics())
          entry.values[m.name] = e.at("metrics").at(m.name).is_null()
                                     ? std::numeric_limits<double>::quiet_NaN()
                                     : e.at("metrics").at(m.name).get<double>();
        entry.map_hash = e.at("map_hash").get<std::uint64_t>();
      }
      entries[e.at("id").get<std::string>()] = entry;
    }
    baseline.host = readHost(doc);
    if (doc.contains("suite")) baseline.suite = doc.at("suite").get<std::string>();
  } catch (const json::exception& e) {
    throw env::InputError(file.string(), 0, "baseline", std::string("not a baseline: ") + e.what());
  }
  return baseline;
}

}  // namespace

const std::vector<BaselineMetric>& baselineMetrics() {
  static const std::vector<BaselineMetric> all = {
      {"duration_s", 0.02, 0.5, [](const EpisodeRecord& r) { return r.table3.duration_s; }},
      {"flight_length_m", 0.02, 1.0,
       [](const EpisodeRecord& r) { return r.table3.flight_length_m; }},
      {"average_velocity_mps", 0.02, 0.05,
       [](const EpisodeRecord& r) { return r.table3.average_velocity_mps; }},
      {"mapped_volume_m3", 0.02, 10.0,
       [](const EpisodeRecord& r) { return r.table3.mapped_volume_m3; }},
      {"average_rate_of_mapping_m3ps", 0.03, 1.0,
       [](const EpisodeRecord& r) { return r.table3.average_rate_of_mapping_m3ps; }},
      {"mapping_efficiency_m3pm", 0.03, 0.5,
       [](const EpisodeRecord& r) { return r.table3.mapping_efficiency_m3pm; }},
      {"mapped_volume_at_reference_time_m3", 0.02, 10.0,
       [](const EpisodeRecord& r) {
         return r.reference_time_reached ? r.mapped_volume_at_reference_time_m3
                                         : std::numeric_limits<double>::quiet_NaN();
       }},
      {"coverage", 0.0, 0.01, [](const EpisodeRecord& r) { return r.coverage; }},
  };
  return all;
}

std::string baselineJson(const std::vector<SuiteEpisode>& episodes, const BuildInfo& build) {
  JsonWriter w;
  w.beginObject();
  w.key("schema").value("peacock-bench/baseline/1");
  w.key("build").beginObject();
  w.key("git_commit").value(build.git_commit);
  w.key("compiler").value(build.compiler);
  w.key("build_type").value(build.build_type);
  w.key("libraries").value(build.libraries);
  w.endObject();
  writeHostJson(w, build.host);
  // The suite the episodes belong to: a comparison with another suite's episodes says so first.
  w.key("suite").value(episodes.empty() ? std::string() : episodes.front().meta.suite);
  w.key("episodes").beginArray();
  for (const SuiteEpisode& e : episodes) {
    w.beginObject();
    w.key("id").value(e.id);
    w.key("status").value(e.record.status);
    if (e.has_metrics) {
      w.key("metrics").beginObject();
      for (const BaselineMetric& m : baselineMetrics()) w.key(m.name).value(m.value(e.record));
      w.endObject();
      w.key("map_hash").value(e.record.map_hash);
    }
    w.endObject();
  }
  w.endArray();
  w.endObject();
  return w.str();
}

BaselineComparison compareToBaseline(const std::vector<SuiteEpisode>& episodes,
                                     const std::filesystem::path& baseline_file, bool exact) {
  const Baseline read = readBaseline(baseline_file);
  const std::map<std::string, Entry>& baseline = read.entries;
  BaselineComparison c;
  std::string rows;
  const auto row = [&](const std::string& id, const std::string& what, const std::string& old_value,
                       const std::string& new_value, const std::string& change, bool regression) {
    rows += "| " + id + " | " + what + " | " + old_value + " | " + new_value + " | " + change +
            " | " +
            (regression           ? "REGRESSION"
             : what == "map_hash" ? "information"
                                  : "within tolerance") +
            " |\n";
    c.regressions += regression ? 1 : 0;
  };
  std::map<std::string, const SuiteEpisode*> by_id;
  for (const SuiteEpisode& e : episodes) by_id[e.id] = &e;
  for (const auto& [id, old] : baseline)
    if (!by_id.contains(id)) row(id, "episode", old.status, "missing", "", true);
  for (const SuiteEpisode& e : episodes) {
    const auto it = baseline.find(e.id);
    if (it == baseline.end()) {
      row(e.id, "episode", "not in the baseline", e.record.status, "", true);
      continue;
    }
    ++c.compared;
    const Entry& old = it->second;
    if (old.status != e.record.status) {
      row(e.id, "status", old.status, e.record.status, "", true);
      continue;
    }
    if (!old.has_metrics || !e.has_metrics) continue;
    c.identical_maps += old.map_hash == e.record.map_hash ? 1 : 0;
    if (old.map_hash != e.record.map_hash) {
      row(e.id, "map_hash", std::to_string(old.map_hash), std::to_string(e.record.map_hash), "",
          exact);
    }
    for (const BaselineMetric& m : baselineMetrics()) {
      const double before = old.values.at(m.name);
      const double after = m.value(e.record);
      if (before == after || (std::isnan(before) && std::isnan(after))) continue;
      if (std::isnan(before) || std::isnan(after)) {  // defined on one side only
        row(e.id, m.name, std::isnan(before) ? "null" : env::roundedText(before),
            std::isnan(after) ? "null" : env::roundedText(after), "", true);
        continue;
      }
      const double change = std::abs(after - before);
      const double relative = change / std::max(std::abs(before), 1e-12);
      row(e.id, m.name, env::roundedText(before), env::roundedText(after),
          (after > before ? "+" : "-") + env::roundedText(100.0 * relative) + "%",
          exact ||
              (change > m.absolute_tolerance && change > m.relative_tolerance * std::abs(before)));
    }
  }
  // Another suite's episodes: every row below may be that, so it comes first and counts.
  std::string other_suite;
  for (const SuiteEpisode& e : episodes)
    if (!read.suite.empty() && e.meta.suite != read.suite) other_suite = e.meta.suite;
  c.report.clear();
  if (!other_suite.empty()) {
    c.report = "**Different suites**: the baseline was written from suite '" + read.suite +
               "', these episodes are of suite '" + other_suite +
               "'; the rows below compare different suites.\n\n";
    ++c.regressions;
  }
  c.report += hostLine(read.host, currentHostInfo());
  c.report += rows.empty() ? "Nothing moved.\n"
                           : "| Episode | Metric | Baseline | Now | Change | Verdict |\n"
                             "|---|---|---:|---:|---:|---|\n" +
                                 rows;
  c.report += "\n" + std::to_string(c.compared) + " episodes compared, " +
              std::to_string(c.regressions) + " regressions; map hashes identical for " +
              std::to_string(c.identical_maps) + (exact ? " (exact comparison).\n" : ".\n");
  return c;
}

}  // namespace peacock::metrics
