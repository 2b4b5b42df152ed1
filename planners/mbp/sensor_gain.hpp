#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "env/core/aabb.hpp"
#include "planners/mbp/local_cells.hpp"
#include "planners/mbp/mbp_params.hpp"
#include "planners/planner.hpp"

namespace peacock::planners {

/// The rays of MBP's volumetric gain (params.cpp getFrustumEndpoints) for the scenario's
/// sensor: the LiDAR's 360 deg by its elevation span, or the camera's hfov by vfov about its
/// optical axis, sampled from the low edge in gain_azimuth_step_deg x gain_elevation_step_deg
/// (MBP's loops are half-open: the upper edges are not sampled), out to the sensor's range.
struct GainRays {
  std::vector<Eigen::Vector3d> directions;  // unit, body frame at yaw 0
  double range = 0.0;                       // m
  bool follows_yaw = false;                 // camera: rotate with the vertex yaw
};

GainRays gainRays(const PlannerContext& context, const MbpParams& params);

struct VertexGain {
  double gain = 0.0;
  std::uint32_t unknown = 0, free = 0, occupied = 0;  // cells counted (per ray, as MBP)
};

/// MBP's computeVolumetricGainRayModel: every ray from `origin` walks the cells it crosses
/// (the origin's cell included, the end point's excluded, as OctoMap's computeRayKeys), stops
/// after the first occupied one, and counts each crossed cell whose centre is inside `bounds`
/// by kind (a cell crossed by two rays counts twice, as MBP's per-ray log does); gain =
/// unknown * gain_unknown + free * gain_free + occupied * gain_occupied.
VertexGain vertexGain(const LocalCells& cells, const Eigen::Vector3d& origin, double yaw,
                      const GainRays& rays, const env::Aabb& bounds, const MbpParams& params);

}  // namespace peacock::planners
