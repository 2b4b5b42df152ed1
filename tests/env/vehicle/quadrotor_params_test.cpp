#include "env/vehicle/quadrotor_params.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace peacock::env {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The InputError validate() throws, or nullopt-like empty field if none.
std::string thrownField(const QuadrotorParams& params, const ControllerGains& gains) {
  try {
    validate(params, gains, "vehicle.yaml");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "vehicle.yaml");
    return e.field();
  }
  return "";
}

TEST(QuadrotorParams, DefaultsAreValidIrisClassValues) {
  const QuadrotorParams p;
  const ControllerGains g;
  EXPECT_TRUE(problems(p, g).empty());
  EXPECT_NO_THROW(validate(p, g));
  EXPECT_EQ(p.mass, 1.5);
  EXPECT_EQ(p.inertia, Eigen::Vector3d(0.029125, 0.029125, 0.055225));
  EXPECT_DOUBLE_EQ(p.max_thrust / (p.mass * p.gravity), 2.0);
  EXPECT_EQ(p.physics_step, 0.002);
  EXPECT_EQ(p.gravity, 9.81);
  EXPECT_EQ(p.motor_time_constant, 0.0);
}

TEST(QuadrotorParams, DefaultGainsPlaceThePolesAsDocumented) {
  const QuadrotorParams p;
  const ControllerGains g;
  // Position: kx/m = omega^2 = 9, kv/m = 2 zeta omega = 5.4.
  EXPECT_NEAR(g.kx.x() / p.mass, 9.0, 1e-12);
  EXPECT_NEAR(g.kv.x() / p.mass, 2 * 0.9 * 3.0, 1e-12);
  // Attitude: kR/J = omega^2 (16^2 roll/pitch, 6^2 yaw), kOmega/J = 2 zeta omega.
  EXPECT_NEAR(g.kR.x() / p.inertia.x(), 256.0, 1e-9);
  EXPECT_NEAR(g.kR.z() / p.inertia.z(), 36.0, 1e-9);
  EXPECT_NEAR(g.kOmega.x() / p.inertia.x(), 2 * 0.9 * 16.0, 1e-9);
  EXPECT_NEAR(g.kOmega.z() / p.inertia.z(), 2 * 0.9 * 6.0, 1e-9);
  // All loops underdamped: the fastest pole is the roll/pitch natural frequency.
  EXPECT_NEAR(fastestClosedLoopPole(p, g), 16.0, 1e-9);
}

TEST(QuadrotorParams, EveryFieldRejectsNonFiniteAndNegativeValues) {
  using Edit = std::function<void(QuadrotorParams&, ControllerGains&, double)>;
  struct Case {
    std::string field;
    Edit edit;
    bool zero_allowed;
  };
  const std::vector<Case> cases = {
      {"quadrotor.mass", [](auto& p, auto&, double v) { p.mass = v; }, false},
      {"quadrotor.inertia.x", [](auto& p, auto&, double v) { p.inertia.x() = v; }, false},
      {"quadrotor.inertia.y", [](auto& p, auto&, double v) { p.inertia.y() = v; }, false},
      {"quadrotor.inertia.z", [](auto& p, auto&, double v) { p.inertia.z() = v; }, false},
      {"quadrotor.gravity", [](auto& p, auto&, double v) { p.gravity = v; }, true},
      {"quadrotor.min_thrust", [](auto& p, auto&, double v) { p.min_thrust = v; }, true},
      {"quadrotor.max_thrust", [](auto& p, auto&, double v) { p.max_thrust = v; }, false},
      {"quadrotor.max_torque.x", [](auto& p, auto&, double v) { p.max_torque.x() = v; }, false},
      {"quadrotor.max_torque.z", [](auto& p, auto&, double v) { p.max_torque.z() = v; }, false},
      {"quadrotor.motor_time_constant", [](auto& p, auto&, double v) { p.motor_time_constant = v; },
       true},
      {"quadrotor.physics_step", [](auto& p, auto&, double v) { p.physics_step = v; }, false},
      {"controller.kx.x", [](auto&, auto& g, double v) { g.kx.x() = v; }, true},
      {"controller.kv.y", [](auto&, auto& g, double v) { g.kv.y() = v; }, true},
      {"controller.kR.z", [](auto&, auto& g, double v) { g.kR.z() = v; }, true},
      {"controller.kOmega.x", [](auto&, auto& g, double v) { g.kOmega.x() = v; }, true},
  };
  for (const Case& c : cases) {
    for (double bad : {kNaN, kInf, -kInf, -1.0}) {
      QuadrotorParams p;
      ControllerGains g;
      c.edit(p, g, bad);
      EXPECT_EQ(thrownField(p, g), c.field) << c.field << " = " << bad;
    }
    QuadrotorParams p;
    ControllerGains g;
    c.edit(p, g, 0.0);
    if (c.zero_allowed) {
      EXPECT_EQ(thrownField(p, g), "") << c.field << " = 0 should be accepted";
    } else {
      EXPECT_EQ(thrownField(p, g), c.field) << c.field << " = 0 should be rejected";
    }
  }
}

