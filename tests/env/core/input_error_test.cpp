#include "env/core/input_error.hpp"

#include <gtest/gtest.h>

namespace peacock::env {
namespace {

TEST(InputError, NamesFileLineAndField) {
  const InputError error("maze.yaml", 12, "map.resolution", "expected a number > 0, got -1");
  EXPECT_STREQ(error.what(), "maze.yaml:12: field 'map.resolution': expected a number > 0, got -1");
  EXPECT_EQ(error.file(), "maze.yaml");
  EXPECT_EQ(error.line(), 12);
  EXPECT_EQ(error.field(), "map.resolution");
}

TEST(InputError, OmitsUnknownLineAndField) {
  const InputError error("w.world", 0, "", "file not found");
  EXPECT_STREQ(error.what(), "w.world: file not found");
}

// Issue 14: an option's error read "<input>: field '--out': ...".
TEST(InputError, AnOptionWithoutAFileIsTheCommandLines) {
  EXPECT_STREQ(InputError("", 0, "--out", "expected a folder").what(),
               "command line: field '--out': expected a folder");
  EXPECT_STREQ(InputError("", 0, "speed", "too fast").what(), "<input>: field 'speed': too fast");
}

TEST(InputError, NumbersInMessages) {
  EXPECT_EQ(numberText(0.25), "0.25");
  EXPECT_EQ(numberText(1e308), "1e+308");
  EXPECT_EQ(numberText(7), "7");
  EXPECT_EQ(roundedText(2.0e300), "2e+300");
  EXPECT_EQ(roundedText(1234567.0), "1.23457e+06");
  EXPECT_EQ(roundedText(0.5), "0.5");
}

}  // namespace
}  // namespace peacock::env
