// Mesh-world throughput (issue 26): a closed cave tube of about 100k triangles around the
// maze's first-corridor poses, for the camera, the frame pipeline and start-up, beside the
// maze's BM_CameraCastDefaultStride and BM_FramePipelineDefault in the same run.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "bench/micro/camera_frame_loop.hpp"
#include "env/map/occupancy_map.hpp"
#include "env/sensors/depth_camera.hpp"
#include "env/sensors/embree_scene.hpp"
#include "env/world/collision_checker.hpp"
#include "env/world/free_volume.hpp"
#include "env/world/triangle_mesh.hpp"
#include "env/world/world_loader.hpp"

namespace peacock::env {
namespace {

constexpr int kSides = 48;
constexpr int kRings = 1042;  // 2 x 48 x 1041 + 2 x 46 caps = 100,028 triangles

// The tube's triangle corners: centreline along x over [-45, 45] at y = 0, z = 2, radius 4 with
// a slow wobble, inward normals (a cave shell), both ends capped.
std::vector<Eigen::Vector3d> tubeCorners() {
  const auto at = [](int ring, int side) {
    const double x = -45.0 + 90.0 * ring / (kRings - 1);
    const double phi = 2.0 * std::numbers::pi * (side % kSides) / kSides;
    const double r = 4.0 + 0.4 * std::sin(0.7 * x + 3.0 * phi) + 0.2 * std::sin(1.9 * x);
    return Eigen::Vector3d(x, r * std::cos(phi), 2.0 + r * std::sin(phi));
  };
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i + 1 < kRings; ++i) {
    for (int j = 0; j < kSides; ++j) {
      const Eigen::Vector3d a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      corners.insert(corners.end(), {a, b, c, a, c, d});  // inward: normals toward the axis
    }
  }
  for (int j = 1; j + 1 < kSides; ++j) {  // fans closing both ends, facing in
    corners.insert(corners.end(), {at(0, 0), at(0, j + 1), at(0, j)});
    corners.insert(corners.end(), {at(kRings - 1, 0), at(kRings - 1, j), at(kRings - 1, j + 1)});
  }
  return corners;
}

World tubeWorld() {
  World world;
  world.source_file = "mesh_world_bench";
  Shape shape;
  shape.model = "tube";
  shape.link = "link";
  shape.collision = "collision";
  shape.type = ShapeType::mesh;
  shape.mesh = std::make_shared<const TriangleMesh>(makeTriangleMesh(tubeCorners()));
  world.shapes.push_back(shape);
  return world;
}

const World& tube() {
  static const World world = tubeWorld();
  return world;
}

const EmbreeScene& tubeScene() {
  static const EmbreeScene scene(tube());
  return scene;
}

// The camera benchmark's corridor poses, in the tube.
const Eigen::Vector2d kCorridorStart(-37.5, 0.0);

void BM_CameraCastMeshTunnel(benchmark::State& state) {
  cameraCastLoop(state, tubeScene(), DepthCameraParams{}.pixel_stride, kCorridorStart);
  state.counters["triangles"] = static_cast<double>(tube().shapes.front().mesh->triangles.size());
}
BENCHMARK(BM_CameraCastMeshTunnel)->Unit(benchmark::kMillisecond);

// BM_FramePipelineDefault's loop in the tube.
void BM_FramePipelineMeshTunnel(benchmark::State& state) {
  framePipelineLoop(state, tubeScene(), Aabb{{-45, -5, -3}, {45, 5, 7}}, kCorridorStart, false);
}
BENCHMARK(BM_FramePipelineMeshTunnel)->Unit(benchmark::kMillisecond);

// The tube as a binary STL beside a world naming it, written once per process.
std::filesystem::path tubeWorldFile() {
  static const std::filesystem::path file = [] {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("peacock_mesh_bench_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::vector<Eigen::Vector3d> corners = tubeCorners();
    std::ofstream stl(dir / "tube.stl", std::ios::binary);
    const std::string header(80, ' ');
    stl.write(header.data(), 80);
    const auto count = static_cast<std::uint32_t>(corners.size() / 3);
    stl.write(reinterpret_cast<const char*>(&count), 4);
    for (std::size_t t = 0; t < corners.size(); t += 3) {
      float values[12] = {};
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a)
          values[3 + 3 * k + a] = static_cast<float>(corners[t + static_cast<std::size_t>(k)][a]);
      stl.write(reinterpret_cast<const char*>(values), sizeof(values));
      const std::uint16_t attributes = 0;
      stl.write(reinterpret_cast<const char*>(&attributes), 2);
    }
    std::ofstream(dir / "tube.world")
        << "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\"><world name=\"tube\"><model "
           "name=\"tube\"><static>true</static><link name=\"l\"><collision name=\"c\"><geometry>"
           "<mesh><uri>tube.stl</uri></mesh></geometry></collision></link></model></world></sdf>\n";
    return dir / "tube.world";
  }();
  return file;
}

// Start-up: sdformat, assimp and the mesh cleaning (a world with a mesh is never cached).
void BM_LoadMeshWorld(benchmark::State& state) {
  const std::filesystem::path file = tubeWorldFile();
  for (auto _ : state) benchmark::DoNotOptimize(loadWorld(file).shapes.size());
}
BENCHMARK(BM_LoadMeshWorld)->Unit(benchmark::kMillisecond);

// Start-up: what every episode builds from the loaded world.
void BM_BuildMeshConsumers(benchmark::State& state) {
  for (auto _ : state) {
    const EmbreeScene scene(tube());
    const CollisionChecker collision(tube());
    const ShapeContainment solid(tube(), 0.25);
    benchmark::DoNotOptimize(solid.contains(Eigen::Vector3d(0, 0, 2)));
  }
}
BENCHMARK(BM_BuildMeshConsumers)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace peacock::env
