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

/// "peacock, rrt, ...": the names for a message.
std::string knownPlanners();

/// The planner's parameters as a Markdown table (key, default, allowed, meaning), generated
/// from its parameter table; its doc page holds the same table. Throws env::InputError for an
/// unknown name.
std::string plannerParameterTable(const std::string& name);

/// The planner's doc page (docs/planners/<page>.md), relative to the repository; empty for an
/// unknown name.
std::string plannerDoc(const std::string& name);

}  // namespace peacock::planners
