#include "planners/peacock/peacock_bunch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "env/trajectory/trajectory.hpp"

namespace peacock::planners {
namespace {

// Table 2's v = 5 m/s as the nominal speed with T = 1 s: the geometry these tests were written
// for (the defaults are the tuning protocol's 4 m/s and 1.5 s).
PeacockParams table2Params() {
  PeacockParams p;
  p.speed = 5.0;
  p.period = 1.0;
  return p;
}

constexpr double kDeg = std::numbers::pi / 180.0;

// Arc length by composite Simpson on |velocity| (independent of the bunch's chord table).
double arcLength(const env::PolynomialSegment& s) {
  const env::Trajectory t({s});
  const int n = 2000;
  const double h = s.duration / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += w * t.sample(i * h).velocity.norm();
  }
  return sum * h / 3.0;
}

class PeacockBunchTest : public ::testing::Test {
 protected:
  PeacockParams params = table2Params();
  PeacockBunch bunch{params, 0.5};
};

TEST_F(PeacockBunchTest, GridMatchesTable2) {
  EXPECT_EQ(bunch.rows(), 9);
  EXPECT_EQ(bunch.cols(), 9);
  EXPECT_EQ(bunch.branches(), 7);
  EXPECT_EQ(bunch.candidates(), 81);
  EXPECT_NEAR(bunch.yaw(0), -60 * kDeg, 1e-15);
  EXPECT_NEAR(bunch.yaw(4), 0.0, 1e-15);
  EXPECT_NEAR(bunch.yaw(8), 60 * kDeg, 1e-15);
  EXPECT_NEAR(bunch.yaw(1), -45 * kDeg, 1e-15);
  EXPECT_NEAR(bunch.pitch(0), -40 * kDeg, 1e-15);
  EXPECT_NEAR(bunch.pitch(8), 40 * kDeg, 1e-15);
  EXPECT_NEAR(bunch.pitch(5), 10 * kDeg, 1e-15);
  EXPECT_NEAR(bunch.branchYaw(0), -27 * kDeg, 1e-15);
  EXPECT_NEAR(bunch.branchYaw(3), 0.0, 1e-15);
  EXPECT_NEAR(bunch.branchYaw(6), 27 * kDeg, 1e-15);
  EXPECT_EQ(bunch.index(2, 7), 2 * 9 + 7);
}

TEST_F(PeacockBunchTest, FirstStepEndpointsHaveEq4AnglesAndDistanceVT) {
  for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
    for (int row = 0; row < 9; ++row) {
      for (int col = 0; col < 9; ++col) {
        const env::Trajectory t({bunch.firstStep(start, bunch.index(row, col))});
        const Eigen::Vector3d end = t.sample(t.duration()).position;
        EXPECT_NEAR(end.norm(), 5.0, 1e-9);
        EXPECT_NEAR(std::atan2(end.y(), end.x()), (-60 + 15 * row) * kDeg, 1e-9);
        EXPECT_NEAR(std::asin(end.z() / end.norm()), (-40 + 10 * col) * kDeg, 1e-9);
        // Sampled endpoint is the trajectory end.
        const auto points = bunch.firstStepPoints(start, bunch.index(row, col));
        EXPECT_NEAR((points.back() - end).norm(), 0.0, 1e-12);
      }
    }
  }
}

