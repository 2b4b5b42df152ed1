#include "planners/common/vehicle_validity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tests/planners/common/hand_map.hpp"

namespace peacock::planners::common {
namespace {

using testing::handMapParams;
using testing::markFreeBox;
using testing::markOccupied;

PlannerContext context() {
  PlannerContext c;
  c.map_bounds = {Eigen::Vector3d(-5, -5, -5), Eigen::Vector3d(5, 5, 5)};
  c.flight_volume = {{Eigen::Vector3d(-4, -4, -4), Eigen::Vector3d(4, 4, 4)}};
  c.vehicle_radius = 0.35;
  c.map_resolution = 0.5;
  return c;
}

// Free cube [-3, 3]^3 with one occupied cell whose centre is (1.25, 0.25, 0.25).
env::OccupancyMap cubeMap() {
  env::OccupancyMap map(handMapParams());
  markFreeBox(map, Eigen::Vector3d::Constant(-3.0), Eigen::Vector3d::Constant(3.0));
  markOccupied(map, {1.25, 0.25, 0.25});
  return map;
}

// Independent check: every cell within a generous window, exact box-sphere distance.
bool bruteForceFree(const env::OccupancyMap& map, const Eigen::Vector3d& p, double r,
                    bool unknown_blocks) {
  const double res = 0.5;
  for (double x = std::floor(p.x() / res - 4) * res; x < p.x() + 2.0; x += res) {
    for (double y = std::floor(p.y() / res - 4) * res; y < p.y() + 2.0; y += res) {
      for (double z = std::floor(p.z() / res - 4) * res; z < p.z() + 2.0; z += res) {
        const Eigen::Vector3d lo(x, y, z);
        const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(res);
        if ((p - p.cwiseMax(lo).cwiseMin(hi)).norm() > r) continue;
        const env::CellState s = map.state(lo + Eigen::Vector3d::Constant(res / 2), 16);
        if (s == env::CellState::occupied) return false;
        if (s == env::CellState::unknown && unknown_blocks) return false;
      }
    }
  }
  return true;
}

TEST(VehicleValidity, FreeSpaceIsValidAndAnOccupiedCellInTheSphereIsNot) {
  const env::OccupancyMap map = cubeMap();
  const VehicleValidity validity(context(), {});
  EXPECT_TRUE(validity.positionValid(map, {-1.0, 0.0, 0.0}));
  // Sphere radius 0.45: the occupied cell's face is at x = 1.0.
  EXPECT_FALSE(validity.positionValid(map, {0.6, 0.25, 0.25}));
  EXPECT_TRUE(validity.positionValid(map, {0.5, 0.25, 0.25}));
  EXPECT_GT(validity.lookups(), 0u);
}

TEST(VehicleValidity, UnknownBlocksOnlyWhenAsked) {
  const env::OccupancyMap map = cubeMap();
  const PlannerContext c = context();
  // 3.2: the sphere reaches into the unknown cells beyond the free cube's face at 3.0.
  const Eigen::Vector3d near_unknown(2.8, 0.0, 0.0);
  EXPECT_FALSE(VehicleValidity(c, {}).positionValid(map, near_unknown));
  ValidityParams optimistic;
  optimistic.unknown_is_blocked = false;
  EXPECT_TRUE(VehicleValidity(c, optimistic).positionValid(map, near_unknown));
}

TEST(VehicleValidity, UnknownCellsAroundTheVehicleCanBeTreatedAsFree) {
  env::OccupancyMap map = cubeMap();
  const Eigen::Vector3d at_face(2.8, 0.0, 0.0);  // its sphere reaches unknown cells past x = 3
  VehicleValidity validity(context(), {});
  EXPECT_FALSE(validity.positionValid(map, at_face));
  validity.treatAsFreeAround(at_face);
  EXPECT_TRUE(validity.positionValid(map, at_face));
  EXPECT_TRUE(validity.positionValid(map, {2.7, 0.1, 0.0}));   // touches only those cells
  EXPECT_FALSE(validity.positionValid(map, {2.8, 0.0, 0.6}));  // touches other unknown cells
  EXPECT_FALSE(validity.positionValid(map, {3.4, 0.0, 0.0}));
  validity.treatAsFreeAround({0.8, 0.25, 0.25});  // occupied cells still block
  EXPECT_FALSE(validity.positionValid(map, {0.8, 0.25, 0.25}));
  validity.clearTreatAsFree();
  EXPECT_FALSE(validity.positionValid(map, at_face));
}

TEST(VehicleValidity, FlightVolumeAndMapBoundsLimit) {
  env::OccupancyMap map(handMapParams());
  PlannerContext c = context();
  ValidityParams optimistic;
  optimistic.unknown_is_blocked = false;
  EXPECT_TRUE(VehicleValidity(c, optimistic).positionValid(map, {3.9, 0.0, 0.0}));
  EXPECT_FALSE(VehicleValidity(c, optimistic).positionValid(map, {4.1, 0.0, 0.0}));
  c.flight_volume.clear();  // no limit but the map bounds
  EXPECT_TRUE(VehicleValidity(c, optimistic).positionValid(map, {4.1, 0.0, 0.0}));
  EXPECT_FALSE(VehicleValidity(c, optimistic).positionValid(map, {5.1, 0.0, 0.0}));
}

TEST(VehicleValidity, AgreesWithABruteForceSphereTest) {
  const env::OccupancyMap map = cubeMap();
  const VehicleValidity validity(context(), {});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.4, 3.4);
  int invalid = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(u(rng) * 0.5 + 0.8, u(rng) * 0.3, u(rng));
    const bool expected = bruteForceFree(map, p, 0.45, true);
    ASSERT_EQ(validity.positionValid(map, p), expected) << p.transpose();
    invalid += expected ? 0 : 1;
  }
  EXPECT_GT(invalid, 100);  // both outcomes are exercised
  EXPECT_LT(invalid, 1900);
}

