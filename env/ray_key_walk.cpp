#include "env/ray_key_walk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace peacock::env {

// Each expression below mirrors OcTreeBaseImpl::computeRayKeys of OctoMap 1.9.7 (the types of
// every operand included: float direction and length, double borders and t values), since a
// different rounding would move a ray's key at a voxel boundary.
void insertRayKeys(const octomap::OcTree& tree, const octomap::point3d& origin,
                   const octomap::point3d& end, KeyBoxSet& cells, octomap::KeyRay& scratch) {
  octomap::OcTreeKey key_origin;
  octomap::OcTreeKey key_end;
  if (!tree.coordToKeyChecked(origin, key_origin) || !tree.coordToKeyChecked(end, key_end)) {
    tree.computeRayKeys(origin, end, scratch);
    return;
  }
  if (key_origin == key_end) return;  // one cell: no free key
  cells.insert(key_origin);

  octomap::point3d direction = end - origin;
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  const double resolution = tree.getResolution();
  int step[3];
  double t_max[3];
  double t_delta[3];
  octomap::OcTreeKey current = key_origin;
  for (unsigned i = 0; i < 3; ++i) {
    const double d = direction(i);  // compared as a double, as computeRayKeys does
    step[i] = d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
    if (step[i] != 0) {
      double border = tree.keyToCoord(current[i]);
      border += double{static_cast<float>(step[i] * resolution * 0.5)};
      t_max[i] = (border - double{origin(i)}) / double{direction(i)};
      t_delta[i] = resolution / std::fabs(double{direction(i)});
    } else {
      t_max[i] = std::numeric_limits<double>::max();
      t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  while (true) {
    unsigned dim = 0;
    if (t_max[0] < t_max[1]) {
      dim = t_max[0] < t_max[2] ? 0 : 2;
    } else {
      dim = t_max[1] < t_max[2] ? 1 : 2;
    }
    current[dim] = static_cast<octomap::key_type>(current[dim] + step[dim]);
    t_max[dim] += t_delta[dim];
    if (current == key_end) return;
    // Past the end's distance without reaching its cell (rounding): the ray stops here too.
    if (std::min(std::min(t_max[0], t_max[1]), t_max[2]) > double{length}) return;
    cells.insert(current);
  }
}

}  // namespace peacock::env
