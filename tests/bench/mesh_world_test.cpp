// One world truth (issue 26): a world whose boxes are meshes gives the camera, the collisions,
// the volumes and the map of the same world built from box primitives.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "bench/sim/episode_runner.hpp"
#include "bench/sim/simulated_world.hpp"
#include "env/scenario/scenario.hpp"
#include "planners/scripted_planner.hpp"
#include "tests/bench/test_scenarios.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::bench {
namespace {

SimulatedWorld load(const std::string& world) {
  const testing::TempScenario file("", "mesh_world", world);
  return loadSimulatedWorld(env::loadScenario(file.path()));
}

EpisodeOutput fly(const SimulatedWorld& world, const env::Trajectory& path, env::VehicleMode mode) {
  planners::ScriptedPlanner planner(path);
  EpisodeOptions options;
  options.mode = mode;
  return runEpisode(world, planner, options);
}

class MeshWorld : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    primitives_ = new SimulatedWorld(load("wall.world"));
    meshes_ = new SimulatedWorld(load("wall_mesh.world"));
  }
  static void TearDownTestSuite() {
    delete primitives_;
    delete meshes_;
  }
  static SimulatedWorld* primitives_;
  static SimulatedWorld* meshes_;
};
SimulatedWorld* MeshWorld::primitives_ = nullptr;
SimulatedWorld* MeshWorld::meshes_ = nullptr;

TEST_F(MeshWorld, LoadsAsMeshes) {
  ASSERT_EQ(meshes_->world.shapes.size(), 2u);
  for (const env::Shape& s : meshes_->world.shapes) {
    EXPECT_EQ(s.type, env::ShapeType::mesh);
    ASSERT_TRUE(s.mesh);
    EXPECT_EQ(s.mesh->triangles.size(), 12u);
    EXPECT_TRUE(s.mesh->solidInside());
  }
  EXPECT_NE(meshes_->world.shapes[1].mesh_file.find("box_quads.obj"), std::string::npos);
}

TEST_F(MeshWorld, TheCameraSeesTheSameDepths) {
  int hits = 0;
  for (const Eigen::Vector3d& origin : {Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(5, -3, 6.5),
                                        Eigen::Vector3d(12, 4, 9), Eigen::Vector3d(10, 0, 4)}) {
    for (int i = 0; i < 40; ++i) {
      for (int j = 0; j < 20; ++j) {
        const double yaw = 2 * std::numbers::pi * i / 40 + 0.013;
        const double pitch = std::numbers::pi * (j + 0.5) / 20 - std::numbers::pi / 2;
        const Eigen::Vector3d d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                std::sin(pitch));
        const double a = primitives_->scene->castRay(origin, d, 0.0, 40.0);
        const double b = meshes_->scene->castRay(origin, d, 0.0, 40.0);
        ASSERT_EQ(std::isinf(a), std::isinf(b)) << origin.transpose() << " " << d.transpose();
        if (std::isinf(a)) continue;
        ++hits;
        EXPECT_NEAR(a, b, 1e-9 * (1.0 + a));
      }
    }
  }
  EXPECT_GT(hits, 1500);
}

TEST_F(MeshWorld, CollisionsAndClearancesAgree) {
  for (double x = 8.5; x <= 11.5; x += 0.05) {
    for (const double z : {0.2, 0.41, 4.0, 8.3, 8.4}) {  // none exactly tangent
      const Eigen::Vector3d p(x, 1.0, z);
      const auto a = primitives_->collision->sphereCollides(p, 0.35);
      const auto b = meshes_->collision->sphereCollides(p, 0.35);
      // Inside the wall the mesh has no volume: the sphere touches no triangle.
      const bool inside_wall = std::abs(x - 10.0) <= 0.4 - 0.35 + 1e-9 && z < 8.0 - 0.35 && z > 0.4;
      if (inside_wall) continue;
      ASSERT_EQ(a.has_value(), b.has_value()) << p.transpose();
      if (a) {
        EXPECT_EQ(a->model, b->model);
      } else {
        EXPECT_NEAR(primitives_->collision->distanceToNearest(p, 0.35),
                    meshes_->collision->distanceToNearest(p, 0.35), 1e-6);
      }
    }
  }
}

TEST_F(MeshWorld, VolumesAgreeExactly) {
  EXPECT_EQ(primitives_->true_free_volume_m3, meshes_->true_free_volume_m3);
  EXPECT_EQ(primitives_->connected_free_volume_m3, meshes_->connected_free_volume_m3);
  EXPECT_EQ(primitives_->observable_volume_m3, meshes_->observable_volume_m3);
}

TEST_F(MeshWorld, AFlightMapsTheSameInBothModes) {
  for (const auto mode : {env::VehicleMode::kinematic, env::VehicleMode::dynamic}) {
    const env::Trajectory path = testing::constantVelocity({0, 0, 2}, {1.2, 0.6, 0.1}, 6.0);
    const EpisodeOutput a = fly(*primitives_, path, mode);
    const EpisodeOutput b = fly(*meshes_, path, mode);
    EXPECT_EQ(a.record.status, b.record.status);
    EXPECT_EQ(a.record.map_hash, b.record.map_hash);
    EXPECT_EQ(a.record.table3.mapped_volume_m3, b.record.table3.mapped_volume_m3);
  }
}

TEST_F(MeshWorld, FlyingIntoAMeshWallCrashesAndNamesIt) {
  const EpisodeOutput primitive =
      fly(*primitives_, testing::constantVelocity({0, 0, 2}, {2, 0, 0}, 10.0),
          env::VehicleMode::kinematic);
  const EpisodeOutput mesh = fly(*meshes_, testing::constantVelocity({0, 0, 2}, {2, 0, 0}, 10.0),
                                 env::VehicleMode::kinematic);
  EXPECT_EQ(mesh.record.status, "crashed");
  EXPECT_NE(mesh.record.status_detail.find("'wall'"), std::string::npos)
      << mesh.record.status_detail;
  EXPECT_EQ(mesh.record.end_time_s, primitive.record.end_time_s);
}

}  // namespace
}  // namespace peacock::bench
