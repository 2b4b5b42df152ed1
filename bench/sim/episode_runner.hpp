#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/sim/plan_snapshot.hpp"
#include "bench/sim/simulated_world.hpp"
#include "env/map/occupancy_map.hpp"
#include "env/vehicle/vehicle_simulator.hpp"
#include "metrics/collectors/metric_collector.hpp"
#include "metrics/io/episode_record.hpp"
#include "planners/planner.hpp"

namespace peacock::bench {

/// One pose of the vehicle and its reference, logged at the camera rate.
struct TraceSample {
  double time_s = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  Eigen::Vector3d reference_position = Eigen::Vector3d::Zero();
};

/// What the caller chooses for one episode beyond the scenario.
struct EpisodeOptions {
  env::VehicleMode mode = env::VehicleMode::kinematic;
  std::uint64_t seed = 0;  // recorded; camera noise and sampling planners derive theirs from it
  std::string planner_params_yaml = "{}";  // recorded with the result
  // s of episode time: the first planning cycle at or after it is captured as a PlanSnapshot
  // (negative: never). Capturing reads the map only, so results are unchanged.
  double snapshot_time = -1.0;
};

/// Everything an episode produces.
struct EpisodeOutput {
  metrics::EpisodeRecord record;
  metrics::EpisodeTiming timing;
  std::vector<metrics::FrameSample> volume_series;
  std::vector<TraceSample> trace;
  std::unique_ptr<env::OccupancyMap> map;
  std::optional<PlanSnapshot> snapshot;  // when EpisodeOptions::snapshot_time was reached
};

/// Runs one episode: take-off (not counted), then the plan / track / sense loop in sim time
/// with a fixed physics step, until goal_reached, crashed, time_limit, exploration_complete,
/// no_feasible_move, planner_failed or diverged. Owns the loop and the clock; every other piece is
/// called by it. Deterministic: the wall clock only feeds EpisodeTiming.
EpisodeOutput runEpisode(const SimulatedWorld& world, planners::Planner& planner,
                         const EpisodeOptions& options);

const char* toString(env::VehicleMode mode);

/// The start pose of an episode with this seed: the scenario's, moved by its start jitter.
/// Throws InputError (field start.jitter_position, naming the seed) when the jittered start or
/// hover point is inside an obstacle, the hover point leaves the flight volume, or it is not
/// in the space the goal check flooded.
env::VehicleState episodeStart(const SimulatedWorld& world, std::uint64_t seed);

/// Derives an independent stream seed from the episode seed (SplitMix64), so adding a random
/// source never shifts another's numbers.
std::uint64_t derivedSeed(std::uint64_t episode_seed, std::uint64_t stream);

}  // namespace peacock::bench
