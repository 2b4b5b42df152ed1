#include "metrics/io/number_format.hpp"

#include <gtest/gtest.h>

namespace peacock::metrics {
namespace {

TEST(NumberFormat, ShortestRoundTrip) {
  std::string out;
  appendShortest(out, 0.1);
  out += ',';
  appendShortest(out, 27712.125);
  out += ',';
  appendShortest(out, 1e-300);
  EXPECT_EQ(out, "0.1,27712.125,1e-300");
}

TEST(NumberFormat, ShortestTextIsAppendShortest) {
  for (const double v : {0.1, 1.0 / 3.0, 1e-300, 140.24, -0.0}) {
    std::string appended;
    appendShortest(appended, v);
    EXPECT_EQ(shortestText(v), appended);
  }
  EXPECT_EQ(shortestText(0.1), "0.1");
}

}  // namespace
}  // namespace peacock::metrics
