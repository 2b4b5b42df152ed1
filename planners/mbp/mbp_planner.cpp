#include "planners/mbp/mbp_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "env/core/input_error.hpp"
#include "env/core/seed_stream.hpp"
#include "env/trajectory/brake.hpp"
#include "env/trajectory/smooth_path.hpp"
#include "planners/mbp/braking_check.hpp"
#include "planners/mbp/global_path.hpp"

namespace peacock::planners {
namespace {

double wrapAngle(double a) {
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

std::uint64_t cycleSeed(std::uint64_t seed, std::uint64_t cycle) {
  return env::streamSeed(seed, cycle);
}

env::Aabb intersect(const env::Aabb& a, const env::Aabb& b) {
  return {a.min.cwiseMax(b.min), a.max.cwiseMin(b.max)};
}

}  // namespace

MbpPlanner::MbpPlanner(const MbpParams& params) : params_(params) {
  const std::vector<ParamProblem> problems = validate(params_);
  if (!problems.empty()) throw std::invalid_argument("MbpParams: " + describe(problems));
}

void MbpPlanner::setup(const PlannerContext& context) {
  context_ = context;
  // The scenario's limits unless a parameter lowers one (docs/fair_baselines.md).
  const auto limit = [](double configured, double scenario, const char* field) {
    if (configured > scenario) {
      throw env::InputError("", 0, field,
                            "expected 0 (the scenario's " + env::numberText(scenario) +
                                ") or at most the scenario's: a planner parameter may only lower "
                                "a vehicle limit, got " +
                                env::numberText(configured));
    }
    return configured > 0.0 ? configured : scenario;
  };
  max_speed_ = limit(params_.max_speed, context.max_speed, "max_speed");
  max_acceleration_ = limit(params_.max_acceleration, context.max_acceleration, "max_acceleration");
  braking_deceleration_ =
      params_.braking_deceleration > 0.0 ? params_.braking_deceleration : max_acceleration_;
  // A braking test checks a state every braking_step until rest; at the scenario's top speed
  // that is at most this many (the defaults: 2.5 m/s / 2 m/s^2 / 0.05 s = 25).
  constexpr double kMaxBrakingStates = 1000.0;
  const double braking_states = max_speed_ / braking_deceleration_ / params_.braking_step;
  if (!(braking_states <= kMaxBrakingStates)) {
    throw env::InputError("", 0, "braking_step",
                          "expected at most 1000 braking states per test (max speed " +
                              env::numberText(max_speed_) + " m/s / deceleration " +
                              env::numberText(braking_deceleration_) +
                              " m/s^2 / braking_step), got " + env::numberText(braking_states));
  }
  rays_ = gainRays(context, params_);
  // Every tree vertex casts every gain ray out to the gain range: bound the cells one cycle can
  // walk (defaults: camera 180 rays, LiDAR 720, x 720 vertices x 31-41 cells = 4e6-2.1e7).
  // (planner_params_fuzz: 1,544 vertices x 540 rays x 11 cells, 9e6, took 0.2 s in Release.)
  constexpr double kMaxGainCellsPerCycle = 2.5e7;
  const double gain_cells = maxTreeVertices(params_) *
                            static_cast<double>(rays_.directions.size()) *
                            (rays_.range / context.map_resolution + 1.0);
  if (!(gain_cells <= kMaxGainCellsPerCycle)) {
    throw env::InputError("", 0, "gain_azimuth_step_deg",
                          "expected at most 2.5e7 gain-ray cells per cycle (tree vertices x gain "
                          "rays x gain range / map resolution), got " +
                              env::numberText(gain_cells) + " (" +
                              std::to_string(rays_.directions.size()) + " rays)");
  }
  const double unknown_radius =
      params_.unknown_radius == 0.0 ? context.vehicle_radius : params_.unknown_radius;
  if (unknown_radius < context.vehicle_radius) {
    throw env::InputError("", 0, "unknown_radius",
                          "expected 0 (the vehicle radius) or at least the vehicle radius " +
                              env::numberText(context.vehicle_radius) +
                              " m: unknown cells nearer the centre may be walls, got " +
                              env::numberText(params_.unknown_radius));
  }
  check_.emplace(context.flight_volume, context.map_bounds,
                 context.vehicle_radius + params_.clearance, unknown_radius,
                 context.map_resolution);
  bare_check_.emplace(context.flight_volume, context.map_bounds, context.vehicle_radius,
                      unknown_radius, context.map_resolution);
  tree_.emplace(params_, max_speed_, max_acceleration_);
  cycle_ = 0;
  current_ = env::Trajectory();
  elapsed_ = 0.0;
  moving_ = false;
  has_direction_ = false;
  zero_unknown_cycles_ = 0;
  failed_cycles_ = 0;
  unreachable_frontiers_.clear();
  graph_.emplace(params_.graph_link_range, 0.5 * context.map_resolution);
  graph_yaw_.clear();
  last_root_vertex_ = -1;
  last_flown_.clear();
}

void MbpPlanner::growGraph(const std::vector<std::pair<double, int>>& ranked,
                           const std::vector<VertexGain>& gains) {
  // The graph is global (mbplanner_ros links it in the whole map): this cycle's local box must
  // not cut its links, or a climb of local_box_z leaves the older vertices unlinked.
  check_->clearLocalBox();
  // The visited pose: this cycle's root, linked along the segment flown to it.
  const Eigen::Vector3d root = last_.root.position;
  const std::optional<int> from =
      last_root_vertex_ >= 0 ? std::optional<int>(last_root_vertex_) : std::nullopt;
  last_root_vertex_ = graph_->addVertex(root, false, from, last_flown_, cells_, *check_);
  graph_yaw_.push_back(0.0);
  // Up to three leaves that see unknown cells, 2 m apart, linked along their branches.
  constexpr int kLeavesKept = 3;
  constexpr double kLeafSpacing = 2.0;
  std::vector<Eigen::Vector3d> kept;
  for (const auto& [score, leaf] : ranked) {
    if (static_cast<int>(kept.size()) >= kLeavesKept) break;
    const TreeNode& l = last_.nodes[static_cast<std::size_t>(leaf)];
    if (gains[static_cast<std::size_t>(leaf)].unknown == 0) continue;
    const bool spaced = std::all_of(kept.begin(), kept.end(), [&](const Eigen::Vector3d& k) {
      return (k - l.state.position).norm() >= kLeafSpacing;
    });
    if (!spaced) continue;
    std::vector<Eigen::Vector3d> via;
    for (const int v : tree_->branch(leaf)) {
      if (v != 0 && v != leaf)
        via.push_back(last_.nodes[static_cast<std::size_t>(v)].state.position);
    }
    graph_->addVertex(l.state.position, true, last_root_vertex_, via, cells_, *check_);
    graph_yaw_.push_back(l.yaw);
    kept.push_back(l.state.position);
  }
}

PlanResult MbpPlanner::brake(PlanResult result, const std::string& why) {
  // The stop at the end of the current segment was checked when that segment was chosen.
  env::Trajectory trajectory =
      env::trajectoryFrom(current_, elapsed_)
          .concatenated(brakingTrajectory(pending_end_, braking_deceleration_));
  result.status = PlanStatus::recovery;
  result.replan_after = trajectory.duration();
  result.trajectory = trajectory;
  result.message = why;
  current_ = std::move(trajectory);
  elapsed_ = result.replan_after;
  moving_ = false;
  // The flight since the last graph vertex goes on to the segment's end, then straight ahead
  // to rest: the next vertex links along both (mbplanner's global graph is the flown one).
  last_flown_.push_back(pending_end_.position);
  last_.braked = true;
  return result;
}

PlanResult MbpPlanner::reposition(PlanResult result, const PlanRequest& request) {
  const Eigen::Vector3d at = last_.root.position;
  check_->clearLocalBox();  // links and the path run in the whole map, as growGraph's
  // The start joins the graph along the path flown to it from the last visited vertex (this
  // cycle's root when growGraph ran, else the one before), as every visited pose does: a start
  // beside unknown cells has no free straight link, and before 2026-12-21 it had only those
  // (63-77 frontiers ended "no graph link to the start" on the maze).
  std::optional<int> from;
  std::vector<Eigen::Vector3d> via;
  if (last_root_vertex_ >= 0) {
    from = last_root_vertex_;
    if ((graph_->position(last_root_vertex_) - at).norm() > 1e-6) via = last_flown_;
  }
  const int start = graph_->addVertex(at, false, from, via, cells_, *check_);
  graph_yaw_.push_back(0.0);
  last_root_vertex_ = start;
  last_flown_.clear();
  const auto unknownGain = [&](int v) {
    return params_.gain_unknown * vertexGain(cells_, graph_->position(v),
                                             graph_yaw_[static_cast<std::size_t>(v)], rays_,
                                             context_.map_bounds, params_)
                                      .unknown;
  };
  env::MotionLimits limits = limitsOf(context_);
  limits.max_speed = max_speed_;
  limits.max_acceleration = max_acceleration_;
  constexpr int kAttempts = 3;
  int attempt = 0;
  for (; attempt < kAttempts; ++attempt) {
    const std::optional<GlobalGraph::Target> target =
        graph_->bestFrontier(start, params_.global_distance_decay, unknownGain);
    if (!target) break;
    const std::optional<env::Trajectory> found =
        globalPath(at, request.state.yaw, target->waypoints, limits, 1.0, cells_, *check_);
    if (!found) {
      graph_->dropFrontier(target->vertex);
      unreachable_frontiers_.push_back(target->vertex);
      continue;
    }
    const env::Trajectory& path = *found;
    graph_->dropFrontier(target->vertex);  // going there: its leaf is used up
    result.status = PlanStatus::ok;
    result.trajectory = path;
    result.replan_after = path.duration();
    result.message = "global re-positioning";
    result.stats.counters.emplace_back("global_path_length", target->length);
    current_ = path;
    elapsed_ = path.duration();
    moving_ = false;
    zero_unknown_cycles_ = 0;
    failed_cycles_ = 0;
    last_.global = true;
    last_.global_path = target->waypoints;
    // The next root (the target, where the path ends at rest) links along the graph path.
    last_flown_.assign(target->waypoints.begin(), target->waypoints.empty()
                                                      ? target->waypoints.end()
                                                      : target->waypoints.end() - 1);
    return result;
  }
  if (attempt == kAttempts) {
    // Every attempt this cycle failed, and those frontiers are dropped: hold, and the next
    // cycle tries the next ones rather than ending with frontiers untried.
    result.status = PlanStatus::recovery;
    result.trajectory = env::holdAt(at, request.state.yaw, params_.hold_duration);
    result.replan_after = params_.hold_duration;
    result.message = "global planner: the " + std::to_string(kAttempts) +
                     " best frontiers had no smooth path; holding to try the next";
    last_.held = true;
    return result;
  }
  // Once per episode (it ends here): frontiers that still see unknown cells, dropped for want
  // of a smooth path or left unconnected to the start by the graph's links.
  int no_path = 0;
  int unlinked = 0;
  for (int v = 0; v < static_cast<int>(graph_->size()); ++v) {
    if (v == start) continue;
    const bool dropped = std::find(unreachable_frontiers_.begin(), unreachable_frontiers_.end(),
                                   v) != unreachable_frontiers_.end();
    if (!dropped && !graph_->isFrontier(v)) continue;
    if (unknownGain(v) <= 0.0) continue;
    ++(dropped ? no_path : unlinked);
  }
  if (no_path + unlinked > 0) {
    result.status = PlanStatus::no_feasible_move;
    result.message = "global planner: no frontier reachable; " + std::to_string(no_path) +
                     " with unknown cells had no smooth path, " + std::to_string(unlinked) +
                     " no graph link to the start";
    return result;
  }
  result.status = PlanStatus::no_informative_move;
  result.message = "global planner: no frontier with unknown cells left";
  return result;
}

void MbpPlanner::updateExploringDirection(const Eigen::Vector3d& position) {
  // mbtree.cpp timerCallback: once the vehicle has moved 0.5 m (horizontally) from the last
  // kept position, the direction moves 70% of the way to that motion's heading.
  constexpr double kMinDist = 0.5;
  constexpr double kAlpha = 0.3;
  const Eigen::Vector2d d = (position - last_direction_position_).head<2>();
  if (d.norm() < kMinDist) return;
  const double heading = std::atan2(d.y(), d.x());
  exploring_direction_ =
      wrapAngle(exploring_direction_ + (1.0 - kAlpha) * wrapAngle(heading - exploring_direction_));
  last_direction_position_ = position;
}

PlanResult MbpPlanner::plan(const PlanRequest& request) {
  if (!check_) throw std::logic_error("MbpPlanner::plan before setup");
  const std::uint64_t cycle = cycle_++;
  std::mt19937_64 rng(cycleSeed(context_.seed, cycle));
  last_ = CycleRecord{};
  PlanResult result;

  if (!has_direction_) {
    has_direction_ = true;
    exploring_direction_ = request.state.yaw;  // MBP's exp_dir: where the vehicle faces
    last_direction_position_ = request.state.position;
  }
  updateExploringDirection(request.state.position);

  // Root: the end of the segment being flown, or (at rest) where the reference holds.
  PrimitiveState root;
  if (moving_) {
    root = pending_end_;
  } else {
    root.position = request.reference ? request.reference->position : request.state.position;
  }
  root.acceleration = Eigen::Vector3d::Zero();
  last_.root = root;
  last_.from_rest = !moving_;

  const Eigen::Vector3d local(params_.local_box_xy, params_.local_box_xy, params_.local_box_z);
  const env::Aabb local_box{root.position - local, root.position + local};
  // Gain cells count inside the map bounds and MBP's local box plus its extension (= size).
  const env::Aabb gain_bounds =
      intersect(context_.map_bounds, {root.position - 2.0 * local, root.position + 2.0 * local});
  const Eigen::Vector3d reach = local + Eigen::Vector3d::Constant(rays_.range + 1.0);
  cells_.reset(request.map,
               intersect(context_.map_bounds, {root.position - reach, root.position + reach}),
               context_.map_resolution);
  for (VehicleCheck* c : {&*check_, &*bare_check_}) {
    c->setLocalBox(local_box);
    c->setFreeCentre(root.position);
  }
  // This cycle's check: the bare sphere when the root is within the clearance of a wall.
  last_.bare_clearance = check_->check(cells_, root.position) == Footprint::occupied &&
                         bare_check_->check(cells_, root.position) != Footprint::occupied;
  const VehicleCheck& check = last_.bare_clearance ? *bare_check_ : *check_;

  tree_->build(root, exploring_direction_, cells_, check, rng);
  const std::vector<TreeNode>& nodes = tree_->nodes();
  last_.nodes = nodes;
  const TreeCounts& tc = tree_->counts();

  // Gains: leaves one by one; interior vertices in the same cluster_range cell share the gain
  // of the first of them (mbtree.cpp clusters interior vertices within kdtree_range).
  std::vector<VertexGain> gains(nodes.size());
  std::vector<std::pair<Eigen::Vector3i, std::size_t>> clusters;
  std::uint64_t gain_evaluations = 0;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const Eigen::Vector3d& p = nodes[i].state.position;
    if (!nodes[i].children.empty() && params_.cluster_range > 0.0) {
      const Eigen::Vector3d s = p / params_.cluster_range;
      const Eigen::Vector3i key(static_cast<int>(std::floor(s.x())),
                                static_cast<int>(std::floor(s.y())),
                                static_cast<int>(std::floor(s.z())));
      const auto it = std::find_if(clusters.begin(), clusters.end(),
                                   [&](const auto& c) { return c.first == key; });
      if (it != clusters.end()) {
        gains[i] = gains[it->second];
        continue;
      }
      clusters.emplace_back(key, i);
    }
    gains[i] = vertexGain(cells_, p, nodes[i].yaw, rays_, gain_bounds, params_);
    ++gain_evaluations;
  }

