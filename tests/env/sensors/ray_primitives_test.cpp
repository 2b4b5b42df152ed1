#include "env/sensors/ray_primitives.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace peacock::env {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Eigen::Vector3d kOrigin = Eigen::Vector3d::Zero();
const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();

TEST(RayPrimitives, BoxSlabsNearFaceFarFaceAndInside) {
  const RayBox box{Eigen::Matrix3d::Identity(), {10, 0, 0}, {1, 2, 3}};
  EXPECT_EQ(intersect(box, kOrigin, kX, 0.0, kInf), 9.0);
  EXPECT_EQ(intersect(box, kOrigin, 2.0 * kX, 0.0, kInf), 4.5);  // in units of |direction|
  EXPECT_EQ(intersect(box, kOrigin, kX, 9.5, kInf), 11.0);       // t_near past the near face
  EXPECT_TRUE(std::isnan(intersect(box, kOrigin, kX, 0.0, 8.9)));
  EXPECT_TRUE(std::isnan(intersect(box, kOrigin, -kX, 0.0, kInf)));
  // Parallel to a slab and outside it: no hit; on its boundary: a grazing hit.
  EXPECT_TRUE(std::isnan(intersect(box, {0, 2.5, 0}, kX, 0.0, kInf)));
  EXPECT_EQ(intersect(box, {0, 2.0, 0}, kX, 0.0, kInf), 9.0);
  // From inside, the way out.
  EXPECT_EQ(intersect(box, {10, 0, 0}, Eigen::Vector3d::UnitZ(), 0.0, kInf), 3.0);
}

TEST(RayPrimitives, RotatedBoxAndItsBounds) {
  const Eigen::Matrix3d yaw45 =
      Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const RayBox box{yaw45, {10, 0, 0}, {1, 1, 1}};
  EXPECT_NEAR(intersect(box, kOrigin, kX, 0.0, kInf), 10.0 - std::sqrt(2.0), 1e-12);
  const Eigen::Vector3d half = boundingHalfExtent(box);
  EXPECT_NEAR(half.x(), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(half.y(), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(half.z(), 1.0, 1e-12);
}

TEST(RayPrimitives, CylinderSideCapsAndBounds) {
  const RayCylinder c{Eigen::Matrix3d::Identity(), {5, 0, 0}, 1.0, 1.0};
  EXPECT_EQ(intersect(c, kOrigin, kX, 0.0, kInf), 4.0);
  EXPECT_NEAR(intersect(c, {0, 0.99, 0}, kX, 0.0, kInf), 5.0 - std::sqrt(1.0 - 0.99 * 0.99), 1e-12);
  EXPECT_TRUE(std::isnan(intersect(c, {0, 1.01, 0}, kX, 0.0, kInf)));
  EXPECT_EQ(intersect(c, {5.5, 0, 10}, -Eigen::Vector3d::UnitZ(), 0.0, kInf), 9.0);  // top cap
  EXPECT_TRUE(std::isnan(intersect(c, {0, 0, 1.01}, kX, 0.0, kInf)));
  EXPECT_EQ(boundingHalfExtent(c), Eigen::Vector3d(1, 1, 1));
}

TEST(RayPrimitives, SphereNearAndFarSide) {
  const RaySphere s{{0, 5, 0}, 1.0};
  EXPECT_EQ(intersect(s, kOrigin, Eigen::Vector3d::UnitY(), 0.0, kInf), 4.0);
  EXPECT_EQ(intersect(s, {0, 5, 0}, Eigen::Vector3d::UnitY(), 0.0, kInf), 1.0);  // from inside
  EXPECT_TRUE(std::isnan(intersect(s, kOrigin, kX, 0.0, kInf)));
  EXPECT_TRUE(std::isnan(intersect(s, kOrigin, Eigen::Vector3d::Zero(), 0.0, kInf)));
  EXPECT_EQ(boundingHalfExtent(s), Eigen::Vector3d(1, 1, 1));
}

TEST(RayPrimitives, RectangleWithinItsSidesOnly) {
  const RayRectangle r{Eigen::Matrix3d::Identity(), {0, 0, -1}, {2, 3}};
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  EXPECT_EQ(intersect(r, kOrigin, down, 0.0, kInf), 1.0);
  EXPECT_EQ(intersect(r, {0, 0, -2}, Eigen::Vector3d::UnitZ(), 0.0, kInf), 1.0);  // both sides
  EXPECT_TRUE(std::isnan(intersect(r, {2.1, 0, 0}, down, 0.0, kInf)));
  EXPECT_TRUE(std::isnan(intersect(r, {0, 3.1, 0}, down, 0.0, kInf)));
  EXPECT_TRUE(std::isnan(intersect(r, kOrigin, kX, 0.0, kInf)));  // parallel
  EXPECT_EQ(boundingHalfExtent(r), Eigen::Vector3d(2, 3, 0));
}

// The tests are plain IEEE operations: the same inputs give the same bits every time.
TEST(RayPrimitives, RepeatedCallsGiveTheSameBits) {
  const RayBox box{Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
                   {7.3, -1.1, 0.4},
                   {0.7, 1.9, 0.35}};
  const Eigen::Vector3d d = Eigen::Vector3d(1, -0.13, 0.021).normalized();
  const double first = intersect(box, kOrigin, d, 0.0, kInf);
  ASSERT_FALSE(std::isnan(first));
  for (int i = 0; i < 100; ++i) EXPECT_EQ(intersect(box, kOrigin, d, 0.0, kInf), first);
}

}  // namespace
}  // namespace peacock::env
