#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace peacock::env {

/// A triangle mesh of a `<mesh>` collision, in its shape's frame (the SDF `<scale>` applied),
/// cleaned so every consumer sees the same surface: identical vertices joined, triangles with
/// a repeated vertex or zero area dropped (makeTriangleMesh).
///
/// What is solid (env/world/mesh_containment.hpp): a closed mesh (every edge shared by exactly two
/// triangles that run it in opposite directions) with a positive signed volume (normals point
/// out, as a modelled object's do) is solid inside; a closed mesh with a negative signed
/// volume is a cave shell, solid outside (normals point into the free space); an open mesh is
/// a surface of no volume. The camera and collisions use the surface alone in every case.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  // vertex indices, counter-clockwise seen from outside
  bool closed = false;
  double signed_volume = 0.0;  // m^3, by the divergence theorem; meaningful when closed
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // bounds of the vertices
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  std::size_t dropped_degenerate = 0;  // triangles makeTriangleMesh left out

  bool solidInside() const { return closed && signed_volume > 0.0; }
  bool solidOutside() const { return closed && signed_volume < 0.0; }
};

/// Builds the cleaned mesh from raw triangles (three corners each, in order): corners with
/// bit-identical coordinates become one vertex (first-seen order), triangles with a repeated
/// vertex or a cross product of zero are dropped and counted, then closedness, signed volume
/// and bounds are computed. Deterministic: the result depends only on the corners' order.
TriangleMesh makeTriangleMesh(const std::vector<Eigen::Vector3d>& corners);

}  // namespace peacock::env
