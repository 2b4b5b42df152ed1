#include "planners/rrt/rrt_planner.hpp"

#include "env/core/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <random>

#include "env/trajectory/brake.hpp"
#include "env/trajectory/min_snap.hpp"
#include "env/trajectory/yaw_policy.hpp"
#include "planners/common/ompl_space.hpp"
#include "planners/common/waypoint_execution.hpp"
#include "planners/rrt/branch_value.hpp"
#include "planners/rrt/value_rewiring.hpp"

namespace peacock::planners {
namespace {

// Streams of one cycle's seed: OMPL's samplers and the planner's own yaw draws.
constexpr std::uint64_t kSamplerStream = 1;
constexpr std::uint64_t kYawStream = 2;

// A start slower than this is at rest (a reference that ended its trajectory is exactly 0).
constexpr double kAtRestSpeed = 0.05;        // m/s
constexpr double kAtRestAcceleration = 0.1;  // m/s^2
// m beyond extension_range within which value rewiring looks for parents
// (mav_active_3d_planning's max_rewire_range default: max_extension_range + 0.1).
constexpr double kRewireRangeMargin = 0.1;
// Lengths (m) tried, shortest first, for an escape from a start that is no longer valid.
constexpr double kEscapeLengths[] = {0.25, 0.5, 0.75, 1.0};

std::uint64_t cycleSeed(std::uint64_t seed, std::uint64_t cycle, std::uint64_t stream) {
  const std::uint64_t high = common::derivedSeed(seed, 2 * (cycle * 4 + stream));
  const std::uint64_t low = common::derivedSeed(seed, 2 * (cycle * 4 + stream) + 1);
  return (high << 32) | low;
}

// Uniform in [-pi, pi) from a 64-bit generator, independent of the library's distributions.
double drawYaw(std::mt19937_64& rng) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return (2.0 * u - 1.0) * std::numbers::pi;
}

}  // namespace

RrtPlanner::RrtPlanner(const RrtParams& params, TreeKind kind) : params_(params), kind_(kind) {}

void RrtPlanner::setup(const PlannerContext& context) {
  context_ = context;
  cycle_ = 0;
  remembered_.clear();
  last_ = {};
  previous_ = {};
  previous_time_ = 0.0;
  infeasible_cycles_ = 0;
  setup_error_.clear();
  validity_.reset();
  bare_validity_.reset();
  frustum_.reset();
  const std::vector<ParamProblem> problems = validate(params_);
  if (!problems.empty()) {
    setup_error_ = "parameter " + problems.front().field + ": " + problems.front().message;
    return;
  }
  // A motion checked at steps longer than a map cell would pass through cells unchecked, and
  // OMPL refuses a step as long as the space (issue 27: motion_step 100 was accepted, then
  // every cycle failed inside OMPL).
  if (params_.motion_step > context.map_resolution)
    throw env::InputError("", 0, "motion_step",
                          "expected 0 (half the map resolution) or at most the map resolution (" +
                              env::numberText(context.map_resolution) + " m), got " +
                              env::numberText(params_.motion_step));
  try {
    common::ValidityParams validity;
    validity.clearance = params_.clearance;
    validity.unknown_is_blocked = true;  // NBVP: the tree lives in known free space
    validity.motion_step = params_.motion_step;
    validity_.emplace(context, validity);
    validity.clearance = 0.0;
    bare_validity_.emplace(context, validity);
    frustum_ = common::Frustum::fromSensor(
        context, params_.gain_range > 0.0 ? params_.gain_range : common::sensorRange(context));
  } catch (const std::exception& e) {
    setup_error_ = e.what();
  }
  weights_ = {params_.gain_unknown, params_.gain_free, params_.gain_occupied};
  limits_ = limitsOf(context);
  common::silenceOmplLogging();
}

