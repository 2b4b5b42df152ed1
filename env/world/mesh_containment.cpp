#include "env/world/mesh_containment.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

namespace peacock::env {
namespace {

// Lexicographic order of 2-D points (x, then y): the canonical order of an edge's ends.
bool lexLess(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

// Sign of the orientation of p relative to the directed edge a -> b in x-y, with p moved by
// (e, e^2): +1 left, -1 right, 0 only for an edge of zero length in x-y. Computed as for the
// canonical direction and negated for the other, so the two triangles of an edge see exactly
// opposite signs.
int orientation(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p) {
  const bool reversed = lexLess(b, a);
  const Eigen::Vector3d& u = reversed ? b : a;
  const Eigen::Vector3d& v = reversed ? a : b;
  const double o = (v.x() - u.x()) * (p.y() - u.y()) - (v.y() - u.y()) * (p.x() - u.x());
  int sign = o > 0.0 ? 1 : (o < 0.0 ? -1 : 0);
  if (sign == 0) {
    const double dx = -(v.y() - u.y());  // d orientation / d p.x, the e term
    const double dy = v.x() - u.x();     // d orientation / d p.y, the e^2 term
    sign = dx > 0.0 ? 1 : (dx < 0.0 ? -1 : (dy > 0.0 ? 1 : (dy < 0.0 ? -1 : 0)));
  }
  return reversed ? -sign : sign;
}

// Closest distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denominator = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denominator) + ac * (vc * denominator))).norm();
}

// Whether p lies on vertical triangle abc (normal n, n.z = 0): exactly in its plane and
// inside or on it, in the plane's coordinates (the horizontal axis |n| is smaller along, z).
bool onVerticalTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, const Eigen::Vector3d& n,
                        const Eigen::Vector3d& p) {
  if (n.dot(p - a) != 0.0) return false;
  const int u = std::abs(n.x()) >= std::abs(n.y()) ? 1 : 0;  // keep y when the wall faces x
  const auto edge = [&](const Eigen::Vector3d& e0, const Eigen::Vector3d& e1) {
    return (e1[u] - e0[u]) * (p.z() - e0.z()) - (e1.z() - e0.z()) * (p[u] - e0[u]);
  };
  const double e0 = edge(a, b), e1 = edge(b, c), e2 = edge(c, a);
  return (e0 >= 0.0 && e1 >= 0.0 && e2 >= 0.0) || (e0 <= 0.0 && e1 <= 0.0 && e2 <= 0.0);
}

}  // namespace

MeshContainment::MeshContainment(std::shared_ptr<const TriangleMesh> mesh, double open_surface_band)
    : mesh_(std::move(mesh)), band_(mesh_->closed ? 0.0 : std::max(0.0, open_surface_band)) {
  const TriangleMesh& m = *mesh_;
  std::vector<XyBins::Item> items;
  items.reserve(m.triangles.size());
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const Eigen::Vector3i& t = m.triangles[i];
    const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t.x())];
    const Eigen::Vector3d& b = m.vertices[static_cast<std::size_t>(t.y())];
    const Eigen::Vector3d& c = m.vertices[static_cast<std::size_t>(t.z())];
    items.push_back({a.cwiseMin(b).cwiseMin(c).head<2>().array() - band_,
                     a.cwiseMax(b).cwiseMax(c).head<2>().array() + band_, i});
  }
  bins_ = XyBins(m.min.head<2>() - Eigen::Vector2d::Constant(band_),
                 (m.max.head<2>() - m.min.head<2>()).array() + 2.0 * band_, 128.0, items);
}

template <typename F>
void MeshContainment::forEachInBin(const Eigen::Vector3d& local, F&& f) const {
  for (const std::size_t i : bins_.at(local.head<2>())) f(i);
}

MeshContainment::Side MeshContainment::sideOf(const Eigen::Vector3d& p) const {
  const TriangleMesh& m = *mesh_;
  if (!(p.x() >= m.min.x() && p.x() <= m.max.x() && p.y() >= m.min.y() && p.y() <= m.max.y() &&
        p.z() <= m.max.z()))
    return Side::outside;  // the +z ray meets nothing
  bool inside = false;
  bool on_surface = false;
  forEachInBin(p, [&](std::size_t i) {
    if (on_surface) return;
    const Eigen::Vector3i& t = m.triangles[i];
    const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t.x())];
    const Eigen::Vector3d& b = m.vertices[static_cast<std::size_t>(t.y())];
    const Eigen::Vector3d& c = m.vertices[static_cast<std::size_t>(t.z())];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.z() == 0.0) {  // vertical: the ray runs beside it, unless p lies on it
      on_surface = onVerticalTriangle(a, b, c, n, p);
      return;
    }
    const int sense = n.z() > 0.0 ? 1 : -1;
    if (orientation(a, b, p) != sense || orientation(b, c, p) != sense ||
        orientation(c, a, p) != sense)
      return;
    const double z = a.z() - (n.x() * (p.x() - a.x()) + n.y() * (p.y() - a.y())) / n.z();
    if (z == p.z()) {
      on_surface = true;
    } else if (z > p.z()) {
      inside = !inside;
    }
  });
  return on_surface ? Side::on_surface : (inside ? Side::inside : Side::outside);
}

double MeshContainment::distanceWithin(const Eigen::Vector3d& p, double limit) const {
  const TriangleMesh& m = *mesh_;
  double best = limit + 1.0;
  if ((p.array() < m.min.array() - limit).any() || (p.array() > m.max.array() + limit).any())
    return best;
  forEachInBin(p, [&](std::size_t i) {
    const Eigen::Vector3i& t = m.triangles[i];
    best = std::min(best, pointTriangleDistance(p, m.vertices[static_cast<std::size_t>(t.x())],
                                                m.vertices[static_cast<std::size_t>(t.y())],
                                                m.vertices[static_cast<std::size_t>(t.z())]));
  });
  return best;
}

bool MeshContainment::contains(const Eigen::Vector3d& local) const {
  const TriangleMesh& m = *mesh_;
  if (m.solidInside()) return sideOf(local) != Side::outside;
  if (m.solidOutside()) return sideOf(local) != Side::inside;
  return band_ > 0.0 && distanceWithin(local, band_) <= band_;
}

}  // namespace peacock::env
