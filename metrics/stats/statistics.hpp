#pragma once

#include <cstddef>
#include <vector>

namespace peacock::metrics {

/// Mean, sample standard deviation (n - 1; 0 for fewer than two values), median and the
/// quartiles of a set of values. Quantiles interpolate linearly between order statistics
/// (position q * (n - 1), as numpy's default), so a median of an even count is the mean of the
/// two middle values. All zero when empty.
struct Distribution {
  std::size_t count = 0;
  double mean = 0.0;
  double stddev = 0.0;
  double median = 0.0;
  double q1 = 0.0;
  double q3 = 0.0;
  double min = 0.0;
  double max = 0.0;
};

Distribution distributionOf(std::vector<double> values);

/// Median, min and max of values (all zero when empty); the median of an even count is
/// 0.5 * (a + b) of the two middle values. The tuning choice ranks by it (its rounding can differ
/// from distributionOf's interpolated median in the last digit, so it is kept as it was).
struct Spread {
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
};
Spread spreadOf(std::vector<double> values);

/// Ranks of values, higher better: 1 for the best, ties share the mean of their ranks (so n
/// values' ranks always sum to n(n + 1)/2). +inf ranks first and -inf last, like any value.
std::vector<double> ranksHigherBetter(const std::vector<double>& values);

/// The q-quantile (q in [0, 1]) of sorted values by linear interpolation; 0 when empty.
double quantileOfSorted(const std::vector<double>& sorted, double q);

/// A proportion's 95 % Wilson score interval (z = 1.96): better than the normal approximation
/// for small counts and proportions near 0 or 1. [0, 0] for no trials.
struct Interval {
  double low = 0.0;
  double high = 0.0;
};
Interval wilsonInterval(std::size_t successes, std::size_t trials);

/// Paired comparison of A and B over the same seeds: the median of the differences a - b and
/// how many pairs A wins, B wins or tie, where "wins" follows higher_is_better.
struct PairedComparison {
  std::size_t pairs = 0;
  double median_difference = 0.0;
  std::size_t a_better = 0;
  std::size_t b_better = 0;
  std::size_t ties = 0;
};
PairedComparison pairedComparison(const std::vector<double>& a, const std::vector<double>& b,
                                  bool higher_is_better);

}  // namespace peacock::metrics
