#include "env/trajectory/smooth_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "env/trajectory/yaw_policy.hpp"

namespace peacock::env {
namespace {

constexpr double kLimitMargin = 0.98;   // scale until peaks are within 98% of the limits
constexpr int kSamplesPerSegment = 64;  // peak check resolution
constexpr int kMaxScalings = 40;
constexpr double kMaxScalingPerRound = 2.0;
constexpr double kMinSegmentTime = 0.05;  // s, for (near) zero-length legs

// Rest-to-rest time of a trapezoidal (or triangular) speed profile over distance d.
double trapezoidTime(double d, double v, double a) {
  if (d * a <= v * v) return 2.0 * std::sqrt(d / a);
  return d / v + v / a;
}

struct Peaks {
  double speed = 0.0;
  double acceleration = 0.0;
};

Peaks segmentPeaks(const PolynomialSegment& s) {
  Peaks peaks;
  for (int i = 0; i <= kSamplesPerSegment; ++i) {
    const double t = s.duration * i / kSamplesPerSegment;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    for (int k = 1; k < PolynomialSegment::kCoefficients; ++k) {
      v += k * s.coefficients.col(k) * std::pow(t, k - 1);
      if (k >= 2) a += k * (k - 1) * s.coefficients.col(k) * std::pow(t, k - 2);
    }
    peaks.speed = std::max(peaks.speed, v.norm());
    peaks.acceleration = std::max(peaks.acceleration, a.norm());
  }
  return peaks;
}

// Coefficients of q(tau) = p(t0 + tau) for p(t) = sum c_k t^k (degree <= 7).
Eigen::Matrix<double, 1, 8> shifted(const Eigen::Matrix<double, 1, 8>& c, double t0) {
  Eigen::Matrix<double, 1, 8> out = Eigen::Matrix<double, 1, 8>::Zero();
  for (int k = 0; k < 8; ++k) {
    double binomial = 1.0;  // C(k, j)
    for (int j = 0; j <= k; ++j) {
      out[j] += c[k] * binomial * std::pow(t0, k - j);
      binomial = binomial * (k - j) / (j + 1);
    }
  }
  return out;
}

std::vector<PolynomialSegment> solveSegments(const std::vector<Eigen::Vector3d>& points,
                                             const BoundaryState& start,
                                             const std::vector<double>& times) {
  const std::size_t n = times.size();
  std::vector<BoundaryState> states{start};
  for (std::size_t i = 1; i <= n; ++i) {
    BoundaryState waypoint;
    waypoint.position = points[i];
    states.push_back(waypoint);
  }
  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::Vector3d in = points[i] - points[i - 1];
    const Eigen::Vector3d out = points[i + 1] - points[i];
    if (in.norm() < 1e-9 || out.norm() < 1e-9) continue;
    const Eigen::Vector3d bisector = in.normalized() + out.normalized();
    if (bisector.norm() < 1e-9) continue;  // reversal: stop at the waypoint
    const double cos_half_turn = bisector.norm() / 2.0;
    const double speed = 0.5 * (in.norm() / times[i - 1] + out.norm() / times[i]);
    states[i].velocity = bisector.normalized() * speed * cos_half_turn;
  }
  std::vector<PolynomialSegment> segments;
  segments.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    segments.push_back(minSnapSegment(states[i], states[i + 1], times[i]));
  }
  return segments;
}

}  // namespace

bool skipsFirstWaypoint(const std::vector<Eigen::Vector3d>& waypoints, const BoundaryState& start) {
  return waypoints.size() > 1 && (waypoints[0] - start.position).norm() < 1e-6;
}

Trajectory smoothPath(const std::vector<Eigen::Vector3d>& waypoints, const BoundaryState& start,
                      double start_yaw, std::optional<double> final_yaw,
                      const MotionLimits& limits) {
  return smoothPath(waypoints, start, start_yaw, final_yaw, limits, SmoothPathOptions{});
}

