#include "bench/sim/episode_runner.hpp"

#include <chrono>
#include <iostream>
#include <random>

#include "bench/sim/episode_session.hpp"
#include "env/core/input_error.hpp"
#include "env/core/seed_stream.hpp"

namespace peacock::bench {
namespace {

constexpr std::uint64_t kStartStream = 3;

}  // namespace

env::VehicleState episodeStart(const SimulatedWorld& world, std::uint64_t seed) {
  const env::Scenario& s = world.scenario;
  env::VehicleState state;
  state.position = s.start_position;
  state.yaw = s.start_yaw;
  if (s.start_jitter_position > 0.0 || s.start_jitter_yaw > 0.0) {
    std::mt19937_64 rng(derivedSeed(seed, kStartStream));
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    state.position.x() += s.start_jitter_position * unit(rng);
    state.position.y() += s.start_jitter_position * unit(rng);
    state.yaw += s.start_jitter_yaw * unit(rng);
    const Eigen::Vector3d hover(state.position.x(), state.position.y(), s.takeoff_altitude);
    const std::string which = "seed " + std::to_string(seed) + " moves the start ";
    for (const Eigen::Vector3d& p : {state.position, hover}) {
      if (const auto hit = world.collision->sphereCollides(p, s.vehicle_radius))
        throw env::InputError(s.file, 0, "start.jitter_position",
                              which + "into obstacle '" + hit->model + "'");
    }
    if (!s.insideFlightVolume(hover))
      throw env::InputError(s.file, 0, "start.jitter_position",
                            which + "so that the hover point leaves the flight volume");
    if (world.flight_reach && !world.flight_reach->reachedNear(hover))
      throw env::InputError(s.file, 0, "start.jitter_position",
                            which + "out of the space connected to the goal");
  }
  state.rotation = Eigen::AngleAxisd(state.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return state;
}

const char* toString(env::VehicleMode mode) {
  return mode == env::VehicleMode::kinematic ? "kinematic" : "dynamic";
}

std::uint64_t derivedSeed(std::uint64_t episode_seed, std::uint64_t stream) {
  return env::streamSeed(episode_seed, stream);
}

EpisodeOutput runEpisode(const SimulatedWorld& world, planners::Planner& planner,
                         const EpisodeOptions& options) {
  EpisodeSession session(world, options, planner.name());
  session.reset();
  if (session.running()) {
    planner.setup(session.plannerContext());
    session.start(planner.effectiveLimits());
  }
  auto last_progress = std::chrono::steady_clock::now();
  while (session.running()) {
    const double cpu = session.planWith(planner);
    // A progress line every 10 s of wall-clock time, for slow cycles (issue 27: an rrt run at
    // 22 s per cycle was silent). Measurement only: nothing the episode computes reads it.
    if (std::chrono::steady_clock::now() - last_progress >= std::chrono::seconds(10)) {
      last_progress = std::chrono::steady_clock::now();
      std::cerr << "episode: t = " << session.time() << " of " << world.scenario.time_limit
                << " s, " << session.cycles() << " cycles, the last " << cpu << " s of CPU\n";
    }
  }
  return session.finish();
}

}  // namespace peacock::bench
