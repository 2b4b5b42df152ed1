#include "env/sensor_params/depth_camera_params.hpp"

#include <Eigen/LU>  // determinant of the mount rotation
#include <cmath>
#include <string>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"

namespace peacock::env {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& expected, double got) {
  throw InputError("", 0, "camera." + field,
                   "expected " + expected + ", got " + env::numberText(got));
}

void requireFov(double deg, const char* field) {
  if (!std::isfinite(deg) || deg <= 0.0 || deg >= 180.0)
    fail(field, "an angle in (0, 180) deg", deg);
}

}  // namespace

void DepthCameraParams::validate() const {
  if (width <= 0) fail("width", "a pixel count > 0", width);
  if (height <= 0) fail("height", "a pixel count > 0", height);
  const std::string side_limit = env::numberText(limits::kMaxCameraSide);
  if (width > limits::kMaxCameraSide) fail("width", "at most " + side_limit + " pixels", width);
  if (height > limits::kMaxCameraSide) fail("height", "at most " + side_limit + " pixels", height);
  requireFov(hfov_deg, "hfov_deg");
  requireFov(vfov_deg, "vfov_deg");
  if (!std::isfinite(min_range) || min_range < 0.0) fail("min_range", "a range >= 0 m", min_range);
  if (!std::isfinite(max_range) || max_range <= 0.0) fail("max_range", "a range > 0 m", max_range);
  if (min_range >= max_range) fail("min_range", "less than max_range", min_range);
  if (!std::isfinite(rate_hz) || rate_hz < limits::kMinSensorRate)
    fail("rate_hz", "a rate >= 0.1 Hz", rate_hz);
  if (rate_hz > limits::kMaxCameraRate) fail("rate_hz", "at most 1000 Hz", rate_hz);
  if (pixel_stride < 1 || pixel_stride > std::min(width, height)) {
    fail("pixel_stride", "a stride in 1..min(width, height)", pixel_stride);
  }
  // Ray-casting cost: rays per frame times frames per second.
  const double rays_per_second = static_cast<double>(imageWidth()) * imageHeight() * rate_hz;
  if (rays_per_second > limits::kMaxRaysPerSecond) {
    throw InputError("", 0, "camera.width",
                     "expected at most 2e7 rays per second ((width / pixel_stride) x (height / "
                     "pixel_stride) x rate_hz), got " +
                         env::numberText(rays_per_second) +
                         "; lower the resolution or the rate, or raise pixel_stride");
  }
  if (!std::isfinite(noise_stddev) || noise_stddev < 0.0) {
    fail("noise_stddev", "a standard deviation >= 0 m", noise_stddev);
  }
  if (!std::isfinite(free_ray_margin) || free_ray_margin <= 0.0) {
    fail("free_ray_margin", "a margin > 0 m", free_ray_margin);
  }
  if (!mount_translation.allFinite()) {
    throw InputError("", 0, "camera.mount_translation", "expected a finite offset");
  }
  // The camera sits on the vehicle: an offset past this puts it (and every ray origin) far
  // from the body, outside the map and Embree's precision.
  if (mount_translation.norm() > limits::kMaxMountOffset) {
    throw InputError("", 0, "camera.mount_translation",
                     "expected an offset of at most 10 m from the body centre, got " +
                         env::numberText(mount_translation.norm()) + " m");
  }
  const bool orthonormal =
      mount_rotation.allFinite() &&
      (mount_rotation.transpose() * mount_rotation - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
      mount_rotation.determinant() > 0.0;
  if (!orthonormal) {
    throw InputError("", 0, "camera.mount_rotation", "expected a proper rotation matrix");
  }
}

}  // namespace peacock::env
