#pragma once

#include <vector>

#include "planners/rrt/exploration_tree.hpp"

namespace peacock::planners {

/// A tree vertex's path length from the root and its NBVP value.
struct BranchValue {
  double distance = 0.0;  // m along the tree from the root
  double value = 0.0;     // cumulative discounted gain
};

/// NBVP's value of every vertex (Bircher et al. 2016, Eq. 2 as nbvplanner computes it):
/// value(n) = value(parent) + gain(n) * exp(-lambda * distance(n)), value(root) = 0 (the root's
/// view is what the vehicle already sees). gains[i] is vertex i's gain (gains[root] unused).
/// Throws std::invalid_argument if the sizes differ, a parent index is out of range or the
/// parents do not form one tree rooted at the single vertex with parent -1.
std::vector<BranchValue> discountedValues(const std::vector<TreeVertex>& vertices,
                                          const std::vector<double>& gains, double lambda);

/// The vertex of highest value (the lowest index among equals); -1 when no vertex but the
/// root has a value > 0.
int bestVertex(const std::vector<BranchValue>& values, const std::vector<TreeVertex>& vertices);

/// Vertex indices from the root to `vertex`, both included.
std::vector<int> branchTo(const std::vector<TreeVertex>& vertices, int vertex);

}  // namespace peacock::planners
