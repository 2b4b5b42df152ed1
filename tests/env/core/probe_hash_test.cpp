#include "env/core/probe_hash.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace peacock::env {
namespace {

TEST(ProbeRandom, TheSameSeedGivesTheSameDrawsInRange) {
  ProbeRandom a(42);
  ProbeRandom b(42);
  for (int i = 0; i < 1000; ++i) {
    const double x = a.uniform(-3.0, 5.0);
    EXPECT_EQ(x, b.uniform(-3.0, 5.0));
    EXPECT_GE(x, -3.0);
    EXPECT_LT(x, 5.0);
  }
  EXPECT_NE(ProbeRandom(1).uniform(), ProbeRandom(2).uniform());
}

TEST(ProbeHash, OneFlippedBitChangesTheHash) {
  ProbeHash a;
  ProbeHash b;
  a.add(1.0);
  b.add(std::nextafter(1.0, 2.0));
  EXPECT_NE(a.value(), b.value());
  ProbeHash c;
  ProbeHash d;
  c.add(1.0f);
  d.add(std::nextafter(1.0f, 2.0f));
  EXPECT_NE(c.value(), d.value());
  ProbeHash e;
  e.add(1.0);
  EXPECT_EQ(e.value(), a.value());
  EXPECT_NE(ProbeHash().value(), a.value());
}

}  // namespace
}  // namespace peacock::env
