#include "env/trajectory/trajectory.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace peacock::env {
namespace {

constexpr int kN = PolynomialSegment::kCoefficients;
constexpr double kContinuityTolerance = 1e-6;  // m, see concatenated()

// Falling factorial k!/(k-d)!: the factor the tau^k term picks up after d derivatives.
constexpr double fallingFactorial(int k, int d) {
  double f = 1.0;
  for (int i = 0; i < d; ++i) f *= static_cast<double>(k - i);
  return f;
}

// d-th derivative of sum_k c.col(k) tau^k by Horner on the derivative's own coefficients.
template <int Rows>
Eigen::Matrix<double, Rows, 1> evaluate(const Eigen::Matrix<double, Rows, kN>& c, int d,
                                        double tau) {
  Eigen::Matrix<double, Rows, 1> value = Eigen::Matrix<double, Rows, 1>::Zero();
  for (int k = kN - 1; k >= d; --k) value = value * tau + c.col(k) * fallingFactorial(k, d);
  return value;
}

void validateSegment(const PolynomialSegment& s, std::size_t index) {
  const std::string where = "segment " + std::to_string(index) + ": ";
  if (!std::isfinite(s.duration) || s.duration <= 0.0) {
    throw std::invalid_argument("Trajectory: " + where + "duration must be finite and > 0, got " +
                                std::to_string(s.duration));
  }
  if (!s.coefficients.allFinite()) {
    throw std::invalid_argument("Trajectory: " + where + "non-finite position coefficient");
  }
  if (s.explicit_yaw && !s.yaw_coefficients.allFinite()) {
    throw std::invalid_argument("Trajectory: " + where + "non-finite yaw coefficient");
  }
}

}  // namespace

Trajectory::Trajectory(std::vector<PolynomialSegment> segments) : segments_(std::move(segments)) {
  start_times_.reserve(segments_.size());
  double start = 0.0;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    validateSegment(segments_[i], i);
    start_times_.push_back(start);
    start += segments_[i].duration;
  }
}

double Trajectory::duration() const {
  if (segments_.empty()) return 0.0;
  return start_times_.back() + segments_.back().duration;
}

ReferenceSample Trajectory::sample(double t) const {
  if (segments_.empty()) throw std::invalid_argument("Trajectory::sample: empty trajectory");
  if (std::isnan(t)) throw std::invalid_argument("Trajectory::sample: t is NaN");
  t = std::clamp(t, 0.0, duration());
  // Last segment whose start is <= t (a boundary belongs to the segment it starts).
  const auto it = std::upper_bound(start_times_.begin(), start_times_.end(), t);
  const std::size_t index = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, std::distance(start_times_.begin(), it) - 1));
  const PolynomialSegment& s = segments_[index];
  const double tau = std::clamp(t - start_times_[index], 0.0, s.duration);

  ReferenceSample r;
  r.position = evaluate<3>(s.coefficients, 0, tau);
  r.velocity = evaluate<3>(s.coefficients, 1, tau);
  r.acceleration = evaluate<3>(s.coefficients, 2, tau);
  r.jerk = evaluate<3>(s.coefficients, 3, tau);
  r.snap = evaluate<3>(s.coefficients, 4, tau);
  r.explicit_yaw = s.explicit_yaw;
  if (s.explicit_yaw) {
    r.yaw = evaluate<1>(s.yaw_coefficients, 0, tau)(0);
    r.yaw_rate = evaluate<1>(s.yaw_coefficients, 1, tau)(0);
  }
  return r;
}

Trajectory Trajectory::concatenated(const Trajectory& other) const {
  if (other.empty()) return *this;
  if (empty()) return other;
  const Eigen::Vector3d end = sample(duration()).position;
  const Eigen::Vector3d start = other.sample(0.0).position;
  const double gap = (end - start).norm();
  if (!(gap <= kContinuityTolerance)) {
    throw std::invalid_argument("Trajectory::concatenated: other starts " + std::to_string(gap) +
                                " m from where this trajectory ends (tolerance 1e-6 m)");
  }
  std::vector<PolynomialSegment> joined = segments_;
  joined.insert(joined.end(), other.segments_.begin(), other.segments_.end());
  return Trajectory(std::move(joined));
}

Trajectory Trajectory::transformed(double yaw, const Eigen::Vector3d& translation) const {
  if (!std::isfinite(yaw) || !translation.allFinite()) {
    throw std::invalid_argument("Trajectory::transformed: non-finite yaw or translation");
  }
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<PolynomialSegment> moved = segments_;
  for (PolynomialSegment& s : moved) {
    // Every derivative rotates the same way; only the constant term is translated.
    s.coefficients = rz * s.coefficients;
    s.coefficients.col(0) += translation;
    if (s.explicit_yaw) s.yaw_coefficients(0) += yaw;
  }
  return Trajectory(std::move(moved));
}

}  // namespace peacock::env
