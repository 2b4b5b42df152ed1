#include "planners/mbp/primitive_tree.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace peacock::planners {
namespace {

constexpr double kExpDirSpread = 0.1747;  // rad, mbtree.cpp: +-10 deg around the direction

}  // namespace

PrimitiveTree::PrimitiveTree(const MbpParams& params, double max_speed, double max_acceleration)
    : params_(params),
      max_speed_(max_speed),
      max_acceleration_(max_acceleration),
      steps_per_primitive_(std::max(
          1, static_cast<int>(std::floor(params.primitive_time / params.step_time + 1e-9)))) {}

PrimitiveRollout PrimitiveTree::rollout(const PrimitiveState& from, const Eigen::Vector3d& a,
                                        bool last_level, const LocalCells& cells,
                                        const VehicleCheck& check) {
  ++counts_.samples;
  PrimitiveRollout out;
  PrimitiveState prev = from;
  for (int k = 0; k < steps_per_primitive_; ++k) {
    const PrimitiveState next = integrateStep(prev, a, params_.step_time, max_speed_);
    ++counts_.state_checks;
    const Footprint f = check.check(cells, next.position);
    if (f == Footprint::outside) {
      ++counts_.rejected_outside;
      out.stop = f;
      out.steps.clear();
      return out;
    }
    if (f == Footprint::occupied || f == Footprint::unknown) {
      out.stop = f;
      // Unknown space at the last level only truncates (mbtree.cpp: the tree may end at the
      // frontier); otherwise too short a primitive is rejected.
      const bool short_allowed = f == Footprint::unknown && last_level;
      if ((k < params_.min_edge_steps && !short_allowed) || out.steps.empty()) {
        ++(f == Footprint::occupied ? counts_.rejected_occupied : counts_.rejected_unknown);
        out.steps.clear();
        return out;
      }
      ++counts_.truncated;
      out.end = PrimitiveEnd::truncated;
      return out;
    }
    out.steps.push_back(next);
    prev = next;
  }
  out.end = PrimitiveEnd::complete;
  return out;
}

Eigen::Vector3d PrimitiveTree::sampleChild(const TreeNode& parent, bool first, bool first_level,
                                           int slot, int& exp_dir_left, double& exp_delta,
                                           double exploration_direction,
                                           std::mt19937_64& rng) const {
  const double amax = max_acceleration_;
  const double azmax = params_.max_vertical_acceleration;
  std::uniform_real_distribution<double> magnitude(0.0, amax);
  if (first_level) {
    std::uniform_real_distribution<double> vertical(-azmax, azmax);
    if (exp_dir_left > 0) {
      const double theta = exploration_direction + exp_delta;
      const int fixed = std::max(1, params_.first_level_samples / 4);
      exp_delta += fixed > 1 ? 2.0 * kExpDirSpread / (fixed - 1) : 0.0;
      --exp_dir_left;
      return {amax * std::cos(theta), amax * std::sin(theta), vertical(rng)};
    }
    if (slot == params_.first_level_samples - 1 && params_.x_bias) {
      return {amax, 0.0, vertical(rng)};  // MBP's x_bias: along world +x, not the direction
    }
    std::uniform_real_distribution<double> heading(0.0, 2.0 * std::numbers::pi);
    const double theta = heading(rng);
    const double mag = magnitude(rng);
    return {mag * std::cos(theta), mag * std::sin(theta), vertical(rng)};
  }
  if (first) return parent.command;
  const double centre = std::atan2(parent.command.y(), parent.command.x());
  std::uniform_real_distribution<double> heading(centre - params_.acceleration_cone,
                                                 centre + params_.acceleration_cone);
  const double lo = std::max(parent.command.z() - params_.vertical_cone, -azmax);
  const double hi = std::min(parent.command.z() + params_.vertical_cone, azmax);
  std::uniform_real_distribution<double> vertical(std::min(lo, hi), std::max(lo, hi));
  const double theta = heading(rng);
  const double mag = magnitude(rng);
  return {mag * std::cos(theta), mag * std::sin(theta), vertical(rng)};
}

