#pragma once

#include <string>

namespace peacock::env {

/// Every key of the scenario file's sections (vehicle, controller, camera, lidar, map) as a
/// Markdown table: the dotted key, its default (the value when the file leaves it out) and its
/// meaning, generated from the key lists of scenario_keys.hpp that the reader and the record walk.
/// docs/scenarios.md holds the same table; a test keeps them equal.
std::string scenarioKeyTable();

}  // namespace peacock::env
