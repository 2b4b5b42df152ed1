#include "planners/mbp/vehicle_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace peacock::planners {
namespace {

double squaredDistanceToBox(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                            const Eigen::Vector3d& hi) {
  return (p - p.cwiseMax(lo).cwiseMin(hi)).squaredNorm();
}

}  // namespace

VehicleCheck::VehicleCheck(std::vector<env::Aabb> flight_volume, env::Aabb map_bounds,
                           double sphere_radius, double unknown_radius, double resolution)
    : flight_volume_(std::move(flight_volume)),
      map_bounds_(map_bounds),
      sphere_radius_(sphere_radius),
      unknown_radius_(std::min(unknown_radius, sphere_radius)),
      resolution_(resolution) {
  clearLocalBox();
  if (!(sphere_radius >= 0.0) || !(unknown_radius >= 0.0) || !(resolution > 0.0))
    throw std::invalid_argument("VehicleCheck: radii must be >= 0 and the resolution > 0");
  const int reach = static_cast<int>(std::ceil(sphere_radius_ / resolution_));
  for (int z = -reach; z <= reach; ++z) {
    for (int y = -reach; y <= reach; ++y) {
      for (int x = -reach; x <= reach; ++x) {
        const Eigen::Vector3d gap(std::max(0, std::abs(x) - 1), std::max(0, std::abs(y) - 1),
                                  std::max(0, std::abs(z) - 1));
        if ((gap * resolution_).squaredNorm() <= sphere_radius_ * sphere_radius_)
          offsets_.emplace_back(x, y, z);
      }
    }
  }
}

void VehicleCheck::clearLocalBox() {
  local_box_ = {Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity()),
                Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())};
}

void VehicleCheck::setFreeCentre(const Eigen::Vector3d& centre) {
  has_free_centre_ = true;
  free_centre_ = centre;
}

Footprint VehicleCheck::check(const LocalCells& cells, const Eigen::Vector3d& p) const {
  if (!env::withinFlightVolume(flight_volume_, p) || !map_bounds_.contains(p) ||
      !local_box_.contains(p))
    return Footprint::outside;
  const Eigen::Vector3i centre = cells.cellOf(p);
  const double r2 = sphere_radius_ * sphere_radius_;
  const double u2 = unknown_radius_ * unknown_radius_;
  bool unknown = false;
  for (const Eigen::Vector3i& offset : offsets_) {
    const Eigen::Vector3d lo = (centre + offset).cast<double>() * resolution_;
    const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(resolution_);
    const double d2 = squaredDistanceToBox(p, lo, hi);
    if (d2 > r2) continue;
    const env::CellState s = cells.state(Eigen::Vector3i(centre + offset));
    if (s == env::CellState::occupied) return Footprint::occupied;
    if (s == env::CellState::unknown && d2 <= u2 &&
        !(has_free_centre_ && squaredDistanceToBox(free_centre_, lo, hi) <= r2))
      unknown = true;
  }
  return unknown ? Footprint::unknown : Footprint::free;
}

}  // namespace peacock::planners
