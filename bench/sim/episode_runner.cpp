#include "bench/sim/episode_runner.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <random>

#include "bench/sim/planner_context.hpp"
#include "env/core/input_error.hpp"
#include "env/core/seed_stream.hpp"
#include "env/sensors/depth_camera.hpp"
#include "env/sensors/lidar.hpp"
#include "env/trajectory/takeoff.hpp"
#include "env/trajectory/yaw_policy.hpp"
#include "metrics/collectors/flight_collector.hpp"
#include "metrics/collectors/limits_collector.hpp"
#include "metrics/collectors/mapping_collector.hpp"
#include "metrics/collectors/planning_collector.hpp"
#include "metrics/io/build_info.hpp"
#include "metrics/io/episode_status.hpp"

namespace peacock::bench {
namespace {

constexpr std::uint64_t kCameraNoiseStream = 1;
constexpr std::uint64_t kPlannerStream = 2;
constexpr std::uint64_t kStartStream = 3;

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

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

namespace {

// The episode's mutable state and the pieces it steps; one instance per episode.
class Episode {
 public:
  Episode(const SimulatedWorld& world, planners::Planner& planner, const EpisodeOptions& options)
      : world_(world),
        s_(world.scenario),
        planner_(planner),
        options_(options),
        camera_(cameraParams(), *world.scene),
        lidar_(s_.sensor == env::SensorKind::lidar
                   ? std::make_unique<env::Lidar>(s_.lidar, *world.scene)
                   : nullptr),
        map_(std::make_unique<env::OccupancyMap>(s_.map)),
        start_(episodeStart(world, options.seed)),
        vehicle_(s_.quadrotor, s_.controller, options.mode, start_),
        yaw_(start_.yaw, s_.yaw),
        mapping_(world.true_free_volume_m3, world.observable_volume_m3, s_.reference_time) {
    map_->trackKnownVolume(s_.map_bounds);
    steps_per_frame_ = std::max<std::int64_t>(
        1, std::llround(1.0 / (s_.sensorRateHz() * s_.quadrotor.physics_step)));
  }

  EpisodeOutput run();

 private:
  env::DepthCameraParams cameraParams() const {
    env::DepthCameraParams params = s_.camera;
    params.seed = derivedSeed(options_.seed, kCameraNoiseStream);
    return params;
  }

  // Advances one physics step tracking ref; false when the episode ended.
  bool step(const env::Trajectory& trajectory, double tau, bool counted);
  void sense(const env::ReferenceSample& ref, bool counted);
  void end(metrics::EpisodeStatus status, const std::string& detail);
  // The first obstacle the vehicle sphere meets on the straight step from `from` to `to`.
  std::optional<env::Collision> sweptCollision(const Eigen::Vector3d& from,
                                               const Eigen::Vector3d& to) const;
  PlanSnapshot capture(const planners::PlanRequest& request) const;
  double episodeTime() const { return vehicle_.time() - takeoff_end_s_; }

