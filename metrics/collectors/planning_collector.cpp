#include "metrics/collectors/planning_collector.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace peacock::metrics {

void PlanningCollector::onPlan(const PlanSample& sample) {
  cpu_ms_.push_back(sample.cpu_time_s * 1e3);
  recoveries_ += sample.recovery ? 1 : 0;
  candidates_ += sample.candidates_evaluated;
  lookups_ += sample.map_lookups;
  for (const auto& [name, value] : sample.counters) {
    Accumulated& counter = counters_[name];
    counter.total += value;
    counter.max = counter.seen ? std::max(counter.max, value) : value;
    counter.seen = true;
  }
}

void PlanningCollector::finish(EpisodeRecord& record, EpisodeTiming& timing) const {
  record.cycles = cpu_ms_.size();
  record.recoveries = recoveries_;
  record.candidates_evaluated = candidates_;
  record.map_lookups = lookups_;
  record.planner_counters.clear();
  for (const auto& [name, counter] : counters_) {
    const double mean = cpu_ms_.empty() ? 0.0 : counter.total / static_cast<double>(cpu_ms_.size());
    record.planner_counters.push_back({name, counter.total, mean, counter.max});
  }
  timing.planning_cpu_ms = summarize(cpu_ms_);
}

Summary summarize(std::vector<double> values) {
  Summary summary;
  if (values.empty()) return summary;
  std::sort(values.begin(), values.end());
  const auto rank = [&](double p) {
    const auto index = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
    return values[std::clamp<std::size_t>(index, 1, values.size()) - 1];
  };
  summary.mean =
      std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  summary.p50 = rank(0.50);
  summary.p99 = rank(0.99);
  summary.max = values.back();
  return summary;
}

}  // namespace peacock::metrics