TEST(VehicleValidity, MotionThroughAnObstacleIsInvalidAndItsValidFractionStopsShort) {
  const env::OccupancyMap map = cubeMap();
  const VehicleValidity validity(context(), {});
  const Eigen::Vector3d a(-1.0, 0.25, 0.25);
  const Eigen::Vector3d b(2.5, 0.25, 0.25);
  EXPECT_FALSE(validity.motionValid(map, a, b));
  const double s = validity.validFraction(map, a, b);
  const Eigen::Vector3d last = a + s * (b - a);
  EXPECT_TRUE(validity.positionValid(map, last));
  EXPECT_LE(last.x(), 0.55 + 1e-9);  // sphere face 0.45 from the cell face at 1.0
  EXPECT_GE(last.x(), 0.55 - validity.motionStep() - 1e-9);
  // A motion beside the obstacle is valid, and a motion from an invalid start has fraction 0.
  EXPECT_TRUE(validity.motionValid(map, {-1.0, -1.0, 0.25}, {2.5, -1.0, 0.25}));
  EXPECT_EQ(validity.validFraction(map, {1.25, 0.25, 0.25}, a), 0.0);
  EXPECT_DOUBLE_EQ(validity.motionStep(), 0.25);
}

TEST(VehicleValidity, BlockingCellsCountsWhatTheSphereTouches) {
  const env::OccupancyMap map = cubeMap();
  const VehicleValidity validity(context(), {});  // radius 0.45
  EXPECT_EQ(validity.blockingCells(map, {0.0, 0.25, 0.25}), 0u);
  // 0.3 m from the occupied cell's face (x = 1.0): it touches that cell only.
  EXPECT_EQ(validity.blockingCells(map, {0.7, 0.25, 0.25}), 1u);
  EXPECT_FALSE(validity.positionValid(map, {0.7, 0.25, 0.25}));
  // Near the free cube's corner, unknown cells outside it block too.
  EXPECT_GT(validity.blockingCells(map, {2.8, 2.8, 2.8}), 1u);
  EXPECT_EQ(validity.blockingCells(map, {4.5, 0.0, 0.0}), std::numeric_limits<std::size_t>::max());
}

TEST(VehicleValidity, RejectsBadParameters) {
  ValidityParams p;
  p.clearance = -0.1;
  EXPECT_THROW(VehicleValidity(context(), p), std::invalid_argument);
  p = {};
  p.motion_step = std::nan("");
  EXPECT_THROW(VehicleValidity(context(), p), std::invalid_argument);
}

}  // namespace
}  // namespace peacock::planners::common
