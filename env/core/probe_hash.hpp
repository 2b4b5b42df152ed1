#pragma once

#include <cstdint>

namespace peacock::env {

/// xorshift64 draws for the host probes (libm_probe, embree_isa_probe): the same arguments on
/// every run and host.
class ProbeRandom {
 public:
  explicit ProbeRandom(std::uint64_t seed) : state_(seed) {}
  double uniform();                      // [0, 1)
  double uniform(double lo, double hi);  // [lo, hi)

 private:
  std::uint64_t state_;
};

/// FNV-1a over the bit patterns of the results a probe computes, a word at a time: one flipped
/// bit anywhere changes it.
class ProbeHash {
 public:
  void add(double value);
  void add(float value);
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;  // FNV-1a's offset basis
};

}  // namespace peacock::env
