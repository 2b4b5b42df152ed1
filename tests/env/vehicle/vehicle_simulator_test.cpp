#include "env/vehicle/vehicle_simulator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "env/trajectory/takeoff.hpp"
#include "env/trajectory/yaw_policy.hpp"

namespace peacock::env {
namespace {

constexpr double kPi = std::numbers::pi;

// Position and its first three derivatives at a segment end.
struct Boundary {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();
};

// Degree-7 minimum-snap segment through both boundary states (8x8 solve per axis); kept here
// so this test does not depend on the planners library.
PolynomialSegment minSnap(const Boundary& a, const Boundary& b, double T) {
  Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
  for (int d = 0; d < 4; ++d) {
    for (int k = d; k < 8; ++k) {
      double f = 1.0;
      for (int i = 0; i < d; ++i) f *= k - i;
      if (k == d) A(d, k) = f;
      A(4 + d, k) = f * std::pow(T, k - d);
    }
  }
  Eigen::Matrix<double, 8, 3> rhs;
  rhs.row(0) = a.position.transpose();
  rhs.row(1) = a.velocity.transpose();
  rhs.row(2) = a.acceleration.transpose();
  rhs.row(3) = a.jerk.transpose();
  rhs.row(4) = b.position.transpose();
  rhs.row(5) = b.velocity.transpose();
  rhs.row(6) = b.acceleration.transpose();
  rhs.row(7) = b.jerk.transpose();
  PolynomialSegment s;
  s.duration = T;
  s.coefficients = A.fullPivLu().solve(rhs).transpose();
  return s;
}

Boundary at(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  Boundary b;
  b.position = p;
  b.velocity = v;
  return b;
}

// 5 m/s test flight at 2 m: accelerate, straight, 60 deg left turn, 4 m climb, stop (16 s).
Trajectory testFlight() {
  const double v = 5.0;
  const double turn = kPi / 3;
  const double radius = v * 3.0 / turn;  // arc of the 3 s turn
  const Eigen::Vector3d heading(std::cos(turn), std::sin(turn), 0.0);
  const Boundary p0 = at({0, 0, 2}, {0, 0, 0});
  const Boundary p1 = at({10, 0, 2}, {v, 0, 0});
  const Boundary p2 = at({20, 0, 2}, {v, 0, 0});
  const Boundary p3 = at(
      p2.position + radius * Eigen::Vector3d(std::sin(turn), 1 - std::cos(turn), 0), v * heading);
  const Boundary p4 = at(p3.position + 15.0 * heading + Eigen::Vector3d(0, 0, 4), v * heading);
  const Boundary p5 = at(p4.position + 10.0 * heading, Eigen::Vector3d::Zero());
  return Trajectory({minSnap(p0, p1, 4.0), minSnap(p1, p2, 2.0), minSnap(p2, p3, 3.0),
                     minSnap(p3, p4, 3.0), minSnap(p4, p5, 4.0)});
}

VehicleState startAt(const Eigen::Vector3d& p) {
  VehicleState s;
  s.position = p;
  return s;
}

struct Flight {
  std::vector<VehicleState> log;
  double rms = 0.0;
  double max = 0.0;
};

// Flies the trajectory from t = 0 to its end (+1 s), reference sampled at reference_time().
Flight fly(VehicleSimulator& sim, const Trajectory& trajectory) {
  YawPolicy yaw(sim.state().yaw);
  Flight flight;
  double sum = 0.0;
  const auto steps = static_cast<int>(std::lround((trajectory.duration() + 1.0) / sim.dt()));
  const double t0 = sim.time();
  for (int i = 0; i < steps; ++i) {
    const ReferenceSample ref = trajectory.sample(sim.reference_time() - t0);
    sim.step(ref, yaw.step(ref, sim.dt()));
    flight.log.push_back(sim.state());
    // Compare with the reference at the new time (the state is at time()).
    const double e = (sim.state().position - trajectory.sample(sim.time() - t0).position).norm();
    sum += e * e;
    flight.max = std::max(flight.max, e);
  }
  flight.rms = std::sqrt(sum / steps);
  return flight;
}

bool identical(const VehicleState& a, const VehicleState& b) {
  // Field by field (no padding in doubles-only Eigen members), bitwise.
  auto same = [](const auto& x, const auto& y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<std::size_t>(x.size())) ==
           0;
  };
  return same(a.position, b.position) && same(a.velocity, b.velocity) &&
         same(a.acceleration, b.acceleration) && same(a.rotation, b.rotation) &&
         same(a.body_rates, b.body_rates) && std::memcmp(&a.yaw, &b.yaw, sizeof(double)) == 0;
}

TEST(VehicleSimulator, HoverHoldsPositionWithinOneCentimetreAfterFiveSeconds) {
  VehicleState start = startAt({0, 0, 2});
  // Disturbed start: 0.5 m/s sideways, 10 deg roll, spinning 0.5 rad/s.
  start.velocity = Eigen::Vector3d(0.5, -0.3, 0.2);
  start.rotation = Eigen::AngleAxisd(10 * kPi / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  start.body_rates = Eigen::Vector3d(0.0, 0.3, 0.5);
  VehicleSimulator sim(QuadrotorParams{}, ControllerGains{}, VehicleMode::dynamic, start);
  ReferenceSample hover;
  hover.position = Eigen::Vector3d(0, 0, 2);
  double worst_after_5s = 0.0;
  for (int i = 0; i < 3500; ++i) {  // 7 s
    sim.step(hover, 0.0);
    if (sim.time() >= 5.0) {
      worst_after_5s = std::max(worst_after_5s, (sim.state().position - hover.position).norm());
    }
  }
  EXPECT_LT(worst_after_5s, 0.01);
  EXPECT_LT(sim.state().velocity.norm(), 0.01);
  EXPECT_NEAR(sim.state().yaw, 0.0, 1e-3);
  EXPECT_FALSE(sim.diverged());
}

TEST(VehicleSimulator, TracksFiveMetrePerSecondMinimumSnapFlight) {
  const Trajectory trajectory = testFlight();
  ASSERT_NEAR(trajectory.duration(), 16.0, 1e-12);
  VehicleSimulator sim(QuadrotorParams{}, ControllerGains{}, VehicleMode::dynamic,
                       startAt({0, 0, 2}));
  const Flight flight = fly(sim, trajectory);
  EXPECT_FALSE(sim.diverged());
  EXPECT_LT(flight.rms, 0.15);
  EXPECT_LT(flight.max, 0.4);
  // The trajectory really is a 5 m/s flight with a turn and a climb.
  EXPECT_NEAR(trajectory.sample(5.0).velocity.norm(), 5.0, 1e-9);
  EXPECT_NEAR(trajectory.sample(16.0).position.z(), 6.0, 1e-9);
  RecordProperty("rms_mm", static_cast<int>(flight.rms * 1000));
  RecordProperty("max_mm", static_cast<int>(flight.max * 1000));
  std::printf("dynamic tracking: rms %.4f m, max %.4f m\n", flight.rms, flight.max);
}

TEST(VehicleSimulator, TracksWithMotorLagToo) {
  QuadrotorParams lagged;
  lagged.motor_time_constant = 0.02;
  VehicleSimulator sim(lagged, ControllerGains{}, VehicleMode::dynamic, startAt({0, 0, 2}));
  const Flight flight = fly(sim, testFlight());
  EXPECT_FALSE(sim.diverged());
  EXPECT_LT(flight.rms, 0.3);
  std::printf("dynamic tracking, 20 ms motor lag: rms %.4f m, max %.4f m\n", flight.rms,
              flight.max);
}

TEST(VehicleSimulator, KinematicStateIsTheReferenceExactly) {
  const Trajectory trajectory = testFlight();
  VehicleSimulator sim(QuadrotorParams{}, ControllerGains{}, VehicleMode::kinematic,
                       startAt({0, 0, 2}));
  const double g = QuadrotorParams{}.gravity;
  for (int i = 0; i < 4000; ++i) {
    ASSERT_EQ(sim.reference_time(), static_cast<double>(sim.steps() + 1) * sim.dt());
    const ReferenceSample ref = trajectory.sample(sim.reference_time());
    const double yaw = 0.3;
    sim.step(ref, yaw);
    // No lag: the state at time() is the reference at time().
    ASSERT_EQ(sim.state().position, trajectory.sample(sim.time()).position);
    ASSERT_EQ(sim.state().position, ref.position);
    ASSERT_EQ(sim.state().velocity, ref.velocity);
    ASSERT_EQ(sim.state().acceleration, ref.acceleration);
    // Body z along the flatness thrust direction, heading from the commanded yaw.
    const Eigen::Vector3d thrust_dir =
        (ref.acceleration + g * Eigen::Vector3d::UnitZ()).normalized();
    ASSERT_LT((sim.state().rotation.col(2) - thrust_dir).norm(), 1e-12);
    ASSERT_LT(sim.state().rotation.col(1).dot(Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0)),
              1e-12);
  }
  EXPECT_FALSE(sim.diverged());
}

TEST(VehicleSimulator, TimeIsStepCountTimesDt) {
  VehicleSimulator sim(QuadrotorParams{}, ControllerGains{}, VehicleMode::dynamic,
                       startAt({0, 0, 2}));
  ReferenceSample hover;
  hover.position = Eigen::Vector3d(0, 0, 2);
  EXPECT_EQ(sim.time(), 0.0);
  for (int i = 0; i < 12345; ++i) sim.step(hover, 0.0);
  EXPECT_EQ(sim.steps(), 12345);
  EXPECT_EQ(sim.time(), 12345.0 * 0.002);  // bitwise: no accumulated sum
  EXPECT_EQ(sim.dt(), 0.002);
}

TEST(VehicleSimulator, SameScriptedFlightIsBitIdenticalInEachMode) {
  for (VehicleMode mode : {VehicleMode::kinematic, VehicleMode::dynamic}) {
    const VehicleState ground = startAt({1, -2, 0});
    auto run = [&] {
      VehicleSimulator sim(QuadrotorParams{}, ControllerGains{}, mode, ground);
      // Take-off, then the test flight re-anchored at the hover point.
      const Takeoff takeoff(ground);
      std::vector<VehicleState> log;
      while (!takeoff.settled(sim.time(), sim.state())) {
        const ReferenceSample ref = takeoff.trajectory().sample(sim.reference_time());
        sim.step(ref, ref.yaw);
        log.push_back(sim.state());
      }
      const Trajectory flight =
          testFlight().transformed(0.7, takeoff.hover_point() - Eigen::Vector3d(0, 0, 2));
      const Flight f = fly(sim, flight);
      log.insert(log.end(), f.log.begin(), f.log.end());
      return log;
    };
    const std::vector<VehicleState> a = run();
    const std::vector<VehicleState> b = run();
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 8000u);
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(identical(a[i], b[i])) << "step " << i << " mode " << static_cast<int>(mode);
      ASSERT_EQ(a[i].position, b[i].position);
    }
  }
}

