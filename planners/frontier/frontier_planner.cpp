#include "planners/frontier/frontier_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "env/core/input_error.hpp"
#include "env/trajectory/brake.hpp"
#include "env/trajectory/min_snap.hpp"
#include "env/trajectory/smooth_path.hpp"
#include "planners/common/ompl_space.hpp"
#include "planners/frontier/frontier_target_cost.hpp"

namespace peacock::planners {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kAtRest = 1e-3;                    // m/s
constexpr double kViewTakenYaw = 10.0 * kDegToRad;  // a target this close in yaw and position...

double pathLength(const std::vector<Eigen::Vector3d>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace

FrontierPlanner::FrontierPlanner(const FrontierParams& params) : params_(params) {
  const std::vector<ParamProblem> problems = validate(params_);
  if (!problems.empty()) {
    throw std::invalid_argument("FrontierPlanner: " + describe(problems));
  }
}

void FrontierPlanner::setup(const PlannerContext& context) {
  env::requirePositiveNumber("", 0, "map_resolution", context.map_resolution);
  env::requirePositiveNumber("", 0, "max_speed", context.max_speed);
  env::requirePositiveNumber("", 0, "max_acceleration", context.max_acceleration);
  env::requirePositiveNumber("", 0, "max_yaw_rate", context.max_yaw_rate);
  if (!std::isfinite(context.vehicle_radius) || context.vehicle_radius < 0.0) {
    throw env::InputError(
        "", 0, "vehicle_radius",
        "expected a finite number >= 0, got " + env::numberText(context.vehicle_radius));
  }
  if (!context.map_bounds.valid()) {
    throw env::InputError("", 0, "map_bounds", "expected min < max on every axis");
  }
  context_ = context;
  grid_.emplace(context.map_bounds, context.flight_volume, context.map_resolution);
  common::ValidityParams validity;
  validity.clearance = params_.clearance;
  validity.unknown_is_blocked = true;
  validity_.emplace(context, validity);
  validity.unknown_is_blocked = false;
  occupied_validity_.emplace(context, validity);
  validity.unknown_is_blocked = true;
  validity.clearance = params_.viewpoint_clearance;
  viewpoint_validity_.emplace(context, validity);
  frustum_ = common::Frustum::fromSensor(context, common::sensorRange(context));
  blacklist_ = FrontierBlacklist(params_.blacklist_radius, params_.blacklist_duration);
  clusters_.clear();
  cache_.clear();
  next_cache_.clear();
  trajectory_ = env::Trajectory();
  trajectory_start_ = 0.0;
  target_.reset();
  target_cells_.clear();
  replan_reason_.clear();
  cycle_ = 0;
  failed_cycles_ = 0;
  start_recoveries_ = 0;
}

FrontierPlanner::Start FrontierPlanner::startOf(const PlanRequest& request) const {
  Start start;
  if (request.reference != nullptr) {
    start.boundary.position = request.reference->position;
    start.boundary.velocity = request.reference->velocity;
    start.boundary.acceleration = request.reference->acceleration;
    start.boundary.jerk = request.reference->jerk;
    start.yaw = request.reference->explicit_yaw ? request.reference->yaw : request.state.yaw;
  } else {
    start.boundary.position = request.state.position;
    start.boundary.velocity = request.state.velocity;
    start.yaw = request.state.yaw;
  }
  return start;
}

std::string FrontierPlanner::replanReason(const PlanRequest& request, double elapsed) const {
  if (trajectory_.empty()) return "no plan";
  if (trajectory_.duration() - elapsed < params_.replan_time_to_end)
    return "trajectory nearly done";
  if (elapsed >= params_.covered_min_time && !target_cells_.empty()) {
    std::size_t gone = 0;
    for (std::size_t i : target_cells_) gone += grid_->isFrontier(i) ? 0 : 1;
    if (static_cast<double>(gone) >=
        params_.covered_fraction * static_cast<double>(target_cells_.size())) {
      return "target covered";
    }
  }
  if (elapsed >= params_.replan_period) return "periodic";
  // The rest of the path was in known free space when planned; a known cell never becomes
  // unknown again, so only a cell turned occupied can block it.
  const double step = 0.5 * context_.map_resolution / context_.max_speed;
  for (double t = elapsed; t <= trajectory_.duration(); t += step) {
    if (!occupied_validity_->positionValid(request.map, trajectory_.sample(t).position)) {
      return "path blocked";
    }
  }
  return "";
}

const std::vector<Viewpoint>& FrontierPlanner::viewpointsOf(const FrontierCluster& cluster,
                                                            const env::OccupancyMap& map,
                                                            PlanStats& stats) {
  for (CachedViewpoints& cached : cache_) {
    if (cached.cells == cluster.cells) {
      next_cache_.push_back(std::move(cached));
      cached.cells.clear();  // moved from: never matches again this cycle
      return next_cache_.back().viewpoints;
    }
  }
  ViewpointSearch search = findViewpoints(cluster, map, *viewpoint_validity_, *frustum_, params_);
  stats.map_lookups += search.map_lookups;
  for (auto& [name, value] : stats.counters) {
    if (name == "viewpoints_evaluated") value += static_cast<double>(search.positions_evaluated);
    if (name == "rays_cast") value += static_cast<double>(search.rays_cast);
  }
  next_cache_.push_back({cluster.cells, std::move(search.viewpoints)});
  return next_cache_.back().viewpoints;
}

bool FrontierPlanner::flyable(const env::Trajectory& trajectory, const Start& start,
                              const env::OccupancyMap& map) const {
  if (!env::withinLimits(trajectory, start.boundary, limitsOf(context_))) return false;
  const double step = 0.5 * context_.map_resolution / context_.max_speed;
  for (double s = 0.0; s <= trajectory.duration() + 0.5 * step; s += step) {
    if (!validity_->positionValid(map, trajectory.sample(s).position)) return false;
  }
  return true;
}

std::optional<env::Trajectory> FrontierPlanner::smoothTrajectory(
    const std::vector<Eigen::Vector3d>& path, const Start& start, double final_yaw,
    const env::OccupancyMap& map, bool* braked_first) const {
  const env::MotionLimits limits = limitsOf(context_);
  // env::smoothPath from the reference's full state, so the reference stays continuous.
  auto smooth = [&](const std::vector<Eigen::Vector3d>& points, const env::BoundaryState& from,
                    double yaw0, double yaw1) -> std::optional<env::Trajectory> {
    try {
      return env::smoothPath(points, from, yaw0, yaw1, limits);
    } catch (const std::invalid_argument&) {
      return std::nullopt;  // e.g. a non-finite segment: treat as not smoothable
    }
  };
  // Stop-and-go: at rest at every waypoint, so each leg after the first is a straight motion
  // OMPL already checked.
  auto stopAndGo = [&](const env::BoundaryState& first) -> std::optional<env::Trajectory> {
    env::Trajectory legs;
    env::BoundaryState from = first;
    for (std::size_t i = 1; i < path.size(); ++i) {
      const bool last = i + 1 == path.size();
      const std::optional<env::Trajectory> leg =
          smooth({path[i]}, from, start.yaw, last ? final_yaw : start.yaw);
      if (!leg) return std::nullopt;
      legs = legs.empty() ? *leg : legs.concatenated(*leg);
      from = env::BoundaryState{};
      from.position = legs.sample(legs.duration()).position;
    }
    if (legs.empty()) return std::nullopt;
    return legs;
  };
  std::optional<env::Trajectory> whole = smooth(path, start.boundary, start.yaw, final_yaw);
  if (whole && flyable(*whole, start, map)) return whole;
  std::optional<env::Trajectory> legs = stopAndGo(start.boundary);
  if (legs && flyable(*legs, start, map)) return legs;
  if (start.boundary.velocity.norm() <= kAtRest) return std::nullopt;
  // At speed the turn onto a path that leads elsewhere swings over a limit or out of free
  // space: stop along the velocity first (the shortest checked brake), then stop-and-go from
  // the stop point. Its first leg is not the straight line OMPL checked, but every sample of
  // the whole is checked here.
  for (const double factor : env::kBrakeDistanceFactors) {
    env::Trajectory brake;
    try {
      brake = env::brakeToRest(start.boundary, start.yaw, factor, limits);
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
    if (!flyable(brake, start, map)) continue;
    env::BoundaryState stopped;
    stopped.position = brake.sample(brake.duration()).position;
    const std::optional<env::Trajectory> rest = stopAndGo(stopped);
    if (!rest) return std::nullopt;
    env::Trajectory braked = brake.concatenated(*rest);
    if (!flyable(braked, start, map)) return std::nullopt;
    if (braked_first != nullptr) *braked_first = true;
    return braked;
  }
  return std::nullopt;
}

PlanResult FrontierPlanner::keepOrHold(const Start& start, double elapsed, PlanResult result,
                                       const std::string& why, const env::OccupancyMap& map) {
  result.message = why;
  if (!trajectory_.empty() && elapsed < trajectory_.duration() - 1e-6) {
    result.status = PlanStatus::ok;
    result.trajectory = env::trajectoryFrom(trajectory_, elapsed);
    result.replan_after = std::min(params_.check_interval, result.trajectory.duration());
    return result;
  }
  trajectory_ = env::Trajectory();
  target_cells_.clear();
  result.status = PlanStatus::recovery;
  const Eigen::Vector3d& p = start.boundary.position;
  if (start.boundary.velocity.norm() > kAtRest) {
    // Brake along the current velocity: the shortest stop that stays in known free space within
    // the limits; if none does (a cell beside the vehicle turned occupied closer than it can
    // stop), the shortest within the limits, counted as unchecked.
    const env::MotionLimits limits = limitsOf(context_);
    std::optional<env::Trajectory> unchecked;
    for (const double factor : env::kBrakeDistanceFactors) {
      env::Trajectory brake = env::brakeToRest(start.boundary, start.yaw, factor, limits);
      if (flyable(brake, start, map)) {
        result.trajectory = std::move(brake);
        break;
      }
      if (!unchecked && env::withinLimits(brake, start.boundary, limits)) unchecked = brake;
    }
    if (result.trajectory.empty()) {
      result.trajectory = unchecked ? std::move(*unchecked)
                                    : env::brakeToRest(start.boundary, start.yaw,
                                                       env::kBrakeDistanceFactors[0], limits);
      for (auto& [name, value] : result.stats.counters) {
        if (name == "unchecked_brakes") value += 1.0;
      }
    }
  } else {
    result.trajectory =
        env::Trajectory({env::yawInPlaceSegment(p, start.yaw, 0.0, params_.hold_duration)});
  }
  result.replan_after = result.trajectory.duration();
  return result;
}

double& FrontierPlanner::counter(PlanStats& stats, const char* name) {
  for (auto& [n, value] : stats.counters)
    if (n == name) return value;
  throw std::logic_error("FrontierPlanner: no counter " + std::string(name));
}

// Viewpoints of every cluster; candidates are those not blacklisted, each with the cost bound
// that uses the straight distance for the path length.
FrontierPlanner::Candidates FrontierPlanner::candidatesOf(const PlanRequest& request,
                                                          const Start& start, PlanStats& stats) {
  const double now = request.sim_time;
  Candidates out;
  next_cache_.clear();
  const env::MotionLimits limits = limitsOf(context_);
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    const std::vector<Viewpoint>& viewpoints = viewpointsOf(clusters_[c], request.map, stats);
    if (viewpoints.empty()) ++out.dormant;
    for (const Viewpoint& vp : viewpoints) {
      if (blacklist_.contains(vp.position, now)) {
        ++out.blacklisted;
        continue;
      }
      // A view already taken whose cells are still frontier: the visibility
      // estimate was wrong (e.g. a ray through unknown space), so do not come
      // back to it.
      if ((vp.position - start.boundary.position).norm() <= params_.blacklist_radius &&
          yawDifference(vp.yaw, start.yaw) < kViewTakenYaw) {
        blacklist_.add(vp.position, now);
        ++out.blacklisted;
        continue;
      }
      TargetCostInput in{start.boundary.position, start.boundary.velocity, start.yaw, vp.position,
                         vp.yaw};
      const double bound =
          targetCost(params_.target_choice, in, (vp.position - start.boundary.position).norm(),
                     limits.max_speed, limits.max_yaw_rate, params_.w_dir);
      out.list.push_back({c, vp, bound});
    }
  }
  cache_.swap(next_cache_);
  return out;
}

// The start is not in known free space (unknown cells in the vehicle's own sphere, never seen:
// behind the camera at take-off): yaw in place to see them, up to max_start_recoveries; moving,
// brake first.
PlanResult FrontierPlanner::recoverInvalidStart(const Start& start, double elapsed,
                                                PlanResult result, const env::OccupancyMap& map) {
  if (start.boundary.velocity.norm() > kAtRest ||
      start_recoveries_ >= params_.max_start_recoveries) {
    if (start.boundary.velocity.norm() <= kAtRest) {
      // Frontiers remain but no path can leave the start: infeasible, not a planner failure
      // (it was planner_failed before 2026-12-21).
      result.status = PlanStatus::no_feasible_move;
      result.message =
          "the vehicle's position stays invalid for path "
          "planning (unknown or "
          "occupied cells within radius + clearance) after " +
          std::to_string(start_recoveries_) + " yaw recoveries";
      return result;
    }
    return keepOrHold(start, elapsed, std::move(result), "start invalid; braking", map);
  }
  ++start_recoveries_;
  trajectory_ = env::Trajectory();
  target_cells_.clear();
  const double step = params_.recovery_yaw_step_deg * kDegToRad;
  const double duration = env::yawInPlaceDuration(step, context_.max_yaw_rate);
  result.status = PlanStatus::recovery;
  result.trajectory =
      env::Trajectory({env::yawInPlaceSegment(start.boundary.position, start.yaw, step, duration)});
  result.replan_after = duration;
  result.message = "start position not in known free space; yaw recovery " +
                   std::to_string(start_recoveries_) + " of " +
                   std::to_string(params_.max_start_recoveries);
  return result;
}

// Candidates in order of their bound, each with an OMPL path and a smoothed trajectory, up to
// max_path_attempts or until the bound exceeds the best cost found; a viewpoint no path reached
// is blacklisted.
FrontierPlanner::PathChoice FrontierPlanner::bestPath(const PlanRequest& request,
                                                      const Start& start,
                                                      std::vector<Candidate>& candidates) {
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.bound < b.bound; });
  const ompl::base::SpaceInformationPtr si = common::makeSpaceInformation(
      context_, *validity_, request.map, common::derivedSeed(context_.seed, cycle_ * 64));
  common::PathPlanOptions options;
  options.planner = params_.path_planner;
  options.iterations = static_cast<unsigned>(params_.path_iterations);
  const env::MotionLimits limits = limitsOf(context_);

