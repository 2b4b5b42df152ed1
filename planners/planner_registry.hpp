#pragma once

#include <memory>
#include <string>
#include <vector>

#include "env/core/yaml_fields.hpp"
#include "planners/planner.hpp"

namespace peacock::planners {

/// Builds the planner called name from its parameter mapping. Throws env::InputError for an
/// unknown name (listing the known ones), an unknown parameter key or an invalid value.
std::unique_ptr<Planner> createPlanner(const std::string& name, env::YamlFields& params);

/// Names createPlanner() accepts, in the registry's order (the paper's planner first).
std::vector<std::string> plannerNames();

}  // namespace peacock::planners