TEST(QuadrotorParams, ReportsEveryProblemNotJustTheFirst) {
  QuadrotorParams p;
  p.mass = -1.0;
  p.physics_step = kNaN;
  ControllerGains g;
  g.kv.z() = -2.0;
  const std::vector<InputError> found = problems(p, g);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].field(), "quadrotor.mass");
  EXPECT_EQ(found[1].field(), "quadrotor.physics_step");
  EXPECT_EQ(found[2].field(), "controller.kv.z");
}

TEST(QuadrotorParams, RejectsInconsistentThrustLimits) {
  QuadrotorParams p;
  p.min_thrust = 20.0;
  p.max_thrust = 10.0;
  EXPECT_EQ(thrownField(p, ControllerGains{}), "quadrotor.min_thrust");
  QuadrotorParams weak;
  weak.max_thrust = weak.mass * weak.gravity;  // cannot climb
  EXPECT_EQ(thrownField(weak, ControllerGains{}), "quadrotor.max_thrust");
}

TEST(QuadrotorParams, RejectsStepTooLargeForRk4WithTheseGains) {
  // Fastest pole 16 1/s: the limit is 2.78 / 16 = 0.17375 s.
  QuadrotorParams p;
  p.physics_step = 0.17;
  EXPECT_EQ(thrownField(p, ControllerGains{}), "");
  p.physics_step = 0.18;
  try {
    validate(p, ControllerGains{});
    FAIL() << "unstable step accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "quadrotor.physics_step");
    EXPECT_NE(std::string(e.what()).find("RK4 stability"), std::string::npos) << e.what();
  }
}

TEST(QuadrotorParams, StiffGainsOrFastMotorsShrinkTheStableStep) {
  // Overdamped roll: J s^2 + kOmega s + kR with kOmega = 10 has a pole near -kOmega/J = 343.
  const QuadrotorParams p;
  ControllerGains stiff;
  stiff.kOmega.x() = 10.0;
  const double J = p.inertia.x();
  const double expected = (10.0 + std::sqrt(100.0 - 4 * J * stiff.kR.x())) / (2 * J);
  EXPECT_NEAR(fastestClosedLoopPole(p, stiff), expected, 1e-9);
  QuadrotorParams coarse;
  coarse.physics_step = 0.01;  // 3.4 > 2.78
  EXPECT_EQ(thrownField(coarse, stiff), "quadrotor.physics_step");
  EXPECT_EQ(thrownField(p, stiff), "");  // 0.002 s: 0.69, fine

  QuadrotorParams fast_motor;
  fast_motor.motor_time_constant = 0.0005;  // pole 2000 1/s, 4.0 at 2 ms
  EXPECT_NEAR(fastestClosedLoopPole(fast_motor, ControllerGains{}), 2000.0, 1e-9);
  EXPECT_EQ(thrownField(fast_motor, ControllerGains{}), "quadrotor.physics_step");
  fast_motor.motor_time_constant = 0.02;  // typical motor, 0.1 at 2 ms
  EXPECT_EQ(thrownField(fast_motor, ControllerGains{}), "");
}

// Issue 14: 1e-9 s was accepted and an episode never finished.
TEST(QuadrotorParams, PhysicsStepBelowTheLowerBoundIsRefused) {
  QuadrotorParams tiny;
  tiny.physics_step = 1e-9;
  EXPECT_EQ(thrownField(tiny, ControllerGains{}), "quadrotor.physics_step");
  QuadrotorParams small;
  small.physics_step = 1e-5;
  EXPECT_EQ(thrownField(small, ControllerGains{}), "");
}

TEST(QuadrotorParams, FastestPoleFieldNamesTheGainBehindThePole) {
  const QuadrotorParams params;
  ControllerGains stiff;
  stiff.kx.setConstant(1e9);
  EXPECT_EQ(fastestPoleField(params, stiff), "controller.kx");
  ControllerGains damped;
  damped.kv.setConstant(1e6);
  EXPECT_EQ(fastestPoleField(params, damped), "controller.kv");
  ControllerGains attitude;
  attitude.kR.setConstant(1e9);
  EXPECT_EQ(fastestPoleField(params, attitude), "controller.kR");
  QuadrotorParams fast_motor;
  fast_motor.motor_time_constant = 1e-6;
  EXPECT_EQ(fastestPoleField(fast_motor, ControllerGains{}), "quadrotor.motor_time_constant");
}

}  // namespace
}  // namespace peacock::env
