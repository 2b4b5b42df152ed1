#include "planners/peacock/peacock_bunch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace peacock::planners {
namespace {

// Time sub-intervals per step for the arc-length table (chords of a smooth 5 m curve: the
// chord-vs-arc error is far below a millimetre).
constexpr int kArcIntervals = 24;

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::vector<double> grid(int count, double lo_deg, double hi_deg) {
  std::vector<double> out(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double deg = count == 1 ? 0.5 * (lo_deg + hi_deg)
                                  : lo_deg + (hi_deg - lo_deg) * i / static_cast<double>(count - 1);
    out[static_cast<std::size_t>(i)] = deg * kDegToRad;
  }
  return out;
}

// Power basis rather than Horner: the eight products are independent, so they pipeline
// instead of forming a seven-deep multiply-add latency chain (precompute is sampling-bound).
Eigen::Vector3d positionAt(const env::PolynomialSegment& s, double t) {
  Eigen::Matrix<double, 8, 1> powers;
  powers(0) = 1.0;
  for (int k = 1; k < 8; ++k) powers(k) = powers(k - 1) * t;
  return s.coefficients * powers;
}

Eigen::Vector3d velocityAt(const env::PolynomialSegment& s, double t) {
  Eigen::Matrix<double, 8, 1> powers;
  powers(0) = 0.0;
  double tk = 1.0;
  for (int k = 1; k < 8; ++k) {
    powers(k) = static_cast<double>(k) * tk;
    tk *= t;
  }
  return s.coefficients * powers;
}

Eigen::Vector3d accelerationAt(const env::PolynomialSegment& s, double t) {
  Eigen::Matrix<double, 8, 1> powers;
  powers(0) = 0.0;
  powers(1) = 0.0;
  double tk = 1.0;
  for (int k = 2; k < 8; ++k) {
    powers(k) = static_cast<double>(k * (k - 1)) * tk;
    tk *= t;
  }
  return s.coefficients * powers;
}

double peakAccelerationOf(const env::PolynomialSegment& s, int samples) {
  double peak2 = 0.0;  // squared: one square root instead of one per sample
  for (int i = 0; i <= samples; ++i)
    peak2 = std::max(peak2, accelerationAt(s, s.duration * i / samples).squaredNorm());
  return std::sqrt(peak2);
}

double peakSpeedOf(const env::PolynomialSegment& s, int samples) {
  double peak2 = 0.0;
  for (int i = 0; i <= samples; ++i)
    peak2 = std::max(peak2, velocityAt(s, s.duration * i / samples).squaredNorm());
  return std::sqrt(peak2);
}

Eigen::Vector3d horizontal(double yaw) { return {std::cos(yaw), std::sin(yaw), 0.0}; }

}  // namespace

