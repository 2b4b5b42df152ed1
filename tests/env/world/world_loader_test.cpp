#include "env/world/world_loader.hpp"

#include <gtest/gtest.h>

#include "tests/skip_unless_ci.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>
#include <sdf/ParserConfig.hh>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

namespace fs = std::filesystem;

const std::string kData = PEACOCK_SOURCE_DIR "/tests/env/data/";
const std::string kModels = kData + "models";
const std::string kMaze = PEACOCK_SOURCE_DIR "/env/worlds/peacock_maze.world";
const std::string kUpstreamDir = PEACOCK_SHARED_DIR "/worlds/peacock_maze_upstream";

// Sets an environment variable for one scope and restores the previous value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) previous_ = old;
    if (value)
      ::setenv(name, value->c_str(), 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (previous_)
      ::setenv(name_, previous_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> previous_;
};

// The InputError thrown by loading `file`; fails the test when nothing is thrown.
InputError loadError(const std::string& file, const std::vector<fs::path>& paths = {kModels}) {
  const ScopedEnv no_env("GAZEBO_MODEL_PATH", std::nullopt);
  try {
    loadWorld(file, paths);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError for " << file;
  return InputError(file, 0, "", "none");
}

Eigen::Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix(); }
Eigen::Matrix3d rotY(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }

constexpr double kQuarter = std::numbers::pi / 2.0;

TEST(WorldLoader, LoadsEachPrimitiveInDocumentOrder) {
  const World world = loadWorld(kData + "primitives.world", {});
  EXPECT_EQ(world.source_file, kData + "primitives.world");
  ASSERT_EQ(world.shapes.size(), 4u);

  const Shape& box = world.shapes[0];
  EXPECT_EQ(box.model, "things");
  EXPECT_EQ(box.link, "base");
  EXPECT_EQ(box.collision, "b");
  EXPECT_EQ(box.type, ShapeType::box);
  EXPECT_EQ(box.box_size, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(box.pose.translation().isApprox(Eigen::Vector3d(1, 2, 3), 1e-15));

  const Shape& cylinder = world.shapes[1];
  EXPECT_EQ(cylinder.collision, "c");
  EXPECT_EQ(cylinder.type, ShapeType::cylinder);
  EXPECT_DOUBLE_EQ(cylinder.radius, 0.5);
  EXPECT_DOUBLE_EQ(cylinder.length, 2.0);
  EXPECT_TRUE(cylinder.pose.translation().isApprox(Eigen::Vector3d(-5, 0, 1), 1e-15));

  // A model that is not static is still an obstacle.
  const Shape& sphere = world.shapes[2];
  EXPECT_EQ(sphere.model, "ball");
  EXPECT_EQ(sphere.type, ShapeType::sphere);
  EXPECT_DOUBLE_EQ(sphere.radius, 0.75);
  EXPECT_TRUE(sphere.pose.translation().isApprox(Eigen::Vector3d(0, 5, 2), 1e-15));

  const Shape& plane = world.shapes[3];
  EXPECT_EQ(plane.model, "ground");
  EXPECT_EQ(plane.type, ShapeType::plane);
  EXPECT_EQ(plane.plane_normal, Eigen::Vector3d(0, 0, 1));  // <normal>0 0 2</normal>, normalised
  EXPECT_EQ(plane.plane_size, Eigen::Vector2d(100, 100));
}

TEST(WorldLoader, ComposesRotatedNestedPoses) {
  const World world = loadWorld(kData + "rotated_nested.world", {});
  ASSERT_EQ(world.shapes.size(), 1u);
  const Shape& shape = world.shapes[0];
  EXPECT_EQ(shape.model, "outer::inner");
  // Hand-composed: (0.5,0,0) +z1 -> (0.5,0,1); roll 90 -> (0.5,-1,0); +x1 -> (1.5,-1,0);
  // yaw 90 -> (1,1.5,0); +(1,2,3) -> (2,3.5,3).
  EXPECT_LT((shape.pose.translation() - Eigen::Vector3d(2, 3.5, 3)).norm(), 1e-12);
  // Rz(90) Rx(90) Ry(90), multiplied out by hand.
  Eigen::Matrix3d expected;
  expected << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  EXPECT_LT((shape.pose.linear() - expected).norm(), 1e-12);
  EXPECT_LT((shape.pose.linear() - rotZ(kQuarter) * rotX(kQuarter) * rotY(kQuarter)).norm(), 1e-12);
}

TEST(WorldLoader, ResolvesIncludesNestedInsideIncludedModels) {
  const ScopedEnv no_env("GAZEBO_MODEL_PATH", std::nullopt);
  const World world = loadWorld(kData + "nested_include.world", {kModels});
  ASSERT_EQ(world.shapes.size(), 2u);
  EXPECT_EQ(world.shapes[0].model, "pair::a");
  EXPECT_EQ(world.shapes[1].model, "pair::b");
  for (const Shape& shape : world.shapes) {
    EXPECT_EQ(shape.link, "body");
    EXPECT_EQ(shape.collision, "shell");
    EXPECT_EQ(shape.box_size, Eigen::Vector3d(2, 1, 0.5));
  }
  // pair at (10,0,1) yaw 90; a at pair origin, link z 0.25.
  EXPECT_LT((world.shapes[0].pose.translation() - Eigen::Vector3d(10, 0, 1.25)).norm(), 1e-12);
  EXPECT_LT((world.shapes[0].pose.linear() - rotZ(kQuarter)).norm(), 1e-12);
  // b at (3,0,0) yaw 90 in pair -> (0,3,0.25) after the pair's yaw -> (10,3,1.25), yaw 180.
  EXPECT_LT((world.shapes[1].pose.translation() - Eigen::Vector3d(10, 3, 1.25)).norm(), 1e-12);
  EXPECT_LT((world.shapes[1].pose.linear() - rotZ(2 * kQuarter)).norm(), 1e-12);
}

TEST(WorldLoader, LeavesGlobalParserConfigAsItWas) {
  const bool had_callback = static_cast<bool>(sdf::ParserConfig::GlobalConfig().FindFileCallback());
  loadWorld(kData + "nested_include.world", {kModels});
  EXPECT_EQ(static_cast<bool>(sdf::ParserConfig::GlobalConfig().FindFileCallback()), had_callback);
}

TEST(WorldLoader, LoadsBareModelFile) {
  const World world = loadWorld(kData + "bare_model.sdf", {kModels});
  ASSERT_EQ(world.shapes.size(), 1u);
  EXPECT_EQ(world.shapes[0].model, "lonely::c");
  EXPECT_LT((world.shapes[0].pose.translation() - Eigen::Vector3d(0, 0, 1.25)).norm(), 1e-12);
}

TEST(WorldLoader, ResolvesModelUriFromGazeboModelPath) {
  const ScopedEnv env("GAZEBO_MODEL_PATH", "/no/such/dir::" + kModels);
  const World world = loadWorld(kData + "one_crate.world", {});
  ASSERT_EQ(world.shapes.size(), 1u);
  EXPECT_EQ(world.shapes[0].box_size, Eigen::Vector3d(2, 1, 0.5));
}

TEST(WorldLoader, ExplicitModelPathsComeBeforeEnvironment) {
  const ScopedEnv env("GAZEBO_MODEL_PATH", kModels);
  const World world = loadWorld(kData + "one_crate.world", {kData + "models_alt"});
  ASSERT_EQ(world.shapes.size(), 1u);
  EXPECT_EQ(world.shapes[0].box_size, Eigen::Vector3d(4, 4, 4));
}

TEST(WorldLoader, ModelPathsFromEnvironmentSplitsOnColons) {
  {
    const ScopedEnv env("GAZEBO_MODEL_PATH", "/a:/b/c::/d:");
    EXPECT_EQ(modelPathsFromEnvironment(), (std::vector<fs::path>{"/a", "/b/c", "/d"}));
  }
  {
    const ScopedEnv env("GAZEBO_MODEL_PATH", std::nullopt);
    EXPECT_TRUE(modelPathsFromEnvironment().empty());
  }
}

TEST(WorldLoader, IsDeterministic) {
  const World a = loadWorld(kMaze, {});
  const World b = loadWorld(kMaze, {});
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (size_t i = 0; i < a.shapes.size(); ++i) {
    EXPECT_EQ(a.shapes[i].model, b.shapes[i].model);
    EXPECT_EQ(a.shapes[i].pose.matrix(), b.shapes[i].pose.matrix());
    EXPECT_EQ(a.shapes[i].box_size, b.shapes[i].box_size);
  }
}

// --- bad input: one test each ---

TEST(WorldLoaderError, MissingFile) {
  const InputError error = loadError(kData + "no_such.world");
  EXPECT_EQ(error.file(), kData + "no_such.world");
  EXPECT_EQ(error.field(), "file");
  EXPECT_NE(std::string(error.what()).find("no_such.world"), std::string::npos);
  EXPECT_NE(std::string(error.what()).find("does not exist"), std::string::npos);
}

TEST(WorldLoaderError, MalformedXml) {
  const InputError error = loadError(kData + "malformed.world");
  EXPECT_EQ(error.file(), kData + "malformed.world");
  EXPECT_EQ(error.line(), 6);  // tinyxml2 reports the unclosed <link>
  EXPECT_EQ(error.field(), "xml");
  EXPECT_NE(std::string(error.what()).find("malformed.world:6"), std::string::npos);
  EXPECT_NE(std::string(error.what()).find("malformed XML"), std::string::npos);
}

TEST(WorldLoaderError, UnresolvableModelUri) {
  const InputError error = loadError(kData + "unresolvable.world");
  EXPECT_EQ(error.file(), kData + "unresolvable.world");
  EXPECT_EQ(error.line(), 6);
  EXPECT_NE(error.field().find("uri"), std::string::npos) << error.field();
  EXPECT_NE(std::string(error.what()).find("model://no_such_model_anywhere"), std::string::npos);
}

TEST(WorldLoaderError, UnsupportedGeometry) {
  const InputError error = loadError(kData + "heightmap.world");
  EXPECT_EQ(error.file(), kData + "heightmap.world");
  EXPECT_EQ(error.line(), 9);
  EXPECT_EQ(error.field(), "model[terrain]/link[l]/collision[c]/geometry");
  EXPECT_NE(std::string(error.what()).find("unsupported geometry: heightmap in model terrain"),
            std::string::npos);
  EXPECT_NE(std::string(error.what()).find("supported: box, cylinder, sphere, plane, mesh"),
            std::string::npos);
}

TEST(WorldLoaderError, MissingMeshFileNamesTheWorldLineAndMeshFile) {
  const InputError error = loadError(kData + "mesh.world");
  EXPECT_EQ(error.file(), kData + "mesh.world");
  EXPECT_EQ(error.line(), 11);
  EXPECT_EQ(error.field(), "model[statue]/link[l]/collision[c]/geometry/mesh/uri");
  EXPECT_NE(std::string(error.what()).find("statue.dae': mesh file does not exist"),
            std::string::npos)
      << error.what();
}

TEST(WorldLoaderError, MissingMeshInIncludedModelNamesThatFile) {
  const InputError error = loadError(kData + "mesh_in_include.world");
  EXPECT_EQ(fs::path(error.file()), fs::path(kModels) / "statue" / "model.sdf");
  EXPECT_EQ(error.line(), 10);
  // file://statue.dae is relative to the model's own folder.
  EXPECT_NE(std::string(error.what()).find((fs::path(kModels) / "statue" / "statue.dae").string()),
            std::string::npos)
      << error.what();
}

TEST(WorldLoaderError, BadMeshScaleAndFormatAreNamed) {
  const InputError scale = loadError(kData + "bad_mesh_scale.world");
  EXPECT_EQ(scale.line(), 12);
  EXPECT_EQ(scale.field(), "model[flat]/link[l]/collision[c]/geometry/mesh/scale");
  EXPECT_NE(std::string(scale.what()).find("1 0 1"), std::string::npos) << scale.what();
  const InputError format = loadError(kData + "bad_mesh_format.world");
  EXPECT_EQ(format.line(), 11);
  EXPECT_NE(std::string(format.what()).find("box.ply': unsupported mesh format 'ply'"),
            std::string::npos)
      << format.what();
}

TEST(WorldLoader, MeshesThroughModelUrisArePosedAndScaled) {
  const ScopedEnv no_env("GAZEBO_MODEL_PATH", std::nullopt);
  const World world = loadWorld(kData + "mesh_include.world", {kModels});
  ASSERT_EQ(world.shapes.size(), 2u);
  for (const Shape& s : world.shapes) {
    EXPECT_EQ(s.type, ShapeType::mesh);
    ASSERT_TRUE(s.mesh);
    EXPECT_EQ(s.mesh->triangles.size(), 12u);
    EXPECT_NEAR(s.mesh->max.z(), 0.5, 1e-12);  // 0.25 scaled by 2
    EXPECT_EQ(fs::path(s.mesh_file), fs::path(kModels) / "mesh_crate" / "meshes" / "crate.stl");
  }
  EXPECT_EQ(world.shapes[0].model, "crate_a");
  EXPECT_NEAR((world.shapes[0].pose.translation() - Eigen::Vector3d(5, 0, 0.5)).norm(), 0, 1e-12);
  EXPECT_NEAR((world.shapes[1].pose.translation() - Eigen::Vector3d(0, 5, 0.5)).norm(), 0, 1e-12);
  // crate_b is turned a quarter about z: its long side runs along y.
  const Eigen::Vector3d long_side = world.shapes[1].pose.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::abs(long_side.y()), 1.0, 1e-12);
}

TEST(WorldLoaderError, NegativeBoxSize) {
  const InputError error = loadError(kData + "bad_box_size.world");
  EXPECT_EQ(error.file(), kData + "bad_box_size.world");
  EXPECT_EQ(error.line(), 11);
  EXPECT_EQ(error.field(), "model[wall]/link[l]/collision[c]/geometry/box/size");
  EXPECT_NE(std::string(error.what()).find("30 -0.8 8"), std::string::npos);
}

TEST(WorldLoaderError, ZeroCylinderRadius) {
  const InputError error = loadError(kData + "bad_radius.world");
  EXPECT_EQ(error.file(), kData + "bad_radius.world");
  EXPECT_EQ(error.line(), 11);
  EXPECT_EQ(error.field(), "model[post]/link[l]/collision[c]/geometry/cylinder/radius");
}

TEST(WorldLoaderError, NanBoxSize) {
  // sdformat itself rejects "nan" while parsing; the error still names file, line and field.
  const InputError error = loadError(kData + "nan_size.world");
  EXPECT_EQ(error.file(), kData + "nan_size.world");
  EXPECT_EQ(error.line(), 11);
  EXPECT_NE(error.field().find("size"), std::string::npos) << error.field();
}

// Issue 14: sdformat's own console lines (a coloured error, then its URDF fallback's "missing
// 'robot' element") came before the real message.
TEST(WorldLoaderError, BadWorldPrintsNothingBesidesTheError) {
  std::ostringstream console;
  std::streambuf* const previous = std::cerr.rdbuf(console.rdbuf());
  const InputError error = loadError(kData + "nan_size.world");
  std::cerr.rdbuf(previous);
  EXPECT_EQ(console.str(), "");
  EXPECT_NE(error.field().find("size"), std::string::npos);
}

// Issue 14: an element sdformat does not know inside <geometry> was "unsupported geometry:
// empty".
TEST(WorldLoaderError, UnknownGeometryElementIsNamed) {
  const fs::path file = fs::temp_directory_path() /
                        ("peacock_unknown_geometry_" + std::to_string(::getpid()) + ".world");
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"><world name=\"w\">"
                         "<model name=\"m\"><static>true</static><link name=\"l\">"
                         "<collision name=\"c\"><geometry><blob><size>1</size></blob></geometry>"
                         "</collision></link></model></world></sdf>\n";
  const InputError error = loadError(file.string());
  fs::remove(file);
  EXPECT_NE(error.message().find("unsupported geometry: <blob>"), std::string::npos)
      << error.what();
}

// Issue 27 item 17: a 1 m box posed at 1e200 m beside a normal ground made `run` crash (exit
// 139). Every position and size that reaches FCL, Embree and the floods is bounded at input.
TEST(WorldLoaderError, FarPosesAndHugeSizesAreRefusedWithTheLimit) {
  const fs::path file =
      fs::temp_directory_path() / ("peacock_far_world_" + std::to_string(::getpid()) + ".world");
  const auto worldWith = [&](const std::string& pose, const std::string& geometry) {
    std::ofstream(file) << "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"><world name=\"w\">\n"
                           "<model name=\"far\"><static>true</static><pose>"
                        << pose << "</pose>\n<link name=\"l\"><collision name=\"c\"><geometry>"
                        << geometry << "</geometry>\n</collision></link></model></world></sdf>\n";
    return loadError(file.string());
  };
  const std::string box = "<box><size>1 1 1</size></box>";
  for (const std::string pose : {"1e200 0 0 0 0 0", "0 -1e200 0 0 0 0", "0 0 100001 0 0 0"}) {
    const InputError error = worldWith(pose, box);
    EXPECT_EQ(error.file(), file.string());
    EXPECT_EQ(error.line(), 4) << pose;
    EXPECT_EQ(error.field(), "model[far]/link[l]/collision[c]") << pose;
    EXPECT_NE(error.message().find("within 1e5 m of the world's origin"), std::string::npos)
        << error.what();
  }
  EXPECT_NE(worldWith("0 0 0 0 0 0", "<box><size>1 1e200 1</size></box>")
                .message()
                .find("at most 1e5 m, got 1 1e+200 1"),
            std::string::npos);
  EXPECT_EQ(worldWith("0 0 0 0 0 0", "<sphere><radius>2e5</radius></sphere>").field(),
            "model[far]/link[l]/collision[c]/geometry/sphere/radius");
  EXPECT_EQ(
      worldWith("0 0 0 0 0 0", "<cylinder><radius>1</radius><length>1e300</length></cylinder>")
          .field(),
      "model[far]/link[l]/collision[c]/geometry/cylinder/length");
  EXPECT_EQ(
      worldWith("0 0 0 0 0 0", "<plane><normal>0 0 1</normal><size>1e6 1</size></plane>").field(),
      "model[far]/link[l]/collision[c]/geometry/plane/size");
  // At the limit it loads.
  {
    std::ofstream(file) << "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"><world name=\"w\">"
                           "<model name=\"m\"><static>true</static><pose>1e5 0 0 0 0 0</pose>"
                           "<link name=\"l\"><collision name=\"c\"><geometry><box><size>1e5 1 1"
                           "</size></box></geometry></collision></link></model></world></sdf>\n";
    const ScopedEnv no_env("GAZEBO_MODEL_PATH", std::nullopt);
    EXPECT_EQ(loadWorld(file, {}).shapes.size(), 1u);
  }
  fs::remove(file);
}

// Issue 27 item 6: a model named with the bytes \xe9\xff loaded, and a crash into it wrote
// them raw into episode.json.
TEST(WorldLoaderError, NamesThatAreNotUtf8AreRefused) {
  const fs::path file =
      fs::temp_directory_path() / ("peacock_utf8_world_" + std::to_string(::getpid()) + ".world");
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"><world name=\"w\">\n"
                         "<model name=\"wall\xE9\xFF\"><static>true</static><link name=\"l\">\n"
                         "<collision name=\"c\"><geometry><box><size>1 1 1</size></box>"
                         "</geometry></collision></link></model></world></sdf>\n";
  const InputError error = loadError(file.string());
  fs::remove(file);
  EXPECT_NE(error.message().find("UTF-8"), std::string::npos) << error.what();
  EXPECT_EQ(error.line(), 4);
}

// --- the paper maze ---

// A box as its 8 world-frame corners, sorted: independent of names and of which of the
// equivalent poses describes it.
using Corners = std::array<std::array<double, 3>, 8>;

Corners corners(const Shape& box) {
  Corners result;
  int k = 0;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2) {
        const Eigen::Vector3d local =
            0.5 *
            Eigen::Vector3d(sx * box.box_size.x(), sy * box.box_size.y(), sz * box.box_size.z());
        const Eigen::Vector3d p = box.pose * local;
        // Rounded sort keys keep the order stable against last-bit differences.
        result[static_cast<size_t>(k++)] = {std::round(p.x() * 1e4) / 1e4,
                                            std::round(p.y() * 1e4) / 1e4,
                                            std::round(p.z() * 1e4) / 1e4};
      }
  std::sort(result.begin(), result.end());
  return result;
}

