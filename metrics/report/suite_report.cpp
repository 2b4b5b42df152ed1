#include "metrics/report/suite_report.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <utility>

#include "metrics/io/episode_status.hpp"
#include "metrics/io/number_format.hpp"

namespace peacock::metrics {
namespace {

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string spreadCell(const Spread& s, int digits) {
  return fixed(s.median, digits) + " [" + fixed(s.min, digits) + ", " + fixed(s.max, digits) + "]";
}

struct Column {
  const char* title;
  int digits;
  std::function<double(const EpisodeRecord&)> value;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> all = {
      {"Duration (s)", 2, [](const EpisodeRecord& r) { return r.table3.duration_s; }},
      {"Flight length (m)", 1, [](const EpisodeRecord& r) { return r.table3.flight_length_m; }},
      {"Avg. velocity (m/s)", 2,
       [](const EpisodeRecord& r) { return r.table3.average_velocity_mps; }},
      {"Mapped volume (m^3)", 0, [](const EpisodeRecord& r) { return r.table3.mapped_volume_m3; }},
      {"Avg. rate of mapping (m^3/s)", 1,
       [](const EpisodeRecord& r) { return r.table3.average_rate_of_mapping_m3ps; }},
      {"Mapping efficiency (m^3/m)", 1,
       [](const EpisodeRecord& r) { return r.table3.mapping_efficiency_m3pm; }},
      {"Volume at reference time (m^3)", 0,
       [](const EpisodeRecord& r) { return r.mapped_volume_at_reference_time_m3; }},
      {"Coverage", 3, [](const EpisodeRecord& r) { return r.coverage; }},
  };
  return all;
}

std::string groupOf(const EpisodeRecord& r) { return r.planner + ", " + r.mode; }

}  // namespace

Spread spreadOf(std::vector<double> values) {
  Spread s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.min = values.front();
  s.max = values.back();
  s.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return s;
}

std::string suiteMarkdown(const std::vector<EpisodeRecord>& records) {
  std::vector<std::string> groups;
  for (const EpisodeRecord& r : records)
    if (std::find(groups.begin(), groups.end(), groupOf(r)) == groups.end())
      groups.push_back(groupOf(r));

  std::string out =
      "| Planner, mode | Episodes | Goal reached | Crashed | No feasible move | Other |";
  std::string rule = "|---|---:|---:|---:|---:|---:|";
  for (const Column& c : columns()) {
    out += std::string(" ") + c.title + " |";
    rule += "---:|";
  }
  out += "\n" + rule + "\n";
  for (const std::string& group : groups) {
    std::vector<const EpisodeRecord*> members;
    for (const EpisodeRecord& r : records)
      if (groupOf(r) == group) members.push_back(&r);
    const auto count = [&](const char* status) {
      return std::count_if(members.begin(), members.end(),
                           [&](const EpisodeRecord* r) { return r->status == status; });
    };
    const auto reached = count(toString(EpisodeStatus::goal_reached));
    const auto crashed = count(toString(EpisodeStatus::crashed));
    const auto stuck =
        count(toString(EpisodeStatus::no_feasible_move));  // apart from exploration_complete
    const auto n = static_cast<long>(members.size());
    out += "| " + group + " | " + std::to_string(n) + " | " + std::to_string(reached) + " | " +
           std::to_string(crashed) + " | " + std::to_string(stuck) + " | " +
           std::to_string(n - reached - crashed - stuck) + " |";
    for (const Column& c : columns()) {
      std::vector<double> values;
      for (const EpisodeRecord* r : members) values.push_back(c.value(*r));
      out += " " + spreadCell(spreadOf(values), c.digits) + " |";
    }
    out += "\n";
  }
  out += "\nCells: median [min, max] over all episodes of the group.\n\n";
  out += "| Planner, mode | Seed | Status | End time (s) | Mapped volume (m^3) | Coverage |\n";
  out += "|---|---:|---|---:|---:|---:|\n";
  for (const EpisodeRecord& r : records) {
    out += "| " + groupOf(r) + " | " + std::to_string(r.seed) + " | " + r.status + " | " +
           fixed(r.end_time_s, 2) + " | " + fixed(r.table3.mapped_volume_m3, 0) + " | " +
           fixed(r.coverage, 3) + " |\n";
  }
  return out;
}

std::string suiteCsv(const std::vector<EpisodeRecord>& records) {
  std::string out =
      "planner,mode,seed,status,end_time_s,duration_s,flight_length_m,average_velocity_mps,"
      "mapped_volume_m3,average_rate_of_mapping_m3ps,mapping_efficiency_m3pm,"
      "mapped_volume_at_reference_time_m3,coverage,tracking_error_rms_m,tracking_error_max_m,"
      "recoveries\n";
  for (const EpisodeRecord& r : records) {
    out += r.planner + "," + r.mode + "," + std::to_string(r.seed) + "," + r.status;
    for (const double v : {r.end_time_s, r.table3.duration_s, r.table3.flight_length_m,
                           r.table3.average_velocity_mps, r.table3.mapped_volume_m3,
                           r.table3.average_rate_of_mapping_m3ps, r.table3.mapping_efficiency_m3pm,
                           r.mapped_volume_at_reference_time_m3, r.coverage, r.tracking_error_rms_m,
                           r.tracking_error_max_m}) {
      out += ',';
      appendShortest(out, v);
    }
    out += "," + std::to_string(r.recoveries) + "\n";
  }
  return out;
}

}  // namespace peacock::metrics
