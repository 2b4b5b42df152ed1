#include "metrics/stats/paired_tests.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace peacock::metrics {
namespace {

// Up to this many non-zero differences the signed-rank p-value is exact.
constexpr std::size_t kExactLimit = 60;

// Mean ranks (1-based) of |d|, ties sharing their mean, doubled so every rank is an integer.
std::vector<std::size_t> doubledRanks(const std::vector<double>& magnitudes) {
  const std::size_t n = magnitudes.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return magnitudes[a] < magnitudes[b]; });
  std::vector<std::size_t> ranks(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && magnitudes[order[j + 1]] == magnitudes[order[i]]) ++j;
    const std::size_t doubled = (i + 1) + (j + 1);  // 2 x the mean of ranks i+1 .. j+1
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = doubled;
    i = j + 1;
  }
  return ranks;
}

// Standard normal upper tail.
double normalUpper(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

// Unbiased index in [0, n) from a 64-bit generator (rejection of the short last interval).
std::size_t drawIndex(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % range;
  std::uint64_t x = rng();
  while (x >= limit) x = rng();
  return static_cast<std::size_t>(x % range);
}

}  // namespace

double wilcoxonSignedRankP(const std::vector<double>& differences) {
  std::vector<double> magnitudes;
  std::vector<bool> positive;
  for (const double d : differences) {
    if (!std::isfinite(d)) throw std::invalid_argument("wilcoxonSignedRankP: non-finite value");
    if (d == 0.0) continue;
    magnitudes.push_back(std::abs(d));
    positive.push_back(d > 0.0);
  }
  const std::size_t n = magnitudes.size();
  if (n == 0) return 1.0;
  const std::vector<std::size_t> ranks = doubledRanks(magnitudes);
  std::size_t total = 0;   // doubled sum of all ranks: n (n + 1)
  std::size_t w_plus = 0;  // doubled sum of the positive differences' ranks
  for (std::size_t i = 0; i < n; ++i) {
    total += ranks[i];
    if (positive[i]) w_plus += ranks[i];
  }
  if (n <= kExactLimit) {
    // counts[s]: sign assignments whose doubled positive rank sum is s, each of 2^-n.
    std::vector<double> counts{1.0};  // the empty assignment
    counts.resize(total + 1, 0.0);
    std::size_t reach = 0;
    for (const std::size_t r : ranks) {
      reach += r;
      for (std::size_t s = reach; s >= r; --s) counts[s] += counts[s - r];
    }
    const double all = std::ldexp(1.0, static_cast<int>(n));
    // Two-sided: the probability of a sum at least as far from the centre as the observed one.
    const std::size_t low = std::min(w_plus, total - w_plus);
    double tail = 0.0;
    for (std::size_t s = 0; s <= low; ++s) tail += counts[s];
    return std::min(1.0, 2.0 * tail / all);
  }
  const double nd = static_cast<double>(n);
  const double mean = nd * (nd + 1.0) / 4.0;
  double tie_term = 0.0;  // sum of t^3 - t over the tie groups
  std::vector<std::size_t> sorted = ranks;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && sorted[j + 1] == sorted[i]) ++j;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  const double variance = nd * (nd + 1.0) * (2.0 * nd + 1.0) / 24.0 - tie_term / 48.0;
  const double w = static_cast<double>(w_plus) / 2.0;
  const double z = (std::abs(w - mean) - 0.5) / std::sqrt(variance);
  return std::min(1.0, 2.0 * normalUpper(std::max(0.0, z)));
}

double mcnemarExactP(std::size_t a_only, std::size_t b_only) {
  const std::size_t n = a_only + b_only;
  if (n == 0) return 1.0;
  const std::size_t k = std::min(a_only, b_only);
  // P(X <= k) for X ~ Binomial(n, 1/2). The coefficients C(n, i) by the exact recurrence (whole
  // numbers, exact in double while below 2^53, and finite up to n = 1020), then one scaling by
  // 2^-n; beyond, by log-gamma.
  double tail = 0.0;
  if (n <= 1020) {
    double choose = 1.0;
    for (std::size_t i = 0; i <= k; ++i) {
      if (i > 0) choose = choose * static_cast<double>(n - i + 1) / static_cast<double>(i);
      tail += choose;
    }
    tail = std::ldexp(tail, -static_cast<int>(n));
  } else {
    for (std::size_t i = 0; i <= k; ++i) {
      const double log_choose = std::lgamma(static_cast<double>(n) + 1.0) -
                                std::lgamma(static_cast<double>(i) + 1.0) -
                                std::lgamma(static_cast<double>(n - i) + 1.0);
      tail += std::exp(log_choose - static_cast<double>(n) * std::log(2.0));
    }
  }
  return std::min(1.0, 2.0 * tail);
}

std::vector<double> holmAdjusted(const std::vector<double>& p_values) {
  const std::size_t m = p_values.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const double scaled = std::min(1.0, static_cast<double>(m - k) * p_values[order[k]]);
    running = std::max(running, scaled);
    adjusted[order[k]] = running;
  }
  return adjusted;
}

Interval bootstrapMedianInterval(const std::vector<double>& values, std::uint64_t seed,
                                 int resamples) {
  if (values.empty() || resamples <= 0) return {};
  std::mt19937_64 rng(seed);
  std::vector<double> medians;
  medians.reserve(static_cast<std::size_t>(resamples));
  std::vector<double> sample(values.size());
  for (int r = 0; r < resamples; ++r) {
    for (double& s : sample) s = values[drawIndex(rng, values.size())];
    std::sort(sample.begin(), sample.end());
    medians.push_back(quantileOfSorted(sample, 0.5));
  }
  std::sort(medians.begin(), medians.end());
  return {quantileOfSorted(medians, 0.025), quantileOfSorted(medians, 0.975)};
}

}  // namespace peacock::metrics
