#include "env/input_error.hpp"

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

}  // namespace
}  // namespace peacock::env
