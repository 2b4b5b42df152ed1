#include "env/world/xy_bins.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace peacock::env {
namespace {

// A bin lists every item whose box holds the point (in the given order), at any point: inside
// the grid, on bin edges, and outside it (clamped to the border bins).
TEST(XyBins, EveryItemWhoseBoxHoldsThePointIsListedInOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<XyBins::Item> items;
  for (std::size_t i = 0; i < 300; ++i) {
    const Eigen::Vector2d lo(100 * unit(rng), 40 * unit(rng));
    items.push_back({lo, lo + Eigen::Vector2d(10 * unit(rng), 3 * unit(rng)), 1000 + i});
  }
  const XyBins bins(Eigen::Vector2d(0, 0), Eigen::Vector2d(110, 43), 64.0, items);
  EXPECT_EQ(bins.binsX(), 64u);
  EXPECT_EQ(bins.binsY(), 26u);  // square bins: ceil(43 / (110 / 64))
  for (int k = 0; k < 20000; ++k) {
    Eigen::Vector2d p(130 * unit(rng) - 10, 60 * unit(rng) - 10);
    if (k % 3 == 0) p = p.array().round();  // on bin and box edges
    const auto listed = bins.at(p);
    EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end()));
    for (const XyBins::Item& item : items) {
      if ((p.array() >= item.min.array()).all() && (p.array() <= item.max.array()).all()) {
        ASSERT_NE(std::find(listed.begin(), listed.end(), item.id), listed.end())
            << p.transpose() << " item " << item.id;
      }
    }
  }
}

TEST(XyBins, AnEmptyOrDegenerateGridAnswersSafely) {
  EXPECT_TRUE(XyBins().empty());
  EXPECT_TRUE(XyBins().at(Eigen::Vector2d(1, 2)).empty());
  // A zero-size extent still gives one bin holding the item.
  const XyBins point(Eigen::Vector2d(5, 5), Eigen::Vector2d(0, 0), 128.0,
                     {{Eigen::Vector2d(5, 5), Eigen::Vector2d(5, 5), 3}});
  EXPECT_EQ(point.binsX(), 1u);
  ASSERT_EQ(point.at(Eigen::Vector2d(-1e300, 1e300)).size(), 1u);
  EXPECT_EQ(point.at(Eigen::Vector2d(5, 5))[0], 3u);
}

}  // namespace
}  // namespace peacock::env
