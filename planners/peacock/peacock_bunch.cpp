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

// Time-scale search (PeacockBunch class comment): geometric scan, then bisection.
constexpr int kScaleScanSteps = 16;
constexpr int kScaleBisections = 12;

Eigen::Vector3d horizontal(double yaw) { return {std::cos(yaw), std::sin(yaw), 0.0}; }

struct Peaks {
  double speed = 0.0;
  double acceleration = 0.0;
};

Peaks peaksOf(const env::PolynomialSegment& s) {
  return {peakSpeedOf(s, PeacockBunch::kAccelerationSamples),
          peakAccelerationOf(s, PeacockBunch::kAccelerationSamples)};
}

// The largest peak speed of the nominal first steps (both starts) at the parameters' v and T:
// speed_is peak divides every speed by it over v.
double nominalPeakSpeed(const PeacockParams& p, const std::vector<double>& yaw,
                        const std::vector<double>& pitch) {
  double peak = p.speed;
  for (const double start_speed : {p.speed, 0.0}) {
    const double duration = start_speed > 0.0 ? p.period : p.rest_start_period_factor * p.period;
    const env::MinSnapBoundarySolver solver(duration);
    env::BoundaryState from;
    from.velocity = Eigen::Vector3d(start_speed, 0.0, 0.0);
    for (const double psi : yaw) {
      for (const double theta : pitch) {
        env::BoundaryState to;
        to.position = p.speed * p.period *
                      Eigen::Vector3d(std::cos(psi) * std::cos(theta),
                                      std::sin(psi) * std::cos(theta), std::sin(theta));
        to.velocity = p.speed * horizontal(psi);
        peak =
            std::max(peak, peakSpeedOf(solver.solve(from, to), PeacockBunch::kAccelerationSamples));
      }
    }
  }
  return peak;
}

}  // namespace

PeacockBunch::PeacockBunch(const PeacockParams& params, double sample_spacing, double max_speed,
                           double max_acceleration)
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
  if (std::isnan(max_speed) || std::isnan(max_acceleration) || !(max_speed > 0.0) ||
      !(max_acceleration > 0.0)) {
    throw std::invalid_argument("PeacockBunch: limits must be > 0 (or infinite)");
  }
  yaw_ = grid(rows_, params.yaw_min_deg, params.yaw_max_deg);
  pitch_ = grid(cols_, params.pitch_min_deg, params.pitch_max_deg);
  branch_ = grid(branches_, params.branch_min_deg, params.branch_max_deg);
  if (params.speed_is == SpeedIs::peak) {
    // Peak speed is linear in v at fixed geometry vT: v / s, T s divides it by s exactly.
    speed_scale_ = nominalPeakSpeed(params, yaw_, pitch_) / params.speed;
    speed_ = params.speed / speed_scale_;
    period_ = params.period * speed_scale_;
  }

  const bool time_scale = params.limit_rule == LimitRule::time_scale;
  const int moving_levels = time_scale ? params.speed_levels : 1;
  first_.resize(static_cast<std::size_t>(moving_levels) + 1);
  for (int k = 0; k <= moving_levels; ++k)
    first_[static_cast<std::size_t>(k)].speed = speed_ * k / moving_levels;
  second_.resize(first_.size());
  const int top = moving_levels;
  // Rest and cruise always; a slower moving level only once a time-scaled step ends there
  // (without limits, or with kill, the bunch is the rest and cruise sets alone).
  buildFirstSteps(top, params, time_scale, max_speed, max_acceleration);
  buildFirstSteps(0, params, time_scale, max_speed, max_acceleration);
  for (bool grew = true; grew;) {
    grew = false;
    for (int e = top - 1; e >= 1; --e) {
      if (first_[static_cast<std::size_t>(e)].built) continue;
      bool reached = false;
      for (const FirstSteps& set : first_)
        reached = reached ||
                  std::find(set.end_level.begin(), set.end_level.end(), e) != set.end_level.end();
      if (!reached) continue;
      buildFirstSteps(e, params, time_scale, max_speed, max_acceleration);
      grew = true;
    }
  }
  const bool mirror_z = params.pitch_min_deg == -params.pitch_max_deg;
  const std::size_t n = static_cast<std::size_t>(candidates());
  if (mirror_z) {  // the mirrored steps' time-grid positions, which only their sources noted
    min_z_ = std::min(min_z_, -max_z_);
    max_z_ = std::max(max_z_, -min_z_);
  }
  // Stopping paths: straight, so equal spacing in distance is exact. Sized for an end at v,
  // the longest (a slower end stops sooner), and shared by every level.
  const double stop_length = 0.5 * speed_ * params.recovery_brake_duration;
  const int stop_points = std::max(1, static_cast<int>(std::ceil(stop_length / spacing_ - 1e-9)));
  stopping_points_.points.reserve(n * static_cast<std::size_t>(stop_points));
  stopping_points_.offsets.reserve(n + 1);
  stopping_points_.offsets.push_back(0);
  for (std::size_t c = 0; c < n; ++c) {
    const env::BoundaryState end = firstStepEnd(static_cast<int>(c));
    const Eigen::Vector3d direction = end.velocity.normalized();
    for (int k = 1; k <= stop_points; ++k) {
      const Eigen::Vector3d p = end.position + stop_length * k / stop_points * direction;
      stopping_points_.points.push_back(p);
      reach_xy_ = std::max(reach_xy_, p.head<2>().norm());  // the scorer's cache must cover it
    }
    stopping_points_.offsets.push_back(stopping_points_.points.size());
  }
  // Second steps for every end level some first step ends at (the top one always).
  std::vector<bool> used(first_.size(), false);
  used[static_cast<std::size_t>(top)] = true;
  for (const FirstSteps& set : first_)
    for (const int e : set.end_level) used[static_cast<std::size_t>(e)] = true;
  for (int e = 1; e <= top; ++e)
    if (used[static_cast<std::size_t>(e)]) buildSecondSteps(e);
}

