#include "env/world/triangle_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <utility>

namespace peacock::env {
namespace {

// Bit patterns of a corner: identical coordinates join, whatever their sign of zero is not
// (-0.0 and 0.0 are the same point, so both map to +0.0 first).
struct CornerKey {
  std::uint64_t x, y, z;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  std::size_t operator()(const CornerKey& k) const {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= k.y + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= k.z + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};
std::uint64_t bitsOf(double v) { return std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v); }

}  // namespace

TriangleMesh makeTriangleMesh(const std::vector<Eigen::Vector3d>& corners) {
  TriangleMesh mesh;
  std::unordered_map<CornerKey, int, CornerHash> index;
  index.reserve(corners.size());
  const auto vertexOf = [&](const Eigen::Vector3d& p) {
    const CornerKey key{bitsOf(p.x()), bitsOf(p.y()), bitsOf(p.z())};
    const auto [it, inserted] = index.try_emplace(key, static_cast<int>(mesh.vertices.size()));
    if (inserted) mesh.vertices.push_back(p);
    return it->second;
  };
  for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
    const Eigen::Vector3i tri(vertexOf(corners[t]), vertexOf(corners[t + 1]),
                              vertexOf(corners[t + 2]));
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(tri.x())];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(tri.y())];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(tri.z())];
    if (tri.x() == tri.y() || tri.y() == tri.z() || tri.z() == tri.x() ||
        (b - a).cross(c - a).squaredNorm() == 0.0) {
      ++mesh.dropped_degenerate;
      continue;
    }
    mesh.triangles.push_back(tri);
  }
  // A vertex only a dropped triangle used stays: it changes no surface, only the bounds, and
  // bounds of what the file holds are what an error about it should name.
  if (!mesh.vertices.empty()) {
    mesh.min = mesh.max = mesh.vertices.front();
    for (const Eigen::Vector3d& v : mesh.vertices) {
      mesh.min = mesh.min.cwiseMin(v);
      mesh.max = mesh.max.cwiseMax(v);
    }
  }
  // Closed: each directed edge once, and its reverse once (so every undirected edge has
  // exactly two triangles running it in opposite directions: consistently oriented).
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  mesh.closed = !mesh.triangles.empty();
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) {
      mesh.closed = false;
      break;
    }
  }
  // Signed volume about the bounds' centre (smaller terms than about the origin).
  const Eigen::Vector3d centre = 0.5 * (mesh.min + mesh.max);
  double six_volume = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[static_cast<std::size_t>(t.x())] - centre;
    const Eigen::Vector3d b = mesh.vertices[static_cast<std::size_t>(t.y())] - centre;
    const Eigen::Vector3d c = mesh.vertices[static_cast<std::size_t>(t.z())] - centre;
    six_volume += a.dot(b.cross(c));
  }
  mesh.signed_volume = six_volume / 6.0;
  return mesh;
}

}  // namespace peacock::env