TEST_F(PeacockBunchTest, FirstStepBoundaryStates) {
  for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
    const double v0 = start == BunchStart::cruise ? 5.0 : 0.0;
    for (int c = 0; c < 81; ++c) {
      const env::Trajectory t({bunch.firstStep(start, c)});
      const env::ReferenceSample s0 = t.sample(0.0);
      const env::ReferenceSample s1 = t.sample(t.duration());
      // From rest the first step takes rest_start_period_factor (2) periods.
      EXPECT_EQ(t.duration(), start == BunchStart::cruise ? 1.0 : 2.0);
      const double psi = bunch.yaw(c / 9);
      EXPECT_NEAR((s0.position).norm(), 0.0, 1e-12);
      EXPECT_NEAR((s0.velocity - Eigen::Vector3d(v0, 0, 0)).norm(), 0.0, 1e-9);
      EXPECT_NEAR(s0.acceleration.norm(), 0.0, 1e-9);
      EXPECT_NEAR(s0.jerk.norm(), 0.0, 1e-9);
      EXPECT_NEAR((s1.velocity - 5.0 * Eigen::Vector3d(std::cos(psi), std::sin(psi), 0)).norm(),
                  0.0, 1e-9);
      EXPECT_NEAR(s1.acceleration.norm(), 0.0, 1e-9);
      EXPECT_NEAR(s1.jerk.norm(), 0.0, 1e-9);
      EXPECT_FALSE(s0.explicit_yaw);  // the yaw policy faces the velocity
    }
  }
}

TEST_F(PeacockBunchTest, SecondStepsContinueTheFirstAndHoldAltitude) {
  for (int c = 0; c < 81; ++c) {
    const env::ReferenceSample end1 =
        env::Trajectory({bunch.firstStep(BunchStart::cruise, c)}).sample(1.0);
    const double psi = bunch.yaw(c / 9);
    for (int b = 0; b < 7; ++b) {
      const env::Trajectory t({bunch.secondStep(c, b)});
      const env::ReferenceSample s0 = t.sample(0.0);
      EXPECT_NEAR((s0.position - end1.position).norm(), 0.0, 1e-9);
      EXPECT_NEAR((s0.velocity - end1.velocity).norm(), 0.0, 1e-9);
      EXPECT_NEAR((s0.acceleration - end1.acceleration).norm(), 0.0, 1e-9);
      EXPECT_NEAR((s0.jerk - end1.jerk).norm(), 0.0, 1e-9);
      const env::ReferenceSample s1 = t.sample(t.duration());
      const double heading = psi + bunch.branchYaw(b);
      const Eigen::Vector3d step = s1.position - s0.position;
      EXPECT_NEAR(step.head<2>().norm(), 5.0, 1e-9);
      EXPECT_NEAR(std::atan2(step.y(), step.x()), heading, 1e-9);
      EXPECT_NEAR(
          (s1.velocity - 5.0 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0)).norm(),
          0.0, 1e-9);
      for (int k = 0; k <= 10; ++k) {
        EXPECT_NEAR(t.sample(0.1 * k).position.z(), end1.position.z(), 1e-9);
      }
      for (const Eigen::Vector3d& p : bunch.secondStepPoints(c, b)) {
        EXPECT_NEAR(p.z(), end1.position.z(), 1e-9);
      }
    }
  }
}

TEST_F(PeacockBunchTest, BunchIsMirrorSymmetricInYawAndPitch) {
  for (int row = 0; row < 9; ++row) {
    for (int col = 0; col < 9; ++col) {
      const auto p = bunch.firstStepPoints(BunchStart::cruise, bunch.index(row, col));
      const auto q = bunch.firstStepPoints(BunchStart::cruise, bunch.index(8 - row, 8 - col));
      ASSERT_EQ(p.size(), q.size());
      for (std::size_t k = 0; k < p.size(); ++k) {
        EXPECT_NEAR(p[k].x(), q[k].x(), 1e-9);
        EXPECT_NEAR(p[k].y(), -q[k].y(), 1e-9);
        EXPECT_NEAR(p[k].z(), -q[k].z(), 1e-9);
      }
    }
  }
}

