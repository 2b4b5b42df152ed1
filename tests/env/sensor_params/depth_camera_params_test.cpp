#include "env/sensor_params/depth_camera_params.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

std::string fieldOf(const DepthCameraParams& p) {
  try {
    p.validate();
  } catch (const InputError& e) {
    return e.field();
  }
  return "<no error>";
}

TEST(DepthCameraParams, RejectsEachBadField) {
  auto with = [](auto change) {
    DepthCameraParams p;
    change(p);
    return fieldOf(p);
  };
  EXPECT_EQ(with([](auto& p) { p.width = 0; }), "camera.width");
  EXPECT_EQ(with([](auto& p) { p.height = -1; }), "camera.height");
  EXPECT_EQ(with([](auto& p) { p.hfov_deg = 180.0; }), "camera.hfov_deg");
  EXPECT_EQ(with([](auto& p) { p.hfov_deg = 0.0; }), "camera.hfov_deg");
  EXPECT_EQ(with([](auto& p) { p.vfov_deg = 200.0; }), "camera.vfov_deg");
  EXPECT_EQ(with([](auto& p) { p.vfov_deg = -5.0; }), "camera.vfov_deg");
  EXPECT_EQ(with([](auto& p) { p.min_range = 15.0; }), "camera.min_range");
  EXPECT_EQ(with([](auto& p) { p.min_range = -0.1; }), "camera.min_range");
  EXPECT_EQ(with([](auto& p) { p.max_range = 0.0; }), "camera.max_range");
  EXPECT_EQ(with([](auto& p) { p.rate_hz = 0.0; }), "camera.rate_hz");
  EXPECT_EQ(with([](auto& p) { p.rate_hz = 1e-300; }), "camera.rate_hz");  // issue 27 item 17
  EXPECT_EQ(with([](auto& p) { p.rate_hz = 0.09; }), "camera.rate_hz");
  EXPECT_EQ(with([](auto& p) { p.rate_hz = 0.1; }), "<no error>");
  EXPECT_EQ(with([](auto& p) { p.pixel_stride = 0; }), "camera.pixel_stride");
  EXPECT_EQ(with([](auto& p) { p.pixel_stride = 481; }), "camera.pixel_stride");
  EXPECT_EQ(with([](auto& p) { p.noise_stddev = -0.01; }), "camera.noise_stddev");
  EXPECT_EQ(with([](auto& p) { p.free_ray_margin = 0.0; }), "camera.free_ray_margin");
  EXPECT_EQ(with([](auto& p) { p.mount_translation.x() = std::nan(""); }),
            "camera.mount_translation");
  EXPECT_EQ(with([](auto& p) { p.mount_rotation(0, 0) = 2.0; }), "camera.mount_rotation");
  EXPECT_EQ(with([](auto& p) { p.mount_rotation = -Eigen::Matrix3d::Identity(); }),
            "camera.mount_rotation");
  EXPECT_EQ(with([](auto& p) { p.pixel_stride = 1; }), "<no error>");
  // Issue 14: resource bounds (a 1e20 m mount aborted inside Embree).
  EXPECT_EQ(with([](auto& p) { p.mount_translation.x() = 1e20; }), "camera.mount_translation");
  EXPECT_EQ(with([](auto& p) { p.mount_translation.z() = 10.5; }), "camera.mount_translation");
  EXPECT_EQ(with([](auto& p) { p.width = 20000; }), "camera.width");
  EXPECT_EQ(with([](auto& p) { p.height = 20000; }), "camera.height");
  EXPECT_EQ(with([](auto& p) { p.rate_hz = 2000.0; }), "camera.rate_hz");
  EXPECT_EQ(with([](auto& p) {
              p.width = p.height = 16000;
              p.pixel_stride = 1;
            }),
            "camera.width");
}

}  // namespace
}  // namespace peacock::env
