#pragma once

#include <string>

#include "env/scenario/scenario.hpp"

namespace peacock::metrics {

/// Every value of a loaded scenario (defaults and overrides applied) as YAML in the scenario
/// file's own layout (angles in degrees, paths resolved): what episode.json records, so the
/// result says exactly what ran. The sections' keys are the reader's
/// (env/scenario/scenario_keys.hpp); the camera's mount rotation and seed are derived, not keys.
std::string scenarioYaml(const env::Scenario& scenario);

}  // namespace peacock::metrics