  // Candidates: leaves with a long enough branch, by score (sum of vertex gains, root excluded).
  std::vector<double> scores(nodes.size(), -1.0);
  std::vector<std::pair<double, int>> ranked;
  for (const int leaf : tree_->leaves()) {
    if (nodes[static_cast<std::size_t>(leaf)].length <= params_.min_path_length) continue;
    double score = 0.0;
    for (const int v : tree_->branch(leaf)) score += gains[static_cast<std::size_t>(v)].gain;
    scores[static_cast<std::size_t>(leaf)] = score;
    if (score > 0.0) ranked.emplace_back(score, leaf);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  last_.positive_branches = ranked.size();

  std::uint64_t braking_checks = 0;
  int best = -1;
  std::vector<PrimitiveState> executed;
  for (const auto& [score, leaf] : ranked) {
    const TreeNode& l = nodes[static_cast<std::size_t>(leaf)];
    // MBP's filter at the leaf, then the stop this planner would actually fly: from the end
    // of the executed part.
    if (!brakingSafe(cells_, check, l.state, braking_deceleration_, params_.braking_step,
                     &braking_checks)) {
      ++last_.braking_rejected;
      continue;
    }
    std::vector<PrimitiveState> states = tree_->branchStates(leaf);
    double length = 0.0;
    std::size_t cut = states.size();
    for (std::size_t i = 1; i < states.size(); ++i) {
      length += (states[i].position - states[i - 1].position).norm();
      if (length >= params_.max_traverse_length) {
        cut = i + 1;
        break;
      }
    }
    states.resize(cut);
    if (!brakingSafe(cells_, check, states.back(), braking_deceleration_, params_.braking_step,
                     &braking_checks)) {
      ++last_.braking_rejected;
      continue;
    }
    best = leaf;
    executed = std::move(states);
    break;
  }
  last_.gains = gains;
  last_.scores = scores;
  last_.best_leaf = best;

  PlanStats& st = result.stats;
  st.candidates_evaluated = tc.samples;
  st.map_lookups = cells_.octreeLookups();
  st.counters = {{"tree_nodes", static_cast<double>(nodes.size())},
                 {"primitives", static_cast<double>(tc.samples)},
                 {"rejected_occupied", static_cast<double>(tc.rejected_occupied)},
                 {"rejected_unknown", static_cast<double>(tc.rejected_unknown)},
                 {"rejected_outside", static_cast<double>(tc.rejected_outside)},
                 {"rejected_separation", static_cast<double>(tc.rejected_separation)},
                 {"truncated", static_cast<double>(tc.truncated)},
                 {"gain_evaluations", static_cast<double>(gain_evaluations)},
                 {"rays_cast", static_cast<double>(gain_evaluations * rays_.directions.size())},
                 {"braking_rejected", static_cast<double>(last_.braking_rejected)},
                 {"cell_queries", static_cast<double>(cells_.queries())},
                 {"bare_clearance", last_.bare_clearance ? 1.0 : 0.0}};

  if (best < 0) return fail(std::move(result), request, nodes.size() > 1);

  for (const int v : tree_->branch(best))
    last_.best_unknown += gains[static_cast<std::size_t>(v)].unknown;
  st.counters.emplace_back("best_score", scores[static_cast<std::size_t>(best)]);
  st.counters.emplace_back("best_unknown_cells", static_cast<double>(last_.best_unknown));
  zero_unknown_cycles_ = last_.best_unknown == 0 ? zero_unknown_cycles_ + 1 : 0;
  failed_cycles_ = 0;
  growGraph(ranked, gains);
  st.counters.emplace_back("graph_vertices", static_cast<double>(graph_->size()));
  if (zero_unknown_cycles_ >= params_.global_trigger_cycles) {
    st.counters.emplace_back("global_triggered", 1.0);
    if (moving_)
      return brake(std::move(result), "no unknown cell in sight: braking for the global planner");
    return reposition(std::move(result), request);
  }

  const env::Trajectory segment = primitiveTrajectory(executed, params_.step_time);
  env::Trajectory trajectory =
      moving_ ? env::trajectoryFrom(current_, elapsed_).concatenated(segment) : segment;
  const double lead = std::min(params_.replan_lead_time, 0.5 * segment.duration());
  result.status = PlanStatus::ok;
  result.replan_after = trajectory.duration() - lead;
  result.trajectory = trajectory;
  current_ = std::move(trajectory);
  elapsed_ = result.replan_after;
  pending_end_ = executed.back();
  moving_ = pending_end_.velocity.norm() > 1e-9;
  last_flown_.clear();
  for (std::size_t i = 4; i + 1 < executed.size(); i += 4)
    last_flown_.push_back(executed[i].position);
  last_.executed = std::move(executed);
  return result;
}

PlanResult MbpPlanner::fail(PlanResult result, const PlanRequest& request, bool tree_grew) {
  if (moving_)
    return brake(std::move(result), tree_grew ? "no safe branch: braking" : "no tree: braking");
  // At rest with nothing to fly: the global planner gets its chance before giving up.
  if (failed_cycles_ + 1 >= params_.max_failed_cycles && graph_->size() > 0) {
    PlanResult global = reposition(std::move(result), request);
    if (global.status == PlanStatus::ok || global.status == PlanStatus::recovery) return global;
    result = std::move(global);
  }
  if (++failed_cycles_ >= params_.max_failed_cycles) {
    // Infeasible unless the tree grew, no branch saw anything and the global planner found
    // nothing informative either.
    const bool global_infeasible = result.status == PlanStatus::no_feasible_move;
    const std::string global_why = global_infeasible ? "; " + result.message : "";
    if (!tree_grew) {
      result.status = PlanStatus::no_feasible_move;
      result.message = "no motion primitive leaves the start" + global_why;
    } else if (last_.positive_branches > 0) {
      result.status = PlanStatus::no_feasible_move;
      result.message = "every branch with a positive gain (" +
                       std::to_string(last_.positive_branches) + ") fails a braking test" +
                       global_why;
    } else {
      result.status =
          global_infeasible ? PlanStatus::no_feasible_move : PlanStatus::no_informative_move;
      result.message = "no branch with a positive gain" + global_why;
    }
    return result;
  }
  const Eigen::Vector3d at =
      request.reference ? request.reference->position : request.state.position;
  result.status = PlanStatus::recovery;
  result.trajectory = env::holdAt(at, request.state.yaw, params_.hold_duration);
  result.replan_after = params_.hold_duration;
  result.message = "holding at rest";
  last_.held = true;
  return result;
}

PlannerLimits MbpPlanner::effectiveLimits() const { return {max_speed_, max_acceleration_}; }

}  // namespace peacock::planners