void PeacockBunch::buildFirstSteps(int level, const PeacockParams& params, bool time_scale,
                                   double max_speed, double max_acceleration) {
  const int top = levels() - 1;
  const std::size_t n = static_cast<std::size_t>(candidates());
  const double speed_limit = max_speed * (1.0 + 1e-9);  // the scorer's tolerance
  const auto within = [&](const Peaks& k) {
    return k.speed <= speed_limit && k.acceleration <= max_acceleration;
  };
  // The time the speed lost by ending at u costs afterwards: regaining v at max_acceleration
  // (a constant-acceleration estimate) takes (v - u)^2 / (2 a v) longer than cruising.
  const auto lostTime = [&](double u) {
    return std::isfinite(max_acceleration)
               ? (speed_ - u) * (speed_ - u) / (2.0 * max_acceleration * speed_)
               : 0.0;
  };
  // With ranges symmetric about 0, candidate (row, col) is the mirror image of (rows-1-row, col)
  // in y and of (row, cols-1-col) in z. Mirroring the boundary states mirrors the min-snap
  // solution exactly (it is linear in them), and the time-scale search sees the same norms, so
  // only the quarter with row <= rows-1-row and col <= cols-1-col is solved and sampled; the
  // rest is negated copies.
  const bool mirror_y = params.yaw_min_deg == -params.yaw_max_deg;
  const bool mirror_z = params.pitch_min_deg == -params.pitch_max_deg;
  FirstSteps& set = first_[static_cast<std::size_t>(level)];
  set.built = true;
  const env::BoundaryState from = firstStepStart(level);
  // From rest, covering vT within T would peak near 2v; the rest bunch takes longer.
  const double nominal = level == 0 ? params.rest_start_period_factor * period_ : period_;
  const env::MinSnapBoundarySolver solver(nominal);
  set.steps.reserve(n);
  set.peak_acceleration.reserve(n);
  set.peak_speed.reserve(n);
  set.end_level.reserve(n);
  set.scaled.reserve(n);
  set.points.points.reserve(n * 12);
  set.points.offsets.reserve(n + 1);
  set.points.offsets.push_back(0);
  for (int c = 0; c < candidates(); ++c) {
    const int row = c / cols_;
    const int col = c % cols_;
    const bool flip_y = mirror_y && rows_ - 1 - row < row;
    const bool flip_z = mirror_z && cols_ - 1 - col < col;
    if (!flip_y && !flip_z) {
      env::PolynomialSegment step = solver.solve(from, firstStepEnd(c));
      Peaks peaks = peaksOf(step);
      int end_level = top;
      bool scaled = false;
      if (time_scale && !within(peaks)) {
        double best_cost = std::numeric_limits<double>::infinity();
        for (int e = top; e >= 1; --e) {
          env::BoundaryState to = firstStepEnd(c);
          to.velocity *= levelSpeed(e) / speed_;
          const auto fits = [&](double duration, env::PolynomialSegment& out, Peaks& at) {
            out = env::minSnapSegment(from, to, duration);
            at = peaksOf(out);
            return within(at);
          };
          env::PolynomialSegment found;
          Peaks found_peaks;
          double lo = nominal;
          double hi = -1.0;
          for (int k = e == top ? 1 : 0; k <= kScaleScanSteps && hi < 0.0; ++k) {
            const double d =
                nominal * std::pow(params.time_scale_max, static_cast<double>(k) / kScaleScanSteps);
            if (fits(d, found, found_peaks)) {
              hi = d;
            } else {
              lo = d;
            }
          }
          if (hi < 0.0) continue;  // this end level does not fit within time_scale_max
          if (hi > nominal) {
            for (int i = 0; i < kScaleBisections; ++i) {
              const double mid = 0.5 * (lo + hi);
              env::PolynomialSegment s;
              Peaks at;
              if (fits(mid, s, at)) {
                hi = mid;
                found = std::move(s);
                found_peaks = at;
              } else {
                lo = mid;
              }
            }
          }
          const double cost = hi + lostTime(levelSpeed(e));
          if (cost < best_cost) {  // ties keep the faster end (levels run downward)
            best_cost = cost;
            step = std::move(found);
            peaks = found_peaks;
            end_level = e;
            scaled = true;
          }
        }
      }
      set.steps.push_back(std::move(step));
      sample(set.steps.back(), set.points);
      set.peak_acceleration.push_back(peaks.acceleration);
      set.peak_speed.push_back(peaks.speed);
      set.end_level.push_back(end_level);
      set.scaled.push_back(scaled ? 1 : 0);
      continue;
    }
    const std::size_t source = static_cast<std::size_t>(
        index(flip_y ? rows_ - 1 - row : row, flip_z ? cols_ - 1 - col : col));
    const Eigen::Vector3d sign(1.0, flip_y ? -1.0 : 1.0, flip_z ? -1.0 : 1.0);
    env::PolynomialSegment s = set.steps[source];
    s.coefficients = sign.asDiagonal() * s.coefficients;
    set.steps.push_back(std::move(s));
    const std::span<const Eigen::Vector3d> mirrored = set.points.of(source);
    const std::vector<Eigen::Vector3d> copy(mirrored.begin(), mirrored.end());
    for (const Eigen::Vector3d& p : copy) {
      set.points.points.push_back(sign.cwiseProduct(p));
      noteExtent(set.points.points.back());
    }
    set.points.offsets.push_back(set.points.points.size());
    set.peak_acceleration.push_back(set.peak_acceleration[source]);
    set.peak_speed.push_back(set.peak_speed[source]);
    set.end_level.push_back(set.end_level[source]);
    set.scaled.push_back(set.scaled[source]);
  }
}

