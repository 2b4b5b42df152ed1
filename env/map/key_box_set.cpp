#include "env/map/key_box_set.hpp"

#include <algorithm>
#include <stdexcept>

namespace peacock::env {

bool KeyBoxSet::reset(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi) {
  std::fill(bits_.begin(), bits_.begin() + static_cast<std::ptrdiff_t>(words_used_), 0);
  words_used_ = 0;
  size_ = 0;
  outside_.clear();
  nx_ = ny_ = nz_ = row_words_ = 0;
  if (lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]) return false;
  const std::size_t nx = std::size_t{hi[0]} - lo[0] + 1;
  const std::size_t ny = std::size_t{hi[1]} - lo[1] + 1;
  const std::size_t nz = std::size_t{hi[2]} - lo[2] + 1;
  const std::size_t row_words = (nx + 63) / 64;
  if (row_words * 64 * ny * nz > kMaxCells) return false;
  lo_ = lo;
  nx_ = nx;
  ny_ = ny;
  nz_ = nz;
  row_words_ = row_words;
  words_used_ = row_words * ny * nz;
  if (bits_.size() < words_used_) bits_.resize(words_used_, 0);
  return true;
}

bool KeyBoxSet::insertOutside(const octomap::OcTreeKey& key) {
  const bool inserted = outside_.insert(key).second;
  size_ += inserted ? 1 : 0;
  return inserted;
}

void KeyBoxSet::requireSameBox(const KeyBoxSet& other) const {
  if (other.lo_ != lo_ || other.nx_ != nx_ || other.ny_ != ny_ || other.nz_ != nz_) {
    throw std::logic_error("KeyBoxSet::forEachNotIn: the sets' boxes differ");
  }
}

}  // namespace peacock::env
