#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

// OcTreeKey.h uses size_t, uint16_t and std::vector without including them.
#include <octomap/OcTreeKey.h>

namespace peacock::env {

/// A set of octree keys with one bit per key of a box: what a frame's insertion deduplicates
/// its end points, free and occupied cells with, in place of octomap::KeySet (a hash set that
/// allocates a node per key). A key outside the box still works, through a small hash set.
/// Reused across frames: reset() clears only the bits of the new box.
class KeyBoxSet {
 public:
  /// Largest box (in keys) reset() accepts: 2 MB of bits.
  static constexpr std::size_t kMaxCells = std::size_t{1} << 24;

  /// Empties the set and fits its bits to the keys in [lo, hi] on every axis (inclusive).
  /// False (and the set unusable until the next reset) when the box exceeds kMaxCells or
  /// lo > hi on some axis.
  bool reset(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi);

  /// True when key was not in the set yet.
  bool insert(const octomap::OcTreeKey& key);
  bool contains(const octomap::OcTreeKey& key) const;
  /// Number of keys in the set.
  std::size_t size() const { return size_; }

  /// Calls f(key) for every key of the set, box keys first in box order (x fastest), then
  /// the keys outside the box in no particular order.
  template <class F>
  void forEach(F&& f) const {
    for (std::size_t w = 0; w < words_used_; ++w) {
      for (std::uint64_t bits = bits_[w]; bits != 0; bits &= bits - 1) {
        f(keyAt(64 * w + static_cast<std::size_t>(__builtin_ctzll(bits))));
      }
    }
    for (const octomap::OcTreeKey& key : outside_) f(key);
  }

 private:
  // Bit index of key, or npos outside the box.
  std::size_t indexOf(const octomap::OcTreeKey& key) const;
  octomap::OcTreeKey keyAt(std::size_t index) const;

  static constexpr std::size_t npos = ~std::size_t{0};
  octomap::OcTreeKey lo_{0, 0, 0};
  std::size_t nx_ = 0;
  std::size_t ny_ = 0;
  std::size_t nz_ = 0;
  std::vector<std::uint64_t> bits_;
  std::size_t words_used_ = 0;
  std::size_t size_ = 0;
  octomap::KeySet outside_;
};

}  // namespace peacock::env
