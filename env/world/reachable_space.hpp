#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "env/core/aabb.hpp"

namespace peacock::env {

/// The cells of a regular grid that a 6-connected flood fill reaches from a seed point, moving
/// only through cells whose centre passes a test (e.g. "the vehicle sphere fits here").
/// Used to check before an episode that the goal can be reached at all, and to measure the
/// free volume connected to the start (the coverage reference): a world may hold space that
/// no path from the start enters, such as the paper maze's walled-off middle hall.
///
/// The grid covers `bounds` with whole cubes of edge `cell` from bounds.min: a partial last
/// cell on an axis is left out, so volumes come out low when the bounds are not a whole
/// number of cells (the maze's are). A wall thinner than one cell may fall between two cell
/// centres and let the flood through, so choose cell below the thinnest obstacle.
/// Deterministic: the result depends only on the inputs, not on traversal order.
class ReachableSpace {
 public:
  using CellTest = std::function<bool(const Eigen::Vector3d& centre)>;

  /// Floods from the cell containing `seed`. If that cell's centre fails the test, the flood
  /// starts from the passing cells among its 26 neighbours (the seed may sit near a wall);
  /// if none passes, nothing is reached. Throws InputError (field "bounds" or "cell") for
  /// non-finite or empty bounds or a cell that is not finite and > 0.
  ReachableSpace(const Aabb& bounds, double cell, const Eigen::Vector3d& seed,
                 const CellTest& passable);

  /// Number of reached cells.
  std::size_t reachedCount() const { return reached_count_; }
  /// Whether the cell containing p (inside the grid) was reached.
  bool reached(const Eigen::Vector3d& p) const;
  /// Whether the cell containing p or one of its 26 neighbours was reached (p may sit closer
  /// to a wall than its own cell centre may).
  bool reachedNear(const Eigen::Vector3d& p) const;
  /// Whether any reached cell has its centre inside box.
  bool reachesAny(const Aabb& box) const;
  /// Total volume (m^3) of the reached cells whose centre is inside box.
  double reachedVolumeIn(const Aabb& box) const;
  /// Total volume (m^3) of the cells inside box that failed the test next to a reached cell:
  /// the surface the flood ran into (for free space: the obstacle cells a sensor could see).
  double surfaceVolumeIn(const Aabb& box) const;

  double cell() const { return cell_; }

 private:
  std::optional<std::size_t> indexOf(const Eigen::Vector3d& p) const;
  Eigen::Vector3d centre(std::int64_t i, std::int64_t j, std::int64_t k) const;
  std::size_t countMarkedIn(const Aabb& box, std::uint8_t mark) const;

  Eigen::Vector3d origin_;
  double cell_ = 0.0;
  std::int64_t nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint8_t> marks_;  // 0 untested, 1 reached, 2 failed next to a reached cell
  std::size_t reached_count_ = 0;
};

}  // namespace peacock::env
