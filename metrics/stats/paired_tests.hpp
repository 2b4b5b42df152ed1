#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "metrics/stats/statistics.hpp"

namespace peacock::metrics {

/// Two-sided p-value of the Wilcoxon signed-rank test that the paired differences are
/// symmetric about 0. Zero differences are dropped (Wilcoxon's method), tied magnitudes get
/// their mean rank. Up to 60 non-zero differences the p-value is exact (the distribution of
/// the signed rank sum under random signs, by dynamic programming over half-ranks), as SciPy's
/// method="exact"; beyond, the normal approximation with the tie correction and a continuity
/// correction. 1 when no difference is non-zero.
double wilcoxonSignedRankP(const std::vector<double>& differences);

/// Two-sided exact p-value that two paired binary outcomes have the same rate (McNemar's exact
/// test): a_only pairs where only A succeeded, b_only where only B did; the binomial
/// distribution of the discordant pairs with p = 1/2. 1 when there is no discordant pair.
double mcnemarExactP(std::size_t a_only, std::size_t b_only);

/// Holm's step-down adjustment of a family of p-values (same order as given): the family-wise
/// error stays at the nominal level however the tests depend on each other.
std::vector<double> holmAdjusted(const std::vector<double>& p_values);

/// The 95 % percentile bootstrap interval of the median of `values`: `resamples` resamples
/// drawn with std::mt19937_64 seeded by `seed` (so a report is the same on every host), each
/// index by an unbiased 64-bit draw. [0, 0] when empty.
Interval bootstrapMedianInterval(const std::vector<double>& values, std::uint64_t seed,
                                 int resamples = 2000);

}  // namespace peacock::metrics
