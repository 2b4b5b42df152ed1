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
/// Reused across frames: reset() clears only the bits of the new box. Each x row of the box
/// takes whole 64-bit words, so iteration needs no division.
class KeyBoxSet {
 public:
  /// Largest box (in keys, rows rounded up to 64) reset() accepts: 2 MB of bits.
  static constexpr std::size_t kMaxCells = std::size_t{1} << 24;

  /// Empties the set and fits its bits to the keys in [lo, hi] on every axis (inclusive).
  /// False when the box exceeds kMaxCells or lo > hi on some axis; the set then keeps every
  /// key in its hash set (correct, only slower) until the next reset.
  bool reset(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi);

  /// True when key was not in the set yet.
  bool insert(const octomap::OcTreeKey& key) {
    const std::size_t i = indexOf(key);
    if (i == npos) return insertOutside(key);
    return insertAt(i);
  }
  bool contains(const octomap::OcTreeKey& key) const {
    const std::size_t i = indexOf(key);
    if (i == npos) return outside_.count(key) != 0;
    return ((bits_[i / 64] >> (i % 64)) & 1) != 0;
  }
  /// Number of keys in the set.
  std::size_t size() const { return size_; }

  /// The bit index of a key of the box, npos for a key outside it (unsigned wrap-around turns
  /// a key below lo into a huge offset, so one compare per axis). With strideOf() and
  /// extentOf(), a walk over neighbouring keys (env/map/ray_key_walk) moves an index instead of
  /// recomputing it per key.
  static constexpr std::size_t npos = ~std::size_t{0};
  std::size_t indexOf(const octomap::OcTreeKey& key) const {
    const std::size_t x = std::size_t{key[0]} - lo_[0];
    const std::size_t y = std::size_t{key[1]} - lo_[1];
    const std::size_t z = std::size_t{key[2]} - lo_[2];
    if (x >= nx_ || y >= ny_ || z >= nz_) return npos;
    return ((z * ny_ + y) * row_words_ * 64) + x;
  }
  /// How far the bit index moves for one key along axis (0, 1, 2).
  std::size_t strideOf(unsigned axis) const {
    return axis == 0 ? 1 : (axis == 1 ? row_words_ * 64 : ny_ * row_words_ * 64);
  }
  /// The box's size in keys along axis, and its lowest key.
  std::size_t extentOf(unsigned axis) const { return axis == 0 ? nx_ : (axis == 1 ? ny_ : nz_); }
  const octomap::OcTreeKey& lo() const { return lo_; }
  /// insert() of the box key with bit index i (from indexOf(), not npos).
  bool insertAt(std::size_t i) {
    std::uint64_t& word = bits_[i / 64];
    const std::uint64_t bit = std::uint64_t{1} << (i % 64);
    if ((word & bit) != 0) return false;
    word |= bit;
    ++size_;
    return true;
  }

  /// Calls f(key) for every key of the set, box keys first in box order (x fastest), then
  /// the keys outside the box in no particular order.
  template <class F>
  void forEach(F&& f) const {
    forEachWords([](std::size_t) { return ~std::uint64_t{0}; }, f);
    for (const octomap::OcTreeKey& key : outside_) f(key);
  }
  /// Calls f(key) for every key of the set that other does not contain, in forEach's order.
  /// other must have been reset to the same box (checked: it throws std::logic_error).
  template <class F>
  void forEachNotIn(const KeyBoxSet& other, F&& f) const {
    requireSameBox(other);
    forEachWords([&](std::size_t w) { return ~other.bits_[w]; }, f);
    for (const octomap::OcTreeKey& key : outside_) {
      if (!other.contains(key)) f(key);
    }
  }

 private:
  bool insertOutside(const octomap::OcTreeKey& key);
  void requireSameBox(const KeyBoxSet& other) const;

  // f(key) for every set bit of the box whose word is also set in mask(word index).
  template <class Mask, class F>
  void forEachWords(Mask&& mask, F& f) const {
    std::size_t w = 0;
    for (std::size_t z = 0; z < nz_; ++z) {
      for (std::size_t y = 0; y < ny_; ++y) {
        for (std::size_t rw = 0; rw < row_words_; ++rw, ++w) {
          for (std::uint64_t bits = bits_[w] & mask(w); bits != 0; bits &= bits - 1) {
            const std::size_t x = 64 * rw + static_cast<std::size_t>(__builtin_ctzll(bits));
            f(octomap::OcTreeKey(static_cast<octomap::key_type>(lo_[0] + x),
                                 static_cast<octomap::key_type>(lo_[1] + y),
                                 static_cast<octomap::key_type>(lo_[2] + z)));
          }
        }
      }
    }
  }

  octomap::OcTreeKey lo_{0, 0, 0};
  std::size_t nx_ = 0;
  std::size_t ny_ = 0;
  std::size_t nz_ = 0;
  std::size_t row_words_ = 0;  // 64-bit words per x row
  std::vector<std::uint64_t> bits_;
  std::size_t words_used_ = 0;
  std::size_t size_ = 0;
  octomap::KeySet outside_;
};

}  // namespace peacock::env
