#include "planners/frontier/trajectory_tail.hpp"

#include <array>
#include <vector>

namespace peacock::planners {
namespace {

constexpr int kN = env::PolynomialSegment::kCoefficients;
constexpr double kMinDuration = 1e-6;  // s: shorter remainders are dropped

// Coefficients of q(s) = p(tau + s) from those of p (row-wise): q_j = sum_k C(k, j) tau^(k-j) p_k.
template <typename Matrix>
Matrix shifted(const Matrix& p, double tau) {
  std::array<std::array<double, kN>, kN> binomial{};
  for (int k = 0; k < kN; ++k) {
    binomial[k][0] = 1.0;
    for (int j = 1; j <= k; ++j) {
      binomial[k][j] = binomial[k - 1][j - 1] + (j < k ? binomial[k - 1][j] : 0.0);
    }
  }
  std::array<double, kN> power{};
  power[0] = 1.0;
  for (int k = 1; k < kN; ++k) power[k] = power[k - 1] * tau;
  Matrix q = Matrix::Zero();
  for (int j = 0; j < kN; ++j)
    for (int k = j; k < kN; ++k) q.col(j) += binomial[k][j] * power[k - j] * p.col(k);
  return q;
}

}  // namespace

env::Trajectory trajectoryTail(const env::Trajectory& trajectory, double from) {
  std::vector<env::PolynomialSegment> tail;
  double start = 0.0;
  for (const env::PolynomialSegment& segment : trajectory.segments()) {
    const double end = start + segment.duration;
    if (end - from >= kMinDuration) {
      if (from <= start) {
        tail.push_back(segment);
      } else {
        env::PolynomialSegment piece = segment;
        const double tau = from - start;
        piece.duration = segment.duration - tau;
        piece.coefficients = shifted(segment.coefficients, tau);
        piece.yaw_coefficients = shifted(segment.yaw_coefficients, tau);
        tail.push_back(piece);
      }
    }
    start = end;
  }
  if (tail.empty()) return {};
  return env::Trajectory(std::move(tail));
}

}  // namespace peacock::planners