Trajectory smoothPath(const std::vector<Eigen::Vector3d>& waypoints, const BoundaryState& start,
                      double start_yaw, std::optional<double> final_yaw, const MotionLimits& limits,
                      const SmoothPathOptions& options) {
  if (waypoints.empty()) throw std::invalid_argument("smoothPath: no waypoints");
  if (!(limits.max_speed > 0.0) || !(limits.max_acceleration > 0.0) ||
      !(limits.max_yaw_rate > 0.0) || !std::isfinite(limits.max_speed) ||
      !std::isfinite(limits.max_acceleration) || !std::isfinite(limits.max_yaw_rate)) {
    throw std::invalid_argument("smoothPath: limits must be finite and > 0");
  }
  if (!start.position.allFinite() || !start.velocity.allFinite() ||
      !start.acceleration.allFinite() || !start.jerk.allFinite() || !std::isfinite(start_yaw) ||
      (final_yaw && !std::isfinite(*final_yaw))) {
    throw std::invalid_argument("smoothPath: non-finite start or yaw");
  }
  std::vector<Eigen::Vector3d> points{start.position};
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (!waypoints[i].allFinite()) throw std::invalid_argument("smoothPath: non-finite waypoint");
    if (i == 0 && skipsFirstWaypoint(waypoints, start)) continue;
    points.push_back(waypoints[i]);
  }
  const std::size_t legs = points.size() - 1;
  std::vector<double> times(legs);
  for (std::size_t i = 0; i < legs; ++i) {
    const double d = (points[i + 1] - points[i]).norm();
    if (options.allocation == TimeAllocation::rest_to_rest) {
      times[i] =
          std::max(kMinSegmentTime, trapezoidTime(d, limits.max_speed, limits.max_acceleration));
      continue;
    }
    // A trapezoid from speed u to v spends (v - u)^2 / (2 a v) longer than cruising at v.
    const double v = limits.max_speed;
    const double a = limits.max_acceleration;
    double t = d / v;
    if (i == 0) {
      const double u = std::min(start.velocity.norm(), v);
      t += (v - u) * (v - u) / (2.0 * a * v);
    }
    if (i + 1 == legs) t += v / (2.0 * a);
    times[i] = std::max(kMinSegmentTime, t);
  }
  // The yaw turn needs T >= (15/8) |turn| / max_yaw_rate.
  const double turn = final_yaw ? wrapAngle(*final_yaw - start_yaw) : 0.0;
  const double yaw_time = 15.0 / 8.0 * std::abs(turn) / (kLimitMargin * limits.max_yaw_rate);
  double total = 0.0;
  for (double t : times) total += t;
  if (total < yaw_time) {
    for (double& t : times) t *= yaw_time / total;
  }

  std::vector<PolynomialSegment> segments = solveSegments(points, start, times);
  // A start already beyond a limit (a tracked reference can be) cannot be slowed by time: it
  // only has to be no worse than the start.
  const double speed_limit = std::max(limits.max_speed, start.velocity.norm() / kLimitMargin);
  const double accel_limit =
      std::max(limits.max_acceleration, start.acceleration.norm() / kLimitMargin);
  std::vector<PolynomialSegment> best = segments;
  double best_ratio = std::numeric_limits<double>::infinity();
  int rounds_without_progress = 0;
  for (int round = 0; round < kMaxScalings; ++round) {
    Peaks peaks;
    for (const PolynomialSegment& s : segments) {
      const Peaks p = segmentPeaks(s);
      peaks.speed = std::max(peaks.speed, p.speed);
      peaks.acceleration = std::max(peaks.acceleration, p.acceleration);
    }
    const double speed_ratio = peaks.speed / (kLimitMargin * speed_limit);
    const double accel_ratio = peaks.acceleration / (kLimitMargin * accel_limit);
    const double ratio = std::max(speed_ratio, std::sqrt(accel_ratio));
    if (ratio < best_ratio - 1e-3) {
      best_ratio = ratio;
      best = segments;
      rounds_without_progress = 0;
    } else if (++rounds_without_progress >= 3) {
      break;  // longer times no longer help (a fast start heading away): keep the best
    }
    if (ratio <= 1.0) break;
    // Between 5% and 2x per round: the start state does not scale with time, so ratios
    // overshoot, and a bounded step keeps the times finite.
    const double step = std::clamp(ratio, 1.05, kMaxScalingPerRound);
    for (double& t : times) t *= step;
    segments = solveSegments(points, start, times);
  }
  segments = std::move(best);

  if (final_yaw) {
    // The turn's duration: the first yaw_segments segments (all when 0), extended segment by
    // segment until it is at least the yaw-rate limit's minimum.
    const std::size_t turning = options.yaw_segments == 0
                                    ? segments.size()
                                    : std::min(options.yaw_segments, segments.size());
    total = 0.0;
    std::size_t turn_segments = 0;
    for (const PolynomialSegment& s : segments) {
      if (turn_segments >= turning && total >= yaw_time) break;
      total += s.duration;
      ++turn_segments;
    }
    // yaw(t) = start_yaw + turn * (10 u^3 - 15 u^4 + 6 u^5), u = t / total.
    Eigen::Matrix<double, 1, 8> global = Eigen::Matrix<double, 1, 8>::Zero();
    global[0] = start_yaw;
    global[3] = 10.0 * turn / std::pow(total, 3);
    global[4] = -15.0 * turn / std::pow(total, 4);
    global[5] = 6.0 * turn / std::pow(total, 5);
    double t0 = 0.0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      PolynomialSegment& s = segments[i];
      s.explicit_yaw = true;
      if (i < turn_segments) {
        s.yaw_coefficients = shifted(global, t0);
      } else {
        s.yaw_coefficients = Eigen::Matrix<double, 1, 8>::Zero();
        s.yaw_coefficients[0] = start_yaw + turn;
      }
      t0 += s.duration;
    }
  }
  return Trajectory(std::move(segments));
}

