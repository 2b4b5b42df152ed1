#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <vector>

#include "planners/rrt/exploration_tree.hpp"

namespace peacock::planners {

/// RRT* rewiring on the exploration value, as mav_active_3d_planning's RRTStar does
/// (rewireToBestParent, rewire_intermediate): a new vertex takes, among its `neighbours` nearest
/// vertices within `radius` reachable by a valid motion, the parent that gives it the highest
/// NBVP value (discountedValues with `lambda`); then each of those neighbours that is not its
/// ancestor is moved under the new vertex when that raises its own value. OMPL's RRTstar rewires
/// on path length instead, which for exploration makes it a second draw of RRT. The tree's
/// parents here replace OMPL's; positions and insertion order stay OMPL's.
class ValueRewiring {
 public:
  ValueRewiring(double radius, int neighbours, double lambda);

  using MotionValid = std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)>;

  /// `tree` is the exploration tree's vertices (OMPL's parents), `gains` one per vertex. The
  /// vertices seen by earlier calls keep the parents chosen then; each new one (in insertion
  /// order) is connected and rewired as above. OMPL's parent of a new vertex is always a
  /// candidate (its motion was checked). Throws std::invalid_argument on mismatched sizes or a
  /// tree that shrank.
  void update(const std::vector<TreeVertex>& tree, const std::vector<double>& gains,
              const MotionValid& motion_valid);

  const std::vector<TreeVertex>& vertices() const { return vertices_; }
  /// Vertices moved under another parent than OMPL's, by connection or rewiring, since
  /// construction.
  std::size_t rewired() const { return rewired_; }

 private:
  double valueOf(std::size_t vertex) const;
  bool isAncestor(std::size_t ancestor, std::size_t vertex) const;
  void recompute(const std::vector<double>& gains);

  double radius_;
  int neighbours_;
  double lambda_;
  std::vector<TreeVertex> vertices_;
  std::vector<double> values_;
  std::vector<double> distances_;
  std::size_t rewired_ = 0;
};

}  // namespace peacock::planners
