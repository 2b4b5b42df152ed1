#pragma once

#include <memory>

#include "env/collision_checker.hpp"
#include "env/embree_scene.hpp"
#include "env/scenario.hpp"
#include "env/world.hpp"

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
};

/// Loads the scenario's world (model:// from the scenario's model paths, then GAZEBO_MODEL_PATH)
/// and checks
/// the scenario against it (the start must not be inside an obstacle). Throws InputError.
SimulatedWorld loadSimulatedWorld(const env::Scenario& scenario);

}  // namespace peacock::bench
