#include "planners/frontier/frontier_viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace peacock::planners {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Mean direction from p to the points, as a yaw (FUEL's averaged heading).
double meanYaw(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& q : points) {
    const Eigen::Vector2d d = (q - p).head<2>();
    if (d.norm() > 1e-9) sum += d.normalized();
  }
  return std::atan2(sum.y(), sum.x());
}

}  // namespace

int countVisible(const std::vector<Eigen::Vector3d>& points, const env::OccupancyMap& map,
                 const Eigen::Vector3d& position, double yaw, const common::Frustum& frustum,
                 common::UnknownCells unknown) {
  int visible = 0;
  for (const Eigen::Vector3d& q : points) {
    if (frustum.contains(position, yaw, q) && common::lineOfSight(map, position, q, unknown)) {
      ++visible;
    }
  }
  return visible;
}

ViewpointSearch findViewpoints(const FrontierCluster& cluster, const env::OccupancyMap& map,
                               const common::VehicleValidity& validity,
                               const common::Frustum& frustum, const FrontierParams& params) {
  ViewpointSearch search;
  const std::vector<Eigen::Vector3d>& points = cluster.points;
  std::vector<double> yaws(static_cast<std::size_t>(params.viewpoint_yaw_count) + 1);
  std::vector<std::uint8_t> clear(points.size());
  const int radii = params.viewpoint_radius_count;
  const common::UnknownCells unknown = params.viewpoint_unknown_blocks
                                           ? common::UnknownCells::blocking
                                           : common::UnknownCells::transparent;
  const auto searchRings = [&](double r_min, double r_max) {
    for (int r = 0; r < radii; ++r) {
      const double radius = radii == 1 ? r_min : r_min + (r_max - r_min) * r / (radii - 1);
      for (int a = 0; a < params.viewpoint_angle_count; ++a) {
        const double phi = -std::numbers::pi + kTwoPi * a / params.viewpoint_angle_count;
        const Eigen::Vector3d p =
            cluster.mean + radius * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
        ++search.positions_evaluated;
        if (!validity.positionValid(map, p)) continue;
        ++search.positions_valid;
        // One ray per cell that some heading could see (facing it directly keeps
        // it in view iff its elevation and range fit the frustum).
        for (std::size_t k = 0; k < points.size(); ++k) {
          const Eigen::Vector3d d = points[k] - p;
          clear[k] = 0;
          if (!frustum.contains(p, std::atan2(d.y(), d.x()), points[k])) continue;
          ++search.rays_cast;
          clear[k] = common::lineOfSight(map, p, points[k], unknown, &search.map_lookups) ? 1 : 0;
        }
        yaws[0] = meanYaw(points, p);
        for (int y = 0; y < params.viewpoint_yaw_count; ++y) {
          yaws[static_cast<std::size_t>(y) + 1] =
              -std::numbers::pi + kTwoPi * y / params.viewpoint_yaw_count;
        }
        Viewpoint best{p, yaws[0], -1};
        for (double yaw : yaws) {
          int seen = 0;
          for (std::size_t k = 0; k < points.size(); ++k) {
            if (clear[k] != 0 && frustum.contains(p, yaw, points[k])) ++seen;
          }
          if (seen > best.visible) best = {p, yaw, seen};
        }
        if (best.visible > params.min_visible_cells) search.viewpoints.push_back(best);
      }
    }
  };
  searchRings(params.viewpoint_radius_min, params.viewpoint_radius_max);
  if (search.viewpoints.empty() && params.viewpoint_fallback_radius_max > 0.0) {
    search.used_fallback_rings = true;
    searchRings(params.viewpoint_fallback_radius_min, params.viewpoint_fallback_radius_max);
  }
  std::stable_sort(search.viewpoints.begin(), search.viewpoints.end(),
                   [](const Viewpoint& a, const Viewpoint& b) { return a.visible > b.visible; });
  if (!search.viewpoints.empty()) {
    const double least = params.viewpoint_decay * search.viewpoints.front().visible;
    std::size_t keep = 0;
    while (keep < search.viewpoints.size() &&
           keep < static_cast<std::size_t>(params.viewpoints_per_cluster) &&
           search.viewpoints[keep].visible >= least) {
      ++keep;
    }
    search.viewpoints.resize(keep);
  }
  return search;
}

}  // namespace peacock::planners
