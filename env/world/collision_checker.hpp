#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "env/world/world.hpp"

namespace peacock::env {

/// A contact between the vehicle sphere and one world shape.
struct Collision {
  std::size_t shape_index = 0;  // index into World::shapes
  std::string model;            // scoped model name of that shape, e.g. "easy_maze_3d::w7"
};

/// Sphere-vs-world collision queries with FCL (double precision): boxes, cylinders, spheres and
/// meshes (fcl::BVHModel<OBBRSS> of the triangles: the surface, so a sphere wholly inside a
/// closed mesh touches nothing) sit in a DynamicAABBTree broadphase; planes become fcl::Halfspaced
/// (the solid side is behind the normal) and are tested directly, since their bounding box is
/// unbounded.
///
/// Built once from an immutable World (it copies what it needs; the World may go away).
/// Queries are deterministic. They are const but NOT thread-safe: every query reuses one
/// preallocated FCL query sphere (FCL's collide/distance take a non-const object whose pose
/// and AABB are updated per call), so use one checker per thread.
class CollisionChecker {
 public:
  explicit CollisionChecker(const World& world);
  ~CollisionChecker();
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  /// The shape that a sphere (centre, radius > 0) touches or penetrates, or nullopt when it
  /// is clear of all. When several are hit, the lowest shape index is reported (deterministic,
  /// independent of the tree's traversal order). Touching counts as a collision.
  std::optional<Collision> sphereCollides(const Eigen::Vector3d& centre, double radius) const;

  /// Clearance between the sphere's surface and the nearest shape: 0 when the sphere touches
  /// or penetrates any shape, +infinity for an empty world.
  double distanceToNearest(const Eigen::Vector3d& centre, double radius) const;

  std::size_t shapeCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace peacock::env
