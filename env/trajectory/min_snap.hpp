#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include "env/trajectory/trajectory.hpp"

namespace peacock::env {

/// Position and its first three derivatives at one end of a segment (zero-initialised).
struct BoundaryState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();
};

/// Minimum-snap boundary-value solver for one fixed duration T (Mellinger & Kumar; Peacock
/// paper Eq. 1-3). The Euler-Lagrange equation of int_0^T (x'''')^2 dt is x^(8) = 0, so the
/// optimum is the degree-7 polynomial fixed by position, velocity, acceleration and jerk at
/// both ends: an 8x8 linear system A c = b per axis.
///
/// The system is built in normalised time tau = t / T (so A is well conditioned for any T)
/// and LU-factored once in the constructor; solve() then costs two triangular solves for the
/// three axes together. Coefficients are scaled back to real time: c_k = c^_k / T^k.
class MinSnapBoundarySolver {
 public:
  /// Throws std::invalid_argument unless duration is finite and > 0.
  explicit MinSnapBoundarySolver(double duration);

  double duration() const { return duration_; }

  /// Segment of this solver's duration from start to end. Throws std::invalid_argument on a
  /// non-finite boundary value.
  PolynomialSegment solve(const BoundaryState& start, const BoundaryState& end) const;

 private:
  double duration_;
  Eigen::PartialPivLU<Eigen::Matrix<double, 8, 8>> lu_;
  Eigen::Matrix<double, 8, 1> time_powers_;  // T^k, k = 0..7
};

/// One-off convenience: MinSnapBoundarySolver(duration).solve(start, end).
PolynomialSegment minSnapSegment(const BoundaryState& start, const BoundaryState& end,
                                 double duration);

/// Segment holding position p with an explicit yaw from yaw0 to yaw0 + delta, rest to rest:
/// the minimum-snap profile in yaw (peak rate 35/16 * delta / duration). Planners turn in place
/// with it (Peacock's recovery yaw, frontier's look-around).
PolynomialSegment yawInPlaceSegment(const Eigen::Vector3d& p, double yaw0, double delta,
                                    double duration);

/// Duration of a yawInPlaceSegment turning by delta whose peak rate (35/16 of the mean) stays
/// 5% under max_yaw_rate: the planners' recovery turns.
double yawInPlaceDuration(double delta, double max_yaw_rate);

/// Analytic snap cost int_0^T |p''''(t)|^2 dt, summed over the three axes.
double snapCost(const PolynomialSegment& segment);

}  // namespace peacock::env