// Each sample's arc-length position is found on a dense polyline of the trajectory (walking
// forward, since samples are ordered); consecutive positions must differ by L / n <= spacing, and
// every sample lies on the polynomial: the points the scorer checks are the path that is flown.
void expectEvenArcSamples(const env::PolynomialSegment& s, std::span<const Eigen::Vector3d> points,
                          double spacing) {
  // The bunch measures L with a 24-chord table, a hair short of the arc length: a stretched
  // step of 7.0003 m gets 14 points 0.50002 m apart, not 15. 1e-4 is that table's accuracy.
  constexpr double kChordTable = 1e-4;
  const double length = arcLength(s);
  const std::size_t n = points.size();
  ASSERT_GE(n, static_cast<std::size_t>(std::ceil(length / spacing * (1.0 - kChordTable))));
  ASSERT_LE(n, static_cast<std::size_t>(std::ceil(length / spacing * (1.0 + kChordTable))));
  const double step = length / static_cast<double>(n);
  EXPECT_LE(step, spacing * (1.0 + kChordTable));
  const env::Trajectory t({s});
  const int dense = 4000;
  Eigen::Vector3d previous = t.sample(0.0).position;
  double arc = 0.0;
  int j = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    // Advance while the next dense point is closer to the sample.
    while (j < dense) {
      const Eigen::Vector3d next = t.sample(s.duration * (j + 1) / dense).position;
      if ((next - points[k]).norm() > (previous - points[k]).norm()) break;
      arc += (next - previous).norm();
      previous = next;
      ++j;
    }
    EXPECT_NEAR(arc, step * static_cast<double>(k + 1), 3e-3) << "sample " << k;
    EXPECT_LE((points[k] - previous).norm(), 2e-3);  // the sample lies on the trajectory
  }
}

TEST_F(PeacockBunchTest, SamplesAreEvenlySpacedByArcLength) {
  const auto check = [](const env::PolynomialSegment& s, std::span<const Eigen::Vector3d> points) {
    expectEvenArcSamples(s, points, 0.5);
  };
  for (int c = 0; c < 81; ++c) {
    for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
      check(bunch.firstStep(start, c), bunch.firstStepPoints(start, c));
    }
    for (int b = 0; b < 7; ++b) check(bunch.secondStep(c, b), bunch.secondStepPoints(c, b));
  }
  // Straight ahead at cruise: x = 5 t exactly, so points at 0.5, 1.0, ..., 5.0 m.
  const auto straight = bunch.firstStepPoints(BunchStart::cruise, bunch.index(4, 4));
  ASSERT_EQ(straight.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_NEAR((straight[k] - Eigen::Vector3d(0.5 * static_cast<double>(k + 1), 0, 0)).norm(), 0.0,
                1e-9);
  }
}

TEST_F(PeacockBunchTest, ReachBoundsEveryPoint) {
  for (int c = 0; c < 81; ++c) {
    for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
      for (const Eigen::Vector3d& p : bunch.firstStepPoints(start, c)) {
        EXPECT_LE(p.head<2>().norm(), bunch.horizontalReach() + 1e-12);
        EXPECT_GE(p.z(), bunch.minZ() - 1e-12);
        EXPECT_LE(p.z(), bunch.maxZ() + 1e-12);
      }
    }
  }
  EXPECT_NEAR(bunch.maxZ(), 5.0 * std::sin(40 * kDeg), 0.1);  // climbs end level at the top
  EXPECT_GT(bunch.horizontalReach(), 9.0);
  EXPECT_LT(bunch.horizontalReach(), 10.5);
}

TEST_F(PeacockBunchTest, StoppingPathsRunStraightAlongTheEndVelocity) {
  const double length = 0.5 * 5.0 * params.recovery_brake_duration;  // v Tb / 2 = 2.5 m
  for (int c = 0; c < bunch.candidates(); ++c) {
    const env::BoundaryState end = bunch.firstStepEnd(c);
    const Eigen::Vector3d direction = end.velocity.normalized();
    const auto points = bunch.stoppingPoints(c);
    ASSERT_EQ(points.size(), 5u) << c;  // 2.5 m at 0.5 m spacing, end included
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector3d expected =
          end.position + length * static_cast<double>(k + 1) / 5.0 * direction;
      EXPECT_NEAR((points[k] - expected).norm(), 0.0, 1e-12) << c << "," << k;
    }
    EXPECT_LE(points.back().head<2>().norm(), bunch.horizontalReach() + 1e-12);
  }
}

