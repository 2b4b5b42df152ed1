#pragma once

#include <gtest/gtest.h>

#include <cstdlib>

// A test that needs something outside the repository (../shared's upstream maze, GNU parallel,
// matplotlib) skips on a developer's machine without it, and fails in CI, where
// scripts/test.sh sets PEACOCK_CI=1 after install_deps.sh installed it: CI never passes a test
// that checked nothing.
#define PEACOCK_SKIP_UNLESS_CI(why)                                              \
  do {                                                                           \
    if (std::getenv("PEACOCK_CI") != nullptr) FAIL() << why << " (CI needs it)"; \
    GTEST_SKIP() << why;                                                         \
  } while (false)
