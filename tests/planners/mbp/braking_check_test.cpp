#include "planners/mbp/braking_check.hpp"

#include <gtest/gtest.h>

#include "tests/planners/mbp/mbp_test_world.hpp"

namespace peacock::planners {
namespace {

TEST(BrakingCheck, RejectsABrakingPathThatMeetsUnknownOrOccupiedSpace) {
  const testing::MbpHall open(-1.0, 12.0);  // known free up to x = 12, unknown beyond
  const testing::MbpHall walled(12.0);      // a wall at x = 12
  for (const testing::MbpHall* hall : {&open, &walled}) {
    LocalCells cells;
    cells.reset(hall->map, hall->context.map_bounds, 0.5);
    const VehicleCheck check(hall->context.flight_volume, hall->context.map_bounds, 0.7, 0.25, 0.5);
    PrimitiveState s;
    s.position = Eigen::Vector3d(8.0, 4.25, 2.25);
    s.velocity = Eigen::Vector3d(2.5, 0, 0);  // stops 1.5625 m on at 2 m/s^2: x = 9.56
    std::uint64_t checks = 0;
    EXPECT_TRUE(brakingSafe(cells, check, s, 2.0, 0.05, &checks));
    EXPECT_EQ(checks, 25u);  // 1.25 s in 0.05 s steps
    s.position.x() = 10.5;   // stops at 12.06: into the unknown (or the wall's sphere)
    EXPECT_FALSE(brakingSafe(cells, check, s, 2.0, 0.05));
    EXPECT_TRUE(brakingSafe(cells, check, s, 8.0, 0.05));  // harder braking stops at 10.9
  }
}

}  // namespace
}  // namespace peacock::planners