TEST_F(PeacockBunchTest, PeakAccelerationIsZeroStraightAheadAndMirrorSymmetric) {
  EXPECT_LT(bunch.peakAcceleration(BunchStart::cruise, bunch.index(4, 4)), 1e-9);
  // From rest the straight step accelerates 0 -> 5 m/s over 5 m in 2 s: a nonzero peak.
  const double rest = bunch.peakAcceleration(BunchStart::rest, bunch.index(4, 4));
  EXPECT_GT(rest, 2.5);  // at least the mean 5 m/s / 2 s
  EXPECT_LT(rest, 10.0);
  for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
    for (int row = 0; row < 9; ++row) {
      for (int col = 0; col < 9; ++col) {
        const double a = bunch.peakAcceleration(start, bunch.index(row, col));
        EXPECT_NEAR(a, bunch.peakAcceleration(start, bunch.index(8 - row, col)), 1e-9);
        EXPECT_NEAR(a, bunch.peakAcceleration(start, bunch.index(row, 8 - col)), 1e-9);
      }
    }
  }
  // Sharper turns and steeper climbs need more.
  EXPECT_GT(bunch.peakAcceleration(BunchStart::cruise, bunch.index(0, 4)),
            bunch.peakAcceleration(BunchStart::cruise, bunch.index(2, 4)));
  EXPECT_GT(bunch.peakAcceleration(BunchStart::cruise, bunch.index(4, 8)),
            bunch.peakAcceleration(BunchStart::cruise, bunch.index(4, 6)));
}

// The precompute solves a quarter of the first steps and seven base second steps, and mirrors
// or rotates the rest: every step must equal a direct solve of its own boundary states, for a
// symmetric grid (mirrored) and an asymmetric one (all solved directly).
void expectEveryStepIsItsDirectSolve(const PeacockParams& p) {
  const PeacockBunch b(p, 0.5);
  const env::MinSnapBoundarySolver cruise(p.period);
  const env::MinSnapBoundarySolver rest(p.rest_start_period_factor * p.period);
  for (int c = 0; c < b.candidates(); ++c) {
    for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
      const env::PolynomialSegment direct = (start == BunchStart::rest ? rest : cruise)
                                                .solve(b.firstStepStart(start), b.firstStepEnd(c));
      EXPECT_LT((b.firstStep(start, c).coefficients - direct.coefficients).cwiseAbs().maxCoeff(),
                1e-9)
          << c;
    }
    for (int branch = 0; branch < b.branches(); ++branch) {
      const env::BoundaryState from = b.firstStepEnd(c);
      const env::PolynomialSegment direct = cruise.solve(from, b.secondStepEnd(c, branch));
      EXPECT_LT((b.secondStep(c, branch).coefficients - direct.coefficients).cwiseAbs().maxCoeff(),
                1e-9)
          << c << "," << branch;
    }
    // Every point lies within the reach bounds the scorer's cache is sized by.
    auto inside = [&](const Eigen::Vector3d& q) {
      return q.head<2>().norm() <= b.horizontalReach() + 1e-9 && q.z() >= b.minZ() - 1e-9 &&
             q.z() <= b.maxZ() + 1e-9;
    };
    for (const Eigen::Vector3d& q : b.stoppingPoints(c)) EXPECT_TRUE(inside(q)) << c;
    for (int branch = 0; branch < b.branches(); ++branch)
      for (const Eigen::Vector3d& q : b.secondStepPoints(c, branch)) EXPECT_TRUE(inside(q)) << c;
  }
}

TEST(PeacockBunch, MirroredAndRotatedStepsEqualDirectSolves) {
  expectEveryStepIsItsDirectSolve(table2Params());
  PeacockParams asymmetric = table2Params();
  asymmetric.yaw_min_deg = -60;
  asymmetric.yaw_max_deg = 30;
  asymmetric.pitch_min_deg = -10;
  asymmetric.pitch_max_deg = 40;
  expectEveryStepIsItsDirectSolve(asymmetric);
}

