#include "env/world/mesh_containment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "env/world/mesh_file.hpp"

namespace peacock::env {
namespace {

const std::string kMeshes = PEACOCK_SOURCE_DIR "/tests/env/data/meshes/";

std::shared_ptr<const TriangleMesh> meshOf(const std::string& file) {
  return std::make_shared<const TriangleMesh>(loadMeshFile(kMeshes + file));
}

bool inAnalyticBox(const Eigen::Vector3d& p) {
  return std::abs(p.x()) <= 1.0 && std::abs(p.y()) <= 0.5 && std::abs(p.z()) <= 0.25;
}

// Points on a grid that also hits the box's vertices, edges and face diagonals in x-y (the
// quads are split along their diagonals, so (0.5, 0.25) lies on a shared edge).
std::vector<Eigen::Vector3d> probes() {
  std::vector<Eigen::Vector3d> out;
  for (int i = -12; i <= 12; ++i)
    for (int j = -8; j <= 8; ++j)
      for (int k = -5; k <= 5; ++k) out.emplace_back(0.125 * i, 0.0625 * j, 0.0625 * k + 0.01);
  return out;
}

TEST(MeshContainment, ABoxMeshHoldsWhatTheAnalyticBoxHolds) {
  const MeshContainment box(meshOf("box_binary.stl"), 0.0);
  EXPECT_FALSE(box.unbounded());
  int inside = 0;
  for (const Eigen::Vector3d& p : probes()) {
    EXPECT_EQ(box.contains(p), inAnalyticBox(p)) << p.transpose();
    inside += inAnalyticBox(p) ? 1 : 0;
  }
  EXPECT_GT(inside, 500);
  // On shared diagonal edges and at vertices in x-y, inside and above.
  EXPECT_TRUE(box.contains({0.5, 0.25, 0.0}));
  EXPECT_TRUE(box.contains({0.0, 0.0, 0.0}));
  EXPECT_FALSE(box.contains({0.5, 0.25, 0.3}));
  EXPECT_FALSE(box.contains({1.0, 0.5, -0.3}));
  EXPECT_TRUE(box.contains({0.3, 0.1, 0.25}));  // on the top face: the surface counts
}

TEST(MeshContainment, ACaveShellIsSolidOutside) {
  const MeshContainment cave(meshOf("inside_out.obj"), 0.0);
  EXPECT_TRUE(cave.unbounded());
  for (const Eigen::Vector3d& p : probes()) {
    const bool on_surface = inAnalyticBox(p) && (std::abs(p.x()) == 1.0 || std::abs(p.y()) == 0.5);
    EXPECT_EQ(cave.contains(p), !inAnalyticBox(p) || on_surface) << p.transpose();
  }
  EXPECT_TRUE(cave.contains({50.0, 0.0, 0.0}));
  EXPECT_TRUE(cave.contains({0.3, 0.1, 0.25}));  // on the surface: solid
}

TEST(MeshContainment, AnOpenSurfaceIsABandOfGivenThickness) {
  const auto sheet = meshOf("open_sheet.obj");
  const MeshContainment thin(sheet, 0.0);
  const MeshContainment band(sheet, 0.25);
  EXPECT_FALSE(thin.contains({0.0, 0.0, 0.1}));
  EXPECT_FALSE(thin.contains({0.0, 0.0, -0.1}));
  EXPECT_TRUE(band.contains({0.0, 0.0, 0.1}));
  EXPECT_TRUE(band.contains({0.0, 0.0, -0.25}));
  EXPECT_FALSE(band.contains({0.0, 0.0, 0.26}));
  EXPECT_TRUE(band.contains({1.2, 0.0, 0.0}));  // beyond the edge, within the band
  EXPECT_FALSE(band.contains({1.3, 0.0, 0.0}));
  EXPECT_NEAR(band.distanceWithin({1.0, 1.0, 0.2}, 1.0), 0.2, 1e-12);
}

// A closed UV sphere of radius 1 (poles as single vertices), outward.
std::shared_ptr<const TriangleMesh> uvSphere(int stacks, int slices) {
  std::vector<Eigen::Vector3d> corners;
  const auto at = [&](int i, int j) -> Eigen::Vector3d {
    if (i == 0) return {0, 0, -1};
    if (i == stacks) return {0, 0, 1};
    const double theta = std::numbers::pi * i / stacks - std::numbers::pi / 2;
    const double phi = 2 * std::numbers::pi * (j % slices) / slices;
    return {std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), std::sin(theta)};
  };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const Eigen::Vector3d a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      if (i > 0) corners.insert(corners.end(), {a, b, c});
      if (i + 1 < stacks) corners.insert(corners.end(), {a, c, d});
    }
  }
  return std::make_shared<const TriangleMesh>(makeTriangleMesh(corners));
}

TEST(MeshContainment, ASphereMeshAgreesWithTheSphereAwayFromItsSurface) {
  const auto mesh = uvSphere(24, 48);
  ASSERT_TRUE(mesh->closed);
  ASSERT_TRUE(mesh->solidInside());
  const MeshContainment sphere(mesh, 0.0);
  int checked = 0;
  // A grid whose x-y lines pass through the poles and many vertices' projections.
  for (int i = -12; i <= 12; ++i) {
    for (int j = -12; j <= 12; ++j) {
      for (int k = -12; k <= 12; ++k) {
        const Eigen::Vector3d p(0.1 * i, 0.1 * j, 0.1 * k);
        const double r = p.norm();
        if (std::abs(r - 1.0) < 0.02) continue;  // the facets cut inside the true sphere
        EXPECT_EQ(sphere.contains(p), r < 1.0) << p.transpose();
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

}  // namespace
}  // namespace peacock::env
