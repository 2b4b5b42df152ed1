#include "bench/sim/planner_context.hpp"

#include "env/core/input_error.hpp"

namespace peacock::bench {

planners::PlannerContext plannerContext(const env::Scenario& scenario, std::uint64_t seed) {
  planners::PlannerContext context;
  context.map_bounds = scenario.map_bounds;
  context.flight_volume = scenario.flight_volume;
  context.goal_region = scenario.goal_region;
  context.vehicle_radius = scenario.vehicle_radius;
  context.max_speed = scenario.max_speed;
  context.max_acceleration = scenario.max_acceleration;
  context.map_resolution = scenario.map.resolution;
  context.max_yaw_rate = scenario.yaw.max_yaw_rate;
  context.sensor = scenario.sensor;
  context.camera = scenario.camera;
  context.lidar = scenario.lidar;
  context.seed = seed;
  return context;
}

void checkPlannerSetup(planners::Planner& planner, const env::Scenario& scenario,
                       const std::string& params_file) {
  try {
    planner.setup(plannerContext(scenario, 0));
  } catch (const env::InputError& e) {
    if (!e.file().empty()) throw;
    throw env::InputError(params_file, e.line(), e.field(), e.message());
  }
}

}  // namespace peacock::bench
