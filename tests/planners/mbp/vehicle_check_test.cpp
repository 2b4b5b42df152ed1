#include "planners/mbp/vehicle_check.hpp"

#include <gtest/gtest.h>

#include "tests/planners/common/hand_map.hpp"

namespace peacock::planners {
namespace {

TEST(VehicleCheck, OccupiedWithinTheSphereUnknownWithinTheSmallerOneAndTheBoxes) {
  env::OccupancyMap map(common::testing::handMapParams());
  common::testing::markFreeBox(map, {0, 0, 0}, {6, 6, 4});
  common::testing::markOccupied(map, {3.25, 3.25, 2.25});
  const env::Aabb bounds{Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(20, 20, 5)};
  LocalCells cells;
  cells.reset(map, bounds, 0.5);
  const VehicleCheck check({{Eigen::Vector3d(-5, -5, 1), Eigen::Vector3d(20, 20, 4)}}, bounds, 0.7,
                           0.25, 0.5);
  EXPECT_EQ(check.check(cells, {1.25, 1.25, 2.25}), Footprint::free);
  EXPECT_EQ(check.check(cells, {2.5, 3.25, 2.25}), Footprint::occupied);  // 0.5 m to the cell
  EXPECT_EQ(check.check(cells, {2.25, 3.25, 2.25}), Footprint::free);     // 0.75 m away
  // The known box ends at x = 6 (cell centres up to 5.75): unknown cells 0.2 m away block,
  // 0.3 m away do not (unknown_radius 0.25).
  EXPECT_EQ(check.check(cells, {5.8, 1.25, 2.25}), Footprint::unknown);
  EXPECT_EQ(check.check(cells, {5.7, 1.25, 2.25}), Footprint::free);
  EXPECT_EQ(check.check(cells, {1.25, 1.25, 0.75}), Footprint::outside);  // below the volume
  VehicleCheck boxed = check;
  boxed.setLocalBox({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 2, 4)});
  EXPECT_EQ(boxed.check(cells, {2.25, 1.25, 2.25}), Footprint::outside);
  boxed.clearLocalBox();  // what a global path is checked with
  EXPECT_EQ(boxed.check(cells, {2.25, 1.25, 2.25}), Footprint::free);
  EXPECT_EQ(boxed.check(cells, {1.25, 1.25, 0.75}), Footprint::outside);  // the volume stays
  // The vehicle's own position: unknown cells around it are free.
  boxed = check;
  boxed.setFreeCentre({5.8, 1.25, 2.25});
  EXPECT_EQ(boxed.check(cells, {5.8, 1.25, 2.25}), Footprint::free);
}

}  // namespace
}  // namespace peacock::planners
