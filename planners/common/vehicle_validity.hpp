#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "env/core/aabb.hpp"
#include "env/map/occupancy_map.hpp"
#include "planners/planner.hpp"

namespace peacock::planners::common {

/// How a vehicle position is judged against the map.
struct ValidityParams {
  double clearance = 0.1;          // m added to PlannerContext::vehicle_radius
  bool unknown_is_blocked = true;  // NBVP: the tree lives in known free space
  double motion_step = 0.0;  // m between checked points on a straight motion; 0 = resolution / 2
};

/// The vehicle sphere (radius + clearance) against the occupancy map at its finest depth (16,
/// the map's own voxels), inside the flight volume and the map bounds. Not thread-safe: the
/// lookup counter is shared by the const queries.
class VehicleValidity {
 public:
  /// Throws std::invalid_argument for a negative or non-finite clearance or motion_step.
  VehicleValidity(const PlannerContext& context, ValidityParams params);

  /// Inside the flight volume (env::withinFlightVolume) and the map bounds, and every map cell
  /// whose box the sphere touches is free (unknown blocks iff unknown_is_blocked).
  bool positionValid(const env::OccupancyMap& map, const Eigen::Vector3d& p) const;
  /// How many map cells the sphere at p touches that block (0 iff positionValid); the largest
  /// std::size_t outside the flight volume or the map bounds. For an escape from a position
  /// that is no longer valid: a move along which the count never grows does not go deeper.
  std::size_t blockingCells(const env::OccupancyMap& map, const Eigen::Vector3d& p) const;
  /// Every point at <= motion_step spacing along a->b (both ends included) is positionValid.
  bool motionValid(const env::OccupancyMap& map, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b) const;
  /// Largest fraction s in [0, 1] such that a -> a + s (b - a) is valid, in motion_step
  /// increments (0 if a itself is invalid, 1 if the whole motion is valid).
  double validFraction(const env::OccupancyMap& map, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b) const;

  /// Unknown cells that the vehicle sphere at `centre` touches count as free from now on: the
  /// vehicle is there, so they are empty, but a forward camera rarely sees the cells around
  /// and behind it (a tree rooted there could not leave it otherwise). Occupied cells still block.
  void treatAsFreeAround(const Eigen::Vector3d& centre);
  void clearTreatAsFree();

  std::uint64_t lookups() const { return lookups_; }  // map cell queries so far (for PlanStats)
  double sphereRadius() const { return sphere_radius_; }
  double motionStep() const { return motion_step_; }
  const ValidityParams& params() const { return params_; }

 private:
  bool cellsFree(const env::OccupancyMap& map, const Eigen::Vector3d& p) const;
  std::size_t blockingCells(const env::OccupancyMap& map, const Eigen::Vector3d& p,
                            std::size_t stop_at) const;
  int stepsAlong(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  ValidityParams params_;
  env::Aabb map_bounds_;
  std::vector<env::Aabb> flight_volume_;
  double resolution_ = 0.5;
  double sphere_radius_ = 0.45;
  double motion_step_ = 0.25;
  // Cell offsets (from the cell holding the centre) that the sphere can touch from anywhere in
  // that cell: a superset computed once; each query still tests the exact cell-sphere distance.
  std::vector<Eigen::Vector3i> offsets_;
  bool has_free_centre_ = false;
  Eigen::Vector3d free_centre_ = Eigen::Vector3d::Zero();
  mutable std::uint64_t lookups_ = 0;
};

}  // namespace peacock::planners::common
