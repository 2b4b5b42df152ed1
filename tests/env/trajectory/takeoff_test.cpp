#include "env/trajectory/takeoff.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "env/core/input_error.hpp"
#include "env/vehicle/vehicle_simulator.hpp"

namespace peacock::env {
namespace {

VehicleState ground(double x, double y, double z, double yaw) {
  VehicleState s;
  s.position = Eigen::Vector3d(x, y, z);
  s.yaw = yaw;
  s.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return s;
}

TEST(Takeoff, ClimbIsRestToRestMinimumSnapToTwoMetres) {
  const Takeoff takeoff(ground(3, 4, 0.1, 0.5));
  const Trajectory& t = takeoff.trajectory();
  const double dz = 1.9;
  const double T = 35.0 / 16.0 * dz / 1.0;  // peak speed 1 m/s
  EXPECT_NEAR(takeoff.climb_duration(), T, 1e-12);
  EXPECT_NEAR(t.duration(), T + 5.0, 1e-12);
  EXPECT_EQ(takeoff.hover_point(), Eigen::Vector3d(3, 4, 2));

  const ReferenceSample start = t.sample(0.0);
  EXPECT_EQ(start.position, Eigen::Vector3d(3, 4, 0.1));
  EXPECT_EQ(start.velocity, Eigen::Vector3d::Zero());
  const ReferenceSample top = t.sample(T);
  EXPECT_NEAR((top.position - Eigen::Vector3d(3, 4, 2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(top.velocity.norm(), 0.0, 1e-12);
  EXPECT_NEAR(top.acceleration.norm(), 0.0, 1e-11);
  EXPECT_NEAR(top.jerk.norm(), 0.0, 1e-10);
  // Symmetric profile: half way up at T/2, at the peak speed.
  const ReferenceSample mid = t.sample(T / 2);
  EXPECT_NEAR(mid.position.z(), 0.1 + dz / 2, 1e-12);
  EXPECT_NEAR(mid.velocity.z(), 1.0, 1e-12);
  EXPECT_NEAR(mid.acceleration.z(), 0.0, 1e-12);
  // Purely vertical, yaw held explicitly.
  EXPECT_EQ(mid.position.x(), 3.0);
  EXPECT_TRUE(mid.explicit_yaw);
  EXPECT_EQ(mid.yaw, 0.5);
  EXPECT_EQ(t.sample(T + 2).position, takeoff.hover_point());
}

TEST(Takeoff, SettledOnlyAfterClimbAndWithinTolerances) {
  const Takeoff takeoff(ground(0, 0, 0, 0));
  const double T = takeoff.climb_duration();
  VehicleState at_top = ground(0, 0, 2, 0);
  EXPECT_FALSE(takeoff.settled(T - 0.01, at_top));  // still climbing
  EXPECT_TRUE(takeoff.settled(T, at_top));
  VehicleState off = ground(0, 0.06, 2, 0);  // 6 cm away
  EXPECT_FALSE(takeoff.settled(T + 1, off));
  VehicleState fast = at_top;
  fast.velocity = Eigen::Vector3d(0, 0, 0.15);
  EXPECT_FALSE(takeoff.settled(T + 1, fast));
  // After the fixed settle time it is settled regardless.
  EXPECT_TRUE(takeoff.settled(T + 5.0, off));
}

TEST(Takeoff, AlreadyAtAltitudeOnlyHovers) {
  const Takeoff takeoff(ground(1, 1, 2.0, 0));
  EXPECT_EQ(takeoff.climb_duration(), 0.0);
  ASSERT_EQ(takeoff.trajectory().segments().size(), 1u);
  EXPECT_TRUE(takeoff.settled(0.0, ground(1, 1, 2.0, 0)));
}

TEST(Takeoff, DynamicVehicleSettlesBeforeTheFixedSettleTime) {
  const VehicleState start = ground(0, 0, 0, 1.0);
  const Takeoff takeoff(start);
  VehicleSimulator sim(QuadrotorParams{}, ControllerGains{}, VehicleMode::dynamic, start);
  while (!takeoff.settled(sim.time(), sim.state())) {
    const ReferenceSample ref = takeoff.trajectory().sample(sim.reference_time());
    sim.step(ref, ref.yaw);
    ASSERT_LT(sim.time(), 20.0);
  }
  EXPECT_LT(sim.time(), takeoff.climb_duration() + 1.0);
  EXPECT_LT((sim.state().position - takeoff.hover_point()).norm(), 0.05);
  EXPECT_NEAR(sim.state().yaw, 1.0, 1e-3);
}

TEST(Takeoff, RejectsBadParameters) {
  const VehicleState start = ground(0, 0, 0, 0);
  auto field = [&](TakeoffParams p) {
    try {
      Takeoff t(start, p);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string();
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field(TakeoffParams{nan, 1, 0.05, 0.1, 5}), "takeoff.altitude");
  EXPECT_EQ(field(TakeoffParams{2, 0, 0.05, 0.1, 5}), "takeoff.climb_speed");
  EXPECT_EQ(field(TakeoffParams{2, 1, -0.05, 0.1, 5}), "takeoff.position_tolerance");
  EXPECT_EQ(field(TakeoffParams{2, 1, 0.05, nan, 5}), "takeoff.speed_tolerance");
  EXPECT_EQ(field(TakeoffParams{2, 1, 0.05, 0.1, 0}), "takeoff.max_settle_time");
  EXPECT_EQ(field(TakeoffParams{}), "");
}

}  // namespace
}  // namespace peacock::env
