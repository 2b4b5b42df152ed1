#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/sim/episode_runner.hpp"
#include "bench/sim/simulated_world.hpp"
#include "env/map/occupancy_map.hpp"
#include "env/sensors/depth_camera.hpp"
#include "metrics/io/episode_record.hpp"
#include "planners/planner.hpp"

namespace peacock::bench {

/// One episode that a caller steps cycle by cycle (the Python module, runEpisode): the same
/// take-off, physics steps, sensing, collectors and end checks as runEpisode, which is a loop
/// over it, so an episode stepped from outside is bit-identical to one run by the CLI.
///
///   reset(); if (running()) { setup the planner with plannerContext(); start(limits); }
///   while (running()) planWith(planner);   // or applyPlan / followTrajectory
///   finish();
class EpisodeSession {
 public:
  /// planner_name is recorded, names the planner in the latency table and in snapshots.
  EpisodeSession(const SimulatedWorld& world, const EpisodeOptions& options,
                 std::string planner_name);
  ~EpisodeSession();
  EpisodeSession(const EpisodeSession&) = delete;
  EpisodeSession& operator=(const EpisodeSession&) = delete;

  /// Starts the episode over (with another seed when given): a fresh map, vehicle and
  /// collectors, then the take-off, which maps but counts toward nothing. Throws InputError
  /// when the start jitter of this seed is bad or planning_latency fixed has no time for the
  /// planner. running() is false after it if the take-off crashed.
  void reset(std::optional<std::uint64_t> seed = std::nullopt);
  /// What the planner is set up with: the scenario's context and the planner's seed stream.
  planners::PlannerContext plannerContext() const;
  /// After the planner's setup: records the limits it plans with and maps the frame at t = 0.
  void start(const planners::PlannerLimits& effective_limits);

  bool running() const;
  /// The planning request at the current planning time; references live until the next
  /// apply. Captures the PlanSnapshot first when EpisodeOptions::snapshot_time is due.
  planners::PlanRequest request();
  /// One cycle: records it (cpu_seconds is the planner's CPU time, charged as the scenario's
  /// planning latency says), ends the episode on a terminal status, an empty trajectory or a
  /// jump, else flies the latency and then the plan until its replan_after (at least one
  /// physics step), to the next planning time or the episode's end.
  void applyPlan(const planners::PlanResult& plan, double cpu_seconds);
  /// One cycle of a planner: request(), its plan() timed on this thread's CPU clock, then
  /// applyPlan(). Returns the CPU seconds (measurement: only the latency model reads them).
  double planWith(planners::Planner& planner);
  /// A cycle with no planner CPU: fly this reference (t = 0 is now) for replan_after seconds.
  void followTrajectory(const env::Trajectory& trajectory, double replan_after);

  double time() const;  // s of episode time since the end of take-off
  const env::VehicleState& state() const;
  const env::OccupancyMap& map() const;
  /// The last frame the sensor captured (a camera's depth image; the LiDAR's scan only).
  const env::DepthFrame& lastFrame() const;
  const SimulatedWorld& world() const { return world_; }
  const EpisodeOptions& options() const { return options_; }
  const std::string& plannerName() const { return planner_name_; }
  /// The status so far: "" while running, else the episode status's name.
  const std::string& status() const;
  const std::string& statusDetail() const;
  std::size_t cycles() const;
  /// The record as if the episode ended now (the Table 3 row so far); the map is copied
  /// nowhere, only its hash is computed.
  metrics::EpisodeRecord recordSoFar() const;
  /// The episode's output; the session must be reset() before it is used again.
  EpisodeOutput finish();

 private:
  struct Flight;  // the state of one episode, rebuilt by reset()
  Flight& flight() const;

  const SimulatedWorld& world_;
  EpisodeOptions options_;
  std::string planner_name_;
  std::unique_ptr<Flight> flight_;
};

}  // namespace peacock::bench
