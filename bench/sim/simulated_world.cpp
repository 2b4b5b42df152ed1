#include "bench/sim/simulated_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "env/core/input_error.hpp"
#include "env/world/free_volume.hpp"
#include "env/world/reachable_space.hpp"
#include "env/world/world_loader.hpp"

namespace peacock::bench {
namespace {

// Above this many cells a flood fill would take seconds and hundreds of MB; the checks that
// need one are skipped (and say so) rather than run on a coarser grid that could close a
// narrow passage and reject a valid scenario.
constexpr double kMaxFloodCells = 64e6;

env::Aabb boundingBox(const std::vector<env::Aabb>& boxes) {
  env::Aabb box = boxes.front();
  for (const env::Aabb& b : boxes) {
    box.min = box.min.cwiseMin(b.min);
    box.max = box.max.cwiseMax(b.max);
  }
  return box;
}

bool floodAffordable(const env::Aabb& box, double cell) {
  return box.volume() / (cell * cell * cell) <= kMaxFloodCells;
}

}  // namespace

SimulatedWorld loadSimulatedWorld(const env::Scenario& scenario) {
  env::checkEpisodeLength(scenario);  // again: suite overrides may change the time limit
  SimulatedWorld sim;
  sim.scenario = scenario;
  // loadWorld searches GAZEBO_MODEL_PATH after the scenario's model paths.
  sim.world = env::loadWorld(scenario.world_file, scenario.model_paths);
  sim.scene = std::make_unique<env::EmbreeScene>(sim.world);
  sim.collision = std::make_unique<env::CollisionChecker>(sim.world);

  const double cell = scenario.map.resolution;
  // Solid space for the checks and floods below; an open mesh surface counts within half a
  // cell, so the floods on this grid cannot step through it.
  const env::ShapeContainment solid(sim.world, 0.5 * cell);
  // The vehicle must start (and hover after take-off) clear of every obstacle: not touching a
  // surface (FCL) and not inside a solid (a closed mesh, whose surface alone FCL sees).
  const Eigen::Vector3d hover(scenario.start_position.x(), scenario.start_position.y(),
                              scenario.takeoff_altitude);
  for (const auto& [point, field] : {std::pair{scenario.start_position, "start.position"},
                                     std::pair{hover, "takeoff_altitude"}}) {
    if (const auto hit = sim.collision->sphereCollides(point, scenario.vehicle_radius)) {
      std::ostringstream why;
      why << "the vehicle (radius " << scenario.vehicle_radius << " m) would be inside obstacle '"
          << hit->model << "'";
      throw env::InputError(scenario.file, 0, field, why.str());
    }
    if (solid.contains(point)) {
      throw env::InputError(scenario.file, 0, field,
                            "the vehicle would start inside a solid (a closed mesh, or a cave "
                            "shell's outside)");
    }
  }
  sim.true_free_volume_m3 = env::trueFreeVolume(solid, scenario.map_bounds, cell);

  // The goal must be reachable: flood the flight volume (without one, the box around the map
  // bounds and the goal) from the hover point. A goal behind walls would only ever give
  // time_limit, so it is a scenario error, found before any flight. Cell centres carry the
  // vehicle sphere shrunk by half a cell diagonal (a point once that is <= 0): a real path
  // keeps within that of some centre, so a flyable scenario is never rejected; a passage
  // slightly narrower than the vehicle may pass the check and show up in flight instead.
  const double flood_radius = std::max(0.0, scenario.vehicle_radius - 0.5 * std::sqrt(3.0) * cell);
  const env::Aabb flight_box = boundingBox(
      scenario.flight_volume.empty() ? std::vector{scenario.map_bounds, scenario.goal_region}
                                     : scenario.flight_volume);
  if (floodAffordable(flight_box, cell)) {
    sim.flight_reach = std::make_shared<const env::ReachableSpace>(
        flight_box, cell, hover, [&](const Eigen::Vector3d& c) {
          if (!env::withinFlightVolume(scenario.flight_volume, c)) return false;
          return flood_radius > 0.0 ? !sim.collision->sphereCollides(c, flood_radius)
                                    : !solid.contains(c);
        });
    if (!sim.flight_reach->reachesAny(scenario.goal_region)) {
      std::ostringstream why;
      why << "no point of it can be reached from the start: a flood fill of the flight volume "
          << "on a " << cell << " m grid never enters it";
      throw env::InputError(scenario.file, 0, "goal_region", why.str());
    }
  } else {
    std::fprintf(stderr, "note: flight volume too large to check that the goal is reachable\n");
  }
  // The coverage reference: free space connected to the start through free cells and the
  // obstacle cells around it; space behind closed walls can never be seen.
  if (floodAffordable(scenario.map_bounds, cell)) {
    const env::ReachableSpace connected(
        scenario.map_bounds, cell, hover,
        [&](const Eigen::Vector3d& c) { return !solid.contains(c); });
    sim.connected_free_volume_m3 = connected.reachedVolumeIn(scenario.map_bounds);
    sim.observable_volume_m3 =
        sim.connected_free_volume_m3 + connected.surfaceVolumeIn(scenario.map_bounds);
  } else {
    std::fprintf(stderr,
                 "note: map bounds too large to flood; coverage is of the whole free volume\n");
    sim.connected_free_volume_m3 = sim.true_free_volume_m3;
    sim.observable_volume_m3 = sim.true_free_volume_m3;
  }
  return sim;
}

}  // namespace peacock::bench
