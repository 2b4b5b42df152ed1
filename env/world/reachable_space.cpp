#include "env/world/reachable_space.hpp"

#include <cmath>
#include <deque>
#include <string>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

enum : std::uint8_t { kUntested = 0, kReached = 1, kBlocked = 2 };

std::int64_t cellsAlong(double size, double cell) {
  // Whole cells only, tolerating rounding so that 90 / 0.5 is 180 cells, not 179.
  return static_cast<std::int64_t>(std::floor(size / cell + 1e-9));
}

}  // namespace

ReachableSpace::ReachableSpace(const Aabb& bounds, double cell, const Eigen::Vector3d& seed,
                               const CellTest& passable)
    : origin_(bounds.min), cell_(cell) {
  if (!std::isfinite(cell) || cell <= 0.0)
    throw InputError("", 0, "cell", "expected a grid cell size > 0, got " + std::to_string(cell));
  if (!bounds.min.allFinite() || !bounds.max.allFinite() || !bounds.valid())
    throw InputError("", 0, "bounds", "expected finite bounds with max > min on every axis");
  const Eigen::Vector3d size = bounds.size();
  nx_ = cellsAlong(size.x(), cell);
  ny_ = cellsAlong(size.y(), cell);
  nz_ = cellsAlong(size.z(), cell);
  if (nx_ < 1 || ny_ < 1 || nz_ < 1)
    throw InputError("", 0, "cell",
                     "cell " + std::to_string(cell) + " m is larger than the bounds on an axis");
  marks_.assign(static_cast<std::size_t>(nx_ * ny_ * nz_), 0);

  // Breadth-first over (i, j, k); each cell is tested at most once (0 = untested).
  std::deque<std::int64_t> queue;
  auto visit = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    if (i < 0 || j < 0 || k < 0 || i >= nx_ || j >= ny_ || k >= nz_) return;
    const std::int64_t index = i + nx_ * (j + ny_ * k);
    std::uint8_t& mark = marks_[static_cast<std::size_t>(index)];
    if (mark != kUntested) return;
    mark = passable(centre(i, j, k)) ? kReached : kBlocked;
    if (mark == kReached) queue.push_back(index);
  };
  const Eigen::Vector3d local = (seed - origin_) / cell_;
  const auto si = static_cast<std::int64_t>(std::floor(local.x()));
  const auto sj = static_cast<std::int64_t>(std::floor(local.y()));
  const auto sk = static_cast<std::int64_t>(std::floor(local.z()));
  visit(si, sj, sk);
  if (queue.empty()) {
    for (std::int64_t dk = -1; dk <= 1; ++dk)
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t di = -1; di <= 1; ++di) visit(si + di, sj + dj, sk + dk);
  }
  while (!queue.empty()) {
    const std::int64_t index = queue.front();
    queue.pop_front();
    ++reached_count_;
    const std::int64_t i = index % nx_;
    const std::int64_t j = (index / nx_) % ny_;
    const std::int64_t k = index / (nx_ * ny_);
    visit(i - 1, j, k);
    visit(i + 1, j, k);
    visit(i, j - 1, k);
    visit(i, j + 1, k);
    visit(i, j, k - 1);
    visit(i, j, k + 1);
  }
}

Eigen::Vector3d ReachableSpace::centre(std::int64_t i, std::int64_t j, std::int64_t k) const {
  return origin_ + cell_ * Eigen::Vector3d(static_cast<double>(i) + 0.5,
                                           static_cast<double>(j) + 0.5,
                                           static_cast<double>(k) + 0.5);
}

std::optional<std::size_t> ReachableSpace::indexOf(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d local = (p - origin_) / cell_;
  if (!local.allFinite()) return std::nullopt;
  const auto i = static_cast<std::int64_t>(std::floor(local.x()));
  const auto j = static_cast<std::int64_t>(std::floor(local.y()));
  const auto k = static_cast<std::int64_t>(std::floor(local.z()));
  if (i < 0 || j < 0 || k < 0 || i >= nx_ || j >= ny_ || k >= nz_) return std::nullopt;
  return static_cast<std::size_t>(i + nx_ * (j + ny_ * k));
}

bool ReachableSpace::reachedNear(const Eigen::Vector3d& p) const {
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (reached(p + cell_ * Eigen::Vector3d(dx, dy, dz))) return true;
  return false;
}

bool ReachableSpace::reached(const Eigen::Vector3d& p) const {
  const auto index = indexOf(p);
  return index && marks_[*index] == kReached;
}

std::size_t ReachableSpace::countMarkedIn(const Aabb& box, std::uint8_t mark) const {
  std::size_t count = 0;
  for (std::int64_t k = 0; k < nz_; ++k)
    for (std::int64_t j = 0; j < ny_; ++j)
      for (std::int64_t i = 0; i < nx_; ++i)
        if (marks_[static_cast<std::size_t>(i + nx_ * (j + ny_ * k))] == mark &&
            box.contains(centre(i, j, k)))
          ++count;
  return count;
}

bool ReachableSpace::reachesAny(const Aabb& box) const { return countMarkedIn(box, kReached) > 0; }

double ReachableSpace::reachedVolumeIn(const Aabb& box) const {
  return static_cast<double>(countMarkedIn(box, kReached)) * cell_ * cell_ * cell_;
}

double ReachableSpace::surfaceVolumeIn(const Aabb& box) const {
  return static_cast<double>(countMarkedIn(box, kBlocked)) * cell_ * cell_ * cell_;
}

}  // namespace peacock::env
