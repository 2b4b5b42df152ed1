#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace peacock::env {

/// A uniform grid of square bins over an x-y rectangle, each bin listing the items whose x-y
/// box overlaps it, in the order the items were given: what a point query tests instead of
/// every item. Used by the shapes' containment (64 bins a side) and a mesh's triangles (128).
class XyBins {
 public:
  /// An x-y box of one item, and the id a query returns for it.
  struct Item {
    Eigen::Vector2d min;
    Eigen::Vector2d max;
    std::size_t id = 0;
  };

  XyBins() = default;  // no bins: at() returns nothing
  /// Bins of side max(longest extent / max_bins, 1e-6) from origin over extent, at most
  /// max_bins along each axis. An item's box is clamped into the grid.
  XyBins(const Eigen::Vector2d& origin, const Eigen::Vector2d& extent, double max_bins,
         const std::vector<Item>& items);

  bool empty() const { return bins_x_ == 0; }
  const Eigen::Vector2d& origin() const { return origin_; }
  /// The ids of the items whose boxes overlap p's bin (p clamped into the grid): a superset of
  /// the items whose boxes hold p, since the bin of a coordinate is monotonic in it.
  std::span<const std::size_t> at(const Eigen::Vector2d& p) const;
  std::size_t binsX() const { return bins_x_; }
  std::size_t binsY() const { return bins_y_; }

 private:
  // The bin of coordinate v along one axis, clamped to [0, count - 1]; monotonic in v.
  std::size_t binOf(double v, double origin, std::size_t count) const;

  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double bin_size_ = 1.0;
  std::size_t bins_x_ = 0;
  std::size_t bins_y_ = 0;
  // Row-major (x fastest); bin b lists ids_[start_[b] .. start_[b + 1]).
  std::vector<std::size_t> start_;
  std::vector<std::size_t> ids_;
};

}  // namespace peacock::env
