#include "planners/mbp/local_cells.hpp"

#include <cmath>
#include <stdexcept>

namespace peacock::planners {
namespace {

constexpr unsigned kFinestDepth = 16;
constexpr std::int64_t kMaxCells = std::int64_t{1} << 24;

}  // namespace

void LocalCells::reset(const env::OccupancyMap& map, const env::Aabb& box, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("LocalCells: resolution must be finite and > 0");
  map_ = &map;
  resolution_ = resolution;
  first_ = cellOf(box.min);
  const Eigen::Vector3i last = cellOf(box.max);
  dims_ = (last - first_).cwiseMax(-1) + Eigen::Vector3i::Ones();
  // A huge box (a test's map bounds of kilometres) caches nothing rather than allocating.
  const std::int64_t count = std::int64_t{dims_.x()} * dims_.y() * dims_.z();
  if (count > kMaxCells || count <= 0) dims_ = Eigen::Vector3i::Zero();
  cells_.assign(static_cast<std::size_t>(dims_.prod()), 0);
  octree_lookups_ = 0;
  queries_ = 0;
}

Eigen::Vector3i LocalCells::cellOf(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d s = p / resolution_;
  return {static_cast<int>(std::floor(s.x())), static_cast<int>(std::floor(s.y())),
          static_cast<int>(std::floor(s.z()))};
}

Eigen::Vector3d LocalCells::cellCentre(const Eigen::Vector3i& cell) const {
  return (cell.cast<double>() + Eigen::Vector3d::Constant(0.5)) * resolution_;
}

env::CellState LocalCells::state(const Eigen::Vector3i& cell) const {
  ++queries_;
  const Eigen::Vector3i c = cell - first_;
  const bool cached = (c.array() >= 0).all() && (c.array() < dims_.array()).all();
  if (!cached) {
    ++octree_lookups_;
    return map_->state(cellCentre(cell), kFinestDepth);
  }
  const std::size_t index = (static_cast<std::size_t>(c.z()) * static_cast<std::size_t>(dims_.y()) +
                             static_cast<std::size_t>(c.y())) *
                                static_cast<std::size_t>(dims_.x()) +
                            static_cast<std::size_t>(c.x());
  std::uint8_t& slot = cells_[index];
  if (slot == 0) {
    ++octree_lookups_;
    slot = static_cast<std::uint8_t>(1 +
                                     static_cast<int>(map_->state(cellCentre(cell), kFinestDepth)));
  }
  return static_cast<env::CellState>(slot - 1);
}

}  // namespace peacock::planners