TEST(PeacockBunch, SpacingAndPeriodScaleTheBunch) {
  PeacockParams p = table2Params();
  p.speed = 2.0;
  p.period = 2.0;  // vT = 4 m
  const PeacockBunch b(p, 0.25);
  const Eigen::Vector3d end = b.firstStepPoints(BunchStart::cruise, b.index(4, 4)).back();
  EXPECT_NEAR((end - Eigen::Vector3d(4, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_EQ(b.firstStepPoints(BunchStart::cruise, b.index(4, 4)).size(), 16u);
}

TEST(PeacockBunch, SingleAngleGridUsesTheMidpoint) {
  PeacockParams p = table2Params();
  p.yaw_count = 1;
  p.yaw_min_deg = -10;
  p.yaw_max_deg = 30;
  const PeacockBunch b(p, 0.5);
  EXPECT_EQ(b.rows(), 1);
  EXPECT_NEAR(b.yaw(0), 10 * kDeg, 1e-15);
}

TEST(PeacockBunch, RejectsInvalidParamsAndSpacing) {
  PeacockParams p = table2Params();
  p.branch_count = 0;
  EXPECT_THROW(PeacockBunch(p, 0.5), std::invalid_argument);
  EXPECT_THROW(PeacockBunch(table2Params(), 0.0), std::invalid_argument);
  EXPECT_THROW(PeacockBunch(table2Params(), std::nan("")), std::invalid_argument);
}

// --- Limit rule: time scaling (issue 23 item 6) --------------------------------------------------

constexpr double kMaxSpeed = 5.0;          // the paper maze's vehicle.max_speed
constexpr double kMaxAcceleration = 10.0;  // ... and vehicle.max_acceleration

// Peaks sampled far more densely than the bunch's own 65 samples.
struct DensePeaks {
  double speed = 0.0;
  double acceleration = 0.0;
};
DensePeaks densePeaks(const env::PolynomialSegment& s) {
  const env::Trajectory t({s});
  DensePeaks p;
  for (int k = 0; k <= 2000; ++k) {
    const env::ReferenceSample r = t.sample(s.duration * k / 2000);
    p.speed = std::max(p.speed, r.velocity.norm());
    p.acceleration = std::max(p.acceleration, r.acceleration.norm());
  }
  return p;
}

TEST(PeacockBunchTimeScale, CurvedAndClimbingFirstStepsMeetBothLimitsAndKeepTheirEndPoint) {
  const PeacockParams params = table2Params();  // limit_rule time_scale
  ASSERT_EQ(params.limit_rule, LimitRule::time_scale);
  const PeacockBunch scaled(params, 0.5, kMaxSpeed, kMaxAcceleration);
  const PeacockBunch nominal(params, 0.5);  // no limits given: nothing to stretch
  const int cruise = scaled.level(BunchStart::cruise);
  // A 60 deg turn and a 40 deg climb exceed both limits at their nominal 1 s.
  for (const int c : {scaled.index(8, 4), scaled.index(4, 8), scaled.index(0, 0)}) {
    const DensePeaks before = densePeaks(nominal.firstStep(BunchStart::cruise, c));
    EXPECT_GT(before.speed, 1.1 * kMaxSpeed) << c;
    EXPECT_GT(before.acceleration, 1.5 * kMaxAcceleration) << c;
    EXPECT_TRUE(scaled.timeScaled(cruise, c)) << c;
    EXPECT_GT(scaled.firstStep(cruise, c).duration, 1.0) << c;
  }
  int stretched = 0;
  for (int level = 0; level < scaled.levels(); ++level) {
    if (!scaled.levelBuilt(level)) continue;
    const double nominal_duration = level == 0 ? 2.0 : 1.0;
    for (int c = 0; c < scaled.candidates(); ++c) {
      const env::PolynomialSegment& step = scaled.firstStep(level, c);
      const env::Trajectory t({step});
      const DensePeaks peaks = densePeaks(step);
      // The harness counts a violation beyond 1% over a limit; the bunch's 65 samples are exact.
      EXPECT_LE(peaks.speed, kMaxSpeed * 1.005) << level << " " << c;
      EXPECT_LE(peaks.acceleration, kMaxAcceleration * 1.005) << level << " " << c;
      EXPECT_LE(scaled.peakSpeed(level, c), kMaxSpeed * (1 + 1e-9));
      EXPECT_LE(scaled.peakAcceleration(level, c), kMaxAcceleration);
      // Geometry kept: the same end point as the nominal step; heading kept, speed a level's.
      const env::ReferenceSample end = t.sample(step.duration);
      EXPECT_NEAR((end.position - scaled.firstStepEnd(c).position).norm(), 0.0, 1e-9);
      const double psi = scaled.yaw(c / 9);
      const double end_speed = scaled.levelSpeed(scaled.endLevel(level, c));
      EXPECT_GT(end_speed, 0.0);
      EXPECT_NEAR(
          (end.velocity - end_speed * Eigen::Vector3d(std::cos(psi), std::sin(psi), 0)).norm(), 0.0,
          1e-9);
      EXPECT_NEAR((end.velocity - scaled.firstStepEnd(level, c).velocity).norm(), 0.0, 1e-12);
      EXPECT_NEAR(end.acceleration.norm(), 0.0, 1e-9);
      // Starts in the level's state, continuing the previous step.
      const env::ReferenceSample start = t.sample(0.0);
      EXPECT_NEAR(start.position.norm(), 0.0, 1e-12);
      EXPECT_NEAR((start.velocity - Eigen::Vector3d(scaled.levelSpeed(level), 0, 0)).norm(), 0.0,
                  1e-9);
      EXPECT_NEAR(start.acceleration.norm(), 0.0, 1e-9);
      // Stretched, never shortened, and at most time_scale_max times.
      EXPECT_GE(step.duration, nominal_duration - 1e-12);
      EXPECT_LE(step.duration, params.time_scale_max * nominal_duration + 1e-9);
      if (scaled.timeScaled(level, c)) ++stretched;
      EXPECT_NEAR((scaled.firstStepPoints(level, c).back() - end.position).norm(), 0.0, 1e-12);
    }
  }
  EXPECT_GT(stretched, 80);
  // A time-scaled step that ends slower makes the next cycle start from that speed's set.
  EXPECT_TRUE(scaled.levelBuilt(scaled.endLevel(cruise, scaled.index(4, 8))));
  EXPECT_LT(scaled.endLevel(cruise, scaled.index(4, 8)), cruise);
}

TEST(PeacockBunchTimeScale, SecondStepsStartFromTheTimeScaledEndState) {
  const PeacockBunch b(table2Params(), 0.5, kMaxSpeed, kMaxAcceleration);
  for (int level = 0; level < b.levels(); ++level) {
    if (!b.levelBuilt(level)) continue;
    for (int c = 0; c < b.candidates(); ++c) {
      const env::Trajectory first({b.firstStep(level, c)});
      const env::ReferenceSample end = first.sample(first.duration());
      for (int branch = 0; branch < b.branches(); ++branch) {
        const env::Trajectory second({b.secondStep(level, c, branch)});
        const env::ReferenceSample s0 = second.sample(0.0);
        EXPECT_NEAR((s0.position - end.position).norm(), 0.0, 1e-9);
        EXPECT_NEAR((s0.velocity - end.velocity).norm(), 0.0, 1e-9);
        EXPECT_NEAR(s0.acceleration.norm(), 0.0, 1e-9);
        const env::ReferenceSample s1 = second.sample(second.duration());
        EXPECT_NEAR((s1.position - b.secondStepEnd(c, branch).position).norm(), 0.0, 1e-9);
        EXPECT_NEAR(s1.position.z(), end.position.z(), 1e-9);  // altitude held (Eq. 5)
        const auto points = b.secondStepPoints(level, c, branch);
        EXPECT_NEAR((points.back() - s1.position).norm(), 0.0, 1e-9);
      }
    }
  }
}

// Issue 23: kinematic seed 26 of results/paper (formerly results/paper_peacock30) hit the top of
// wall w102 with every check passed. Its cause was the map (the wall's corner voxel is free: README
// "Fair baselines"), not the bunch: at the defaults (4 m/s, 1.5 s, time-scaled to the paper maze's
// limits) every built level's first steps, and the second steps after each end level, are
// checked at points on the polynomial that is flown, no farther apart than the spacing.
TEST(PeacockBunchTimeScale, EveryLevelsCheckedPointsLieEvenlyOnTheFlownStep) {
  const PeacockParams defaults;
  ASSERT_EQ(defaults.limit_rule, LimitRule::time_scale);
  const PeacockBunch b(defaults, 0.5, kMaxSpeed, kMaxAcceleration);
  int levels = 0;
  int scaled = 0;
  for (int level = 0; level < b.levels(); ++level) {
    if (!b.levelBuilt(level)) continue;
    ++levels;
    for (int c = 0; c < b.candidates(); ++c) {
      SCOPED_TRACE(::testing::Message() << "level " << level << " candidate " << c);
      scaled += b.timeScaled(level, c) ? 1 : 0;
      expectEvenArcSamples(b.firstStep(level, c), b.firstStepPoints(level, c), 0.5);
      for (int branch = 0; branch < b.branches(); ++branch)
        expectEvenArcSamples(b.secondStep(level, c, branch), b.secondStepPoints(level, c, branch),
                             0.5);
    }
  }
  EXPECT_GT(levels, 2);  // slower end levels exist at the defaults, and were covered
  EXPECT_GT(scaled, 0);
}

// Checksums of today's bunch (the kill rule, Table 2 values, 0.5 m spacing) as computed by the
// code before time scaling existed (commit 3ef3254) with this project's compile flags.
struct BunchSums {
  double coefficients = 0, points = 0, peaks = 0, second = 0, stopping = 0, durations = 0;
};
BunchSums sumsOf(const PeacockBunch& b) {
  BunchSums s;
  for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
    for (int c = 0; c < b.candidates(); ++c) {
      const env::PolynomialSegment& seg = b.firstStep(start, c);
      s.durations += seg.duration;
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 8; ++k)
          s.coefficients += seg.coefficients(i, k) * (1 + 0.001 * (i * 8 + k + c));
      for (const Eigen::Vector3d& q : b.firstStepPoints(start, c))
        s.points += q.x() + 2 * q.y() + 3 * q.z();
      s.peaks += b.peakSpeed(start, c) + 2 * b.peakAcceleration(start, c);
    }
  }
  for (int c = 0; c < b.candidates(); ++c) {
    for (int branch = 0; branch < b.branches(); ++branch) {
      const env::PolynomialSegment& seg = b.secondStep(c, branch);
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 8; ++k) s.second += seg.coefficients(i, k) * (1 + 0.001 * (i * 8 + k));
      for (const Eigen::Vector3d& q : b.secondStepPoints(c, branch))
        s.second += q.x() + 2 * q.y() + 3 * q.z();
    }
    for (const Eigen::Vector3d& q : b.stoppingPoints(c))
      s.stopping += q.x() + 2 * q.y() + 3 * q.z();
  }
  return s;
}

