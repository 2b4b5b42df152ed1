#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "planners/mbp/local_cells.hpp"
#include "planners/mbp/vehicle_check.hpp"

namespace peacock::planners {

/// MBP's global re-positioning, compact (mbplanner_ros global_planner): a graph of the poses
/// the vehicle visited (linked in flight order along the flown path) and of high-gain leaves
/// of the local trees (linked to their tree's root along their branch), plus straight links
/// between any two vertices within link_range whose segment is free for the vehicle. A search
/// from a vertex picks the frontier vertex of largest gain * exp(-decay * path length)
/// (Dijkstra lengths) and returns the path's waypoints.
class GlobalGraph {
 public:
  GlobalGraph(double link_range, double link_step)
      : link_range_(link_range), link_step_(link_step) {}

  /// Adds a vertex (frontier: a leaf to re-visit) and returns its index. `path_from` (a
  /// vertex) with `waypoints` (from it to the new one, both ends excluded) links it along a
  /// known path; then straight links to every vertex within link_range are added when `check`
  /// finds every point along them free (every link_step metres).
  int addVertex(const Eigen::Vector3d& position, bool frontier, std::optional<int> path_from,
                const std::vector<Eigen::Vector3d>& waypoints, const LocalCells& cells,
                const VehicleCheck& check);

  struct Target {
    int vertex = -1;
    double value = 0.0;                      // gain * exp(-decay * length)
    double length = 0.0;                     // m along the graph
    std::vector<Eigen::Vector3d> waypoints;  // from the start vertex (excluded) to the target
  };
  /// `gain(vertex)` values a frontier vertex now (0: nothing left to see there, and the
  /// vertex stops being a frontier). Nullopt when no frontier vertex is reachable with a gain.
  template <typename Gain>
  std::optional<Target> bestFrontier(int start, double decay, Gain&& gain);

  /// The vertex stops being a frontier (visited, or unreachable by a smooth path).
  void dropFrontier(int v) { vertices_[static_cast<std::size_t>(v)].frontier = false; }
  /// Index of the vertex nearest p (-1 when the graph is empty).
  int nearest(const Eigen::Vector3d& p) const;
  std::size_t size() const { return vertices_.size(); }
  const Eigen::Vector3d& position(int v) const {
    return vertices_[static_cast<std::size_t>(v)].position;
  }
  bool isFrontier(int v) const { return vertices_[static_cast<std::size_t>(v)].frontier; }
  std::size_t edgeCount() const;

 private:
  struct Edge {
    int to = -1;
    double length = 0.0;
    std::vector<Eigen::Vector3d> via;  // waypoints strictly between the two ends, in order
  };
  struct Vertex {
    Eigen::Vector3d position;
    bool frontier = false;
    std::vector<Edge> edges;
  };
  bool segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const LocalCells& cells,
                   const VehicleCheck& check) const;
  void link(int a, int b, double length, std::vector<Eigen::Vector3d> via);
  /// Dijkstra lengths and predecessors from start.
  void shortestPaths(int start, std::vector<double>& dist, std::vector<int>& prev,
                     std::vector<int>& prev_edge) const;
  std::vector<Eigen::Vector3d> pathWaypoints(int target, const std::vector<int>& prev,
                                             const std::vector<int>& prev_edge) const;

  double link_range_;
  double link_step_;
  std::vector<Vertex> vertices_;
};

template <typename Gain>
std::optional<GlobalGraph::Target> GlobalGraph::bestFrontier(int start, double decay, Gain&& gain) {
  if (start < 0 || static_cast<std::size_t>(start) >= vertices_.size()) return std::nullopt;
  std::vector<double> dist;
  std::vector<int> prev, prev_edge;
  shortestPaths(start, dist, prev, prev_edge);
  std::optional<Target> best;
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    if (!vertices_[v].frontier || !std::isfinite(dist[v]) || static_cast<int>(v) == start) continue;
    const double g = gain(static_cast<int>(v));
    if (g <= 0.0) {
      vertices_[v].frontier = false;  // seen since: not worth a visit any more
      continue;
    }
    const double value = g * std::exp(-decay * dist[v]);
    if (!best || value > best->value) best = Target{static_cast<int>(v), value, dist[v], {}};
  }
  if (best) best->waypoints = pathWaypoints(best->vertex, prev, prev_edge);
  return best;
}

}  // namespace peacock::planners
