#include "bench/sim/episode_session.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "bench/sim/planner_context.hpp"
#include "env/core/input_error.hpp"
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

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

// The episode's mutable state and the pieces it steps; one instance per reset().
struct EpisodeSession::Flight {
  Flight(const SimulatedWorld& world, const EpisodeOptions& options,
         const std::string& planner_name)
      : world_(world),
        s_(world.scenario),
        options_(options),
        planner_name_(planner_name),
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

  env::DepthCameraParams cameraParams() const {
    env::DepthCameraParams params = s_.camera;
    params.seed = derivedSeed(options_.seed, kCameraNoiseStream);
    return params;
  }

  void takeOff();
  void start(const planners::PlannerLimits& effective_limits);
  planners::PlanRequest request();
  void applyPlan(const planners::PlanResult& plan, double cpu_seconds);
  // Advances one physics step tracking ref; false when the episode ended.
  bool step(const env::Trajectory& trajectory, double tau, bool counted);
  void sense(const env::ReferenceSample& ref, bool counted);
  void end(metrics::EpisodeStatus status, const std::string& detail);
  // The first obstacle the vehicle sphere meets on the straight step from `from` to `to`.
  std::optional<env::Collision> sweptCollision(const Eigen::Vector3d& from,
                                               const Eigen::Vector3d& to) const;
  PlanSnapshot capture(const planners::PlanRequest& request) const;
  metrics::EpisodeRecord record(metrics::EpisodeTiming& timing) const;
  double episodeTime() const { return vehicle_.time() - takeoff_end_s_; }

  const SimulatedWorld& world_;
  const env::Scenario& s_;
  EpisodeOptions options_;
  std::string planner_name_;
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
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
  bool running_ = true;
  std::size_t cycles_ = 0;
  // What the planner plans with (NaN until start()).
  planners::PlannerLimits effective_limits_{std::numeric_limits<double>::quiet_NaN(),
                                            std::numeric_limits<double>::quiet_NaN()};
  std::string status_;
  std::string detail_;
  std::uint64_t collisions_ = 0;
  env::ReferenceSample last_reference_;  // the tracked reference at the current time
  bool has_reference_ = false;
  // What the vehicle flies while a cycle's latency runs: the take-off's hover at first, then
  // each plan past its replan time.
  env::Trajectory flying_;
  double flying_tau_ = 0.0;
  // Scenario planning_latency: simulated seconds charged over the episode's cycles, and the
  // largest jump of the reference when a plan takes over after its latency (m).
  double latency_charged_s_ = 0.0;
  double latency_max_switch_m_ = 0.0;
  std::optional<PlanSnapshot> snapshot_;
};

PlanSnapshot EpisodeSession::Flight::capture(const planners::PlanRequest& request) const {
  PlanSnapshot s;
  s.time_s = request.sim_time;
  s.state = request.state;
  s.has_reference = request.reference != nullptr;
  if (s.has_reference) s.reference = *request.reference;
  s.map_params = request.map.params();
  s.map_serialized = request.map.serialized();
  s.map_hash = env::OccupancyMap::hashOf(s.map_serialized);  // one serialization, not two
  s.source = s_.name + ", planner " + planner_name_ + ", " + toString(options_.mode) +
             " mode, seed " + std::to_string(options_.seed) + ", commit " +
             metrics::currentBuildInfo().git_commit;
  return s;
}