PeacockBunch::PeacockBunch(const PeacockParams& params, double sample_spacing)
    : rows_(params.yaw_count),
      cols_(params.pitch_count),
      branches_(params.branch_count),
      period_(params.period),
      speed_(params.speed),
      spacing_(sample_spacing) {
  const std::vector<ParamProblem> problems = validate(params);
  if (!problems.empty()) {
    throw std::invalid_argument("PeacockBunch: " + problems.front().field + ": " +
                                problems.front().message);
  }
  if (!std::isfinite(sample_spacing) || sample_spacing <= 0.0) {
    throw std::invalid_argument("PeacockBunch: sample spacing must be finite and > 0, got " +
                                std::to_string(sample_spacing));
  }
  yaw_ = grid(rows_, params.yaw_min_deg, params.yaw_max_deg);
  pitch_ = grid(cols_, params.pitch_min_deg, params.pitch_max_deg);
  branch_ = grid(branches_, params.branch_min_deg, params.branch_max_deg);

  const MinSnapBoundarySolver solver(period_);
  // From rest, covering vT within T would peak near 2v; the rest bunch takes longer.
  const MinSnapBoundarySolver rest_solver(params.rest_start_period_factor * period_);
  const std::size_t n = static_cast<std::size_t>(candidates());
  const std::size_t nb = n * static_cast<std::size_t>(branches_);
  for (auto& v : first_) v.reserve(n);
  for (auto& v : peak_acceleration_) v.reserve(n);
  for (auto& v : peak_speed_) v.reserve(n);
  second_.reserve(nb);
  for (auto& s : first_points_) {
    s.points.reserve(n * 12);
    s.offsets.reserve(n + 1);
    s.offsets.push_back(0);
  }
  second_points_.points.reserve(nb * 12);
  second_points_.offsets.reserve(nb + 1);
  second_points_.offsets.push_back(0);

  // First steps: with ranges symmetric about 0, candidate (row, col) is the mirror image of
  // (rows-1-row, col) in y and of (row, cols-1-col) in z. Mirroring the boundary states mirrors
  // the min-snap solution exactly (it is linear in them), so only the quarter with
  // row <= rows-1-row and col <= cols-1-col is solved and sampled; the rest is negated copies.
  const bool mirror_y = params.yaw_min_deg == -params.yaw_max_deg;
  const bool mirror_z = params.pitch_min_deg == -params.pitch_max_deg;
  for (int start = 0; start < 2; ++start) {
    const BoundaryState from = firstStepStart(static_cast<BunchStart>(start));
    const MinSnapBoundarySolver& first_solver =
        static_cast<BunchStart>(start) == BunchStart::rest ? rest_solver : solver;
    Samples& points = first_points_[start];
    for (int c = 0; c < candidates(); ++c) {
      const int row = c / cols_;
      const int col = c % cols_;
      const bool flip_y = mirror_y && rows_ - 1 - row < row;
      const bool flip_z = mirror_z && cols_ - 1 - col < col;
      if (!flip_y && !flip_z) {
        first_[start].push_back(first_solver.solve(from, firstStepEnd(c)));
        sample(first_[start].back(), points);
        peak_acceleration_[start].push_back(
            peakAccelerationOf(first_[start].back(), kAccelerationSamples));
        peak_speed_[start].push_back(peakSpeedOf(first_[start].back(), kAccelerationSamples));
        continue;
      }
      const int source = index(flip_y ? rows_ - 1 - row : row, flip_z ? cols_ - 1 - col : col);
      const Eigen::Vector3d sign(1.0, flip_y ? -1.0 : 1.0, flip_z ? -1.0 : 1.0);
      env::PolynomialSegment s = first_[start][static_cast<std::size_t>(source)];
      s.coefficients = sign.asDiagonal() * s.coefficients;
      first_[start].push_back(std::move(s));
      const std::span<const Eigen::Vector3d> mirrored = points.of(static_cast<std::size_t>(source));
      const std::vector<Eigen::Vector3d> copy(mirrored.begin(), mirrored.end());
      for (const Eigen::Vector3d& p : copy) {
        points.points.push_back(sign.cwiseProduct(p));
        noteExtent(points.points.back());
      }
      points.offsets.push_back(points.points.size());
      peak_acceleration_[start].push_back(
          peak_acceleration_[start][static_cast<std::size_t>(source)]);
      peak_speed_[start].push_back(peak_speed_[start][static_cast<std::size_t>(source)]);
    }
  }
  if (mirror_z) {  // the mirrored steps' time-grid positions, which only their sources noted
    min_z_ = std::min(min_z_, -max_z_);
    max_z_ = std::max(max_z_, -min_z_);
  }
  // Stopping paths: straight, so equal spacing in distance is exact.
  const double stop_length = 0.5 * speed_ * params.recovery_brake_duration;
  const int stop_points = std::max(1, static_cast<int>(std::ceil(stop_length / spacing_ - 1e-9)));
  stopping_points_.points.reserve(n * static_cast<std::size_t>(stop_points));
  stopping_points_.offsets.reserve(n + 1);
  stopping_points_.offsets.push_back(0);
  for (std::size_t c = 0; c < n; ++c) {
    const BoundaryState end = firstStepEnd(static_cast<int>(c));
    const Eigen::Vector3d direction = end.velocity.normalized();
    for (int k = 1; k <= stop_points; ++k) {
      const Eigen::Vector3d p = end.position + stop_length * k / stop_points * direction;
      stopping_points_.points.push_back(p);
      reach_xy_ = std::max(reach_xy_, p.head<2>().norm());  // the scorer's cache must cover it
    }
    stopping_points_.offsets.push_back(stopping_points_.points.size());
  }
  // Second steps: each is one of branch_count base shapes (start at the origin with velocity
  // v along x, branch yaw psi_b) rotated by the candidate's heading psi_i and moved to its
  // first step's end. The min-snap solution is linear in the boundary states, so the rotated
  // solution is exactly the solution for rotated boundary states, and arc-length sampling is
  // rotation-invariant: 7 solves and samplings instead of 567.
  std::vector<env::PolynomialSegment> base(static_cast<std::size_t>(branches_));
  Samples base_points;
  base_points.offsets.push_back(0);
  std::vector<Eigen::Vector3d> base_grid;  // time-grid positions, for the reach bounds
  for (int b = 0; b < branches_; ++b) {
    BoundaryState from;
    from.velocity = Eigen::Vector3d(speed_, 0.0, 0.0);
    BoundaryState to;
    to.position = speed_ * period_ * horizontal(branchYaw(b));
    to.velocity = speed_ * horizontal(branchYaw(b));
    base[static_cast<std::size_t>(b)] = solver.solve(from, to);
    sample(base[static_cast<std::size_t>(b)], base_points, &base_grid);
  }
  double base_reach = 0.0;
  double base_min_z = 0.0;
  double base_max_z = 0.0;
  for (const Eigen::Vector3d& q : base_grid) {
    base_reach = std::max(base_reach, q.head<2>().norm());
    base_min_z = std::min(base_min_z, q.z());
    base_max_z = std::max(base_max_z, q.z());
  }
  for (std::size_t c = 0; c < n; ++c) {
    const Eigen::Vector3d origin = firstStepEnd(static_cast<int>(c)).position;
    const double psi = yaw(static_cast<int>(c) / cols_);
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    rotation.topLeftCorner<2, 2>() << std::cos(psi), -std::sin(psi), std::sin(psi), std::cos(psi);
    for (int b = 0; b < branches_; ++b) {
      env::PolynomialSegment s = base[static_cast<std::size_t>(b)];
      s.coefficients = rotation * s.coefficients;
      s.coefficients.col(0) += origin;
      second_.push_back(std::move(s));
      for (const Eigen::Vector3d& p : base_points.of(static_cast<std::size_t>(b)))
        second_points_.points.push_back(origin + rotation * p);
      second_points_.offsets.push_back(second_points_.points.size());
    }
    // Bounds by the triangle inequality (rotation keeps norms; z is not rotated): tight for
    // the straight candidate, which is the farthest-reaching, and O(1) per candidate.
    reach_xy_ = std::max(reach_xy_, origin.head<2>().norm() + base_reach);
    min_z_ = std::min(min_z_, origin.z() + base_min_z);
    max_z_ = std::max(max_z_, origin.z() + base_max_z);
  }
}

