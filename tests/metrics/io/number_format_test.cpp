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

}  // namespace
}  // namespace peacock::metrics