std::optional<env::Collision> EpisodeSession::Flight::sweptCollision(
    const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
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

void EpisodeSession::Flight::end(metrics::EpisodeStatus status, const std::string& detail) {
  status_ = metrics::toString(status);
  detail_ = detail;
  running_ = false;
}

void EpisodeSession::Flight::sense(const env::ReferenceSample& ref, bool counted) {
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

bool EpisodeSession::Flight::step(const env::Trajectory& trajectory, double tau, bool counted) {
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

void EpisodeSession::Flight::takeOff() {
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
  if (latency.mode == env::LatencyMode::fixed && !latency.fixedFor(planner_name_)) {
    throw env::InputError(s_.file, 0, "planning_latency.fixed_s",
                          "mode fixed has no time for planner '" + planner_name_ +
                              "' (give fixed_s a number, or an entry for it)");
  }
  flying_ = takeoff.trajectory();
  flying_tau_ = vehicle_.time();
}

void EpisodeSession::Flight::start(const planners::PlannerLimits& effective_limits) {
  effective_limits_ = effective_limits;
  sense(flying_.sample(vehicle_.time()), true);  // the map at t = 0
}

planners::PlanRequest EpisodeSession::Flight::request() {
  const planners::PlanRequest request{vehicle_.state(), *map_, episodeTime(),
                                      has_reference_ ? &last_reference_ : nullptr};
  // Captured before the planner's CPU clock starts: serialising the map is not planning time.
  if (!snapshot_ && options_.snapshot_time >= 0.0 && episodeTime() >= options_.snapshot_time)
    snapshot_ = capture(request);
  return request;
}

void EpisodeSession::Flight::applyPlan(const planners::PlanResult& plan, double cpu) {
  ++cycles_;
  limits_.onPlan({});
  planning_.onPlan({episodeTime(), cpu, plan.status == planners::PlanStatus::recovery,
                    plan.stats.candidates_evaluated, plan.stats.map_lookups, plan.stats.counters});
  if (plan.status == planners::PlanStatus::no_informative_move) {
    end(metrics::EpisodeStatus::exploration_complete, plan.message);
    return;
  }
  if (plan.status == planners::PlanStatus::no_feasible_move) {
    end(metrics::EpisodeStatus::no_feasible_move, plan.message);
    return;
  }
  if (plan.status == planners::PlanStatus::failed || plan.trajectory.empty()) {
    end(metrics::EpisodeStatus::planner_failed,
        plan.message.empty() ? "no trajectory" : plan.message);
    return;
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
    return;
  }
  // The cycle's latency (whole physics steps) is flown on the previous reference; the plan
  // then takes over at its own time of that age and is tracked until replan_after (at least
  // one step), counting steps exactly. Without latency this is the plan from its t = 0.
  const double dt = vehicle_.dt();
  const double charged = s_.planning_latency.chargedSeconds(planner_name_, cpu);
  const auto delay = std::llround(charged / dt);
  latency_charged_s_ += static_cast<double>(delay) * dt;
  bool running = true;
  for (std::int64_t i = 0; running && i < delay; ++i) {
    running = step(flying_, flying_tau_ + static_cast<double>(i) * dt, true);
  }
  if (!running) return;
  if (delay > 0) {
    const double switch_jump =
        (plan.trajectory.sample(static_cast<double>(delay) * dt).position -
         flying_.sample(flying_tau_ + static_cast<double>(delay) * dt).position)
            .norm();
    latency_max_switch_m_ = std::max(latency_max_switch_m_, switch_jump);
  }
  const auto steps = std::max<std::int64_t>(delay + 1, std::llround(plan.replan_after / dt));
  std::int64_t i = delay;
  for (; running && i < steps; ++i) {
    running = step(plan.trajectory, static_cast<double>(i) * dt, true);
  }
  flying_ = plan.trajectory;
  flying_tau_ = static_cast<double>(i) * dt;
}

metrics::EpisodeRecord EpisodeSession::Flight::record(metrics::EpisodeTiming& timing) const {
  metrics::EpisodeRecord r;
  r.scenario_file = s_.file;
  r.scenario_name = s_.name;
  r.planner = planner_name_;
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
  r.planning_latency_mode = env::toString(s_.planning_latency.mode);
  r.planning_latency_charged_s = latency_charged_s_;
  r.planning_latency_max_switch_m = latency_max_switch_m_;
  flight_.finish(r, timing);
  mapping_.finish(r, timing);  // after flight_: it needs duration and length
  planning_.finish(r, timing);
  limits_.finish(r, timing);
  r.map_hash = map_->hash();
  return r;
}

EpisodeSession::EpisodeSession(const SimulatedWorld& world, const EpisodeOptions& options,
                               std::string planner_name)
    : world_(world), options_(options), planner_name_(std::move(planner_name)) {}

EpisodeSession::~EpisodeSession() = default;

EpisodeSession::Flight& EpisodeSession::flight() const {
  if (!flight_) throw std::logic_error("EpisodeSession: reset() was not called");
  return *flight_;
}

void EpisodeSession::reset(std::optional<std::uint64_t> seed) {
  if (seed) options_.seed = *seed;
  flight_.reset();
  auto next = std::make_unique<Flight>(world_, options_, planner_name_);
  next->takeOff();
  flight_ = std::move(next);
}

planners::PlannerContext EpisodeSession::plannerContext() const {
  return bench::plannerContext(world_.scenario, derivedSeed(options_.seed, kPlannerStream));
}

void EpisodeSession::start(const planners::PlannerLimits& effective_limits) {
  flight().start(effective_limits);
}

bool EpisodeSession::running() const { return flight().running_; }

planners::PlanRequest EpisodeSession::request() {
  if (!running()) throw std::logic_error("EpisodeSession: the episode has ended");
  return flight().request();
}

void EpisodeSession::applyPlan(const planners::PlanResult& plan, double cpu_seconds) {
  if (!running()) throw std::logic_error("EpisodeSession: the episode has ended");
  flight().applyPlan(plan, cpu_seconds);
}

double EpisodeSession::planWith(planners::Planner& planner) {
  const planners::PlanRequest planning = request();
  const double cpu_start = threadCpuSeconds();
  const planners::PlanResult plan = planner.plan(planning);
  const double cpu = threadCpuSeconds() - cpu_start;
  applyPlan(plan, cpu);
  return cpu;
}

void EpisodeSession::followTrajectory(const env::Trajectory& trajectory, double replan_after) {
  planners::PlanResult plan;
  plan.status = planners::PlanStatus::ok;
  plan.trajectory = trajectory;
  plan.replan_after = replan_after;
  applyPlan(plan, 0.0);
}

double EpisodeSession::time() const { return flight().episodeTime(); }
const env::VehicleState& EpisodeSession::state() const { return flight().vehicle_.state(); }
const env::OccupancyMap& EpisodeSession::map() const { return *flight().map_; }
const env::DepthFrame& EpisodeSession::lastFrame() const { return flight().frame_; }
const std::string& EpisodeSession::status() const { return flight().status_; }
const std::string& EpisodeSession::statusDetail() const { return flight().detail_; }
std::size_t EpisodeSession::cycles() const { return flight().cycles_; }

metrics::EpisodeRecord EpisodeSession::recordSoFar() const {
  metrics::EpisodeTiming timing;
  return flight().record(timing);
}

EpisodeOutput EpisodeSession::finish() {
  Flight& f = flight();
  EpisodeOutput out;
  out.record = f.record(out.timing);
  out.volume_series = f.mapping_.series();
  out.trace = std::move(f.trace_);
  out.map = std::move(f.map_);
  out.snapshot = std::move(f.snapshot_);
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - f.wall_start_;
  out.timing.wall_time_s = wall.count();
  out.timing.real_time_factor = wall.count() > 0.0 ? f.vehicle_.time() / wall.count() : 0.0;
  flight_.reset();
  return out;
}

}  // namespace peacock::bench