BoundaryState PeacockBunch::firstStepStart(BunchStart start) const {
  BoundaryState s;
  if (start == BunchStart::cruise) s.velocity = Eigen::Vector3d(speed_, 0.0, 0.0);
  return s;
}

BoundaryState PeacockBunch::firstStepEnd(int candidate) const {
  const double psi = yaw(candidate / cols_);
  const double theta = pitch(candidate % cols_);
  const double d = speed_ * period_;
  BoundaryState s;
  s.position = d * Eigen::Vector3d(std::cos(psi) * std::cos(theta), std::sin(psi) * std::cos(theta),
                                   std::sin(theta));
  s.velocity = speed_ * horizontal(psi);
  return s;
}

BoundaryState PeacockBunch::secondStepEnd(int candidate, int branch) const {
  const double heading = yaw(candidate / cols_) + branchYaw(branch);
  BoundaryState s;
  s.position = firstStepEnd(candidate).position + speed_ * period_ * horizontal(heading);
  s.velocity = speed_ * horizontal(heading);
  return s;
}

const env::PolynomialSegment& PeacockBunch::firstStep(BunchStart start, int candidate) const {
  return first_[static_cast<int>(start)].at(static_cast<std::size_t>(candidate));
}

const env::PolynomialSegment& PeacockBunch::secondStep(int candidate, int branch) const {
  return second_.at(static_cast<std::size_t>(candidate * branches_ + branch));
}

