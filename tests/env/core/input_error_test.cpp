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

}  // namespace
}  // namespace peacock::env
