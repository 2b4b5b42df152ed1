#pragma once

#include <cstdint>
#include <string>

#include "env/scenario/scenario.hpp"
#include "planners/planner.hpp"

namespace peacock::bench {

/// What every planner is told of a scenario (the same world, limits and bounds for all of
/// them, so comparisons are fair), with the planner's own seed.
planners::PlannerContext plannerContext(const env::Scenario& scenario, std::uint64_t seed);

/// Sets planner up against the scenario once, before any flight, so parameters that do not
/// fit the scenario (a speed above vehicle.max_speed, ...) fail at once. An env::InputError
/// without a file is re-raised naming params_file (the planner cannot know it).
void checkPlannerSetup(planners::Planner& planner, const env::Scenario& scenario,
                       const std::string& params_file);

}  // namespace peacock::bench
