#pragma once

#include <map>
#include <string>
#include <vector>

#include "metrics/collectors/metric_collector.hpp"

namespace peacock::metrics {

/// Planning cycles, recoveries, candidates, map lookups and the planner's own counters
/// (deterministic), and the thread
/// CPU time per cycle summarised as mean, p50, p99 and max (measured, goes to the timing).
class PlanningCollector final : public MetricCollector {
 public:
  void onPlan(const PlanSample& sample) override;
  void finish(EpisodeRecord& record, EpisodeTiming& timing) const override;

 private:
  std::vector<double> cpu_ms_;
  std::uint64_t recoveries_ = 0;
  std::uint64_t candidates_ = 0;
  std::uint64_t lookups_ = 0;
  struct Accumulated {
    double total = 0.0;
    double max = 0.0;
    bool seen = false;
  };
  std::map<std::string, Accumulated> counters_;  // ordered: the record lists them by name
};

/// Mean and nearest-rank percentiles of values (empty: all zero).
Summary summarize(std::vector<double> values);

}  // namespace peacock::metrics
