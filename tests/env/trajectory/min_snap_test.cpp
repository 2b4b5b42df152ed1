#include "env/trajectory/min_snap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "env/trajectory/trajectory.hpp"

namespace peacock::env {
namespace {

using Poly = std::vector<double>;  // coefficients of t^0, t^1, ...

Poly multiply(const Poly& a, const Poly& b) {
  Poly c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

Poly derivative(const Poly& p, int order) {
  Poly d = p;
  for (int o = 0; o < order; ++o) {
    if (d.size() <= 1) return {0.0};
    Poly next(d.size() - 1);
    for (std::size_t k = 1; k < d.size(); ++k) next[k - 1] = d[k] * static_cast<double>(k);
    d = next;
  }
  return d;
}

double evaluate(const Poly& p, double t) {
  double v = 0.0;
  for (std::size_t k = p.size(); k-- > 0;) v = v * t + p[k];
  return v;
}

Poly axis(const env::PolynomialSegment& s, int row) {
  Poly p(8);
  for (int k = 0; k < 8; ++k) p[k] = s.coefficients(row, k);
  return p;
}

Poly add(const Poly& a, const Poly& b, double scale) {
  Poly c(std::max(a.size(), b.size()), 0.0);
  for (std::size_t k = 0; k < a.size(); ++k) c[k] += a[k];
  for (std::size_t k = 0; k < b.size(); ++k) c[k] += scale * b[k];
  return c;
}

// Composite Simpson of snap^2 over [0, T]: independent of the analytic formula.
double numericSnapCost(const std::vector<Poly>& axes, double duration) {
  const int n = 4000;  // even
  const double h = duration / n;
  double sum = 0.0;
  for (const Poly& p : axes) {
    const Poly snap = derivative(p, 4);
    for (int i = 0; i <= n; ++i) {
      const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      const double s = evaluate(snap, i * h);
      sum += weight * s * s;
    }
  }
  return sum * h / 3.0;
}

env::BoundaryState state(double a, double b, double c, double d) {
  env::BoundaryState s;
  s.position = Eigen::Vector3d(a, -b, 0.5 * c);
  s.velocity = Eigen::Vector3d(b, c, -d);
  s.acceleration = Eigen::Vector3d(-c, 0.25 * d, a);
  s.jerk = Eigen::Vector3d(d, -a, 2.0 * b);
  return s;
}

void expectBoundary(const env::PolynomialSegment& segment, const env::BoundaryState& start,
                    const env::BoundaryState& end) {
  const env::Trajectory trajectory({segment});
  const env::ReferenceSample s0 = trajectory.sample(0.0);
  const env::ReferenceSample s1 = trajectory.sample(segment.duration);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s0.position(i), start.position(i), 1e-9);
    EXPECT_NEAR(s0.velocity(i), start.velocity(i), 1e-9);
    EXPECT_NEAR(s0.acceleration(i), start.acceleration(i), 1e-9);
    EXPECT_NEAR(s0.jerk(i), start.jerk(i), 1e-9);
    EXPECT_NEAR(s1.position(i), end.position(i), 1e-9);
    EXPECT_NEAR(s1.velocity(i), end.velocity(i), 1e-9);
    EXPECT_NEAR(s1.acceleration(i), end.acceleration(i), 1e-9);
    EXPECT_NEAR(s1.jerk(i), end.jerk(i), 1e-9);
  }
}

TEST(MinSnap, MeetsEveryBoundaryConditionForSeveralDurations) {
  const env::BoundaryState start = state(1.0, 2.0, -0.5, 0.3);
  const env::BoundaryState end = state(4.0, -1.5, 2.0, -0.7);
  for (const double duration : {0.25, 1.0, 2.0, 5.0}) {
    SCOPED_TRACE(duration);
    expectBoundary(env::minSnapSegment(start, end, duration), start, end);
  }
}

TEST(MinSnap, RestToRestIsTheClassicDegreeSevenSmoothstep) {
  // 0 -> 1 at rest over T = 1: x = 35 t^4 - 84 t^5 + 70 t^6 - 20 t^7 (all derivatives to 3 zero).
  env::BoundaryState end;
  end.position = Eigen::Vector3d(1.0, 0.0, 0.0);
  const env::PolynomialSegment s = env::minSnapSegment(env::BoundaryState{}, end, 1.0);
  const double expected[8] = {0, 0, 0, 0, 35, -84, 70, -20};
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(s.coefficients(0, k), expected[k], 1e-9);
    EXPECT_NEAR(s.coefficients(1, k), 0.0, 1e-12);
    EXPECT_NEAR(s.coefficients(2, k), 0.0, 1e-12);
  }
}

TEST(MinSnap, SolverReusedForManyRightHandSidesMatchesOneOffSolves) {
  const env::MinSnapBoundarySolver solver(1.5);
  EXPECT_EQ(solver.duration(), 1.5);
  for (int i = 0; i < 5; ++i) {
    const env::BoundaryState start = state(i, 0.5 * i, -1.0, 0.1 * i);
    const env::BoundaryState end = state(-i, 2.0, 0.3 * i, 1.0);
    const env::PolynomialSegment a = solver.solve(start, end);
    const env::PolynomialSegment b = env::minSnapSegment(start, end, 1.5);
    EXPECT_EQ(a.duration, 1.5);
    EXPECT_TRUE((a.coefficients.array() == b.coefficients.array()).all());  // same arithmetic
    expectBoundary(a, start, end);
  }
}