void expectTodaysBunch(const PeacockBunch& b) {
  int built = 0;
  for (int level = 0; level < b.levels(); ++level) built += b.levelBuilt(level) ? 1 : 0;
  EXPECT_EQ(built, 2);  // rest and cruise only
  EXPECT_EQ(b.pointCount(), 7094u);
  const BunchSums s = sumsOf(b);
  EXPECT_DOUBLE_EQ(s.coefficients, 340.75111614480141);
  EXPECT_DOUBLE_EQ(s.points, 3466.0611755106743);
  EXPECT_DOUBLE_EQ(s.peaks, 5366.5987166527748);
  EXPECT_DOUBLE_EQ(s.second, 38695.429912326472);
  EXPECT_DOUBLE_EQ(s.stopping, 1913.4165653013804);
  EXPECT_EQ(s.durations, 243.0);  // 81 x 1 s cruise + 81 x 2 s from rest
  EXPECT_EQ(b.horizontalReach(), 10.0);
  EXPECT_DOUBLE_EQ(b.maxZ(), 3.2139380484326963);
  EXPECT_DOUBLE_EQ(b.minZ(), -3.2139380484326963);
  for (const BunchStart start : {BunchStart::rest, BunchStart::cruise}) {
    const int level = b.level(start);
    for (int c = 0; c < b.candidates(); ++c) {
      EXPECT_FALSE(b.timeScaled(level, c));
      EXPECT_EQ(b.endLevel(level, c), b.level(BunchStart::cruise));
      // Exactly the nominal solve, bit for bit.
      const env::MinSnapBoundarySolver solver(start == BunchStart::rest ? 2.0 : 1.0);
      const env::PolynomialSegment expected =
          solver.solve(b.firstStepStart(start), b.firstStepEnd(c));
      EXPECT_TRUE(
          (b.firstStep(level, c).coefficients.array() == expected.coefficients.array()).all())
          << level << " " << c;
    }
  }
}

