#pragma once

#include <octomap/OcTree.h>

#include "env/map/key_box_set.hpp"

namespace peacock::env {

/// Inserts into cells the keys octomap::OcTree::computeRayKeys(origin, end, ray) would put in
/// ray: the cells a ray crosses from origin's cell up to, not including, end's cell. It walks
/// the same 3D DDA (Amanatides & Woo) with the same arithmetic in the same precision, so the
/// keys are identical (tests compare them on many rays), but it marks them in the bitset as it
/// goes instead of storing them first. An origin or end outside the key range goes to
/// computeRayKeys itself (which warns and yields nothing), with scratch as its ray.
void insertRayKeys(const octomap::OcTree& tree, const octomap::point3d& origin,
                   const octomap::point3d& end, KeyBoxSet& cells, octomap::KeyRay& scratch);

}  // namespace peacock::env