std::vector<Corners> sortedBoxCorners(const World& world) {
  std::vector<Corners> boxes;
  for (const Shape& shape : world.shapes)
    if (shape.type == ShapeType::box) boxes.push_back(corners(shape));
  std::sort(boxes.begin(), boxes.end());
  return boxes;
}

std::map<std::string, const Shape*> byModel(const World& world) {
  std::map<std::string, const Shape*> result;
  for (const Shape& shape : world.shapes) result[shape.model] = &shape;
  return result;
}

TEST(WorldLoaderUpstream, OwnMazeHas37WallsPadAndGround) {
  const World world = loadWorld(kMaze, {});
  ASSERT_EQ(world.shapes.size(), 39u);
  int walls = 0;
  for (const Shape& shape : world.shapes)
    if (shape.model.starts_with("easy_maze_3d::w")) {
      ++walls;
      EXPECT_EQ(shape.type, ShapeType::box);
    }
  EXPECT_EQ(walls, 37);

  const auto shapes = byModel(world);
  ASSERT_TRUE(shapes.count("home"));
  const Shape& pad = *shapes.at("home");
  EXPECT_EQ(pad.type, ShapeType::cylinder);
  EXPECT_DOUBLE_EQ(pad.radius, 1.0);
  EXPECT_DOUBLE_EQ(pad.length, 0.08);
  EXPECT_LT((pad.pose.translation() - Eigen::Vector3d(-37.5, -37.5, 0.06)).norm(), 1e-12);

  ASSERT_TRUE(shapes.count("grass_plane"));
  const Shape& ground = *shapes.at("grass_plane");
  EXPECT_EQ(ground.type, ShapeType::box);
  EXPECT_EQ(ground.box_size, Eigen::Vector3d(150, 150, 0.1));
  EXPECT_EQ(ground.pose.translation(), Eigen::Vector3d::Zero());

  // Spot checks against the geometry table: a rotated full wall, a low and a high wall.
  const Shape& w7 = *shapes.at("easy_maze_3d::w7");
  EXPECT_EQ(w7.box_size, Eigen::Vector3d(30, 0.8, 8));
  EXPECT_LT((w7.pose.translation() - Eigen::Vector3d(45, -30, 4)).norm(), 1e-12);
  EXPECT_LT((w7.pose.linear() - rotZ(1.5708)).norm(), 1e-12);
  const Shape& w101 = *shapes.at("easy_maze_3d::w101");
  EXPECT_EQ(w101.link, "lowlink");
  EXPECT_EQ(w101.box_size, Eigen::Vector3d(15, 0.8, 4));
  EXPECT_LT((w101.pose.translation() - Eigen::Vector3d(0, -37.5, 2)).norm(), 1e-12);
  const Shape& w207 = *shapes.at("easy_maze_3d::w207");
  EXPECT_EQ(w207.link, "highlink");
  EXPECT_LT((w207.pose.translation() - Eigen::Vector3d(-37.5, -15, 6)).norm(), 1e-12);
}

