#include "env/sensors/ray_primitives.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace peacock::env {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The nearer of two candidate distances inside [t_near, t_far], or NaN.
double nearestWithin(double a, double b, double t_near, double t_far) {
  double best = kNaN;
  for (const double t : {a, b}) {
    if (t >= t_near && t <= t_far && !(t >= best)) best = t;
  }
  return best;
}

}  // namespace

double intersect(const RayBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                 double t_near, double t_far) {
  const Eigen::Vector3d o = box.rotation.transpose() * (origin - box.centre);
  const Eigen::Vector3d d = box.rotation.transpose() * direction;
  // Slabs: the ray is inside the box on [entry, exit].
  double entry = -std::numeric_limits<double>::infinity();
  double exit = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double h = box.half_size[i];
    if (d[i] == 0.0) {
      if (o[i] < -h || o[i] > h) return kNaN;  // parallel to this slab and outside it
      continue;
    }
    const double a = (-h - o[i]) / d[i];
    const double b = (h - o[i]) / d[i];
    entry = std::max(entry, std::min(a, b));
    exit = std::min(exit, std::max(a, b));
  }
  if (!(entry <= exit)) return kNaN;
  return nearestWithin(entry, exit, t_near, t_far);
}

double intersect(const RayCylinder& c, const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& direction, double t_near, double t_far) {
  const Eigen::Vector3d o = c.rotation.transpose() * (origin - c.centre);
  const Eigen::Vector3d d = c.rotation.transpose() * direction;
  double best = kNaN;
  auto consider = [&](double t) {
    if (t >= t_near && t <= t_far && !(t >= best)) best = t;
  };
  // Side: (o + t d)_xy on the circle, |z| within the half length.
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 0.0) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double cc = o.x() * o.x() + o.y() * o.y() - c.radius * c.radius;
    const double disc = b * b - a * cc;
    if (disc >= 0.0) {
      const double root = std::sqrt(disc);
      // Numerically stable pair of roots.
      const double q = -(b + std::copysign(root, b));
      for (const double t : {q / a, q != 0.0 ? cc / q : -b / a}) {
        if (std::abs(o.z() + t * d.z()) <= c.half_length) consider(t);
      }
    }
  }
  // Caps at z = +-half_length.
  if (d.z() != 0.0) {
    for (const double zc : {-c.half_length, c.half_length}) {
      const double t = (zc - o.z()) / d.z();
      const double x = o.x() + t * d.x();
      const double y = o.y() + t * d.y();
      if (x * x + y * y <= c.radius * c.radius) consider(t);
    }
  }
  return best;
}

double intersect(const RaySphere& s, const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& direction, double t_near, double t_far) {
  const Eigen::Vector3d o = origin - s.centre;
  const double a = direction.squaredNorm();
  if (!(a > 0.0)) return kNaN;
  const double b = o.dot(direction);
  const double cc = o.squaredNorm() - s.radius * s.radius;
  const double disc = b * b - a * cc;
  if (disc < 0.0) return kNaN;
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  return nearestWithin(q / a, q != 0.0 ? cc / q : -b / a, t_near, t_far);
}

double intersect(const RayRectangle& r, const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& direction, double t_near, double t_far) {
  const Eigen::Vector3d o = r.rotation.transpose() * (origin - r.centre);
  const Eigen::Vector3d d = r.rotation.transpose() * direction;
  if (d.z() == 0.0) return kNaN;  // parallel to the plane
  const double t = -o.z() / d.z();
  if (!(t >= t_near && t <= t_far)) return kNaN;
  const double x = o.x() + t * d.x();
  const double y = o.y() + t * d.y();
  if (std::abs(x) > r.half_size.x() || std::abs(y) > r.half_size.y()) return kNaN;
  return t;
}

Eigen::Vector3d boundingHalfExtent(const RayBox& box) {
  // Extent along world axis i: sum_j |R_ij| h_j.
  return box.rotation.cwiseAbs() * box.half_size;
}

Eigen::Vector3d boundingHalfExtent(const RayCylinder& c) {
  // Extent of a posed cylinder along world axis i: |R_i2| h + r sqrt(1 - R_i2^2).
  Eigen::Vector3d extent;
  for (int i = 0; i < 3; ++i) {
    const double axial = std::abs(c.rotation(i, 2));
    extent[i] = axial * c.half_length + c.radius * std::sqrt(std::max(0.0, 1.0 - axial * axial));
  }
  return extent;
}

Eigen::Vector3d boundingHalfExtent(const RaySphere& s) {
  return Eigen::Vector3d::Constant(s.radius);
}

Eigen::Vector3d boundingHalfExtent(const RayRectangle& r) {
  return r.rotation.leftCols<2>().cwiseAbs() * r.half_size;
}

RayTriangle makeRayTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
  RayTriangle t;
  t.a = a;
  t.edge1 = b - a;
  t.edge2 = c - a;
  const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c);
  const Eigen::Vector3d hi = a.cwiseMax(b).cwiseMax(c);
  t.centre = 0.5 * (lo + hi);
  t.half_extent = 0.5 * (hi - lo);
  return t;
}

double intersect(const RayTriangle& triangle, const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& direction, double t_near, double t_far) {
  // Moller-Trumbore in double precision.
  constexpr double kEdge = 1e-10;
  const Eigen::Vector3d p = direction.cross(triangle.edge2);
  const double det = triangle.edge1.dot(p);
  if (det == 0.0 || !std::isfinite(det)) return kNaN;  // in the triangle's plane
  const double inverse = 1.0 / det;
  const Eigen::Vector3d s = origin - triangle.a;
  const double u = s.dot(p) * inverse;
  if (u < -kEdge || u > 1.0 + kEdge) return kNaN;
  const Eigen::Vector3d q = s.cross(triangle.edge1);
  const double v = direction.dot(q) * inverse;
  if (v < -kEdge || u + v > 1.0 + kEdge) return kNaN;
  const double t = triangle.edge2.dot(q) * inverse;
  return t >= t_near && t <= t_far ? t : kNaN;
}

Eigen::Vector3d boundingHalfExtent(const RayTriangle& triangle) { return triangle.half_extent; }

}  // namespace peacock::env
