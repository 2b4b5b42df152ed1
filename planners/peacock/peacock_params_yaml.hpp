#pragma once

#include <string>

#include "planners/peacock/peacock_params.hpp"

namespace peacock::planners {

/// Every PeacockParams key with its value, defaults included, as a block YAML mapping in the
/// struct's order (numbers in shortest round-trip form): what episode.json records as the
/// resolved parameter set. peacockParamsFromYaml() reads it back to the same values.
std::string peacockParamsYaml(const PeacockParams& params);

}  // namespace peacock::planners
