#include "planners/rrt/value_rewiring.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "planners/rrt/branch_value.hpp"

namespace peacock::planners {

ValueRewiring::ValueRewiring(double radius, int neighbours, double lambda)
    : radius_(radius), neighbours_(neighbours), lambda_(lambda) {}

bool ValueRewiring::isAncestor(std::size_t ancestor, std::size_t vertex) const {
  for (int v = static_cast<int>(vertex); v >= 0;
       v = vertices_[static_cast<std::size_t>(v)].parent) {
    if (static_cast<std::size_t>(v) == ancestor) return true;
  }
  return false;
}

void ValueRewiring::recompute(const std::vector<double>& gains) {
  // update() checked one gain per vertex, and vertices_ holds them all by now.
  const std::vector<BranchValue> values = discountedValues(vertices_, gains, lambda_);
  values_.resize(values.size());
  distances_.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    values_[i] = values[i].value;
    distances_[i] = values[i].distance;
  }
}

void ValueRewiring::update(const std::vector<TreeVertex>& tree, const std::vector<double>& gains,
                           const MotionValid& motion_valid) {
  if (gains.size() != tree.size())
    throw std::invalid_argument("ValueRewiring: one gain per vertex");
  if (tree.size() < vertices_.size()) throw std::invalid_argument("ValueRewiring: tree shrank");
  const std::size_t first_new = vertices_.size();
  if (first_new == tree.size()) return;
  // New vertices hang from OMPL's parents until processed; OMPL's own rewiring may have given
  // one a later vertex as parent, so they are processed parents first.
  std::vector<char> processed(tree.size(), 0);
  std::fill(processed.begin(), processed.begin() + static_cast<std::ptrdiff_t>(first_new), 1);
  std::vector<std::size_t> order;
  std::vector<char> ordered(processed);
  for (std::size_t v = first_new; v < tree.size(); ++v) vertices_.push_back(tree[v]);
  while (order.size() < tree.size() - first_new) {
    const std::size_t before = order.size();
    for (std::size_t v = first_new; v < tree.size(); ++v) {
      const int parent = tree[v].parent;
      if (ordered[v] || (parent >= 0 && !ordered[static_cast<std::size_t>(parent)])) continue;
      ordered[v] = 1;
      order.push_back(v);
    }
    if (order.size() == before) throw std::invalid_argument("ValueRewiring: not one tree");
  }
  recompute(gains);
  for (const std::size_t v : order) {
    processed[v] = 1;
    if (tree[v].parent < 0) continue;  // the root
    const auto ompl_parent = static_cast<std::size_t>(tree[v].parent);
    // Candidates: the nearest processed vertices within the radius (OMPL's parent always).
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t u = 0; u < tree.size(); ++u) {
      if (!processed[u] || u == v) continue;
      const double d = (vertices_[u].position - tree[v].position).norm();
      if (d <= radius_ || u == ompl_parent) near.emplace_back(d, u);
    }
    std::stable_sort(near.begin(), near.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    if (near.size() > static_cast<std::size_t>(neighbours_)) {
      const bool kept = std::any_of(near.begin(), near.begin() + neighbours_,
                                    [&](const auto& c) { return c.second == ompl_parent; });
      near.resize(static_cast<std::size_t>(neighbours_));
      if (!kept)
        near.back() = {(vertices_[ompl_parent].position - tree[v].position).norm(), ompl_parent};
    }
    // The parent that gives v the highest value (ties: OMPL's, then the nearer).
    const double gain = gains[v];
    auto valueUnder = [&](std::size_t p) {
      const double d = distances_[p] + (vertices_[p].position - tree[v].position).norm();
      return values_[p] + gain * std::exp(-lambda_ * d);
    };
    std::size_t best = ompl_parent;
    double best_value = valueUnder(best);
    for (const auto& [d, u] : near) {
      if (u == ompl_parent) continue;
      const double value = valueUnder(u);
      if (value > best_value && motion_valid(vertices_[u].position, tree[v].position)) {
        best = u;
        best_value = value;
      }
    }
    if (best != ompl_parent) ++rewired_;
    vertices_[v].parent = static_cast<int>(best);
    recompute(gains);
    // Intermediate rewiring: processed neighbours that are not v's ancestors move under v when
    // that raises their value.
    for (const auto& [d, u] : near) {
      if (isAncestor(u, v)) continue;
      const double via_v = values_[v] + gains[u] * std::exp(-lambda_ * (distances_[v] + d));
      if (via_v > values_[u] && motion_valid(tree[v].position, vertices_[u].position)) {
        vertices_[u].parent = static_cast<int>(v);
        ++rewired_;
        recompute(gains);
      }
    }
  }
}

}  // namespace peacock::planners
