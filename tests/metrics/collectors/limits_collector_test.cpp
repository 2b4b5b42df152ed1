#include "metrics/collectors/limits_collector.hpp"

#include <gtest/gtest.h>

namespace peacock::metrics {
namespace {

StepSample stepWith(double speed, double acceleration) {
  StepSample s;
  s.reference_velocity = {0.6 * speed, 0.8 * speed, 0.0};
  s.reference_acceleration = {0.0, 0.0, acceleration};
  return s;
}

TEST(LimitsCollector, RecordsPeaksAndCountsCyclesOverTheLimits) {
  LimitsCollector limits(5.0, 10.0);
  limits.onPlan({});
  limits.onStep(stepWith(4.0, 2.0));
  limits.onStep(stepWith(5.2, 2.0));  // over 5 * 1.01
  limits.onStep(stepWith(5.3, 2.0));  // same cycle: counted once
  limits.onPlan({});
  limits.onStep(stepWith(5.04, 10.09));  // within the 1 % tolerance of both
  limits.onPlan({});
  limits.onStep(stepWith(1.0, 12.0));  // the last cycle, still open at the end
  EpisodeRecord r;
  EpisodeTiming t;
  limits.finish(r, t);
  EXPECT_DOUBLE_EQ(r.peak_reference_speed_mps, 5.3);
  EXPECT_DOUBLE_EQ(r.peak_reference_acceleration_mps2, 12.0);
  EXPECT_EQ(r.speed_limit_violations, 1u);
  EXPECT_EQ(r.acceleration_limit_violations, 1u);
}

TEST(LimitsCollector, NothingTrackedIsZero) {
  const LimitsCollector limits(5.0, 10.0);
  EpisodeRecord r;
  EpisodeTiming t;
  limits.finish(r, t);
  EXPECT_EQ(r.peak_reference_speed_mps, 0.0);
  EXPECT_EQ(r.speed_limit_violations, 0u);
}

}  // namespace
}  // namespace peacock::metrics
