#include "planners/frontier/frontier_grid.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace peacock::planners {
namespace {

// OctoMap's key of integer cell coordinate j (floor(x / resolution)) at the finest depth.
constexpr int kKeyOffset = 32768;
constexpr unsigned kTreeDepth = 16;

}  // namespace

FrontierGrid::FrontierGrid(const env::Aabb& map_bounds, const std::vector<env::Aabb>& flight_volume,
                           double resolution)
    : resolution_(resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("FrontierGrid: resolution must be > 0, got " +
                                std::to_string(resolution));
  }
  if (!map_bounds.valid()) throw std::invalid_argument("FrontierGrid: invalid map bounds");
  // Cells whose centre (j + 1/2) * resolution lies in [min, max].
  for (int k = 0; k < 3; ++k) {
    const int lo = static_cast<int>(std::ceil(map_bounds.min[k] / resolution - 0.5 - 1e-9));
    const int hi = static_cast<int>(std::floor(map_bounds.max[k] / resolution - 0.5 + 1e-9));
    if (hi < lo) throw std::invalid_argument("FrontierGrid: the map bounds hold no cell centre");
    first_[k] = lo;
    dims_[k] = hi - lo + 1;
  }
  const std::size_t n = static_cast<std::size_t>(dims_.x()) * static_cast<std::size_t>(dims_.y()) *
                        static_cast<std::size_t>(dims_.z());
  states_.assign(n, static_cast<std::uint8_t>(env::CellState::unknown));
  frontier_.assign(n, 0);
  flyable_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    flyable_[i] = env::withinFlightVolume(flight_volume, centre(i)) ? 1 : 0;
  }
}

std::optional<std::size_t> FrontierGrid::indexOf(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k) {
    const double j = std::floor(p[k] / resolution_);
    if (!std::isfinite(j)) return std::nullopt;
    c[k] = static_cast<int>(j) - first_[k];
  }
  if (!inside(c)) return std::nullopt;
  return index(c);
}

Eigen::Vector3i FrontierGrid::coordinates(std::size_t i) const {
  const auto nx = static_cast<std::size_t>(dims_.x());
  const auto ny = static_cast<std::size_t>(dims_.y());
  return {static_cast<int>(i % nx), static_cast<int>((i / nx) % ny),
          static_cast<int>(i / (nx * ny))};
}

Eigen::Vector3d FrontierGrid::centre(std::size_t i) const {
  const Eigen::Vector3i c = coordinates(i) + first_;
  return (c.cast<double>().array() + 0.5) * resolution_;
}

void FrontierGrid::update(const env::OccupancyMap& map) {
  const octomap::OcTree& tree = map.tree();
  if (std::abs(tree.getResolution() - resolution_) > 1e-9) {
    throw std::invalid_argument("FrontierGrid: the map's resolution " +
                                std::to_string(tree.getResolution()) + " differs from the grid's " +
                                std::to_string(resolution_));
  }
  std::fill(states_.begin(), states_.end(), static_cast<std::uint8_t>(env::CellState::unknown));
  leaves_read_ = 0;
  const Eigen::Vector3i last = first_ + dims_ - Eigen::Vector3i::Ones();
  auto key = [](int j) { return static_cast<octomap::key_type>(j + kKeyOffset); };
  const octomap::OcTreeKey key_min(key(first_.x()), key(first_.y()), key(first_.z()));
  const octomap::OcTreeKey key_max(key(last.x()), key(last.y()), key(last.z()));
  for (auto it = tree.begin_leafs_bbx(key_min, key_max), end = tree.end_leafs_bbx(); it != end;
       ++it) {
    ++leaves_read_;
    const auto value = static_cast<std::uint8_t>(tree.isNodeOccupied(*it) ? env::CellState::occupied
                                                                          : env::CellState::free);
    // A pruned leaf at depth d covers 2^(16 - d) cells per axis from its minimum-corner key.
    const int span = 1 << (kTreeDepth - it.getDepth());
    const octomap::OcTreeKey corner = it.getIndexKey();
    Eigen::Vector3i lo, hi;
    for (int k = 0; k < 3; ++k) {
      const int j = static_cast<int>(corner[static_cast<unsigned>(k)]) - kKeyOffset - first_[k];
      lo[k] = std::max(j, 0);
      hi[k] = std::min(j + span, dims_[k]) - 1;
    }
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y) {
        const std::size_t row = index({lo.x(), y, z});
        std::fill_n(states_.begin() + static_cast<std::ptrdiff_t>(row), hi.x() - lo.x() + 1, value);
      }
  }

  std::fill(frontier_.begin(), frontier_.end(), 0);
  frontier_cells_.clear();
  const auto unknown = static_cast<std::uint8_t>(env::CellState::unknown);
  const auto free = static_cast<std::uint8_t>(env::CellState::free);
  const std::ptrdiff_t stride[3] = {1, dims_.x(),
                                    static_cast<std::ptrdiff_t>(dims_.x()) * dims_.y()};
  for (int z = 0; z < dims_.z(); ++z)
    for (int y = 0; y < dims_.y(); ++y)
      for (int x = 0; x < dims_.x(); ++x) {
        const std::size_t i = index({x, y, z});
        if (states_[i] != free || flyable_[i] == 0) continue;
        const int c[3] = {x, y, z};
        bool open = false;
        for (int k = 0; k < 3 && !open; ++k) {
          // Neighbours outside the grid (the map bounds) never count as unknown.
          if (c[k] > 0 && states_[i - static_cast<std::size_t>(stride[k])] == unknown) open = true;
          if (c[k] + 1 < dims_[k] && states_[i + static_cast<std::size_t>(stride[k])] == unknown)
            open = true;
        }
        if (open) {
          frontier_[i] = 1;
          frontier_cells_.push_back(i);
        }
      }
}

}  // namespace peacock::planners
