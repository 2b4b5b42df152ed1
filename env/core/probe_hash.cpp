#include "env/core/probe_hash.hpp"

#include <cstring>

namespace peacock::env {
namespace {

constexpr std::uint64_t kFnvPrime = 1099511628211ull;

}  // namespace

double ProbeRandom::uniform() {
  state_ ^= state_ << 13;
  state_ ^= state_ >> 7;
  state_ ^= state_ << 17;
  return static_cast<double>(state_ >> 11) / 9007199254740992.0;  // 53 bits / 2^53
}

double ProbeRandom::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

void ProbeHash::add(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  hash_ = (hash_ ^ bits) * kFnvPrime;
}

void ProbeHash::add(float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  hash_ = (hash_ ^ bits) * kFnvPrime;
}

}  // namespace peacock::env
