#include "planners/rrt/branch_value.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace peacock::planners {

std::vector<BranchValue> discountedValues(const std::vector<TreeVertex>& vertices,
                                          const std::vector<double>& gains, double lambda) {
  const std::size_t n = vertices.size();
  if (gains.size() != n) throw std::invalid_argument("discountedValues: one gain per vertex");
  std::vector<std::vector<int>> children(n);
  int root = -1;
  for (std::size_t i = 0; i < n; ++i) {
    const int parent = vertices[i].parent;
    if (parent < 0) {
      if (root >= 0) throw std::invalid_argument("discountedValues: more than one root");
      root = static_cast<int>(i);
    } else if (static_cast<std::size_t>(parent) >= n) {
      throw std::invalid_argument("discountedValues: parent index out of range");
    } else {
      children[static_cast<std::size_t>(parent)].push_back(static_cast<int>(i));
    }
  }
  std::vector<BranchValue> values(n);
  if (n == 0) return values;
  if (root < 0) throw std::invalid_argument("discountedValues: no root");
  // Parents before children, whatever the index order (RRT* rewires to later vertices).
  std::vector<int> order{root};
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (int child : children[static_cast<std::size_t>(order[k])]) order.push_back(child);
  }
  if (order.size() != n) throw std::invalid_argument("discountedValues: not one tree");
  for (std::size_t k = 1; k < n; ++k) {
    const auto i = static_cast<std::size_t>(order[k]);
    const auto parent = static_cast<std::size_t>(vertices[i].parent);
    values[i].distance =
        values[parent].distance + (vertices[i].position - vertices[parent].position).norm();
    values[i].value = values[parent].value + gains[i] * std::exp(-lambda * values[i].distance);
  }
  return values;
}

int bestVertex(const std::vector<BranchValue>& values, const std::vector<TreeVertex>& vertices) {
  int best = -1;
  double best_value = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (vertices[i].parent < 0) continue;
    if (values[i].value > best_value) {
      best_value = values[i].value;
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::vector<int> branchTo(const std::vector<TreeVertex>& vertices, int vertex) {
  std::vector<int> branch;
  for (int v = vertex; v >= 0; v = vertices.at(static_cast<std::size_t>(v)).parent) {
    branch.push_back(v);
    if (branch.size() > vertices.size()) throw std::invalid_argument("branchTo: a cycle");
  }
  std::reverse(branch.begin(), branch.end());
  return branch;
}

}  // namespace peacock::planners