PlanResult RrtPlanner::plan(const PlanRequest& request) {
  if (!setup_error_.empty() || !validity_ || !frustum_) {
    PlanResult failed;
    failed.status = PlanStatus::failed;
    failed.message = setup_error_.empty() ? "plan() before setup()" : setup_error_;
    return failed;
  }
  try {
    return planCycle(request);
  } catch (const std::exception& e) {  // OMPL or the trajectory solver: never escape
    PlanResult failed;
    failed.status = PlanStatus::failed;
    failed.message = std::string(name()) + ": " + e.what();
    return failed;
  }
}

RrtPlanner::Cycle RrtPlanner::beginCycle(const PlanRequest& request) {
  Cycle c{request};
  // The root: where the reference is (dynamic mode keeps it continuous), else the state.
  c.start_yaw = request.state.yaw;
  if (params_.anchor_at_reference && request.reference != nullptr) {
    c.start.position = request.reference->position;
    c.start.velocity = request.reference->velocity;
    c.start.acceleration = request.reference->acceleration;
    c.start.jerk = request.reference->jerk;
    if (request.reference->explicit_yaw) c.start_yaw = env::wrapAngle(request.reference->yaw);
  } else {
    c.start.position = request.state.position;
    c.start.velocity = request.state.velocity;
  }
  const Eigen::Vector3d& root = c.start.position;

  // The start must hold the vehicle sphere with its clearance; if only the bare sphere fits,
  // this cycle's tree uses the bare sphere (else no edge could leave the start), and if not
  // even that, there is no feasible move.
  validity_->treatAsFreeAround(root);
  bare_validity_->treatAsFreeAround(root);
  c.lookups_before = validity_->lookups() + bare_validity_->lookups();
  last_.bare_clearance = !validity_->positionValid(request.map, root);
  c.validity = last_.bare_clearance ? &*bare_validity_ : &*validity_;
  c.at_rest =
      c.start.velocity.norm() <= kAtRestSpeed && c.start.acceleration.norm() <= kAtRestAcceleration;
  return c;
}

void RrtPlanner::finish(const Cycle& c, PlanResult& r, double best_value, std::size_t nodes) const {
  r.stats.candidates_evaluated = c.gain_evaluations;
  r.stats.map_lookups =
      validity_->lookups() + bare_validity_->lookups() - c.lookups_before + c.gain_lookups;
  r.stats.counters = {{"tree_nodes", static_cast<double>(nodes)},
                      {"gain_evaluations", static_cast<double>(c.gain_evaluations)},
                      {"cells_visited", static_cast<double>(c.cells_visited)},
                      {"rays_cast", static_cast<double>(c.rays_cast)},
                      {"best_gain", best_value},
                      {"reseeded_nodes", static_cast<double>(last_.reseeded)},
                      {"bare_clearance", last_.bare_clearance ? 1.0 : 0.0},
                      {"kept_previous", last_.kept_previous ? 1.0 : 0.0},
                      {"braked", last_.braked ? 1.0 : 0.0},
                      {"held", last_.held ? 1.0 : 0.0},
                      {"turned", last_.turned ? 1.0 : 0.0},
                      {"unchecked_stop", last_.unchecked ? 1.0 : 0.0},
                      {"escaped", last_.escaped ? 1.0 : 0.0},
                      {"rest_at_waypoint", last_.rest_at_waypoint ? 1.0 : 0.0},
                      {"look_ahead", last_.look_ahead ? 1.0 : 0.0},
                      {"value_rewired", static_cast<double>(last_.value_rewired)}};
}

// Acceptable: every sampled point a valid vehicle position, and within the limits (or no
// worse than a start that is already beyond them).
bool RrtPlanner::acceptable(const Cycle& c, const env::Trajectory& t) const {
  if (!env::withinLimits(t, c.start, limits_)) return false;
  const double dt = c.validity->motionStep() / std::max(limits_.max_speed, 1e-3);
  const int steps = static_cast<int>(std::ceil(t.duration() / dt));
  for (int i = 0; i <= steps; ++i) {
    if (!c.validity->positionValid(c.request.map,
                                   t.sample(std::min(t.duration(), i * dt)).position)) {
      return false;
    }
  }
  return true;
}