bool PrimitiveTree::tooCloseToAVertex(const Eigen::Vector3d& p) const {
  const double s2 = params_.min_vertex_separation * params_.min_vertex_separation;
  for (const TreeNode& n : nodes_) {
    if ((n.state.position - p).squaredNorm() < s2) return true;
  }
  return false;
}

void PrimitiveTree::build(const PrimitiveState& root_state, double exploration_direction,
                          const LocalCells& cells, const VehicleCheck& check,
                          std::mt19937_64& rng) {
  nodes_.clear();
  counts_ = {};
  TreeNode root;
  root.state = root_state;
  root.state.acceleration = Eigen::Vector3d::Zero();
  nodes_.push_back(root);

  std::vector<int> frontier{0};  // the vertices of the level being expanded
  int filled_levels = 0;         // mbtree.cpp iteration_count: levels that got a vertex
  for (int iter = 0; iter < params_.levels; ++iter) {
    // A level that grew nothing is retried from the root (mbtree.cpp re-queues the root).
    if (frontier.empty()) frontier.push_back(0);
    const bool first_level = filled_levels == 0;
    const bool last_level = iter == params_.levels - 1;
    int exp_dir_left = first_level ? params_.first_level_samples / 4 : 0;
    double exp_delta = -kExpDirSpread;
    std::vector<int> next;
    for (const int parent_index : frontier) {
      int slots = params_.first_level_samples;
      if (!first_level) {
        slots = filled_levels <= params_.branch_limit ? params_.later_level_samples : 1;
      }
      const int budget = params_.max_sampling_iters * (first_level ? 4 : 1);
      int bad = 0;
      for (int slot = 0; slot < slots; ++slot) {
        bool first = filled_levels <= params_.branch_limit;  // only the first copies the parent
        first = first && slot == 0;
        while (true) {
          const TreeNode& parent = nodes_[static_cast<std::size_t>(parent_index)];
          const Eigen::Vector3d a = sampleChild(parent, first, first_level, slot, exp_dir_left,
                                                exp_delta, exploration_direction, rng);
          first = false;  // a redraw of the same slot samples the cone
          PrimitiveRollout r = rollout(parent.state, a, last_level, cells, check);
          bool ok = r.end != PrimitiveEnd::rejected;
          if (ok && filled_levels >= 2 && tooCloseToAVertex(r.steps.back().position)) {
            ++counts_.rejected_separation;
            ok = false;
          }
          if (!ok) {
            if (++bad >= budget) {
              bad = 0;
              break;  // give this slot up
            }
            continue;
          }
          TreeNode child;
          child.parent = parent_index;
          child.level = parent.level + 1;
          child.command = a;
          child.state = r.steps.back();
          double length = parent.length;
          Eigen::Vector3d prev = parent.state.position;
          for (const PrimitiveState& s : r.steps) {
            length += (s.position - prev).norm();
            prev = s.position;
          }
          child.length = length;
          const Eigen::Vector3d d = child.state.position - parent.state.position;
          child.yaw = std::atan2(d.y(), d.x());
          child.steps = std::move(r.steps);
          const int child_index = static_cast<int>(nodes_.size());
          nodes_[static_cast<std::size_t>(parent_index)].children.push_back(child_index);
          nodes_.push_back(std::move(child));
          next.push_back(child_index);
          break;
        }
      }
    }
    if (!next.empty()) ++filled_levels;
    frontier = std::move(next);
  }
}

std::vector<int> PrimitiveTree::leaves() const {
  std::vector<int> out;
  for (std::size_t i = 1; i < nodes_.size(); ++i) {
    if (nodes_[i].children.empty()) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<int> PrimitiveTree::branch(int node) const {
  std::vector<int> out;
  for (int n = node; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent) out.push_back(n);
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<PrimitiveState> PrimitiveTree::branchStates(int node) const {
  std::vector<PrimitiveState> out{nodes_[0].state};
  for (const int n : branch(node)) {
    if (n == 0) continue;
    const auto& steps = nodes_[static_cast<std::size_t>(n)].steps;
    out.insert(out.end(), steps.begin(), steps.end());
  }
  return out;
}

}  // namespace peacock::planners