void PeacockBunch::buildSecondSteps(int end_level) {
  // Each second step is one of branch_count base shapes (start at the origin with velocity
  // u along x, branch yaw psi_b) rotated by the candidate's heading psi_i and moved to its
  // first step's end. The min-snap solution is linear in the boundary states, so the rotated
  // solution is exactly the solution for rotated boundary states, and arc-length sampling is
  // rotation-invariant: 7 solves and samplings instead of 567.
  const env::MinSnapBoundarySolver solver(period_);
  const std::size_t n = static_cast<std::size_t>(candidates());
  const std::size_t nb = n * static_cast<std::size_t>(branches_);
  SecondSteps& out = second_[static_cast<std::size_t>(end_level)];
  out.steps.reserve(nb);
  out.points.points.reserve(nb * 12);
  out.points.offsets.reserve(nb + 1);
  out.points.offsets.push_back(0);
  std::vector<env::PolynomialSegment> base(static_cast<std::size_t>(branches_));
  Samples base_points;
  base_points.offsets.push_back(0);
  std::vector<Eigen::Vector3d> base_grid;  // time-grid positions, for the reach bounds
  for (int b = 0; b < branches_; ++b) {
    env::BoundaryState from;
    from.velocity = Eigen::Vector3d(levelSpeed(end_level), 0.0, 0.0);
    env::BoundaryState to;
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
      out.steps.push_back(std::move(s));
      for (const Eigen::Vector3d& p : base_points.of(static_cast<std::size_t>(b)))
        out.points.points.push_back(origin + rotation * p);
      out.points.offsets.push_back(out.points.points.size());
    }
    // Bounds by the triangle inequality (rotation keeps norms; z is not rotated): tight for
    // the straight candidate, which is the farthest-reaching, and O(1) per candidate.
    reach_xy_ = std::max(reach_xy_, origin.head<2>().norm() + base_reach);
    min_z_ = std::min(min_z_, origin.z() + base_min_z);
    max_z_ = std::max(max_z_, origin.z() + base_max_z);
  }
}

