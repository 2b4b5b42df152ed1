#pragma once

#include <Eigen/Core>
#include <vector>

#include "env/core/aabb.hpp"
#include "planners/mbp/local_cells.hpp"

namespace peacock::planners {

/// What a vehicle position meets, worst first (MBP's getBoxStatus plus its box tests).
enum class Footprint { outside, occupied, unknown, free };

/// MBP's per-state check: the vehicle sphere (radius + clearance) against occupied cells,
/// a smaller sphere (unknown_radius) against unknown cells, and the position against the
/// flight volume, the map bounds and the local box around the tree root.
class VehicleCheck {
 public:
  VehicleCheck(std::vector<env::Aabb> flight_volume, env::Aabb map_bounds, double sphere_radius,
               double unknown_radius, double resolution);

  /// The box states must stay in this cycle (MBP's local box around the root).
  void setLocalBox(const env::Aabb& box) { local_box_ = box; }
  /// No local box: a global path may leave the box of the cycle that planned it.
  void clearLocalBox();
  /// Unknown cells within the vehicle sphere at `centre` count as free (the vehicle is there).
  void setFreeCentre(const Eigen::Vector3d& centre);

  Footprint check(const LocalCells& cells, const Eigen::Vector3d& p) const;
  double sphereRadius() const { return sphere_radius_; }

 private:
  std::vector<env::Aabb> flight_volume_;
  env::Aabb map_bounds_;
  env::Aabb local_box_;
  double sphere_radius_;
  double unknown_radius_;
  double resolution_;
  std::vector<Eigen::Vector3i> offsets_;  // cells the sphere can touch from its centre's cell
  bool has_free_centre_ = false;
  Eigen::Vector3d free_centre_ = Eigen::Vector3d::Zero();
};

}  // namespace peacock::planners
