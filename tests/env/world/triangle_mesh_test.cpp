#include "env/world/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace peacock::env {
namespace {

// A unit tetrahedron's four faces, counter-clockwise from outside.
std::vector<Eigen::Vector3d> tetrahedron() {
  const Eigen::Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  return {o, y, x, o, x, z, o, z, y, x, y, z};
}

TEST(TriangleMesh, JoinsCornersAndFindsAClosedOutwardSolid) {
  const TriangleMesh mesh = makeTriangleMesh(tetrahedron());
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_TRUE(mesh.closed);
  EXPECT_NEAR(mesh.signed_volume, 1.0 / 6.0, 1e-15);
  EXPECT_TRUE(mesh.solidInside());
  EXPECT_EQ(mesh.min, Eigen::Vector3d::Zero());
  EXPECT_EQ(mesh.max, Eigen::Vector3d::Ones());
}

TEST(TriangleMesh, ReversedFacesMakeACaveShell) {
  std::vector<Eigen::Vector3d> corners = tetrahedron();
  for (std::size_t t = 0; t < corners.size(); t += 3) std::swap(corners[t + 1], corners[t + 2]);
  const TriangleMesh mesh = makeTriangleMesh(corners);
  EXPECT_TRUE(mesh.closed);
  EXPECT_TRUE(mesh.solidOutside());
  EXPECT_FALSE(mesh.solidInside());
}

TEST(TriangleMesh, AMissingOrFlippedFaceLeavesItOpen) {
  std::vector<Eigen::Vector3d> corners = tetrahedron();
  corners.resize(9);  // three faces
  EXPECT_FALSE(makeTriangleMesh(corners).closed);
  corners = tetrahedron();
  std::swap(corners[1], corners[2]);  // one face against the others
  EXPECT_FALSE(makeTriangleMesh(corners).closed);
}

TEST(TriangleMesh, DropsDegenerateTrianglesAndJoinsSignedZeros) {
  std::vector<Eigen::Vector3d> corners = tetrahedron();
  corners.push_back({0, 0, 0});  // repeated vertex
  corners.push_back({0, 0, 0});
  corners.push_back({1, 1, 1});
  corners.push_back({0, 0, 0});  // collinear: zero area
  corners.push_back({1, 0, 0});
  corners.push_back({2, 0, 0});
  corners[0] = Eigen::Vector3d(-0.0, 0.0, -0.0);  // the same point as (0, 0, 0)
  const TriangleMesh mesh = makeTriangleMesh(corners);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_EQ(mesh.dropped_degenerate, 2u);
  EXPECT_TRUE(mesh.closed);
  EXPECT_EQ(mesh.vertices.size(), 6u);  // (1,1,1) and (2,0,0) stay as vertices
}

}  // namespace
}  // namespace peacock::env
