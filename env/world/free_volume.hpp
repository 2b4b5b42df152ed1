#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "env/core/aabb.hpp"
#include "env/world/mesh_containment.hpp"
#include "env/world/world.hpp"
#include "env/world/xy_bins.hpp"

namespace peacock::env {

/// True when p lies inside or on the boundary of any collision shape of the world
/// (analytic closed tests: box, cylinder, sphere; a plane is the halfspace behind its normal;
/// a mesh by env/world/mesh_containment.hpp, an open one as a surface of no volume).
/// Tests every shape (no bins; a mesh's triangle grid is built on every call): the reference
/// for ShapeContainment, and for one-off checks.
bool pointInsideAnyShape(const World& world, const Eigen::Vector3d& p);

/// The same test for many points: each shape's inverse pose and world bounds are prepared
/// once, and a point is tested only against shapes whose bounds contain it, found through a
/// grid of at most 64 x 64 bins over x-y (each bin lists the shapes whose bounds overlap it),
/// so a flood fill over a world of many shapes tests a few per point. Keeps a pointer to the
/// world's shapes: the World must outlive it.
class ShapeContainment {
 public:
  /// open_surface_band: how far from an open mesh's surface a point counts as inside it (a
  /// flood on cells of edge c passes band c / 2 so it cannot step through the surface).
  explicit ShapeContainment(const World& world, double open_surface_band = 0.0);
  bool contains(const Eigen::Vector3d& p) const;
  double openSurfaceBand() const { return open_surface_band_; }

  struct Prepared {
    const Shape* shape = nullptr;
    Eigen::Isometry3d world_to_shape = Eigen::Isometry3d::Identity();
    Aabb bounds;                                  // unbounded for planes and cave shells
    std::shared_ptr<const MeshContainment> mesh;  // meshes only
  };

  /// Every shape, prepared, in the world's order.
  const std::vector<Prepared>& shapes() const { return shapes_; }

 private:
  double open_surface_band_ = 0.0;
  std::vector<Prepared> shapes_;
  std::vector<std::size_t> unbounded_;  // planes: tested for every point
  // The bounded shapes by their x-y bounds (over the bounds they span together).
  XyBins bins_;
};

/// The true free volume (m^3) inside `bounds`, the reference for the coverage metric: the
/// bounds are cut into cubes of edge `cell` starting at bounds.min (the last cell on an axis
/// is clipped to bounds.max when the size is not a whole multiple), and a cell counts as free
/// when its centre is inside no shape (pointInsideAnyShape; an open mesh's surface counts in
/// cells whose centre lies within cell / 2 of it). Deterministic: cells are
/// counted as integers per cell-size class and multiplied once.
/// Throws InputError (field "bounds" or "cell") for invalid bounds or a cell that is not
/// finite and > 0.
double trueFreeVolume(const World& world, const Aabb& bounds, double cell);
/// The same over a containment already built from the world with open_surface_band = cell / 2
/// (what an episode builds for its start and flood checks), so its meshes' grids are not built
/// twice; std::invalid_argument for a containment of another band.
double trueFreeVolume(const ShapeContainment& solid, const Aabb& bounds, double cell);

}  // namespace peacock::env
