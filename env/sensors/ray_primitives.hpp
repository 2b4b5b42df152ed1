#pragma once

#include <Eigen/Core>

namespace peacock::env {

/// Exact ray tests of the world's primitives, in double precision and plain IEEE arithmetic
/// (no reciprocal estimates, no fused multiply-add: the project builds with -ffp-contract=off
/// for the x86-64 baseline), so a hit distance is the same bits on every x86-64 host.
/// EmbreeScene traverses with Embree, whose float kernels differ by the CPU's ISA and vendor,
/// but takes every hit distance from these functions.
///
/// Each returns the smallest t in [t_near, t_far] at which origin + t * direction lies on the
/// primitive's surface (in units of |direction|), or NaN when there is none. A ray that starts
/// inside a solid meets its surface on the way out. direction need not be normalised.

/// An oriented box: its frame in the world (rotation, centre) and half the edge lengths.
struct RayBox {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();
};

/// A cylinder about its frame's z axis.
struct RayCylinder {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double half_length = 0.0;  // along the cylinder's local z
};

struct RaySphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// A rectangle in its frame's xy plane (an SDF plane of finite extent).
struct RayRectangle {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // local z is the normal
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();
};

/// One triangle of a mesh, in the world frame: corner a and the edges to the other two.
/// centre and half_extent are its world bounding box (set by makeRayTriangle).
struct RayTriangle {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d edge1 = Eigen::Vector3d::Zero();  // b - a
  Eigen::Vector3d edge2 = Eigen::Vector3d::Zero();  // c - a
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extent = Eigen::Vector3d::Zero();
};
RayTriangle makeRayTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c);

double intersect(const RayBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                 double t_near, double t_far);
double intersect(const RayCylinder& cylinder, const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& direction, double t_near, double t_far);
double intersect(const RaySphere& sphere, const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& direction, double t_near, double t_far);
double intersect(const RayRectangle& rectangle, const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& direction, double t_near, double t_far);
/// Both faces count (a mesh surface has no inside for the camera). Edges and corners belong
/// to the triangle within a relative 1e-10 of its barycentric range, so a ray through an edge
/// two triangles share meets at least one of them; a ray in the triangle's plane misses it.
double intersect(const RayTriangle& triangle, const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& direction, double t_near, double t_far);

/// Half extents of each primitive's world-axis-aligned bounding box about its centre.
Eigen::Vector3d boundingHalfExtent(const RayBox& box);
Eigen::Vector3d boundingHalfExtent(const RayCylinder& cylinder);
Eigen::Vector3d boundingHalfExtent(const RaySphere& sphere);
Eigen::Vector3d boundingHalfExtent(const RayRectangle& rectangle);
Eigen::Vector3d boundingHalfExtent(const RayTriangle& triangle);

}  // namespace peacock::env
