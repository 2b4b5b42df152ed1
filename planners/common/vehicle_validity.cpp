#include "planners/common/vehicle_validity.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace peacock::planners::common {
namespace {

constexpr unsigned kFinestDepth = 16;

// Squared distance from p to the closed box [lo, hi].
double squaredDistanceToBox(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                            const Eigen::Vector3d& hi) {
  const Eigen::Vector3d nearest = p.cwiseMax(lo).cwiseMin(hi);
  return (p - nearest).squaredNorm();
}

}  // namespace

VehicleValidity::VehicleValidity(const PlannerContext& context, ValidityParams params)
    : params_(params),
      map_bounds_(context.map_bounds),
      flight_volume_(context.flight_volume),
      resolution_(context.map_resolution) {
  if (!std::isfinite(params.clearance) || params.clearance < 0.0) {
    throw std::invalid_argument("VehicleValidity: clearance must be finite and >= 0");
  }
  if (!std::isfinite(params.motion_step) || params.motion_step < 0.0) {
    throw std::invalid_argument("VehicleValidity: motion_step must be finite and >= 0");
  }
  if (!std::isfinite(resolution_) || resolution_ <= 0.0) {
    throw std::invalid_argument("VehicleValidity: map resolution must be finite and > 0");
  }
  sphere_radius_ = context.vehicle_radius + params.clearance;
  motion_step_ = params.motion_step > 0.0 ? params.motion_step : 0.5 * resolution_;
  // A cell at integer offset o from the centre's cell can be touched only if the gap between
  // the two cells' boxes is within the radius.
  const int reach = static_cast<int>(std::ceil(sphere_radius_ / resolution_));
  for (int x = -reach; x <= reach; ++x) {
    for (int y = -reach; y <= reach; ++y) {
      for (int z = -reach; z <= reach; ++z) {
        const Eigen::Vector3d gap(std::max(0, std::abs(x) - 1), std::max(0, std::abs(y) - 1),
                                  std::max(0, std::abs(z) - 1));
        if ((gap * resolution_).squaredNorm() <= sphere_radius_ * sphere_radius_) {
          offsets_.emplace_back(x, y, z);
        }
      }
    }
  }
}

bool VehicleValidity::cellsFree(const env::OccupancyMap& map, const Eigen::Vector3d& p) const {
  return blockingCells(map, p, 1) == 0;
}

std::size_t VehicleValidity::blockingCells(const env::OccupancyMap& map, const Eigen::Vector3d& p,
                                           std::size_t stop_at) const {
  const Eigen::Vector3d scaled = p / resolution_;
  const Eigen::Vector3i centre(static_cast<int>(std::floor(scaled.x())),
                               static_cast<int>(std::floor(scaled.y())),
                               static_cast<int>(std::floor(scaled.z())));
  const double r2 = sphere_radius_ * sphere_radius_;
  std::size_t blocking = 0;
  for (const Eigen::Vector3i& offset : offsets_) {
    const Eigen::Vector3d lo = (centre + offset).cast<double>() * resolution_;
    const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(resolution_);
    if (squaredDistanceToBox(p, lo, hi) > r2) continue;
    ++lookups_;
    const env::CellState state = map.state(0.5 * (lo + hi), kFinestDepth);
    const bool blocks = state == env::CellState::occupied ||
                        (state == env::CellState::unknown && params_.unknown_is_blocked &&
                         !(has_free_centre_ && squaredDistanceToBox(free_centre_, lo, hi) <= r2));
    if (blocks && ++blocking >= stop_at) return blocking;
  }
  return blocking;
}

std::size_t VehicleValidity::blockingCells(const env::OccupancyMap& map,
                                           const Eigen::Vector3d& p) const {
  if (!p.allFinite() || !map_bounds_.contains(p) || !env::withinFlightVolume(flight_volume_, p)) {
    return std::numeric_limits<std::size_t>::max();
  }
  return blockingCells(map, p, std::numeric_limits<std::size_t>::max());
}

void VehicleValidity::treatAsFreeAround(const Eigen::Vector3d& centre) {
  has_free_centre_ = true;
  free_centre_ = centre;
}

void VehicleValidity::clearTreatAsFree() { has_free_centre_ = false; }

bool VehicleValidity::positionValid(const env::OccupancyMap& map, const Eigen::Vector3d& p) const {
  if (!p.allFinite()) return false;
  if (!map_bounds_.contains(p)) return false;
  if (!env::withinFlightVolume(flight_volume_, p)) return false;
  return cellsFree(map, p);
}

int VehicleValidity::stepsAlong(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return std::max(1, static_cast<int>(std::ceil((b - a).norm() / motion_step_)));
}

bool VehicleValidity::motionValid(const env::OccupancyMap& map, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b) const {
  return validFraction(map, a, b) >= 1.0;
}

double VehicleValidity::validFraction(const env::OccupancyMap& map, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b) const {
  if (!a.allFinite() || !b.allFinite()) return 0.0;
  const int steps = stepsAlong(a, b);
  for (int i = 0; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    if (!positionValid(map, a + s * (b - a))) {
      return i == 0 ? 0.0 : static_cast<double>(i - 1) / steps;
    }
  }
  return 1.0;
}

}  // namespace peacock::planners::common