TEST(WorldLoaderUpstream, SameBoxesAsUpstreamMaze) {
  const std::string upstream_file = kUpstreamDir + "/easy_maze.world";
  if (!fs::exists(upstream_file))
    PEACOCK_SKIP_UNLESS_CI("upstream maze not present: " << upstream_file);
  const ScopedEnv no_env("GAZEBO_MODEL_PATH", std::nullopt);
  const World ours = loadWorld(kMaze, {});
  const World upstream = loadWorld(upstream_file, {kUpstreamDir});
  ASSERT_EQ(upstream.shapes.size(), 39u);
  ASSERT_EQ(ours.shapes.size(), upstream.shapes.size());

  // Name-independent: the same set of world-frame boxes.
  const std::vector<Corners> a = sortedBoxCorners(ours);
  const std::vector<Corners> b = sortedBoxCorners(upstream);
  ASSERT_EQ(a.size(), 38u);  // 37 walls + ground
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t c = 0; c < 8; ++c)
      for (size_t d = 0; d < 3; ++d) EXPECT_NEAR(a[i][c][d], b[i][c][d], 1e-3) << i;

  // By name: every shape identical to 1e-9 (same names, sizes, world-frame poses).
  const auto ours_by_model = byModel(ours);
  for (const auto& [model, theirs] : byModel(upstream)) {
    ASSERT_TRUE(ours_by_model.count(model)) << model;
    const Shape& mine = *ours_by_model.at(model);
    EXPECT_EQ(mine.link, theirs->link) << model;
    EXPECT_EQ(mine.collision, theirs->collision) << model;
    EXPECT_EQ(mine.type, theirs->type) << model;
    EXPECT_LT((mine.box_size - theirs->box_size).norm(), 1e-9) << model;
    EXPECT_NEAR(mine.radius, theirs->radius, 1e-9) << model;
    EXPECT_NEAR(mine.length, theirs->length, 1e-9) << model;
    EXPECT_LT((mine.pose.matrix() - theirs->pose.matrix()).norm(), 1e-9) << model;
  }
}

}  // namespace
}  // namespace peacock::env