TEST(PeacockBunchTimeScale, KillVariantIsTodaysBunch) {
  PeacockParams kill = table2Params();
  kill.limit_rule = LimitRule::kill;
  // The planner passes the scenario's limits; kill must not act on them.
  expectTodaysBunch(PeacockBunch(kill, 0.5, kMaxSpeed, kMaxAcceleration));
  expectTodaysBunch(PeacockBunch(kill, 0.5));
  // time_scale with nothing above a limit builds no extra level and changes no step.
  expectTodaysBunch(PeacockBunch(table2Params(), 0.5));
  // ... but with the limits it does: the checksums can tell the bunches apart.
  const BunchSums scaled = sumsOf(PeacockBunch(table2Params(), 0.5, kMaxSpeed, kMaxAcceleration));
  EXPECT_NE(scaled.coefficients, 340.75111614480141);
  EXPECT_GT(scaled.durations, 243.0);
}

TEST(PeacockBunchTimeScale, SpeedIsPeakSlowsTheWholeBunchUniformly) {
  PeacockParams p = table2Params();
  p.speed_is = SpeedIs::peak;
  const PeacockBunch peak(p, 0.5);
  const PeacockBunch nominal(table2Params(), 0.5);
  // The worst nominal first step (60 deg turn with a 40 deg climb from cruise) peaks at 8.5 m/s.
  EXPECT_NEAR(peak.speedScale(), 8.52 / 5.0, 0.01);
  EXPECT_NEAR(peak.speed() * peak.period(), 5.0, 1e-12);  // the paper's geometry, vT = 5 m
  double worst = 0.0;
  for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
    for (int c = 0; c < peak.candidates(); ++c) {
      worst = std::max(worst, peak.peakSpeed(start, c));
      // Same path, slower: every speed / s, every acceleration / s^2.
      EXPECT_NEAR(peak.peakSpeed(start, c) * peak.speedScale(), nominal.peakSpeed(start, c), 1e-9);
      EXPECT_NEAR(peak.peakAcceleration(start, c) * peak.speedScale() * peak.speedScale(),
                  nominal.peakAcceleration(start, c), 1e-9);
      EXPECT_NEAR(
          (peak.firstStepPoints(start, c).back() - nominal.firstStepPoints(start, c).back()).norm(),
          0.0, 1e-9);
    }
  }
  EXPECT_NEAR(worst, 5.0, 1e-9);
  EXPECT_EQ(PeacockBunch(table2Params(), 0.5).speedScale(), 1.0);
}

}  // namespace
}  // namespace peacock::planners
