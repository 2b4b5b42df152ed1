#include "env/map/ray_key_walk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace peacock::env {

namespace {

// One DDA step of computeRayKeys: along the axis whose next cell border is nearest (ties go to
// the later axis, as OctoMap's comparisons do).
inline void stepToNextKey(octomap::OcTreeKey& current, const int step[3], double t_max[3],
                          const double t_delta[3]) {
  unsigned dim = 0;
  if (t_max[0] < t_max[1]) {
    dim = t_max[0] < t_max[2] ? 0 : 2;
  } else {
    dim = t_max[1] < t_max[2] ? 1 : 2;
  }
  current[dim] = static_cast<octomap::key_type>(current[dim] + step[dim]);
  t_max[dim] += t_delta[dim];
}

// The rest of a walk that has just stepped to current: computeRayKeys' loop from its checks on.
void finishWalk(octomap::OcTreeKey current, const octomap::OcTreeKey& key_end, const int step[3],
                double t_max[3], const double t_delta[3], double length, KeyBoxSet& cells) {
  while (true) {
    if (current == key_end) return;
    // Past the end's distance without reaching its cell (rounding): the ray stops here too.
    if (std::min(std::min(t_max[0], t_max[1]), t_max[2]) > length) return;
    cells.insert(current);
    stepToNextKey(current, step, t_max, t_delta);
  }
}

// computeRayKeys' loop from the origin's key on, key by key.
void walkKeys(octomap::OcTreeKey current, const octomap::OcTreeKey& key_end, const int step[3],
              double t_max[3], const double t_delta[3], double length, KeyBoxSet& cells) {
  stepToNextKey(current, step, t_max, t_delta);
  finishWalk(current, key_end, step, t_max, t_delta, length, cells);
}

}  // namespace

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
    const double d =
        static_cast<double>(direction(i));  // compared as a double, as computeRayKeys does
    step[i] = d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
    if (step[i] != 0) {
      double border = tree.keyToCoord(current[i]);
      border += static_cast<double>(static_cast<float>(step[i] * resolution * 0.5));
      t_max[i] = (border - static_cast<double>(origin(i))) / static_cast<double>(direction(i));
      t_delta[i] = resolution / std::fabs(static_cast<double>(direction(i)));
    } else {
      t_max[i] = std::numeric_limits<double>::max();
      t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  const std::size_t origin_index = cells.indexOf(key_origin);
  const std::size_t end_index = cells.indexOf(key_end);
  if (origin_index == KeyBoxSet::npos || end_index == KeyBoxSet::npos) {
    walkKeys(current, key_end, step, t_max, t_delta, static_cast<double>(length), cells);
    return;
  }
  // The same walk with the key kept as its bit index and its offsets in the box, each value
  // in a register of its own: the same doubles compared in the same order, so the same keys.
  // Inside the box, index == end_index exactly when the key is key_end. A key that leaves the
  // box (rounding at its margin) hands the rest of the ray to finishWalk.
  double t0 = t_max[0];
  double t1 = t_max[1];
  double t2 = t_max[2];
  const double d0 = t_delta[0];
  const double d1 = t_delta[1];
  const double d2 = t_delta[2];
  const double len = static_cast<double>(length);
  // Offsets from the box's lowest key; unsigned wrap-around makes one compare per step.
  std::size_t off0 = std::size_t{key_origin[0]} - cells.lo()[0];
  std::size_t off1 = std::size_t{key_origin[1]} - cells.lo()[1];
  std::size_t off2 = std::size_t{key_origin[2]} - cells.lo()[2];
  const std::size_t n0 = cells.extentOf(0);
  const std::size_t n1 = cells.extentOf(1);
  const std::size_t n2 = cells.extentOf(2);
  const auto stepOf = [](int s) {
    return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(s));
  };
  const std::size_t s0 = stepOf(step[0]);
  const std::size_t s1 = stepOf(step[1]);
  const std::size_t s2 = stepOf(step[2]);
  const std::size_t i0 = s0 * cells.strideOf(0);
  const std::size_t i1 = s1 * cells.strideOf(1);
  const std::size_t i2 = s2 * cells.strideOf(2);
  std::size_t index = origin_index;
  while (true) {
    bool inside = true;
    if (t0 < t1 ? t0 < t2 : false) {
      off0 += s0;
      index += i0;
      t0 += d0;
      inside = off0 < n0;
    } else if (!(t0 < t1) && t1 < t2) {
      off1 += s1;
      index += i1;
      t1 += d1;
      inside = off1 < n1;
    } else {
      off2 += s2;
      index += i2;
      t2 += d2;
      inside = off2 < n2;
    }
    if (!inside) {
      const octomap::OcTreeKey lo = cells.lo();
      current = octomap::OcTreeKey(static_cast<octomap::key_type>(lo[0] + off0),
                                   static_cast<octomap::key_type>(lo[1] + off1),
                                   static_cast<octomap::key_type>(lo[2] + off2));
      t_max[0] = t0;
      t_max[1] = t1;
      t_max[2] = t2;
      finishWalk(current, key_end, step, t_max, t_delta, len, cells);
      return;
    }
    if (index == end_index) return;
    if (std::min(std::min(t0, t1), t2) > len) return;
    cells.insertAt(index);
  }
}

}  // namespace peacock::env