TEST(MinSnap, AnalyticSnapCostMatchesNumericIntegration) {
  const double duration = 1.7;
  const env::PolynomialSegment s =
      env::minSnapSegment(state(1.0, 2.0, -0.5, 0.3), state(4.0, -1.5, 2.0, -0.7), duration);
  const double analytic = env::snapCost(s);
  const double numeric = numericSnapCost({axis(s, 0), axis(s, 1), axis(s, 2)}, duration);
  ASSERT_GT(analytic, 1.0);
  EXPECT_NEAR(analytic, numeric, 1e-9 * analytic);
}

TEST(MinSnap, PerturbationsKeepingTheBoundaryConditionsIncreaseTheSnapCost) {
  const double duration = 1.3;
  const env::BoundaryState start = state(1.0, 2.0, -0.5, 0.3);
  const env::BoundaryState end = state(4.0, -1.5, 2.0, -0.7);
  const env::PolynomialSegment s = env::minSnapSegment(start, end, duration);
  const std::vector<Poly> optimum = {axis(s, 0), axis(s, 1), axis(s, 2)};
  const double best = numericSnapCost(optimum, duration);
  EXPECT_NEAR(best, env::snapCost(s), 1e-9 * best);

  // q = t^4 (T - t)^4 t^m vanishes with its first three derivatives at t = 0 and t = T, so
  // p + c q satisfies every boundary condition. At the optimum the first variation is zero, so
  // the cost must grow exactly by c^2 J(q).
  Poly bump = {1.0};
  for (int i = 0; i < 4; ++i) bump = multiply(bump, {0.0, 1.0});
  for (int i = 0; i < 4; ++i) bump = multiply(bump, {duration, -1.0});
  for (int m = 0; m < 3; ++m) {
    Poly q = bump;
    for (int i = 0; i < m; ++i) q = multiply(q, {0.0, 1.0});
    // Boundary conditions of the perturbed polynomial are unchanged.
    for (int d = 0; d < 4; ++d) {
      EXPECT_NEAR(evaluate(derivative(q, d), 0.0), 0.0, 1e-12);
      EXPECT_NEAR(evaluate(derivative(q, d), duration), 0.0, 1e-9);
    }
    const double q_cost = numericSnapCost({q}, duration);
    for (const double c : {-1.0, -0.01, 0.01, 0.5}) {
      for (int a = 0; a < 3; ++a) {
        SCOPED_TRACE(testing::Message() << "m=" << m << " c=" << c << " axis=" << a);
        std::vector<Poly> perturbed = optimum;
        perturbed[a] = add(perturbed[a], q, c);
        const double cost = numericSnapCost(perturbed, duration);
        EXPECT_GT(cost, best);
        EXPECT_NEAR(cost - best, c * c * q_cost, 1e-7 * (best + c * c * q_cost));
      }
    }
  }
}

TEST(MinSnap, YawInPlaceHoldsPositionAndTurnsRestToRest) {
  const Eigen::Vector3d p(1, 2, 3);
  const env::Trajectory turn({env::yawInPlaceSegment(p, 0.5, 1.0, 2.0)});
  for (const double t : {0.0, 0.7, 2.0}) {
    const env::ReferenceSample s = turn.sample(t);
    EXPECT_EQ(s.position, p);
    EXPECT_EQ(s.velocity, Eigen::Vector3d::Zero());
    EXPECT_TRUE(s.explicit_yaw);
  }
  EXPECT_NEAR(turn.sample(0.0).yaw, 0.5, 1e-12);
  EXPECT_NEAR(turn.sample(2.0).yaw, 1.5, 1e-12);
  EXPECT_NEAR(turn.sample(0.0).yaw_rate, 0.0, 1e-12);
  EXPECT_NEAR(turn.sample(2.0).yaw_rate, 0.0, 1e-12);
  EXPECT_NEAR(turn.sample(1.0).yaw_rate, 35.0 / 16.0 * 1.0 / 2.0, 1e-9);  // the peak, mid-turn
}

TEST(MinSnap, YawInPlaceDurationKeepsThePeakRateFivePercentUnderTheLimit) {
  const double max_yaw_rate = 0.8;
  for (const double delta : {std::numbers::pi / 2.0, -std::numbers::pi / 2.0, 0.3}) {
    const double duration = env::yawInPlaceDuration(delta, max_yaw_rate);
    const env::Trajectory turn(
        {env::yawInPlaceSegment(Eigen::Vector3d::Zero(), 0.0, delta, duration)});
    EXPECT_NEAR(std::abs(turn.sample(duration / 2.0).yaw_rate), max_yaw_rate / 1.05, 1e-9);
  }
  EXPECT_EQ(env::yawInPlaceDuration(0.0, max_yaw_rate), 0.0);
}

TEST(MinSnap, RejectsBadDurations) {
  const env::BoundaryState s;
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(env::minSnapSegment(s, s, bad), std::invalid_argument);
    EXPECT_THROW(env::MinSnapBoundarySolver{bad}, std::invalid_argument);
  }
}

TEST(MinSnap, RejectsNonFiniteBoundaryValues) {
  const env::MinSnapBoundarySolver solver(1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int field = 0; field < 4; ++field) {
    env::BoundaryState bad;
    Eigen::Vector3d* fields[4] = {&bad.position, &bad.velocity, &bad.acceleration, &bad.jerk};
    (*fields[field])(field % 3) = field % 2 == 0 ? nan : inf;
    EXPECT_THROW(solver.solve(bad, env::BoundaryState{}), std::invalid_argument);
    EXPECT_THROW(solver.solve(env::BoundaryState{}, bad), std::invalid_argument);
  }
}

}  // namespace
}  // namespace peacock::env
