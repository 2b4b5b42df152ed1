#include "env/sensor_params/lidar_params.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"

namespace peacock::env {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

[[noreturn]] void fail(const std::string& field, const std::string& expected, double got) {
  throw InputError("", 0, "lidar." + field,
                   "expected " + expected + ", got " + env::numberText(got));
}

}  // namespace

void LidarParams::validate() const {
  if (beams < 1) fail("beams", "a beam count >= 1", beams);
  for (const auto& [field, deg] : {std::pair{"min_elevation_deg", min_elevation_deg},
                                   std::pair{"max_elevation_deg", max_elevation_deg}}) {
    if (!std::isfinite(deg) || deg < -90.0 || deg > 90.0)
      fail(field, "an angle in [-90, 90] deg", deg);
  }
  if (min_elevation_deg > max_elevation_deg)
    fail("min_elevation_deg", "at most max_elevation_deg", min_elevation_deg);
  if (beams == 1 && min_elevation_deg != max_elevation_deg)
    fail("max_elevation_deg", "equal to min_elevation_deg with a single beam", max_elevation_deg);
  if (beams > 1 && min_elevation_deg == max_elevation_deg)
    fail("max_elevation_deg", "greater than min_elevation_deg with several beams",
         max_elevation_deg);
  if (!std::isfinite(azimuth_step_deg) || azimuth_step_deg <= 0.0 || azimuth_step_deg > 360.0)
    fail("azimuth_step_deg", "an angle in (0, 360] deg", azimuth_step_deg);
  if (!std::isfinite(min_range) || min_range < 0.0) fail("min_range", "a range >= 0 m", min_range);
  if (!std::isfinite(max_range) || max_range <= 0.0) fail("max_range", "a range > 0 m", max_range);
  if (min_range >= max_range) fail("min_range", "less than max_range", min_range);
  if (!std::isfinite(rate_hz) || rate_hz < limits::kMinSensorRate)
    fail("rate_hz", "a rate >= 0.1 Hz", rate_hz);
  if (!std::isfinite(free_ray_margin) || free_ray_margin <= 0.0)
    fail("free_ray_margin", "a margin > 0 m", free_ray_margin);
  if (!mount_translation.allFinite())
    throw InputError("", 0, "lidar.mount_translation", "expected a finite offset");
  // The same bounds as the depth camera's (env/core/resource_limits.hpp): casting cost, and a mount
  // on the body.
  if (rate_hz > limits::kMaxCameraRate) fail("rate_hz", "at most 1000 Hz", rate_hz);
  if (beams > limits::kMaxCameraSide) fail("beams", "at most 16384 beams", beams);
  const double rays_per_second = static_cast<double>(beams) * columns() * rate_hz;
  if (rays_per_second > limits::kMaxRaysPerSecond) {
    throw InputError("", 0, "lidar.azimuth_step_deg",
                     "expected at most 2e7 rays per second (beams x 360 / azimuth_step_deg x "
                     "rate_hz), got " +
                         env::numberText(rays_per_second));
  }
  if (mount_translation.norm() > limits::kMaxMountOffset) {
    throw InputError("", 0, "lidar.mount_translation",
                     "expected an offset of at most 10 m from the body centre, got " +
                         env::numberText(mount_translation.norm()) + " m");
  }
}

int LidarParams::columns() const {
  return std::max(1, static_cast<int>(std::lround(360.0 / azimuth_step_deg)));
}

double LidarParams::beamElevation(int beam) const {
  if (beams == 1) return min_elevation_deg * kDegToRad;
  const double step = (max_elevation_deg - min_elevation_deg) / (beams - 1);
  return (min_elevation_deg + step * beam) * kDegToRad;
}

double LidarParams::columnAzimuth(int column) const {
  // The rounded column count spans exactly 360 deg, so the step may differ from the setting
  // by a rounding remainder (never by more than half a step over the whole turn).
  return 2.0 * std::numbers::pi * column / columns();
}

}  // namespace peacock::env
