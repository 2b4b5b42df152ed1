#include "env/sensor_params/lidar_params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

// The field validate() names for the default parameters changed by mutate ("" if none).
template <typename Mutate>
std::string fieldOf(Mutate mutate) {
  LidarParams p;
  mutate(p);
  try {
    p.validate();
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

TEST(LidarParams, RejectsEachBadField) {
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.beams = 0; }), "lidar.beams");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.min_elevation_deg = -91; }), "lidar.min_elevation_deg");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.min_elevation_deg = 20; }), "lidar.min_elevation_deg");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.beams = 1; }), "lidar.max_elevation_deg");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.azimuth_step_deg = 0; }), "lidar.azimuth_step_deg");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.max_range = 0; }), "lidar.max_range");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.max_range = -1; }), "lidar.max_range");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.min_range = 30; }), "lidar.min_range");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.rate_hz = 0; }), "lidar.rate_hz");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.rate_hz = 1e-300; }), "lidar.rate_hz");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.free_ray_margin = 0; }), "lidar.free_ray_margin");
  EXPECT_EQ(fieldOf([](LidarParams&) {}), "");
}

TEST(LidarParams, CastingCostAndTheMountAreBounded) {
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.beams = 2147483647; }), "lidar.beams");
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.rate_hz = 1e9; }), "lidar.rate_hz");
  // 16 beams x 3.6e6 columns x 10 Hz.
  EXPECT_EQ(fieldOf([](LidarParams& p) { p.azimuth_step_deg = 1e-4; }), "lidar.azimuth_step_deg");
  EXPECT_EQ(fieldOf([](LidarParams& p) {
              p.mount_translation = {1e20, 0.0, 0.0};
            }),
            "lidar.mount_translation");
}

}  // namespace
}  // namespace peacock::env
