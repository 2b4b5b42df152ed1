#pragma once

#include <memory>

#include "env/scenario/scenario.hpp"
#include "env/sensors/embree_scene.hpp"
#include "env/world/collision_checker.hpp"
#include "env/world/reachable_space.hpp"
#include "env/world/world.hpp"

namespace peacock::bench {

/// The immutable truth of one scenario (design.md: constant model apart from changing state):
/// the world's shapes, its Embree scene for the camera, its FCL objects for collision, and
/// the true free volume inside the map bounds for the coverage metric. Built once, shared by
/// every episode of a suite.
struct SimulatedWorld {
  env::Scenario scenario;
  env::World world;
  std::unique_ptr<env::EmbreeScene> scene;
  std::unique_ptr<env::CollisionChecker> collision;
  double true_free_volume_m3 = 0.0;
  // Free volume inside the map bounds connected to the start through free cells (a flood fill
  // at the map resolution). Equals true_free_volume_m3 when every free cell is connected; the
  // paper maze's walled-off middle hall is not.
  double connected_free_volume_m3 = 0.0;
  // connected_free_volume_m3 plus the obstacle cells that bound it: what a sensor could ever
  // map (mapped volume counts occupied cells too), the coverage reference.
  double observable_volume_m3 = 0.0;
  // The flight volume reached from the hover point (null for flight volumes too large to
  // flood, when the goal check is skipped): jittered starts must lie in it too.
  std::shared_ptr<const env::ReachableSpace> flight_reach;
};

/// Loads the scenario's world (model:// from the scenario's model paths, then GAZEBO_MODEL_PATH)
/// and checks the scenario against it: the start must not be inside an obstacle, and the goal
/// region must be reachable from the hover point within the flight volume. Throws InputError.
SimulatedWorld loadSimulatedWorld(const env::Scenario& scenario);

}  // namespace peacock::bench