// Hands over a fallback trajectory, flown to its end before the next cycle.
PlanResult RrtPlanner::hand(const Cycle& c, env::Trajectory t, PlanStatus status,
                            std::string message, double best_value, std::size_t nodes) {
  PlanResult r;
  r.status = status;
  r.message = std::move(message);
  r.replan_after = t.duration();
  previous_ = t;
  previous_time_ = c.request.sim_time;
  r.trajectory = std::move(t);
  finish(c, r, best_value, nodes);
  return r;
}

// No acceptable move this cycle (why). Moving: brake to rest along the velocity, else keep
// flying the previous plan, each checked; only if neither holds, no_feasible_move. At rest:
// hold and retry with the next cycle's samples, up to max_infeasible_cycles in a row.
// look_around: the tree has no edge at all, so from rest turn in place rather than hold.
PlanResult RrtPlanner::noMove(const Cycle& c, const std::string& why, double best_value,
                              std::size_t nodes, bool look_around) {
  if (!c.at_rest) return noMoveWhileMoving(c, why, best_value, nodes);
  PlanResult r;
  ++infeasible_cycles_;
  if (infeasible_cycles_ >= params_.max_infeasible_cycles) {
    r.status = PlanStatus::no_feasible_move;
    r.message = why + " (from rest, " + std::to_string(infeasible_cycles_) + " cycles in a row)";
    finish(c, r, best_value, nodes);
    return r;
  }
  if (look_around && params_.recovery_yaw_step_deg != 0.0) {
    last_.turned = true;
    const double step = params_.recovery_yaw_step_deg * std::numbers::pi / 180.0;
    const double duration = env::yawInPlaceDuration(step, context_.max_yaw_rate);
    return hand(
        c, env::Trajectory({env::yawInPlaceSegment(c.start.position, c.start_yaw, step, duration)}),
        PlanStatus::recovery,
        why + "; turning in place to see more (" + std::to_string(infeasible_cycles_) + " of " +
            std::to_string(params_.max_infeasible_cycles) + ")",
        best_value, nodes);
  }
  last_.held = true;
  return hand(c, env::holdAt(c.start.position, c.start_yaw, params_.hold_duration),
              PlanStatus::recovery,
              why + "; holding at rest to retry (" + std::to_string(infeasible_cycles_) + " of " +
                  std::to_string(params_.max_infeasible_cycles) + ")",
              best_value, nodes);
}

PlanResult RrtPlanner::noMoveWhileMoving(const Cycle& c, const std::string& why, double best_value,
                                         std::size_t nodes) {
  for (const double factor : env::kBrakeDistanceFactors) {
    env::Trajectory brake = env::brakeToRest(c.start, c.start_yaw, factor, limits_);
    if (!acceptable(c, brake)) continue;
    last_.braked = true;
    return hand(c, std::move(brake), PlanStatus::recovery, why + "; braking to rest", best_value,
                nodes);
  }
  if (!previous_.empty()) {
    // (From a moving start the turn onto the new branch can swing out of free space or
    // over a limit, and no straight stop may fit either.)
    env::Trajectory rest = env::trajectoryFrom(previous_, c.request.sim_time - previous_time_);
    if (acceptable(c, rest)) {
      last_.kept_previous = true;
      return hand(c, std::move(rest), PlanStatus::ok, why + "; kept flying the previous plan",
                  best_value, nodes);
    }
    // No checked stop exists (a cell beside the vehicle turned occupied within its sphere's
    // reach, closer than it can stop): the reference keeps stopping as it already does, at
    // the end of the previous plan, and the next cycle escapes from rest.
    last_.kept_previous = true;
    last_.unchecked = true;
    return hand(c, std::move(rest), PlanStatus::recovery,
                why + "; no checked stop: kept stopping along the previous plan", best_value,
                nodes);
  }
  PlanResult r;
  r.status = PlanStatus::no_feasible_move;
  r.message = why +
              " (moving, and neither a brake to rest nor the rest of the previous plan "
              "stays in known free space within the limits)";
  finish(c, r, best_value, nodes);
  return r;
}

