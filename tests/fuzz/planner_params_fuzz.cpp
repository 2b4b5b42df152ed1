// libFuzzer target: planner parameters (planners::createPlanner over the YAML mapping a
// --planner-params file holds), for every registered planner: the first input byte picks the
// planner (modulo the registry's size), the rest is the YAML text. An accepted parameter set is
// set up on a small hand-built context and asked for one plan, so a count, period or spacing
// that passes validation but blows up memory or time is a finding too (-rss_limit_mb,
// -timeout). Built with -DPEACOCK_FUZZ=ON (clang); see docs/bad_input.md "Bad input and resource
// limits". Any outcome but a plan or an env::InputError is a finding.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "env/core/input_error.hpp"
#include "env/core/yaml_fields.hpp"
#include "env/map/occupancy_map.hpp"
#include "planners/planner.hpp"
#include "planners/planner_registry.hpp"
#include "tests/planners/common/hand_map.hpp"

namespace {

using namespace peacock;

// 12 x 6 x 3 m bounds, a 4 x 4 x 2 m free room around the vehicle, the rest unknown: every
// planner finds something to explore at once.
const env::OccupancyMap& handMap() {
  static const env::OccupancyMap map = [] {
    env::OccupancyMap m(planners::common::testing::handMapParams());
    planners::common::testing::markFreeBox(m, {4.0, 1.0, 0.5}, {8.0, 5.0, 2.5});
    return m;
  }();
  return map;
}

planners::PlannerContext handContext() {
  planners::PlannerContext context;
  context.map_bounds = {{0, 0, 0}, {12, 6, 3}};
  context.flight_volume = {context.map_bounds};
  context.goal_region = {{100, 100, 100}, {101, 101, 101}};
  context.camera.max_range = 5.0;
  context.seed = 7;
  return context;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::vector<std::string> names = planners::plannerNames();
  const std::string& name = names[data[0] % names.size()];
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return 0;  // the CLI reports a YAML syntax error as an InputError before createPlanner
  }
  try {
    env::YamlFields params(node, "fuzz.yaml");
    const std::unique_ptr<planners::Planner> planner = planners::createPlanner(name, params);
    planner->setup(handContext());
    env::VehicleState state;
    state.position = {6.0, 3.0, 1.5};
    planner->plan({state, handMap(), 0.0, nullptr});
  } catch (const env::InputError&) {
  }
  return 0;
}
