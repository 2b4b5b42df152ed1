#include "planners/mbp/global_graph.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace peacock::planners {

bool GlobalGraph::segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const LocalCells& cells, const VehicleCheck& check) const {
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / link_step_)));
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / steps);
    if (check.check(cells, p) != Footprint::free) return false;
  }
  return true;
}

void GlobalGraph::link(int a, int b, double length, std::vector<Eigen::Vector3d> via) {
  std::vector<Eigen::Vector3d> back(via.rbegin(), via.rend());
  vertices_[static_cast<std::size_t>(a)].edges.push_back({b, length, std::move(via)});
  vertices_[static_cast<std::size_t>(b)].edges.push_back({a, length, std::move(back)});
}

int GlobalGraph::addVertex(const Eigen::Vector3d& at, bool frontier, std::optional<int> path_from,
                           const std::vector<Eigen::Vector3d>& waypoints, const LocalCells& cells,
                           const VehicleCheck& check) {
  const int index = static_cast<int>(vertices_.size());
  vertices_.push_back({at, frontier, {}});
  if (path_from && *path_from >= 0 && *path_from < index) {
    double length = 0.0;
    Eigen::Vector3d prev = position(*path_from);
    for (const Eigen::Vector3d& w : waypoints) {
      length += (w - prev).norm();
      prev = w;
    }
    length += (at - prev).norm();
    link(*path_from, index, length, waypoints);
  }
  for (int v = 0; v < index; ++v) {
    if (path_from && v == *path_from) continue;
    const double d = (position(v) - at).norm();
    if (d > link_range_) continue;
    if (segmentFree(position(v), at, cells, check)) link(v, index, d, {});
  }
  return index;
}

int GlobalGraph::nearest(const Eigen::Vector3d& p) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    const double d = (vertices_[v].position - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(v);
    }
  }
  return best;
}

std::size_t GlobalGraph::edgeCount() const {
  std::size_t n = 0;
  for (const Vertex& v : vertices_) n += v.edges.size();
  return n / 2;
}

void GlobalGraph::shortestPaths(int start, std::vector<double>& dist, std::vector<int>& prev,
                                std::vector<int>& prev_edge) const {
  const std::size_t n = vertices_.size();
  dist.assign(n, std::numeric_limits<double>::infinity());
  prev.assign(n, -1);
  prev_edge.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[static_cast<std::size_t>(start)] = 0.0;
  open.emplace(0.0, start);
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(v)]) continue;
    const auto& edges = vertices_[static_cast<std::size_t>(v)].edges;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const double nd = d + edges[e].length;
      const auto to = static_cast<std::size_t>(edges[e].to);
      if (nd < dist[to]) {  // ties keep the first found: a deterministic order
        dist[to] = nd;
        prev[to] = v;
        prev_edge[to] = static_cast<int>(e);
        open.emplace(nd, edges[e].to);
      }
    }
  }
}

std::vector<Eigen::Vector3d> GlobalGraph::pathWaypoints(int target, const std::vector<int>& prev,
                                                        const std::vector<int>& prev_edge) const {
  std::vector<Eigen::Vector3d> reversed;
  for (int v = target; prev[static_cast<std::size_t>(v)] >= 0;
       v = prev[static_cast<std::size_t>(v)]) {
    reversed.push_back(position(v));
    const Edge& e = vertices_[static_cast<std::size_t>(prev[static_cast<std::size_t>(v)])]
                        .edges[static_cast<std::size_t>(prev_edge[static_cast<std::size_t>(v)])];
    for (auto it = e.via.rbegin(); it != e.via.rend(); ++it) reversed.push_back(*it);
  }
  return {reversed.rbegin(), reversed.rend()};
}

}  // namespace peacock::planners