// From rest at a start that is no longer a valid vehicle position (not inside an occupied cell:
// that is a collision, not a stale margin): the shortest straight move (rest to rest, so it
// stays on the line) to a valid position along which the sphere never touches more blocking
// cells than at the start.
std::optional<PlanResult> RrtPlanner::escape(const Cycle& c) {
  const env::OccupancyMap& map = c.request.map;
  const Eigen::Vector3d& root = c.start.position;
  if (!c.at_rest || map.state(root, 16) == env::CellState::occupied) return std::nullopt;
  const std::size_t blocking_now = c.validity->blockingCells(map, root);
  for (const double length : kEscapeLengths) {
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const Eigen::Vector3d end = root + Eigen::Vector3d(dx, dy, dz).normalized() * length;
          if (!c.validity->positionValid(map, end)) continue;
          const int steps = static_cast<int>(std::ceil(length / c.validity->motionStep()));
          bool deeper = false;
          for (int i = 1; i < steps && !deeper; ++i) {
            deeper = c.validity->blockingCells(map, root + (end - root) * i / steps) > blocking_now;
          }
          if (deeper) continue;
          last_.escaped = true;
          return hand(c, env::smoothPath({end}, c.start, c.start_yaw, c.start_yaw, limits_),
                      PlanStatus::recovery,
                      "the start is not a valid vehicle position; escaping " +
                          std::to_string(length) + " m to a valid one");
        }
      }
    }
  }
  return std::nullopt;
}

// NBVP's tree of one cycle: the remembered branch re-inserted (each vertex connected to its
// nearest vertex, the edge rechecked against today's map, dropped if blocked), then growth by
// counts, initial_nodes first, then one node at a time until a positive value, up to
// cutoff_nodes; every sample drawn counts against max_samples. Each new vertex gets the best of
// yaw_samples yaws' gains; rrtstar with value_rewiring re-parents on the value.
RrtPlanner::GrownTree RrtPlanner::growTree(Cycle& c, ExplorationTree& tree, std::uint64_t cycle) {
  const env::OccupancyMap& map = c.request.map;
  GrownTree g;
  std::mt19937_64 yaw_rng(cycleSeed(context_.seed, cycle, kYawStream));
  g.yaws = {c.start_yaw};
  g.gains = {0.0};

  last_.remembered = remembered_.size();
  for (const BranchNode& node : remembered_) {
    if (static_cast<int>(tree.size()) >= params_.cutoff_nodes) break;
    if (tree.insertNearest(node.position) >= 0) {
      g.yaws.push_back(node.yaw);
      ++last_.reseeded;
    }
  }
  remembered_.clear();

  const double lambda = params_.lambda_per_extension / params_.extension_range;
  const int yaw_samples =
      params_.yaw_samples > 0 ? params_.yaw_samples : (kind_ == TreeKind::rrtstar ? 4 : 1);
  std::optional<ValueRewiring> rewiring;
  if (kind_ == TreeKind::rrtstar && params_.value_rewiring) {
    rewiring.emplace(params_.extension_range + kRewireRangeMargin, params_.rewire_neighbours,
                     lambda);
  }
  auto evaluate = [&] {
    g.vertices = tree.vertices();
    while (g.yaws.size() < g.vertices.size()) g.yaws.push_back(drawYaw(yaw_rng));
    for (std::size_t i = g.gains.size(); i < g.vertices.size(); ++i) {
      // The best of yaw_samples evenly spaced yaws from the drawn one (ties: the first).
      double best_gain = -1.0;
      const double drawn = g.yaws[i];
      for (int k = 0; k < yaw_samples; ++k) {
        const double yaw =
            k == 0 ? drawn : env::wrapAngle(drawn + 2.0 * std::numbers::pi * k / yaw_samples);
        const common::GainResult gain = common::visibilityGain(
            map, g.vertices[i].position, yaw, *frustum_, context_.map_bounds, weights_);
        ++c.gain_evaluations;
        c.cells_visited += gain.cells_visited;
        c.rays_cast += gain.rays_cast;
        c.gain_lookups += gain.map_lookups;
        if (gain.gain > best_gain) {
          best_gain = gain.gain;
          g.yaws[i] = yaw;
        }
      }
      g.gains.push_back(best_gain);
    }
    if (rewiring) {
      rewiring->update(g.vertices, g.gains,
                       [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
                         return c.validity->motionValid(map, a, b);
                       });
      g.vertices = rewiring->vertices();
      last_.value_rewired = rewiring->rewired();
    }
    g.values = discountedValues(g.vertices, g.gains, lambda);
    g.best = bestVertex(g.values, g.vertices);
  };

  std::uint64_t samples_left = static_cast<std::uint64_t>(params_.max_samples);
  std::size_t target = static_cast<std::size_t>(params_.initial_nodes);
  evaluate();
  while (true) {
    if (tree.size() < target) {
      const std::uint64_t drawn = tree.grow(target, samples_left);
      samples_left -= std::min(drawn, samples_left);
      last_.samples += drawn;
      evaluate();
    }
    if (g.best >= 0 && tree.size() >= static_cast<std::size_t>(params_.initial_nodes)) break;
    if (tree.size() >= static_cast<std::size_t>(params_.cutoff_nodes) || samples_left == 0) break;
    target = std::max(target, tree.size() + 1);
  }

  last_.vertices = g.vertices;
  last_.yaws = g.yaws;
  last_.gains = g.gains;
  for (const BranchValue& v : g.values) last_.values.push_back(v.value);
  return g;
}

