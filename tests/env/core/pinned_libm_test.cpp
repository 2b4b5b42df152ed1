// env/core/pinned_libm.cpp: every executable's sin, exp, pow, ... are SLEEF's deterministic
// kernels, for our code and for every shared library (they look symbols up in the global scope,
// as dlsym(RTLD_DEFAULT) does).
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sleef.h>

#include <cmath>
#include <limits>

namespace {

using Unary = double (*)(double);

double ulpOf(double x) {
  return std::nextafter(std::abs(x), std::numeric_limits<double>::infinity()) - std::abs(x);
}

Unary globalLookup(const char* name) { return reinterpret_cast<Unary>(dlsym(RTLD_DEFAULT, name)); }

Unary glibcLookup(const char* name) {
  void* libm = dlopen("libm.so.6", RTLD_NOW | RTLD_LOCAL);
  return libm == nullptr ? nullptr : reinterpret_cast<Unary>(dlsym(libm, name));
}

TEST(PinnedLibm, SharedLibrariesResolveToTheSleefKernels) {
  for (const char* name : {"sin", "cos", "tan", "atan", "asin", "acos", "exp", "log", "expm1",
                           "log2", "sinh", "cosh", "tanh"}) {
    const Unary global = globalLookup(name);
    ASSERT_NE(global, nullptr) << name;
    EXPECT_NE(global, glibcLookup(name)) << name << " still resolves to glibc's";
  }
  EXPECT_EQ(globalLookup("sin")(0.7), Sleef_cinz_sind1_u10purec(0.7));
  EXPECT_EQ(globalLookup("exp")(-3.25), Sleef_cinz_expd1_u10purec(-3.25));
}

TEST(PinnedLibm, OurCallsAreTheSleefKernelsToo) {
  volatile double x = 1.2345;  // not folded at compile time
  EXPECT_EQ(std::sin(x), Sleef_cinz_sind1_u10purec(x));
  EXPECT_EQ(std::atan2(x, 0.5), Sleef_cinz_atan2d1_u10purec(x, 0.5));
  EXPECT_EQ(std::pow(x, 2.5), Sleef_cinz_powd1_u10purec(x, 2.5));
  EXPECT_EQ(std::log(x), Sleef_cinz_logd1_u10purec(x));
  double s = 0.0;
  double c = 0.0;
  sincos(x, &s, &c);
  EXPECT_EQ(s, Sleef_cinz_sind1_u10purec(x));
  EXPECT_EQ(c, Sleef_cinz_cosd1_u10purec(x));
}

// Within SLEEF's 1-ulp bound of glibc's results, and IEEE special values kept.
TEST(PinnedLibm, AgreesWithGlibcWithinAnUlpAndKeepsSpecialValues) {
  const Unary glibc_sin = glibcLookup("sin");
  const Unary glibc_exp = glibcLookup("exp");
  ASSERT_NE(glibc_sin, nullptr);
  for (double x = -20.0; x < 20.0; x += 0.0137) {
    EXPECT_LE(std::abs(std::sin(x) - glibc_sin(x)), 2.0 * ulpOf(glibc_sin(x))) << x;
    EXPECT_LE(std::abs(std::exp(x) - glibc_exp(x)), 2.0 * ulpOf(glibc_exp(x))) << x;
  }
  volatile double zero = 0.0;
  EXPECT_TRUE(std::isnan(std::log(-1.0 + zero)));
  EXPECT_EQ(std::log(zero), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(std::exp(-1000.0 + zero), 0.0);
  EXPECT_TRUE(std::isinf(std::exp(1000.0 + zero)));
}

}  // namespace
