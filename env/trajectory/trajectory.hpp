#pragma once

#include <Eigen/Core>
#include <vector>

namespace peacock::env {

/// Reference of a flat output (position and its derivatives, yaw) at one time.
struct ReferenceSample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();
  Eigen::Vector3d snap = Eigen::Vector3d::Zero();
  double yaw = 0.0;           // only meaningful when the segment has an explicit yaw
  double yaw_rate = 0.0;      // idem
  bool explicit_yaw = false;  // false: the yaw policy (face horizontal velocity) decides
};

/// One polynomial piece in local time tau in [0, duration]:
/// p(tau) = sum_k coefficients.col(k) * tau^k, k = 0..7 (degree 7, as minimum snap needs).
/// When explicit_yaw is set, yaw(tau) = sum_k yaw_coefficients[k] * tau^k; otherwise the
/// trajectory's yaw follows the horizontal velocity (see YawPolicy in
/// env/trajectory/yaw_policy.hpp).
struct PolynomialSegment {
  static constexpr int kCoefficients = 8;
  double duration = 0.0;
  Eigen::Matrix<double, 3, kCoefficients> coefficients =
      Eigen::Matrix<double, 3, kCoefficients>::Zero();
  bool explicit_yaw = false;
  Eigen::Matrix<double, 1, kCoefficients> yaw_coefficients =
      Eigen::Matrix<double, 1, kCoefficients>::Zero();
};

/// Piecewise polynomial trajectory in time, t in [0, duration()].
/// Every planner hands one over; the runner tracks it from t = 0.
class Trajectory {
 public:
  Trajectory() = default;
  /// Throws std::invalid_argument on a non-finite coefficient or a non-positive or
  /// non-finite segment duration.
  explicit Trajectory(std::vector<PolynomialSegment> segments);

  bool empty() const { return segments_.empty(); }
  double duration() const;
  const std::vector<PolynomialSegment>& segments() const { return segments_; }

  /// Reference at time t; t is clamped to [0, duration()]. Empty trajectory: throws.
  ReferenceSample sample(double t) const;

  /// This trajectory followed by other (other's local time starts at this one's end).
  /// Throws std::invalid_argument if other does not start within 1e-6 m of where this ends.
  Trajectory concatenated(const Trajectory& other) const;

  /// Rigidly rotated about the world z-axis by yaw (rad) and then translated: used to
  /// re-anchor a body-frame trajectory at the current pose. Explicit yaw is offset by yaw.
  Trajectory transformed(double yaw, const Eigen::Vector3d& translation) const;

 private:
  std::vector<PolynomialSegment> segments_;
  std::vector<double> start_times_;  // cumulative, same size as segments_
};

}  // namespace peacock::env