// The executed prefix of a branch: whole edges up to execute_length (at least the first edge);
// the edge that crosses execute_length is cut there.
RrtPlanner::Prefix RrtPlanner::executedPrefix(const GrownTree& g,
                                              const std::vector<int>& branch) const {
  const auto at = [&](std::size_t k) {
    return g.vertices[static_cast<std::size_t>(branch[k])].position;
  };
  Prefix p;
  double flown = 0.0;
  for (std::size_t k = 1; k < branch.size(); ++k) {
    const double edge = (at(k) - at(k - 1)).norm();
    if (params_.execute_length > 0.0 && k > 1 && flown + edge > params_.execute_length) {
      const double part = params_.execute_length - flown;
      if (part > 1e-3) {
        p.waypoints.push_back(at(k - 1) + (at(k) - at(k - 1)) * (part / edge));
        p.final_vertex = k;
      }
      break;
    }
    p.waypoints.push_back(at(k));
    flown += edge;
    p.executed_end = k;
    p.final_vertex = k;
    if (params_.execute_length <= 0.0 || flown >= params_.execute_length) break;
  }
  return p;
}

// The executor (planners/common/waypoint_execution): continuous flies on past the prefix's
// end along the rest of the branch, else a straight look-ahead of one extension_range, and
// rests there only when nothing past it passes the check. (A prefix cut inside an edge
// continues along the rest of that edge.)
std::optional<common::ExecutionPlan> RrtPlanner::execute(const Cycle& c, const GrownTree& g,
                                                         const std::vector<int>& branch,
                                                         const Prefix& prefix) const {
  common::ExecutionRequest execution;
  execution.executed = prefix.waypoints;
  for (std::size_t k = prefix.executed_end + 1; k < branch.size(); ++k) {
    execution.continuation.push_back(g.vertices[static_cast<std::size_t>(branch[k])].position);
  }
  execution.look_ahead = params_.extension_range;
  execution.start = c.start;
  execution.start_yaw = c.start_yaw;
  execution.final_yaw = g.yaws[static_cast<std::size_t>(branch[prefix.final_vertex])];
  execution.limits = limits_;
  execution.pattern = params_.execution;
  execution.lead_time = params_.replan_lead_time;
  return common::planExecution(execution,
                               [&](const env::Trajectory& t) { return acceptable(c, t); });
}

void RrtPlanner::remember(const GrownTree& g, const std::vector<int>& branch, std::size_t from) {
  for (std::size_t k = from; k < branch.size(); ++k) {
    const auto vertex = static_cast<std::size_t>(branch[k]);
    remembered_.push_back({g.vertices[vertex].position, g.yaws[vertex]});
  }
}

