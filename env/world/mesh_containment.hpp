#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "env/world/triangle_mesh.hpp"
#include "env/world/xy_bins.hpp"

namespace peacock::env {

/// Point-in-mesh for the free-volume count and the flood fills, in the mesh's own frame:
/// - closed, normals out (TriangleMesh::solidInside): inside the surface or on it;
/// - closed, normals in (solidOutside, a cave shell): outside the surface or on it;
/// - open: within `open_surface_band` of a triangle (a surface of no volume; the band keeps a
///   flood on a grid of cell 2 x band from stepping through it).
///
/// Inside is the parity of the surface crossings of the ray from the point along +z. Its ties
/// are broken by simulation of simplicity (the point moved by (e, e^2) in x-y, e -> 0), with
/// each edge's orientation computed in one canonical vertex order, so a ray through a shared
/// edge or vertex counts exactly one of the triangles around it: the answer is a pure function
/// of the bits of the vertices and the point. A point exactly on a triangle (in its plane to the
/// last bit, as cell centres on an axis-aligned face are) is on the surface: solid, as the
/// primitives' closed tests count their boundary. Triangles are found through a
/// grid of at most 128 x 128 bins over the mesh's x-y bounds (XyBins).
class MeshContainment {
 public:
  MeshContainment(std::shared_ptr<const TriangleMesh> mesh, double open_surface_band);
  bool contains(const Eigen::Vector3d& local) const;
  /// The band an open surface is thickened by (0 for a closed mesh).
  double band() const { return band_; }
  /// Whether every point outside the mesh's bounds is solid (a cave shell).
  bool unbounded() const { return mesh_->solidOutside(); }
  /// Distance from a point to the nearest triangle within `limit` (limit + 1 when none is).
  double distanceWithin(const Eigen::Vector3d& local, double limit) const;

 private:
  enum class Side { outside, inside, on_surface };
  Side sideOf(const Eigen::Vector3d& local) const;  // by the parity of the +z ray's crossings
  template <typename F>
  void forEachInBin(const Eigen::Vector3d& local, F&& f) const;

  std::shared_ptr<const TriangleMesh> mesh_;
  double band_ = 0.0;
  XyBins bins_;  // the triangles by their x-y boxes widened by the band
};

}  // namespace peacock::env