int PeacockBunch::levelFor(double speed) const {
  int level = 0;
  for (int k = 1; k < levels(); ++k) {
    if (levelBuilt(k) && speed >= 0.5 * (levelSpeed(level) + levelSpeed(k))) level = k;
  }
  return level;
}

env::BoundaryState PeacockBunch::firstStepStart(int level) const {
  env::BoundaryState s;
  s.velocity = Eigen::Vector3d(levelSpeed(level), 0.0, 0.0);
  return s;
}

env::BoundaryState PeacockBunch::firstStepEnd(int candidate) const {
  const double psi = yaw(candidate / cols_);
  const double theta = pitch(candidate % cols_);
  const double d = speed_ * period_;
  env::BoundaryState s;
  s.position = d * Eigen::Vector3d(std::cos(psi) * std::cos(theta), std::sin(psi) * std::cos(theta),
                                   std::sin(theta));
  s.velocity = speed_ * horizontal(psi);
  return s;
}

env::BoundaryState PeacockBunch::firstStepEnd(int level, int candidate) const {
  env::BoundaryState s = firstStepEnd(candidate);
  s.velocity = levelSpeed(endLevel(level, candidate)) * horizontal(yaw(candidate / cols_));
  return s;
}

env::BoundaryState PeacockBunch::secondStepEnd(int candidate, int branch) const {
  const double heading = yaw(candidate / cols_) + branchYaw(branch);
  env::BoundaryState s;
  s.position = firstStepEnd(candidate).position + speed_ * period_ * horizontal(heading);
  s.velocity = speed_ * horizontal(heading);
  return s;
}

const env::PolynomialSegment& PeacockBunch::firstStep(int level, int candidate) const {
  return first_.at(static_cast<std::size_t>(level)).steps.at(static_cast<std::size_t>(candidate));
}

const env::PolynomialSegment& PeacockBunch::secondStep(int level, int candidate, int branch) const {
  return second_.at(static_cast<std::size_t>(endLevel(level, candidate)))
      .steps.at(static_cast<std::size_t>(candidate * branches_ + branch));
}

const env::PolynomialSegment& PeacockBunch::secondStep(int candidate, int branch) const {
  return second_.at(static_cast<std::size_t>(levels() - 1))
      .steps.at(static_cast<std::size_t>(candidate * branches_ + branch));
}

std::span<const Eigen::Vector3d> PeacockBunch::firstStepPoints(int level, int candidate) const {
  return first_.at(static_cast<std::size_t>(level)).points.of(static_cast<std::size_t>(candidate));
}

std::span<const Eigen::Vector3d> PeacockBunch::secondStepPoints(int level, int candidate,
                                                                int branch) const {
  return second_.at(static_cast<std::size_t>(endLevel(level, candidate)))
      .points.of(static_cast<std::size_t>(candidate * branches_ + branch));
}

std::span<const Eigen::Vector3d> PeacockBunch::secondStepPoints(int candidate, int branch) const {
  return second_.at(static_cast<std::size_t>(levels() - 1))
      .points.of(static_cast<std::size_t>(candidate * branches_ + branch));
}

std::span<const Eigen::Vector3d> PeacockBunch::stoppingPoints(int candidate) const {
  return stopping_points_.of(static_cast<std::size_t>(candidate));
}

std::size_t PeacockBunch::pointCount() const {
  return first_.back().points.points.size() + second_.back().points.points.size();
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