  PathChoice choice;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const Candidate& candidate : candidates) {
    if (choice.attempts >= params_.max_path_attempts || candidate.bound >= best_cost) break;
    if (!viewpoint_validity_->positionValid(request.map, candidate.viewpoint.position)) continue;
    ++choice.attempts;
    common::PathPlanStats path_stats;
    const std::vector<Eigen::Vector3d> path = common::planPath(
        si, start.boundary.position, candidate.viewpoint.position, options,
        common::derivedSeed(context_.seed,
                            cycle_ * 64 + 1 + static_cast<std::uint64_t>(choice.attempts)),
        &path_stats);
    choice.iterations += path_stats.iterations;
    if (path.empty()) {
      blacklist_.add(candidate.viewpoint.position, request.sim_time);
      ++choice.unreachable;
      continue;
    }
    // A path that cannot be smoothed from the current state (at speed, braking would leave
    // known free space) says nothing about reachability: no blacklisting, just not now.
    bool braked_first = false;
    std::optional<env::Trajectory> trajectory =
        smoothTrajectory(path, start, candidate.viewpoint.yaw, request.map, &braked_first);
    if (!trajectory) {
      ++choice.unsmoothable;
      continue;
    }
    TargetCostInput in{start.boundary.position, start.boundary.velocity, start.yaw,
                       candidate.viewpoint.position, candidate.viewpoint.yaw};
    const double cost = targetCost(params_.target_choice, in, pathLength(path), limits.max_speed,
                                   limits.max_yaw_rate, params_.w_dir);
    if (cost < best_cost) {
      best_cost = cost;
      choice.best = &candidate;
      choice.trajectory = std::move(trajectory);
      choice.braked_first = braked_first;
    }
  }
  return choice;
}