  const SimulatedWorld& world_;
  const env::Scenario& s_;
  planners::Planner& planner_;
  EpisodeOptions options_;
  env::DepthCamera camera_;
  env::DepthFrame frame_;
  std::unique_ptr<env::Lidar> lidar_;  // set iff the scenario maps with the LiDAR
  std::unique_ptr<env::OccupancyMap> map_;
  env::VehicleState start_;
  env::VehicleSimulator vehicle_;
  env::YawPolicy yaw_;
  metrics::FlightCollector flight_;
  metrics::MappingCollector mapping_;
  metrics::PlanningCollector planning_;
  metrics::LimitsCollector limits_{s_.max_speed, s_.max_acceleration};
  std::vector<TraceSample> trace_;
  std::int64_t steps_per_frame_ = 1;
  double takeoff_end_s_ = 0.0;
  // What the planner plans with (NaN until setup()).
  planners::PlannerLimits effective_limits_{std::numeric_limits<double>::quiet_NaN(),
                                            std::numeric_limits<double>::quiet_NaN()};
  std::string status_;
  std::string detail_;
  std::uint64_t collisions_ = 0;
  env::ReferenceSample last_reference_;  // the tracked reference at the current time
  bool has_reference_ = false;
  // Scenario planning_latency: simulated seconds charged over the episode's cycles, and the
  // largest jump of the reference when a plan takes over after its latency (m).
  double latency_charged_s_ = 0.0;
  double latency_max_switch_m_ = 0.0;
  std::optional<PlanSnapshot> snapshot_;
};

PlanSnapshot Episode::capture(const planners::PlanRequest& request) const {
  PlanSnapshot s;
  s.time_s = request.sim_time;
  s.state = request.state;
  s.has_reference = request.reference != nullptr;
  if (s.has_reference) s.reference = *request.reference;
  s.map_params = request.map.params();
  s.map_serialized = request.map.serialized();
  s.map_hash = env::OccupancyMap::hashOf(s.map_serialized);  // one serialization, not two
  s.source = s_.name + ", planner " + planner_.name() + ", " + toString(options_.mode) +
             " mode, seed " + std::to_string(options_.seed) + ", commit " +
             metrics::currentBuildInfo().git_commit;
  return s;
}

std::optional<env::Collision> Episode::sweptCollision(const Eigen::Vector3d& from,
                                                      const Eigen::Vector3d& to) const {
  // A step shorter than the radius (every normal step: 5 m/s x 2 ms = 1 cm) is checked at its
  // end only; a longer one also at points half a radius apart along it, so it cannot pass
  // through a wall.
  const double radius = s_.vehicle_radius;
  const double length = (to - from).norm();
  if (length > radius && std::isfinite(length)) {
    const auto pieces = static_cast<int>(std::ceil(length / (0.5 * radius)));
    for (int i = 1; i < pieces; ++i) {
      const Eigen::Vector3d p = from + (to - from) * (static_cast<double>(i) / pieces);
      if (auto hit = world_.collision->sphereCollides(p, radius)) return hit;
    }
  }
  return world_.collision->sphereCollides(to, radius);
}

void Episode::end(metrics::EpisodeStatus status, const std::string& detail) {
  status_ = metrics::toString(status);
  detail_ = detail;
}

void Episode::sense(const env::ReferenceSample& ref, bool counted) {
  const env::VehicleState& state = vehicle_.state();
  if (lidar_) {
    lidar_->capture(state.position, state.rotation, frame_.scan);
  } else {
    camera_.capture(state.position, state.rotation, frame_);
  }
  map_->insert(frame_.scan);
  if (!counted) return;
  const double t = episodeTime();
  mapping_.onFrame({t, map_->trackedKnownVolume(), map_->trackedKnownVolumeUnbounded()});
  trace_.push_back({t, state.position, state.velocity, state.yaw, ref.position});
}

bool Episode::step(const env::Trajectory& trajectory, double tau, bool counted) {
  // Kinematic mode puts the vehicle on the reference at the end of the step; dynamic mode
  // holds the controller output computed from the reference at its start. Metrics compare
  // the state at the end of the step with the reference there.
  const double dt = vehicle_.dt();
  const env::ReferenceSample ref_end = trajectory.sample(tau + dt);
  const env::ReferenceSample ref =
      options_.mode == env::VehicleMode::kinematic ? ref_end : trajectory.sample(tau);
  const double commanded_yaw = yaw_.step(ref, dt);
  const Eigen::Vector3d before = vehicle_.state().position;
  vehicle_.step(ref, commanded_yaw);
  const env::VehicleState& state = vehicle_.state();
  if (vehicle_.diverged()) {
    end(metrics::EpisodeStatus::diverged, "the vehicle state became non-finite or ran away");
    return false;
  }
  // The step that ends in a collision is flown, so it counts before the crash ends the episode.
  if (counted) {
    metrics::StepSample sample;
    sample.time_s = episodeTime();
    sample.dt_s = dt;
    sample.position = state.position;
    sample.velocity = state.velocity;
    sample.reference_position = ref_end.position;
    sample.reference_velocity = ref_end.velocity;
    sample.reference_acceleration = ref_end.acceleration;
    sample.reference_jerk = ref_end.jerk;
    sample.reference_snap = ref_end.snap;
    flight_.onStep(sample);
    limits_.onStep(sample);
    last_reference_ = ref_end;
    has_reference_ = true;
  }
  if (const auto hit = sweptCollision(before, state.position)) {
    ++collisions_;
    end(metrics::EpisodeStatus::crashed, "collision with '" + hit->model + "'");
    return false;
  }
  if (vehicle_.steps() % steps_per_frame_ == 0) sense(ref_end, counted);
  if (!counted) return true;
  if (s_.goal_region.contains(state.position)) {
    end(metrics::EpisodeStatus::goal_reached, "arrived in the goal region");
    return false;
  }
  if (episodeTime() >= s_.time_limit) {
    end(metrics::EpisodeStatus::time_limit,
        "time limit of " + std::to_string(s_.time_limit) + " s reached");
    return false;
  }
  return true;
}

EpisodeOutput Episode::run() {
  const auto wall_start = std::chrono::steady_clock::now();

  // Take-off: the camera maps from the ground up, but nothing here counts toward the metrics.
  env::TakeoffParams takeoff_params;
  takeoff_params.altitude = s_.takeoff_altitude;
  const env::Takeoff takeoff(vehicle_.state(), takeoff_params);
  bool running = true;
  sense(takeoff.trajectory().sample(0.0), false);
  while (running) {
    running = step(takeoff.trajectory(), vehicle_.time(), false);
    if (running && takeoff.settled(vehicle_.time(), vehicle_.state())) break;
  }
  takeoff_end_s_ = vehicle_.time();

  const env::PlanningLatency& latency = s_.planning_latency;
  if (latency.mode == env::LatencyMode::fixed && !latency.fixedFor(planner_.name())) {
    throw env::InputError(s_.file, 0, "planning_latency.fixed_s",
                          "mode fixed has no time for planner '" + planner_.name() +
                              "' (give fixed_s a number, or an entry for it)");
  }
  // What the vehicle flies while a cycle's latency runs: the take-off's hover at first, then
  // each plan past its replan time.
  env::Trajectory flying = takeoff.trajectory();
  double flying_tau = vehicle_.time();
  if (running) {
    planner_.setup(plannerContext(s_, derivedSeed(options_.seed, kPlannerStream)));
    effective_limits_ = planner_.effectiveLimits();
    sense(takeoff.trajectory().sample(vehicle_.time()), true);  // the map at t = 0
  }
  auto last_progress = std::chrono::steady_clock::now();
  std::size_t cycles_run = 0;
  while (running) {
    const planners::PlanRequest request{vehicle_.state(), *map_, episodeTime(),
                                        has_reference_ ? &last_reference_ : nullptr};
    // Captured before the CPU clock starts: serialising the map is not planning time.
    if (!snapshot_ && options_.snapshot_time >= 0.0 && episodeTime() >= options_.snapshot_time)
      snapshot_ = capture(request);
    const double cpu_start = threadCpuSeconds();
    const planners::PlanResult plan = planner_.plan(request);
    const double cpu = threadCpuSeconds() - cpu_start;
    // A progress line every 10 s of wall-clock time, for slow cycles (issue 27: an rrt run at
    // 22 s per cycle was silent). Measurement only: nothing the episode computes reads it.
    ++cycles_run;
    if (std::chrono::steady_clock::now() - last_progress >= std::chrono::seconds(10)) {
      last_progress = std::chrono::steady_clock::now();
      std::cerr << "episode: t = " << episodeTime() << " of " << s_.time_limit << " s, "
                << cycles_run << " cycles, the last " << cpu << " s of CPU\n";
    }
    limits_.onPlan({});
    planning_.onPlan({episodeTime(), cpu, plan.status == planners::PlanStatus::recovery,
                      plan.stats.candidates_evaluated, plan.stats.map_lookups,
                      plan.stats.counters});
    if (plan.status == planners::PlanStatus::no_informative_move) {
      end(metrics::EpisodeStatus::exploration_complete, plan.message);
      break;
    }
    if (plan.status == planners::PlanStatus::no_feasible_move) {
      end(metrics::EpisodeStatus::no_feasible_move, plan.message);
      break;
    }
    if (plan.status == planners::PlanStatus::failed || plan.trajectory.empty()) {
      end(metrics::EpisodeStatus::planner_failed,
          plan.message.empty() ? "no trajectory" : plan.message);
      break;
    }
    // A reference that starts away from both the last reference and the vehicle would move
    // a kinematic vehicle there in one step (through walls): the planner failed.
    const Eigen::Vector3d plan_start = plan.trajectory.sample(0.0).position;
    const double jump = std::min((plan_start - vehicle_.state().position).norm(),
                                 has_reference_ ? (plan_start - last_reference_.position).norm()
                                                : std::numeric_limits<double>::infinity());
    if (!(jump <= s_.vehicle_radius)) {
      end(metrics::EpisodeStatus::planner_failed,
          "the trajectory starts " + std::to_string(jump) +
              " m away from the vehicle and its reference (more than the "
              "vehicle radius): a jump, not a path");
      break;
    }
    // The cycle's latency (whole physics steps) is flown on the previous reference; the plan
    // then takes over at its own time of that age and is tracked until replan_after (at least
    // one step), counting steps exactly. Without latency this is the plan from its t = 0.
    const double dt = vehicle_.dt();
    const double charged = latency.chargedSeconds(planner_.name(), cpu);
    const auto delay = std::llround(charged / dt);
    latency_charged_s_ += static_cast<double>(delay) * dt;
    for (std::int64_t i = 0; running && i < delay; ++i) {
      running = step(flying, flying_tau + static_cast<double>(i) * dt, true);
    }
    if (!running) break;
    if (delay > 0) {
      const double switch_jump =
          (plan.trajectory.sample(static_cast<double>(delay) * dt).position -
           flying.sample(flying_tau + static_cast<double>(delay) * dt).position)
              .norm();
      latency_max_switch_m_ = std::max(latency_max_switch_m_, switch_jump);
    }
    const auto steps = std::max<std::int64_t>(delay + 1, std::llround(plan.replan_after / dt));
    std::int64_t i = delay;
    for (; running && i < steps; ++i) {
      running = step(plan.trajectory, static_cast<double>(i) * dt, true);
    }
    flying = plan.trajectory;
    flying_tau = static_cast<double>(i) * dt;
  }

  EpisodeOutput out;
  metrics::EpisodeRecord& r = out.record;
  r.scenario_file = s_.file;
  r.scenario_name = s_.name;
  r.planner = planner_.name();
  r.planner_params = options_.planner_params_yaml;
  r.mode = toString(options_.mode);
  r.seed = options_.seed;
  r.start_position = start_.position;
  r.start_yaw = start_.yaw;
  r.status = status_;
  r.status_detail = detail_;
  r.end_time_s = episodeTime();
  r.end_position = vehicle_.state().position;
  r.takeoff_duration_s = takeoff_end_s_;
  r.planner_max_speed_mps = effective_limits_.max_speed;
  r.planner_max_acceleration_mps2 = effective_limits_.max_acceleration;
  r.collisions = collisions_;
  r.planning_latency_mode = env::toString(latency.mode);
  r.planning_latency_charged_s = latency_charged_s_;
  r.planning_latency_max_switch_m = latency_max_switch_m_;
  flight_.finish(r, out.timing);
  mapping_.finish(r, out.timing);  // after flight_: it needs duration and length
  planning_.finish(r, out.timing);
  limits_.finish(r, out.timing);
  r.map_hash = map_->hash();
  out.volume_series = mapping_.series();
  out.trace = std::move(trace_);
  out.map = std::move(map_);
  out.snapshot = std::move(snapshot_);
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - wall_start;
  out.timing.wall_time_s = wall.count();
  out.timing.real_time_factor = wall.count() > 0.0 ? vehicle_.time() / wall.count() : 0.0;
  return out;
}

}  // namespace

const char* toString(env::VehicleMode mode) {
  return mode == env::VehicleMode::kinematic ? "kinematic" : "dynamic";
}

std::uint64_t derivedSeed(std::uint64_t episode_seed, std::uint64_t stream) {
  return env::streamSeed(episode_seed, stream);
}

EpisodeOutput runEpisode(const SimulatedWorld& world, planners::Planner& planner,
                         const EpisodeOptions& options) {
  Episode episode(world, planner, options);
  return episode.run();
}

}  // namespace peacock::bench
