#include "env/key_box_set.hpp"

#include <algorithm>

namespace peacock::env {

bool KeyBoxSet::reset(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi) {
  std::fill(bits_.begin(), bits_.begin() + static_cast<std::ptrdiff_t>(words_used_), 0);
  words_used_ = 0;
  size_ = 0;
  outside_.clear();
  nx_ = ny_ = nz_ = 0;
  if (lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]) return false;
  const std::size_t nx = std::size_t{hi[0]} - lo[0] + 1;
  const std::size_t ny = std::size_t{hi[1]} - lo[1] + 1;
  const std::size_t nz = std::size_t{hi[2]} - lo[2] + 1;
  if (nx * ny * nz > kMaxCells) return false;
  lo_ = lo;
  nx_ = nx;
  ny_ = ny;
  nz_ = nz;
  words_used_ = (nx * ny * nz + 63) / 64;
  if (bits_.size() < words_used_) bits_.resize(words_used_, 0);
  return true;
}

std::size_t KeyBoxSet::indexOf(const octomap::OcTreeKey& key) const {
  // Unsigned wrap-around turns a key below lo_ into a huge offset, so one compare per axis.
  const std::size_t x = std::size_t{key[0]} - lo_[0];
  const std::size_t y = std::size_t{key[1]} - lo_[1];
  const std::size_t z = std::size_t{key[2]} - lo_[2];
  if (x >= nx_ || y >= ny_ || z >= nz_) return npos;
  return (z * ny_ + y) * nx_ + x;
}

octomap::OcTreeKey KeyBoxSet::keyAt(std::size_t index) const {
  const std::size_t x = index % nx_;
  const std::size_t y = (index / nx_) % ny_;
  const std::size_t z = index / (nx_ * ny_);
  return {static_cast<octomap::key_type>(lo_[0] + x), static_cast<octomap::key_type>(lo_[1] + y),
          static_cast<octomap::key_type>(lo_[2] + z)};
}

bool KeyBoxSet::insert(const octomap::OcTreeKey& key) {
  const std::size_t i = indexOf(key);
  bool inserted = false;
  if (i == npos) {
    inserted = outside_.insert(key).second;
  } else {
    std::uint64_t& word = bits_[i / 64];
    const std::uint64_t bit = std::uint64_t{1} << (i % 64);
    inserted = (word & bit) == 0;
    word |= bit;
  }
  size_ += inserted ? 1 : 0;
  return inserted;
}

bool KeyBoxSet::contains(const octomap::OcTreeKey& key) const {
  const std::size_t i = indexOf(key);
  if (i == npos) return outside_.count(key) != 0;
  return (bits_[i / 64] >> (i % 64)) & 1;
}

}  // namespace peacock::env