PlanResult FrontierPlanner::plan(const PlanRequest& request) {
  PlanResult result;
  if (!grid_ || !validity_ || !frustum_) {
    result.status = PlanStatus::failed;
    result.message = "FrontierPlanner::plan called before setup";
    return result;
  }
  ++cycle_;
  replan_reason_.clear();
  const Start start = startOf(request);
  if (!start.boundary.position.allFinite() || !start.boundary.velocity.allFinite() ||
      !std::isfinite(start.yaw)) {
    result.status = PlanStatus::failed;
    result.message = "FrontierPlanner::plan: non-finite vehicle state";
    return result;
  }
  const double now = request.sim_time;
  const std::uint64_t lookups_before =
      validity_->lookups() + occupied_validity_->lookups() + viewpoint_validity_->lookups();

  grid_->update(request.map);
  clusters_ = clusterFrontiers(*grid_, params_.cluster_min_cells, params_.cluster_split_distance);
  PlanStats& stats = result.stats;
  stats.counters = {{"frontier_cells", static_cast<double>(grid_->frontierCells().size())},
                    {"clusters", static_cast<double>(clusters_.size())},
                    {"viewpoints_evaluated", 0.0},
                    {"rays_cast", 0.0},
                    {"path_attempts", 0.0},
                    {"path_iterations", 0.0},
                    {"paths_not_smoothable", 0.0},
                    {"paths_braked_first", 0.0},
                    {"unchecked_brakes", 0.0},
                    {"replanned", 0.0}};
  stats.map_lookups = grid_->leavesRead();
  auto finish = [&](PlanResult& r) {
    r.stats.map_lookups += validity_->lookups() + occupied_validity_->lookups() +
                           viewpoint_validity_->lookups() - lookups_before;
    return r;
  };

  const double elapsed = now - trajectory_start_;
  const std::string why = replanReason(request, elapsed);
  if (why.empty()) {
    result.status = PlanStatus::ok;
    result.trajectory = env::trajectoryFrom(trajectory_, elapsed);
    result.replan_after = std::min(params_.check_interval, result.trajectory.duration());
    return finish(result);
  }
  replan_reason_ = why;
  counter(stats, "replanned") = 1.0;
  blacklist_.expire(now);

  Candidates candidates = candidatesOf(request, start, stats);
  stats.candidates_evaluated = candidates.list.size();
  if (candidates.list.empty()) {
    result = keepOrHold(start, elapsed, std::move(result), "", request.map);
    // A blacklisted viewpoint is an informative view no path reached: infeasible, not done.
    // Clusters without a valid viewpoint are FUEL's dormant frontiers, which it counts as
    // explored (no free pose sees min_visible_cells of them).
    const bool unreachable = candidates.blacklisted > 0;
    result.status = unreachable ? PlanStatus::no_feasible_move : PlanStatus::no_informative_move;
    result.message = std::string(unreachable ? "every viewpoint left is unreachable"
                                             : "no cluster with a valid viewpoint left") +
                     " (" + std::to_string(clusters_.size()) + " clusters, " +
                     std::to_string(candidates.dormant) + " without a valid viewpoint, " +
                     std::to_string(candidates.blacklisted) +
                     " viewpoints blacklisted as unreachable)";
    return finish(result);
  }
  if (!validity_->positionValid(request.map, start.boundary.position)) {
    result = recoverInvalidStart(start, elapsed, std::move(result), request.map);
    return finish(result);
  }

  PathChoice choice = bestPath(request, start, candidates.list);
  counter(stats, "path_attempts") = choice.attempts;
  counter(stats, "paths_not_smoothable") = choice.unsmoothable;
  counter(stats, "path_iterations") = static_cast<double>(choice.iterations);
  counter(stats, "paths_braked_first") = choice.braked_first ? 1.0 : 0.0;
  if (choice.best == nullptr) {
    ++failed_cycles_;
    const std::string why_not =
        "no path to any of " + std::to_string(choice.attempts) + " targets tried (" +
        std::to_string(candidates.list.size()) + " candidates; " +
        std::to_string(choice.unreachable) + " unreachable, blacklisted; " +
        std::to_string(choice.unsmoothable) + " paths not smoothable from the current state)";
    if (failed_cycles_ >= params_.max_failed_cycles) {
      // Informative targets exist but none can be reached or flown to: every candidate is
      // infeasible, which tables count apart from a planner that failed to produce anything.
      result.status = PlanStatus::no_feasible_move;
      result.message = why_not + " in " + std::to_string(failed_cycles_) + " consecutive cycles";
      return finish(result);
    }
    result = keepOrHold(start, elapsed, std::move(result), why_not, request.map);
    return finish(result);
  }
  failed_cycles_ = 0;
  start_recoveries_ = 0;
  trajectory_ = std::move(*choice.trajectory);
  trajectory_start_ = now;
  target_ = choice.best->viewpoint;
  target_cells_ = clusters_[choice.best->cluster].cells;
  result.status = PlanStatus::ok;
  result.trajectory = trajectory_;
  result.replan_after = std::min(params_.check_interval, trajectory_.duration());
  return finish(result);
}

PlannerLimits FrontierPlanner::effectiveLimits() const {
  const env::MotionLimits limits = limitsOf(context_);
  return {limits.max_speed, limits.max_acceleration};
}

}  // namespace peacock::planners
