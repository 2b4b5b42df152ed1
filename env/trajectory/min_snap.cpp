#include "env/trajectory/min_snap.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace peacock::env {
namespace {

constexpr int kN = PolynomialSegment::kCoefficients;
static_assert(kN == 8, "minimum snap needs degree 7: 8 coefficients");

// k!/(k-d)!: the factor tau^k picks up after d derivatives.
constexpr double fallingFactorial(int k, int d) {
  double f = 1.0;
  for (int i = 0; i < d; ++i) f *= static_cast<double>(k - i);
  return f;
}

// Rows 0-3: derivative d at tau = 0; rows 4-7: derivative d at tau = 1.
Eigen::Matrix<double, 8, 8> normalisedBoundaryMatrix() {
  Eigen::Matrix<double, 8, 8> a = Eigen::Matrix<double, 8, 8>::Zero();
  for (int d = 0; d < 4; ++d) {
    a(d, d) = fallingFactorial(d, d);
    for (int k = d; k < kN; ++k) a(4 + d, k) = fallingFactorial(k, d);
  }
  return a;
}

bool finite(const BoundaryState& s) {
  return s.position.allFinite() && s.velocity.allFinite() && s.acceleration.allFinite() &&
         s.jerk.allFinite();
}

}  // namespace

MinSnapBoundarySolver::MinSnapBoundarySolver(double duration) : duration_(duration) {
  if (!std::isfinite(duration) || duration <= 0.0) {
    throw std::invalid_argument("MinSnapBoundarySolver: duration must be finite and > 0, got " +
                                std::to_string(duration));
  }
  lu_.compute(normalisedBoundaryMatrix());
  double power = 1.0;
  for (int k = 0; k < kN; ++k) {
    time_powers_(k) = power;
    power *= duration;
  }
}

PolynomialSegment MinSnapBoundarySolver::solve(const BoundaryState& start,
                                               const BoundaryState& end) const {
  if (!finite(start) || !finite(end)) {
    throw std::invalid_argument("MinSnapBoundarySolver::solve: non-finite boundary state");
  }
  // In normalised time the d-th derivative scales by T^d.
  Eigen::Matrix<double, 8, 3> b;
  const BoundaryState* ends[2] = {&start, &end};
  for (int side = 0; side < 2; ++side) {
    const BoundaryState& s = *ends[side];
    b.row(4 * side + 0) = s.position.transpose();
    b.row(4 * side + 1) = s.velocity.transpose() * time_powers_(1);
    b.row(4 * side + 2) = s.acceleration.transpose() * time_powers_(2);
    b.row(4 * side + 3) = s.jerk.transpose() * time_powers_(3);
  }
  const Eigen::Matrix<double, 8, 3> normalised = lu_.solve(b);

  PolynomialSegment segment;
  segment.duration = duration_;
  for (int k = 0; k < kN; ++k) {
    segment.coefficients.col(k) = normalised.row(k).transpose() / time_powers_(k);
  }
  return segment;
}

PolynomialSegment minSnapSegment(const BoundaryState& start, const BoundaryState& end,
                                 double duration) {
  return MinSnapBoundarySolver(duration).solve(start, end);
}

double snapCost(const PolynomialSegment& segment) {
  // snap(t) = sum_{k>=4} f_k c_k t^(k-4) with f_k = k!/(k-4)!, so
  // int_0^T snap^2 = sum_{k,l>=4} f_k f_l c_k.c_l T^(k+l-7) / (k+l-7).
  const double t = segment.duration;
  double cost = 0.0;
  for (int k = 4; k < kN; ++k) {
    for (int l = 4; l < kN; ++l) {
      const int p = k + l - 7;
      cost += fallingFactorial(k, 4) * fallingFactorial(l, 4) *
              segment.coefficients.col(k).dot(segment.coefficients.col(l)) * std::pow(t, p) /
              static_cast<double>(p);
    }
  }
  return cost;
}

PolynomialSegment yawInPlaceSegment(const Eigen::Vector3d& p, double yaw0, double delta,
                                    double duration) {
  BoundaryState from, to;
  from.position.x() = yaw0;
  to.position.x() = yaw0 + delta;
  const PolynomialSegment profile = minSnapSegment(from, to, duration);
  PolynomialSegment segment;
  segment.duration = duration;
  segment.coefficients.col(0) = p;
  segment.explicit_yaw = true;
  segment.yaw_coefficients = profile.coefficients.row(0);
  return segment;
}

double yawInPlaceDuration(double delta, double max_yaw_rate) {
  return 35.0 / 16.0 * std::abs(delta) / max_yaw_rate * 1.05;
}

}  // namespace peacock::env
