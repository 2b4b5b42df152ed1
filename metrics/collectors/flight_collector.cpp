#include "metrics/collectors/flight_collector.hpp"

#include <algorithm>
#include <cmath>

namespace peacock::metrics {

void FlightCollector::onStep(const StepSample& sample) {
  duration_s_ = sample.time_s;
  flight_length_m_ += sample.velocity.norm() * sample.dt_s;
  const double error = (sample.position - sample.reference_position).norm();
  squared_error_sum_ += error * error;
  max_error_m_ = std::max(max_error_m_, error);
  ++steps_;
  jerk_sq_ += sample.reference_jerk.squaredNorm() * sample.dt_s;
  snap_sq_ += sample.reference_snap.squaredNorm() * sample.dt_s;
}

void FlightCollector::finish(EpisodeRecord& record, EpisodeTiming& /*timing*/) const {
  record.table3.duration_s = duration_s_;
  record.table3.flight_length_m = flight_length_m_;
  record.table3.average_velocity_mps = duration_s_ > 0.0 ? flight_length_m_ / duration_s_ : 0.0;
  record.tracking_error_rms_m =
      steps_ > 0 ? std::sqrt(squared_error_sum_ / static_cast<double>(steps_)) : 0.0;
  record.tracking_error_max_m = max_error_m_;
  record.control_effort_jerk_sq = jerk_sq_;
  record.control_effort_snap_sq = snap_sq_;
}

}  // namespace peacock::metrics
