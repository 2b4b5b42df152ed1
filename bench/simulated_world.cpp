#include "bench/simulated_world.hpp"

#include "env/free_volume.hpp"
#include "env/input_error.hpp"
#include "env/world_loader.hpp"

namespace peacock::bench {

SimulatedWorld loadSimulatedWorld(const env::Scenario& scenario) {
  SimulatedWorld sim;
  sim.scenario = scenario;
  // loadWorld searches GAZEBO_MODEL_PATH after the scenario's model paths.
  sim.world = env::loadWorld(scenario.world_file, scenario.model_paths);
  sim.scene = std::make_unique<env::EmbreeScene>(sim.world);
  sim.collision = std::make_unique<env::CollisionChecker>(sim.world);

  // The vehicle must start (and hover after take-off) clear of every obstacle.
  const Eigen::Vector3d hover(scenario.start_position.x(), scenario.start_position.y(),
                              scenario.takeoff_altitude);
  for (const auto& [point, field] : {std::pair{scenario.start_position, "start.position"},
                                     std::pair{hover, "takeoff_altitude"}}) {
    if (const auto hit = sim.collision->sphereCollides(point, scenario.vehicle_radius)) {
      throw env::InputError(scenario.file, 0, field,
                            "the vehicle (radius " + std::to_string(scenario.vehicle_radius) +
                                " m) would be inside obstacle '" + hit->model + "'");
    }
  }
  sim.true_free_volume_m3 =
      env::trueFreeVolume(sim.world, scenario.map_bounds, scenario.map.resolution);
  return sim;
}

}  // namespace peacock::bench
