#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "env/map/occupancy_map.hpp"
#include "planners/common/vehicle_validity.hpp"
#include "planners/common/visibility.hpp"
#include "planners/frontier/frontier_clusters.hpp"
#include "planners/frontier/frontier_params.hpp"

namespace peacock::planners {

/// A pose to observe a cluster from.
struct Viewpoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  int visible = 0;  // cluster cells inside the frustum from (position, yaw) in
                    // line of sight
};

struct ViewpointSearch {
  std::vector<Viewpoint> viewpoints;      // best first (visible, then sampling order)
  std::uint64_t positions_evaluated = 0;  // ring positions tested for validity
  std::uint64_t positions_valid = 0;      // of them, in known free space with the clearance
  bool used_fallback_rings = false;       // none on the main rings: the fallback ones were tried
  std::uint64_t rays_cast = 0;            // line-of-sight tests
  std::uint64_t map_lookups = 0;          // cells the rays queried
};

/// Cluster points seen from (position, yaw): inside the frustum and in line of
/// sight (unknown cells on the way block it or not, as `unknown` says).
int countVisible(const std::vector<Eigen::Vector3d>& points, const env::OccupancyMap& map,
                 const Eigen::Vector3d& position, double yaw, const common::Frustum& frustum,
                 common::UnknownCells unknown);

/// FUEL's viewpoint sampling (FrontierFinder::sampleViewpoints): positions on
/// viewpoint_radius_count rings (radii from viewpoint_radius_min to
/// viewpoint_radius_max) at viewpoint_angle_count angles from -pi around the
/// cluster mean, at the mean's height; kept when validity.positionValid (the
/// vehicle sphere in known free space). Each gets the heading, among the mean
/// direction to the cells (FUEL's only one) and viewpoint_yaw_count even
/// headings, that sees the most cluster cells (countVisible, unknown cells blocking
/// iff viewpoint_unknown_blocks, as FUEL; a ray is cast once
/// per cell and position, the headings then only test the frustum). Those
/// seeing more than min_visible_cells are returned best first, cut to
/// viewpoints_per_cluster and to at least viewpoint_decay times the best count.
/// When the rings give none, the fallback rings (viewpoint_fallback_radius_min/max, if
/// set) are searched the same way. An empty result means the cluster is dormant.
ViewpointSearch findViewpoints(const FrontierCluster& cluster, const env::OccupancyMap& map,
                               const common::VehicleValidity& validity,
                               const common::Frustum& frustum, const FrontierParams& params);

}  // namespace peacock::planners
