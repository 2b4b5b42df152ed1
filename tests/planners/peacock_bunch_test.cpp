#include "planners/peacock/peacock_bunch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "env/trajectory.hpp"

namespace peacock::planners {
namespace {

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
  PeacockParams params;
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

TEST_F(PeacockBunchTest, SamplesAreEvenlySpacedByArcLength) {
  // Each sample's arc-length position is found on a dense polyline of the trajectory (walking
  // forward, since samples are ordered); consecutive positions must differ by L / n.
  auto check = [&](const env::PolynomialSegment& s, std::span<const Eigen::Vector3d> points) {
    const double length = arcLength(s);
    const std::size_t n = static_cast<std::size_t>(std::ceil(length / 0.5 - 1e-9));
    ASSERT_EQ(points.size(), n);
    const double step = length / static_cast<double>(n);
    EXPECT_LE(step, 0.5 + 1e-12);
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
    const BoundaryState end = bunch.firstStepEnd(c);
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
  const MinSnapBoundarySolver cruise(p.period);
  const MinSnapBoundarySolver rest(p.rest_start_period_factor * p.period);
  for (int c = 0; c < b.candidates(); ++c) {
    for (const BunchStart start : {BunchStart::cruise, BunchStart::rest}) {
      const env::PolynomialSegment direct = (start == BunchStart::rest ? rest : cruise)
                                                .solve(b.firstStepStart(start), b.firstStepEnd(c));
      EXPECT_LT((b.firstStep(start, c).coefficients - direct.coefficients).cwiseAbs().maxCoeff(),
                1e-9)
          << c;
    }
    for (int branch = 0; branch < b.branches(); ++branch) {
      const BoundaryState from = b.firstStepEnd(c);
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
  expectEveryStepIsItsDirectSolve(PeacockParams{});
  PeacockParams asymmetric;
  asymmetric.yaw_min_deg = -60;
  asymmetric.yaw_max_deg = 30;
  asymmetric.pitch_min_deg = -10;
  asymmetric.pitch_max_deg = 40;
  expectEveryStepIsItsDirectSolve(asymmetric);
}

TEST(PeacockBunch, SpacingAndPeriodScaleTheBunch) {
  PeacockParams p;
  p.speed = 2.0;
  p.period = 2.0;  // vT = 4 m
  const PeacockBunch b(p, 0.25);
  const Eigen::Vector3d end = b.firstStepPoints(BunchStart::cruise, b.index(4, 4)).back();
  EXPECT_NEAR((end - Eigen::Vector3d(4, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_EQ(b.firstStepPoints(BunchStart::cruise, b.index(4, 4)).size(), 16u);
}

TEST(PeacockBunch, SingleAngleGridUsesTheMidpoint) {
  PeacockParams p;
  p.yaw_count = 1;
  p.yaw_min_deg = -10;
  p.yaw_max_deg = 30;
  const PeacockBunch b(p, 0.5);
  EXPECT_EQ(b.rows(), 1);
  EXPECT_NEAR(b.yaw(0), 10 * kDeg, 1e-15);
}

TEST(PeacockBunch, RejectsInvalidParamsAndSpacing) {
  PeacockParams p;
  p.branch_count = 0;
  EXPECT_THROW(PeacockBunch(p, 0.5), std::invalid_argument);
  EXPECT_THROW(PeacockBunch(PeacockParams{}, 0.0), std::invalid_argument);
  EXPECT_THROW(PeacockBunch(PeacockParams{}, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace peacock::planners