std::span<const Eigen::Vector3d> PeacockBunch::firstStepPoints(BunchStart start,
                                                               int candidate) const {
  return first_points_[static_cast<int>(start)].of(static_cast<std::size_t>(candidate));
}

std::span<const Eigen::Vector3d> PeacockBunch::secondStepPoints(int candidate, int branch) const {
  return second_points_.of(static_cast<std::size_t>(candidate * branches_ + branch));
}

std::span<const Eigen::Vector3d> PeacockBunch::stoppingPoints(int candidate) const {
  return stopping_points_.of(static_cast<std::size_t>(candidate));
}

std::size_t PeacockBunch::pointCount() const {
  return first_points_[0].points.size() + second_points_.points.size();
}

void PeacockBunch::noteExtent(const Eigen::Vector3d& p) {
  reach_xy_ = std::max(reach_xy_, p.head<2>().norm());
  min_z_ = std::min(min_z_, p.z());
  max_z_ = std::max(max_z_, p.z());
}

void PeacockBunch::sample(const env::PolynomialSegment& segment, Samples& out,
                          std::vector<Eigen::Vector3d>* grid_out) {
  // Cumulative chord length over a uniform time grid approximates arc length s(t).
  std::array<double, kArcIntervals + 1> length{};
  std::array<Eigen::Vector3d, kArcIntervals + 1> at;
  const double dt = segment.duration / kArcIntervals;
  at[0] = positionAt(segment, 0.0);
  for (int i = 1; i <= kArcIntervals; ++i) {
    at[i] = positionAt(segment, i * dt);
    length[i] = length[i - 1] + (at[i] - at[i - 1]).norm();
  }
  if (grid_out != nullptr) {
    grid_out->insert(grid_out->end(), at.begin(), at.end());
  } else {
    for (const Eigen::Vector3d& p : at) noteExtent(p);
  }
  const double total = length[kArcIntervals];
  const int n = std::max(1, static_cast<int>(std::ceil(total / spacing_ - 1e-9)));
  // Invert s(t): linear guess inside the table interval, then Newton steps on
  // length[i] + |p(t) - p(t_i)| = s (the path is straight to first order within an interval;
  // the linear guess alone is off by percent where the speed changes fast, e.g. from rest).
  int i = 0;
  for (int k = 1; k < n; ++k) {
    const double s = total * k / n;
    while (i < kArcIntervals - 1 && length[i + 1] < s) ++i;
    const double span = length[i + 1] - length[i];
    const double t0 = i * dt;
    double t = t0 + (span > 0.0 ? (s - length[i]) / span : 0.0) * dt;
    for (int iteration = 0; iteration < 2; ++iteration) {
      const double speed = velocityAt(segment, t).norm();
      if (!(speed > 1e-9)) break;
      const double error = length[i] + (positionAt(segment, t) - at[i]).norm() - s;
      t = std::clamp(t - error / speed, t0, t0 + dt);
    }
    out.points.push_back(positionAt(segment, t));
  }
  out.points.push_back(at[kArcIntervals]);
  out.offsets.push_back(out.points.size());
}

}  // namespace peacock::planners
