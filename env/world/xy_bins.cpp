#include "env/world/xy_bins.hpp"

#include <algorithm>
#include <cmath>

namespace peacock::env {

XyBins::XyBins(const Eigen::Vector2d& origin, const Eigen::Vector2d& extent, double max_bins,
               const std::vector<Item>& items)
    : origin_(origin) {
  bin_size_ = std::max(extent.maxCoeff() / max_bins, 1e-6);
  const auto count = [&](double e) {
    return static_cast<std::size_t>(std::clamp(std::ceil(e / bin_size_), 1.0, max_bins));
  };
  bins_x_ = count(extent.x());
  bins_y_ = count(extent.y());
  const auto forEachBin = [&](const Item& item, auto&& f) {
    const std::size_t x0 = binOf(item.min.x(), origin_.x(), bins_x_);
    const std::size_t x1 = binOf(item.max.x(), origin_.x(), bins_x_);
    const std::size_t y0 = binOf(item.min.y(), origin_.y(), bins_y_);
    const std::size_t y1 = binOf(item.max.y(), origin_.y(), bins_y_);
    for (std::size_t y = y0; y <= y1; ++y)
      for (std::size_t x = x0; x <= x1; ++x) f(y * bins_x_ + x);
  };
  // Two passes (count, then fill) give each bin its items in the given order.
  std::vector<std::size_t> per_bin(bins_x_ * bins_y_ + 1, 0);
  for (const Item& item : items) forEachBin(item, [&](std::size_t b) { ++per_bin[b + 1]; });
  for (std::size_t b = 1; b < per_bin.size(); ++b) per_bin[b] += per_bin[b - 1];
  start_ = per_bin;
  ids_.resize(per_bin.back());
  for (const Item& item : items)
    forEachBin(item, [&](std::size_t b) { ids_[per_bin[b]++] = item.id; });
}

std::size_t XyBins::binOf(double v, double origin, std::size_t count) const {
  const double f = std::floor((v - origin) / bin_size_);
  if (!(f > 0.0)) return 0;
  return std::min(static_cast<std::size_t>(std::min(f, 1e9)), count - 1);
}

std::span<const std::size_t> XyBins::at(const Eigen::Vector2d& p) const {
  if (bins_x_ == 0) return {};
  const std::size_t b =
      binOf(p.y(), origin_.y(), bins_y_) * bins_x_ + binOf(p.x(), origin_.x(), bins_x_);
  return {ids_.data() + start_[b], start_[b + 1] - start_[b]};
}

}  // namespace peacock::env