TEST(VehicleSimulator, NaNReferenceMarksDivergedInsteadOfContinuing) {
  for (VehicleMode mode : {VehicleMode::dynamic, VehicleMode::kinematic}) {
    VehicleSimulator sim(QuadrotorParams{}, ControllerGains{}, mode, startAt({0, 0, 2}));
    ReferenceSample ref;
    ref.position = Eigen::Vector3d(0, 0, 2);
    for (int i = 0; i < 10; ++i) sim.step(ref, 0.0);
    EXPECT_FALSE(sim.diverged());
    const VehicleState before = sim.state();
    ref.acceleration.y() = std::numeric_limits<double>::quiet_NaN();
    sim.step(ref, 0.0);
    EXPECT_TRUE(sim.diverged());
    // Latched; the last good state is kept; time still advances.
    ref.acceleration.y() = 0.0;
    sim.step(ref, 0.0);
    EXPECT_TRUE(sim.diverged());
    EXPECT_TRUE(identical(sim.state(), before));
    EXPECT_EQ(sim.steps(), 12);
  }
}

TEST(VehicleSimulator, NaNYawOrRunawayMarksDiverged) {
  VehicleSimulator sim(QuadrotorParams{}, ControllerGains{}, VehicleMode::dynamic,
                       startAt({0, 0, 2}));
  ReferenceSample ref;
  ref.position = Eigen::Vector3d(0, 0, 2);
  sim.step(ref, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(sim.diverged());

  // A finite but absurd reference: the vehicle saturates and never reaches it, but the
  // state stays finite and bounded, so this is tracking error, not divergence.
  VehicleSimulator far(QuadrotorParams{}, ControllerGains{}, VehicleMode::dynamic,
                       startAt({0, 0, 2}));
  ref.position = Eigen::Vector3d(1e6, 0, 2);
  for (int i = 0; i < 500; ++i) far.step(ref, 0.0);
  EXPECT_FALSE(far.diverged());
  EXPECT_TRUE(far.body().finite());
}

TEST(VehicleSimulator, ReportsClampedControlEffort) {
  const QuadrotorParams p;
  VehicleSimulator sim(p, ControllerGains{}, VehicleMode::dynamic, startAt({0, 0, 2}));
  ReferenceSample ref;
  ref.position = Eigen::Vector3d(0, 0, 12);  // 10 m above: full thrust
  sim.step(ref, 0.0);
  EXPECT_EQ(sim.last_input().thrust, p.max_thrust);
  EXPECT_EQ(sim.body().applied.thrust, p.max_thrust);
  EXPECT_GT(sim.state().acceleration.z(), 0.9 * p.gravity);
}

TEST(VehicleSimulator, RejectsBadInitialStateAndParams) {
  VehicleState bad = startAt({0, 0, 0});
  bad.rotation(0, 1) = 0.5;
  try {
    VehicleSimulator sim(QuadrotorParams{}, ControllerGains{}, VehicleMode::dynamic, bad);
    FAIL() << "non-orthonormal rotation accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "initial_state.rotation");
  }
  VehicleState nan_start = startAt({0, std::numeric_limits<double>::quiet_NaN(), 0});
  EXPECT_THROW(
      VehicleSimulator(QuadrotorParams{}, ControllerGains{}, VehicleMode::kinematic, nan_start),
      InputError);
  QuadrotorParams coarse;
  coarse.physics_step = 0.5;
  EXPECT_THROW(
      VehicleSimulator(coarse, ControllerGains{}, VehicleMode::dynamic, startAt({0, 0, 0})),
      InputError);
}

}  // namespace
}  // namespace peacock::env
