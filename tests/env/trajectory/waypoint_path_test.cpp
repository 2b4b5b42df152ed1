#include "env/trajectory/waypoint_path.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "env/core/input_error.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::env {
namespace {

std::filesystem::path writeCsv(const std::string& text) {
  const auto path = testing::uniqueTempPath("peacock_waypoints", ".csv");
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& text) {
  const auto path = writeCsv(text);
  try {
    env::loadWaypoints(path);
  } catch (const env::InputError& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "";
}

TEST(Waypoints, ReadsPointsSkippingHeaderCommentsAndBlanks) {
  const auto path = writeCsv("# comment\nx,y,z\n1, 2, 3\n\n4,5,6\n");
  const auto points = env::loadWaypoints(path);
  std::filesystem::remove(path);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(points[1], Eigen::Vector3d(4, 5, 6));
}

TEST(Waypoints, BadLinesNameTheLine) {
  EXPECT_NE(errorOf("1,2,3\n4,five,6\n").find(":2: field 'waypoint': expected a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf("1,2,3\n4,5\n").find(":2: field 'waypoint': expected three"),
            std::string::npos);
  EXPECT_NE(errorOf("1,2,3\n").find("at least two"), std::string::npos);
  EXPECT_NE(errorOf("1,2,3\n1,2,3\n").find("coincide"), std::string::npos);
  EXPECT_NE(errorOf("1,2,3\n4,5,6x\n").find(":2:"), std::string::npos);
  EXPECT_THROW(env::loadWaypoints("/nonexistent/w.csv"), env::InputError);
}

// Issue 14: /dev/zero was read for 2.2 GB, a folder was "expected at least two waypoints",
// 1e-320 was "not a finite number" and 1e300 reached the solver.
TEST(Waypoints, OnlyBoundedRegularFilesOfBoundedNumbersAreRead) {
  try {
    env::loadWaypoints("/dev/zero");
    ADD_FAILURE() << "read /dev/zero";
  } catch (const env::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  try {
    env::loadWaypoints(std::filesystem::temp_directory_path());
    ADD_FAILURE() << "read a folder";
  } catch (const env::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  EXPECT_EQ(errorOf("0,0,1e-320\n1,0,0\n"), "");
  EXPECT_NE(errorOf("0,0,0\n1e300,0,0\n").find(":2: field 'waypoint': expected coordinates"),
            std::string::npos);
  const auto big = writeCsv("");
  std::filesystem::resize_file(big, (16u << 20) + 1);
  try {
    env::loadWaypoints(big);
    ADD_FAILURE() << "read a 16 MiB + 1 file";
  } catch (const env::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 16 MiB"), std::string::npos) << e.what();
  }
  std::filesystem::remove(big);
}

TEST(WaypointTrajectory, PassesThroughWaypointsContinuously) {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 2}, {10, 0, 2}, {10, 10, 2}};
  const env::Trajectory path = env::waypointTrajectory(points, 2.0);
  ASSERT_EQ(path.segments().size(), 2u);
  EXPECT_LT((path.sample(0.0).position - points[0]).norm(), 1e-9);
  EXPECT_LT(path.sample(0.0).velocity.norm(), 1e-9);
  const double t1 = path.segments()[0].duration;
  EXPECT_LT((path.sample(t1).position - points[1]).norm(), 1e-9);
  // At the corner it moves at the cruise speed along the bisector.
  EXPECT_NEAR(path.sample(t1).velocity.norm(), 2.0, 1e-9);
  EXPECT_NEAR(path.sample(t1).velocity.normalized().dot(Eigen::Vector3d(1, 1, 0).normalized()), 1.0,
              1e-9);
  EXPECT_LT((path.sample(path.duration()).position - points[2]).norm(), 1e-9);
  EXPECT_LT(path.sample(path.duration()).velocity.norm(), 1e-9);
  // Velocity is continuous across the joint.
  EXPECT_LT((path.sample(t1 - 1e-7).velocity - path.sample(t1 + 1e-7).velocity).norm(), 1e-4);
}

}  // namespace
}  // namespace peacock::env
