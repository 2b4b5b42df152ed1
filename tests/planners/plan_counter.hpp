#pragma once

#include <gtest/gtest.h>

#include <string>

#include "planners/planner.hpp"

namespace peacock::planners::testing {

/// The value of the plan's counter called name; a test failure (and -1) when it has none.
inline double counter(const PlanResult& result, const std::string& name) {
  for (const auto& [counter_name, value] : result.stats.counters)
    if (counter_name == name) return value;
  ADD_FAILURE() << "no counter " << name;
  return -1.0;
}

}  // namespace peacock::planners::testing
