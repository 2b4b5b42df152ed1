#pragma once

#include <cstdint>

#include "env/scenario.hpp"
#include "planners/planner.hpp"

namespace peacock::bench {

/// What every planner is told of a scenario (the same world, limits and bounds for all of
/// them, so comparisons are fair), with the planner's own seed.
planners::PlannerContext plannerContext(const env::Scenario& scenario, std::uint64_t seed);

}  // namespace peacock::bench
