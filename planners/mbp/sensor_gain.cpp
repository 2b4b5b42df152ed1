#include "planners/mbp/sensor_gain.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>

namespace peacock::planners {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

Eigen::Vector3d unitRay(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

// Half-open angle samples lo, lo + step, ... < hi (MBP's for loops); at least lo.
std::vector<double> samples(double lo, double hi, double step) {
  std::vector<double> out;
  for (int i = 0; lo + i * step < hi - 1e-12; ++i) out.push_back(lo + i * step);
  if (out.empty()) out.push_back(lo);  // a zero span (a single-beam LiDAR): its one angle
  return out;
}

}  // namespace

GainRays gainRays(const PlannerContext& context, const MbpParams& params) {
  GainRays rays;
  const double az_step = params.gain_azimuth_step_deg * kDegToRad;
  const double el_step = params.gain_elevation_step_deg * kDegToRad;
  if (context.sensor == env::SensorKind::lidar) {
    const env::LidarParams& l = context.lidar;
    rays.range = params.gain_range > 0.0 ? params.gain_range : l.max_range;
    rays.follows_yaw = false;
    for (const double el :
         samples(l.min_elevation_deg * kDegToRad, l.max_elevation_deg * kDegToRad, el_step)) {
      for (const double az : samples(-std::numbers::pi, std::numbers::pi, az_step))
        rays.directions.push_back(unitRay(az, el));
    }
  } else {
    const env::DepthCameraParams& c = context.camera;
    rays.range = params.gain_range > 0.0 ? params.gain_range : c.max_range;
    rays.follows_yaw = true;
    const double h = 0.5 * c.hfov_deg * kDegToRad;
    const double v = 0.5 * c.vfov_deg * kDegToRad;
    for (const double el : samples(-v, v, el_step)) {
      for (const double az : samples(-h, h, az_step))
        rays.directions.push_back(c.mount_rotation * unitRay(az, el));
    }
  }
  return rays;
}

VertexGain vertexGain(const LocalCells& cells, const Eigen::Vector3d& origin, double yaw,
                      const GainRays& rays, const env::Aabb& bounds, const MbpParams& params) {
  VertexGain g;
  const double res = cells.resolution();
  const Eigen::Matrix3d rot =
      rays.follows_yaw ? Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix()
                       : Eigen::Matrix3d::Identity();
  const Eigen::Vector3i start = cells.cellOf(origin);
  for (const Eigen::Vector3d& body_dir : rays.directions) {
    const Eigen::Vector3d dir = rot * body_dir;
    const Eigen::Vector3i end = cells.cellOf(origin + rays.range * dir);
    // Amanatides-Woo from the origin's cell to (not into) the end point's cell.
    Eigen::Vector3i cell = start;
    Eigen::Vector3i step;
    Eigen::Vector3d t_max, t_delta;
    for (int i = 0; i < 3; ++i) {
      if (dir[i] > 0.0) {
        step[i] = 1;
        t_max[i] = ((cell[i] + 1) * res - origin[i]) / dir[i];
        t_delta[i] = res / dir[i];
      } else if (dir[i] < 0.0) {
        step[i] = -1;
        t_max[i] = (cell[i] * res - origin[i]) / dir[i];
        t_delta[i] = -res / dir[i];
      } else {
        step[i] = 0;
        t_max[i] = std::numeric_limits<double>::infinity();
        t_delta[i] = std::numeric_limits<double>::infinity();
      }
    }
    while (cell != end) {
      const Eigen::Vector3d centre = cells.cellCentre(cell);
      const env::CellState s = cells.state(cell);
      if (bounds.contains(centre)) {
        if (s == env::CellState::unknown)
          ++g.unknown;
        else if (s == env::CellState::free)
          ++g.free;
        else
          ++g.occupied;
      }
      if (s == env::CellState::occupied) break;
      int axis = 0;
      if (t_max[1] < t_max[axis]) axis = 1;
      if (t_max[2] < t_max[axis]) axis = 2;
      if (t_max[axis] > rays.range) break;  // numerical guard: never past the end point
      cell[axis] += step[axis];
      t_max[axis] += t_delta[axis];
    }
  }
  g.gain = g.unknown * params.gain_unknown + g.free * params.gain_free +
           g.occupied * params.gain_occupied;
  return g;
}

}  // namespace peacock::planners