Trajectory trajectoryFrom(const Trajectory& trajectory, double t) {
  if (trajectory.empty()) throw std::invalid_argument("trajectoryFrom: empty trajectory");
  const double from = std::clamp(t, 0.0, trajectory.duration());
  std::vector<PolynomialSegment> tail;
  double start = 0.0;
  for (const PolynomialSegment& s : trajectory.segments()) {
    const double end = start + s.duration;
    if (end - from > 1e-9) {
      const double offset = std::max(0.0, from - start);
      PolynomialSegment piece = s;
      piece.duration = s.duration - offset;
      for (int axis = 0; axis < 3; ++axis) {
        piece.coefficients.row(axis) = shifted(s.coefficients.row(axis), offset);
      }
      if (s.explicit_yaw) piece.yaw_coefficients = shifted(s.yaw_coefficients, offset);
      tail.push_back(piece);
    }
    start = end;
  }
  if (tail.empty()) {  // at (or past) the end: hold the last sample for a moment
    PolynomialSegment hold;
    hold.duration = kMinSegmentTime;
    const ReferenceSample last = trajectory.sample(trajectory.duration());
    hold.coefficients.col(0) = last.position;
    hold.explicit_yaw = last.explicit_yaw;
    hold.yaw_coefficients[0] = last.yaw;
    tail.push_back(hold);
  }
  return Trajectory(std::move(tail));
}

TrajectoryPeaks samplePeaks(const Trajectory& trajectory, double dt) {
  TrajectoryPeaks peaks;
  const double duration = trajectory.duration();
  const int steps = static_cast<int>(std::ceil(duration / dt));
  for (int i = 0; i <= steps; ++i) {
    const ReferenceSample s = trajectory.sample(std::min(duration, i * dt));
    peaks.speed = std::max(peaks.speed, s.velocity.norm());
    peaks.acceleration = std::max(peaks.acceleration, s.acceleration.norm());
    if (s.explicit_yaw) peaks.yaw_rate = std::max(peaks.yaw_rate, std::abs(s.yaw_rate));
  }
  return peaks;
}

bool withinLimits(const Trajectory& trajectory, const BoundaryState& start,
                  const MotionLimits& limits) {
  const TrajectoryPeaks peaks = samplePeaks(trajectory, 0.01);
  return peaks.speed <= std::max(limits.max_speed, start.velocity.norm()) + 1e-6 &&
         peaks.acceleration <= std::max(limits.max_acceleration, start.acceleration.norm()) + 1e-6;
}

}  // namespace peacock::env
