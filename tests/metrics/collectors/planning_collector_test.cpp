#include "metrics/collectors/planning_collector.hpp"

#include <gtest/gtest.h>

namespace peacock::metrics {
namespace {

TEST(Summarize, NearestRankPercentiles) {
  std::vector<double> values;
  for (int i = 100; i >= 1; --i) values.push_back(i);
  const Summary s = summarize(values);
  EXPECT_EQ(s.mean, 50.5);
  EXPECT_EQ(s.p50, 50.0);
  EXPECT_EQ(s.p99, 99.0);
  EXPECT_EQ(s.max, 100.0);
  const Summary empty = summarize({});
  EXPECT_EQ(empty.max, 0.0);
}

TEST(PlanningCollector, CountsCyclesRecoveriesAndWork) {
  PlanningCollector collector;
  collector.onPlan({0.0, 0.002, false, 81, 1000, {}});
  collector.onPlan({1.0, 0.004, true, 81, 1200, {}});
  EpisodeRecord record;
  EpisodeTiming timing;
  collector.finish(record, timing);
  EXPECT_EQ(record.cycles, 2u);
  EXPECT_EQ(record.recoveries, 1u);
  EXPECT_EQ(record.candidates_evaluated, 162u);
  EXPECT_EQ(record.map_lookups, 2200u);
  EXPECT_DOUBLE_EQ(timing.planning_cpu_ms.mean, 3.0);
  EXPECT_DOUBLE_EQ(timing.planning_cpu_ms.max, 4.0);
}

TEST(PlanningCollector, SummarisesPlannerCountersByNameOverAllCycles) {
  PlanningCollector collector;
  collector.onPlan({0.0, 0.001, false, 0, 0, {{"tree_nodes", 10.0}, {"best_gain", 2.5}}});
  collector.onPlan({1.0, 0.001, false, 0, 0, {{"tree_nodes", 30.0}}});
  collector.onPlan({2.0, 0.001, false, 0, 0, {{"best_gain", -1.0}}});
  EpisodeRecord record;
  EpisodeTiming timing;
  collector.finish(record, timing);
  ASSERT_EQ(record.planner_counters.size(), 2u);
  EXPECT_EQ(record.planner_counters[0].name, "best_gain");  // by name
  EXPECT_DOUBLE_EQ(record.planner_counters[0].total, 1.5);
  EXPECT_DOUBLE_EQ(record.planner_counters[0].mean, 0.5);  // a cycle without it counts as 0
  EXPECT_DOUBLE_EQ(record.planner_counters[0].max, 2.5);
  EXPECT_EQ(record.planner_counters[1].name, "tree_nodes");
  EXPECT_DOUBLE_EQ(record.planner_counters[1].total, 40.0);
  EXPECT_DOUBLE_EQ(record.planner_counters[1].max, 30.0);
}

}  // namespace
}  // namespace peacock::metrics
