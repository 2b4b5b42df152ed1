#include "metrics/stats/paired_tests.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace peacock::metrics {
namespace {

TEST(WilcoxonSignedRank, MatchesSciPysExactValueOnFishersData) {
  // SciPy's documentation example (Fisher, The Design of Experiments): scipy.stats.wilcoxon(d)
  // gives statistic 24, p = 0.041259765625 (exact).
  EXPECT_DOUBLE_EQ(
      wilcoxonSignedRankP({6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75}),
      0.041259765625);
}

TEST(WilcoxonSignedRank, TiesAndZerosMatchABruteForceEnumeration) {
  // Reference values: all 2^n sign assignments enumerated (Python, mean ranks for ties, zeros
  // dropped), the share at least as extreme, doubled.
  EXPECT_DOUBLE_EQ(wilcoxonSignedRankP({1, -1, 2, 2, -3, 4, 4, 4, 5, -6, 0, 0}), 0.26953125);
  EXPECT_DOUBLE_EQ(wilcoxonSignedRankP({0.5, -0.25, 1.5, 2.0, -3.0, 2.5, 0.75}), 0.375);
  EXPECT_DOUBLE_EQ(wilcoxonSignedRankP({0, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(wilcoxonSignedRankP({}), 1.0);
  // All ten of one sign: 2 / 2^10.
  EXPECT_DOUBLE_EQ(wilcoxonSignedRankP({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), 2.0 / 1024.0);
  EXPECT_THROW(wilcoxonSignedRankP({1.0, std::nan("")}), std::invalid_argument);
}

TEST(WilcoxonSignedRank, BeyondSixtyDifferencesUsesTheNormalApproximation) {
  // d_i = i + 1, negative for every third i (n = 70): W+ = 1633; the normal approximation with
  // continuity correction (computed in Python from the textbook formula) is 0.0224686126596305.
  std::vector<double> d;
  for (int i = 0; i < 70; ++i) d.push_back(i % 3 ? i + 1.0 : -(i + 1.0));
  EXPECT_NEAR(wilcoxonSignedRankP(d), 0.022468612659630478, 1e-12);
}

TEST(McNemarExact, IsTheTwoSidedBinomialOfTheDiscordantPairs) {
  EXPECT_DOUBLE_EQ(mcnemarExactP(1, 9), 22.0 / 1024.0);  // 2 (C(10,0) + C(10,1)) / 2^10
  EXPECT_DOUBLE_EQ(mcnemarExactP(9, 1), 22.0 / 1024.0);
  EXPECT_DOUBLE_EQ(mcnemarExactP(0, 5), 2.0 / 32.0);
  EXPECT_DOUBLE_EQ(mcnemarExactP(3, 3), 1.0);
  EXPECT_DOUBLE_EQ(mcnemarExactP(0, 0), 1.0);
}

TEST(Holm, StepsDownAndKeepsTheOrder) {
  // Sorted 0.005, 0.01, 0.03, 0.04 x 4, 3, 2, 1 = 0.02, 0.03, 0.06, 0.04 -> monotone 0.06.
  const std::vector<double> adjusted = holmAdjusted({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.03);
  EXPECT_DOUBLE_EQ(adjusted[1], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[2], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[3], 0.02);
  EXPECT_DOUBLE_EQ(holmAdjusted({0.6, 0.9})[0], 1.0);
  EXPECT_TRUE(holmAdjusted({}).empty());
}

TEST(BootstrapMedian, IsDeterministicAndBracketsTheMedian) {
  const std::vector<double> v{3, 1, 4, 1, 5, 9, 2, 6, 5, 3};
  const Interval a = bootstrapMedianInterval(v, 7);
  const Interval b = bootstrapMedianInterval(v, 7);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LE(a.low, 3.5);  // the sample median
  EXPECT_GE(a.high, 3.5);
  EXPECT_GE(a.low, 1.0);
  EXPECT_LE(a.high, 9.0);
  const Interval constant = bootstrapMedianInterval({2, 2, 2}, 1);
  EXPECT_EQ(constant.low, 2.0);
  EXPECT_EQ(constant.high, 2.0);
  const Interval none = bootstrapMedianInterval({}, 1);
  EXPECT_EQ(none.low, 0.0);
}

}  // namespace
}  // namespace peacock::metrics
