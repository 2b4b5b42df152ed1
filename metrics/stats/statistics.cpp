#include "metrics/stats/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace peacock::metrics {

double quantileOfSorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

Distribution distributionOf(std::vector<double> values) {
  Distribution d;
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  const auto n = static_cast<double>(values.size());
  d.count = values.size();
  d.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  if (values.size() > 1) {
    double squares = 0.0;
    for (const double v : values) squares += (v - d.mean) * (v - d.mean);
    d.stddev = std::sqrt(squares / (n - 1.0));
  }
  d.median = quantileOfSorted(values, 0.5);
  d.q1 = quantileOfSorted(values, 0.25);
  d.q3 = quantileOfSorted(values, 0.75);
  d.min = values.front();
  d.max = values.back();
  return d;
}

Spread spreadOf(std::vector<double> values) {
  Spread s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.min = values.front();
  s.max = values.back();
  s.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return s;
}

Interval wilsonInterval(std::size_t successes, std::size_t trials) {
  if (trials == 0) return {};
  constexpr double z = 1.959963984540054;  // the 97.5th percentile of the standard normal
  const auto n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double denominator = 1.0 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

PairedComparison pairedComparison(const std::vector<double>& a, const std::vector<double>& b,
                                  bool higher_is_better) {
  if (a.size() != b.size()) throw std::invalid_argument("pairedComparison: unequal lengths");
  PairedComparison c;
  c.pairs = a.size();
  std::vector<double> differences;
  for (std::size_t i = 0; i < a.size(); ++i) {
    differences.push_back(a[i] - b[i]);
    if (a[i] == b[i]) {
      ++c.ties;
    } else if ((a[i] > b[i]) == higher_is_better) {
      ++c.a_better;
    } else {
      ++c.b_better;
    }
  }
  std::sort(differences.begin(), differences.end());
  c.median_difference = quantileOfSorted(differences, 0.5);
  return c;
}

std::vector<double> ranksHigherBetter(const std::vector<double>& values) {
  std::vector<double> ranks(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::size_t better = 0;
    std::size_t equal = 0;
    for (const double v : values) {
      if (v > values[i]) ++better;
      if (v == values[i]) ++equal;
    }
    ranks[i] = static_cast<double>(better) + 0.5 * static_cast<double>(equal + 1);
  }
  return ranks;
}

}  // namespace peacock::metrics
