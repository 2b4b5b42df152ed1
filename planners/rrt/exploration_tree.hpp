#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/SpaceInformation.h>

namespace peacock::planners {

enum class TreeKind { rrt, rrtstar };

const char* toString(TreeKind kind);

/// One vertex of an exploration tree: parent index (-1 for the root) in insertion order.
struct TreeVertex {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int parent = -1;
};

/// An exploration tree grown by OMPL's own RRT or RRTstar loop (ompl::geometric::RRT /
/// RRTstar) with no goal: a goal that is never satisfied, so the planner only grows, and a
/// counted termination that stops it at a node count or a sample budget. Nearest neighbours are
/// NearestNeighborsLinear (the result depends on insertion order only). Beyond OMPL's loop it
/// can insert a vertex connected to its nearest vertex, as NBVP re-inserts the remembered
/// branch. `si` must outlive the tree.
class ExplorationTree {
 public:
  /// range: OMPL's maximum extension (m). rewire_factor: RRTstar only (r-nearest neighbours).
  ExplorationTree(TreeKind kind, const ompl::base::SpaceInformationPtr& si, double range,
                  double rewire_factor);
  ~ExplorationTree();
  ExplorationTree(const ExplorationTree&) = delete;
  ExplorationTree& operator=(const ExplorationTree&) = delete;

  /// Inserts the root; false (and an empty tree) if OMPL's validity checker rejects it.
  bool start(const Eigen::Vector3d& root);
  /// NBVP's re-insertion: p is connected to its nearest vertex, moved to within `range` of it;
  /// inserted if that motion is valid. Returns the new vertex's index, or -1 when dropped.
  int insertNearest(const Eigen::Vector3d& p);
  /// Runs OMPL's loop until the tree has `target_nodes` vertices or `max_samples` samples were
  /// drawn; returns the samples drawn.
  std::uint64_t grow(std::size_t target_nodes, std::uint64_t max_samples);

  std::size_t size() const;
  /// The vertices in insertion order (indices stay fixed; an RRT* parent may change by rewiring).
  std::vector<TreeVertex> vertices() const;
  TreeKind kind() const { return kind_; }

 private:
  class Backend;
  template <typename OmplPlanner>
  class ListedMotions;
  class RrtBackend;
  class RrtStarBackend;
  TreeKind kind_;
  ompl::base::SpaceInformationPtr si_;
  double range_;
  std::unique_ptr<Backend> backend_;
};

}  // namespace peacock::planners
