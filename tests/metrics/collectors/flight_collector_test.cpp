#include "metrics/collectors/flight_collector.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace peacock::metrics {
namespace {

TEST(FlightCollector, IntegratesSpeedErrorAndEffort) {
  FlightCollector collector;
  // 100 steps of 0.01 s at 3 m/s along x, 0.1 m behind the reference for the first half and
  // 0.3 m for the second; constant reference jerk 2 and snap 1.
  for (int i = 1; i <= 100; ++i) {
    StepSample s;
    s.time_s = 0.01 * i;
    s.dt_s = 0.01;
    s.velocity = {3.0, 0.0, 0.0};
    s.position = {0.03 * i, 0.0, 0.0};
    s.reference_position = s.position + Eigen::Vector3d(i <= 50 ? 0.1 : 0.3, 0.0, 0.0);
    s.reference_jerk = {0.0, 2.0, 0.0};
    s.reference_snap = {0.0, 0.0, 1.0};
    collector.onStep(s);
  }
  EpisodeRecord record;
  EpisodeTiming timing;
  collector.finish(record, timing);
  EXPECT_NEAR(record.table3.duration_s, 1.0, 1e-12);
  EXPECT_NEAR(record.table3.flight_length_m, 3.0, 1e-12);
  EXPECT_NEAR(record.table3.average_velocity_mps, 3.0, 1e-12);
  EXPECT_NEAR(record.tracking_error_rms_m, std::sqrt((0.01 + 0.09) / 2.0), 1e-12);
  EXPECT_NEAR(record.tracking_error_max_m, 0.3, 1e-12);
  EXPECT_NEAR(record.control_effort_jerk_sq, 4.0, 1e-12);
  EXPECT_NEAR(record.control_effort_snap_sq, 1.0, 1e-12);
}

TEST(FlightCollector, NoStepsGivesZerosNotNaN) {
  FlightCollector collector;
  EpisodeRecord record;
  EpisodeTiming timing;
  collector.finish(record, timing);
  EXPECT_EQ(record.table3.average_velocity_mps, 0.0);
  EXPECT_EQ(record.tracking_error_rms_m, 0.0);
}

}  // namespace
}  // namespace peacock::metrics
