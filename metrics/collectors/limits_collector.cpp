#include "metrics/collectors/limits_collector.hpp"

#include <algorithm>

namespace peacock::metrics {

void LimitsCollector::onStep(const StepSample& sample) {
  const double speed = sample.reference_velocity.norm();
  const double acceleration = sample.reference_acceleration.norm();
  peak_speed_ = std::max(peak_speed_, speed);
  peak_acceleration_ = std::max(peak_acceleration_, acceleration);
  if (speed > max_speed_ * (1.0 + kLimitTolerance)) cycle_over_speed_ = true;
  if (acceleration > max_acceleration_ * (1.0 + kLimitTolerance)) cycle_over_acceleration_ = true;
}

void LimitsCollector::closeCycle() {
  speed_violations_ += cycle_over_speed_ ? 1 : 0;
  acceleration_violations_ += cycle_over_acceleration_ ? 1 : 0;
  cycle_over_speed_ = false;
  cycle_over_acceleration_ = false;
}

void LimitsCollector::onPlan(const PlanSample& /*sample*/) { closeCycle(); }

void LimitsCollector::finish(EpisodeRecord& record, EpisodeTiming& /*timing*/) const {
  LimitsCollector last = *this;
  last.closeCycle();  // the cycle still running when the episode ended
  record.peak_reference_speed_mps = peak_speed_;
  record.peak_reference_acceleration_mps2 = peak_acceleration_;
  record.speed_limit_violations = last.speed_violations_;
  record.acceleration_limit_violations = last.acceleration_violations_;
}

}  // namespace peacock::metrics