PlanResult RrtPlanner::planCycle(const PlanRequest& request) {
  const std::uint64_t cycle = cycle_++;
  last_ = {};
  Cycle c = beginCycle(request);
  if (!c.validity->positionValid(request.map, c.start.position)) {
    remembered_.clear();
    if (std::optional<PlanResult> escaped = escape(c)) return std::move(*escaped);
    return noMove(c,
                  "the start is not a valid vehicle position (an occupied cell within the "
                  "vehicle sphere, or outside the flight volume)",
                  0.0, 0);
  }

  const auto si = common::makeSpaceInformation(context_, *c.validity, request.map,
                                               cycleSeed(context_.seed, cycle, kSamplerStream));
  ExplorationTree tree(kind_, si, params_.extension_range, params_.rewire_factor);
  if (!tree.start(c.start.position)) return noMove(c, "OMPL rejects the start state", 0.0, 0);
  const GrownTree g = growTree(c, tree, cycle);
  const std::size_t nodes = g.vertices.size();
  if (nodes <= 1) {
    return noMove(
        c, "no edge could be grown from the start in " + std::to_string(last_.samples) + " samples",
        0.0, nodes, true);
  }
  if (g.best < 0 && nodes < static_cast<std::size_t>(params_.cutoff_nodes)) {
    // The sample budget ran out before the tree reached the cutoff: the tree could not grow
    // (clutter, a clearance too wide for the gaps), which says nothing about what is left to
    // explore. A move problem, not exploration complete.
    return noMove(c,
                  "the tree could not grow past " + std::to_string(nodes) + " vertices in " +
                      std::to_string(last_.samples) + " samples (cutoff " +
                      std::to_string(params_.cutoff_nodes) + "), none with a positive gain",
                  0.0, nodes);
  }
  if (g.best < 0) {
    PlanResult result;
    result.status = PlanStatus::no_informative_move;
    result.message = "no vertex with a positive gain among " + std::to_string(nodes) + " (cutoff " +
                     std::to_string(params_.cutoff_nodes) + ", " + std::to_string(last_.samples) +
                     " samples)";
    finish(c, result, 0.0, nodes);
    return result;
  }
  const double best_value = g.values[static_cast<std::size_t>(g.best)].value;

  const std::vector<int> branch = branchTo(g.vertices, g.best);
  last_.best_branch = branch;
  Prefix prefix = executedPrefix(g, branch);
  std::optional<common::ExecutionPlan> plan = execute(c, g, branch, prefix);
  if (!plan && prefix.waypoints.size() > 1) {
    // The smooth curve through several edges left the checked corridor: fly the first edge.
    prefix = {{g.vertices[static_cast<std::size_t>(branch[1])].position}, 1, 1};
    plan = execute(c, g, branch, prefix);
  }
  if (!plan) {
    // Moving, the best branch seeds the next tree (from wherever the brake leaves the vehicle).
    // At rest, the next tree starts here again: its first edge passed the tree's spaced checks
    // but not the trajectory's finer ones, and re-inserted it would be the best again, every
    // cycle until no_feasible_move (maze seed 5).
    if (!c.at_rest) remember(g, branch, 1);
    return noMove(c,
                  "the smooth trajectory along the best branch's first edge leaves free space "
                  "or exceeds a limit",
                  best_value, nodes);
  }
  last_.rest_at_waypoint = plan->rests_at_prefix_end;
  last_.look_ahead = plan->used_look_ahead;

  // Remember the rest of the best branch for the next tree.
  remember(g, branch, prefix.executed_end + 1);
  PlanResult result;
  result.status = PlanStatus::ok;
  infeasible_cycles_ = 0;
  previous_ = plan->trajectory;
  previous_time_ = request.sim_time;
  result.trajectory = std::move(plan->trajectory);
  result.replan_after = plan->replan_after;
  finish(c, result, best_value, nodes);
  return result;
}

PlannerLimits RrtPlanner::effectiveLimits() const {
  return {limits_.max_speed, limits_.max_acceleration};
}

}  // namespace peacock::planners
