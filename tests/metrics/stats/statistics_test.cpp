#include "metrics/stats/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace peacock::metrics {
namespace {

TEST(Statistics, DistributionOfAnOddCountMatchesHandComputedValues) {
  // mean 4; squared deviations 9 + 4 + 1 + 0 + 36 = 50, / (n - 1) = 12.5; quartiles at
  // positions 1 and 3 of the sorted values.
  const Distribution d = distributionOf({10, 2, 4, 1, 3});
  EXPECT_EQ(d.count, 5u);
  EXPECT_DOUBLE_EQ(d.mean, 4.0);
  EXPECT_DOUBLE_EQ(d.stddev, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(d.median, 3.0);
  EXPECT_DOUBLE_EQ(d.q1, 2.0);
  EXPECT_DOUBLE_EQ(d.q3, 4.0);
  EXPECT_DOUBLE_EQ(d.min, 1.0);
  EXPECT_DOUBLE_EQ(d.max, 10.0);
}

TEST(Statistics, QuantilesOfAnEvenCountInterpolate) {
  // positions 0.75, 1.5, 2.25 of {1, 2, 3, 4}
  const Distribution d = distributionOf({4, 3, 2, 1});
  EXPECT_DOUBLE_EQ(d.median, 2.5);
  EXPECT_DOUBLE_EQ(d.q1, 1.75);
  EXPECT_DOUBLE_EQ(d.q3, 3.25);
  EXPECT_DOUBLE_EQ(d.stddev, std::sqrt(5.0 / 3.0));
}

TEST(Statistics, OneValueHasNoSpreadAndNoneIsAllZero) {
  const Distribution one = distributionOf({7});
  EXPECT_DOUBLE_EQ(one.stddev, 0.0);
  EXPECT_DOUBLE_EQ(one.q1, 7.0);
  const Distribution none = distributionOf({});
  EXPECT_EQ(none.count, 0u);
  EXPECT_DOUBLE_EQ(none.mean, 0.0);
}

TEST(Statistics, WilsonIntervalMatchesPublishedValues) {
  // 8 of 10: (0.4902, 0.9433); 0 of 5: (0, 0.4345); 10 of 10: (0.7225, 1).
  const Interval a = wilsonInterval(8, 10);
  EXPECT_NEAR(a.low, 0.4902, 5e-5);
  EXPECT_NEAR(a.high, 0.9433, 5e-5);
  const Interval b = wilsonInterval(0, 5);
  EXPECT_DOUBLE_EQ(b.low, 0.0);
  EXPECT_NEAR(b.high, 0.4345, 5e-5);
  const Interval c = wilsonInterval(10, 10);
  EXPECT_NEAR(c.low, 0.7225, 5e-5);
  EXPECT_DOUBLE_EQ(c.high, 1.0);
  const Interval none = wilsonInterval(0, 0);
  EXPECT_DOUBLE_EQ(none.high, 0.0);
}

TEST(Statistics, PairedComparisonCountsWinsByDirection) {
  const PairedComparison higher = pairedComparison({5, 3, 4, 9}, {4, 4, 4, 1}, true);
  EXPECT_EQ(higher.pairs, 4u);
  EXPECT_DOUBLE_EQ(higher.median_difference, 0.5);  // differences -1, 0, 1, 8
  EXPECT_EQ(higher.a_better, 2u);
  EXPECT_EQ(higher.b_better, 1u);
  EXPECT_EQ(higher.ties, 1u);
  const PairedComparison lower = pairedComparison({5, 3, 4, 9}, {4, 4, 4, 1}, false);
  EXPECT_EQ(lower.a_better, 1u);
  EXPECT_EQ(lower.b_better, 2u);
  EXPECT_THROW(pairedComparison({1}, {1, 2}, true), std::invalid_argument);
}

TEST(Statistics, RanksPutTheBestFirstAndTiesShareTheirMeanRank) {
  const std::vector<double> ranks = ranksHigherBetter({3.0, 7.0, 3.0, -1.0, 9.0});
  EXPECT_EQ(ranks, (std::vector<double>{3.5, 2.0, 3.5, 5.0, 1.0}));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ranksHigherBetter({-inf, 0.0, inf}), (std::vector<double>{3.0, 2.0, 1.0}));
  EXPECT_TRUE(ranksHigherBetter({}).empty());
}

TEST(Statistics, SpreadIsMedianMinMax) {
  const Spread odd = spreadOf({3.0, 1.0, 2.0});
  EXPECT_EQ(odd.median, 2.0);
  EXPECT_EQ(odd.min, 1.0);
  EXPECT_EQ(odd.max, 3.0);
  EXPECT_EQ(spreadOf({4.0, 1.0, 2.0, 3.0}).median, 2.5);
  const Spread none = spreadOf({});
  EXPECT_EQ(none.median, 0.0);
  EXPECT_EQ(none.max, 0.0);
}

}  // namespace
}  // namespace peacock::metrics
