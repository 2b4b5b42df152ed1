#include "env/sensors/embree_scene.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTol = 1e-5;  // Embree works in float; coordinates here are < 20 m

Shape box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double yaw = 0.0) {
  Shape s;
  s.model = "m";
  s.link = "l";
  s.collision = "c";
  s.type = ShapeType::box;
  s.pose = Eigen::Translation3d(centre) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  s.box_size = size;
  return s;
}

Shape cylinder(const Eigen::Isometry3d& pose, double radius, double length) {
  Shape s;
  s.model = "m";
  s.link = "l";
  s.collision = "cyl";
  s.type = ShapeType::cylinder;
  s.pose = pose;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape sphereAt(const Eigen::Vector3d& centre, double radius) {
  Shape s;
  s.type = ShapeType::sphere;
  s.pose = Eigen::Translation3d(centre) * Eigen::Isometry3d::Identity();
  s.radius = radius;
  return s;
}

// A horizontal plane at height z (SDF planes are infinite; the scene makes a 1 km square).
Shape groundAt(double z) {
  Shape s;
  s.type = ShapeType::plane;
  s.pose = Eigen::Translation3d(0, 0, z) * Eigen::Isometry3d::Identity();
  return s;
}

World worldOf(std::initializer_list<Shape> shapes) {
  World w;
  w.source_file = "test.world";
  w.shapes = shapes;
  return w;
}

TEST(EmbreeScene, EmptyWorldHasNoHits) {
  const EmbreeScene scene(World{});
  EXPECT_EQ(scene.primitiveCount(), 0u);
  EXPECT_EQ(scene.castRay(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), kInf);
}

TEST(EmbreeScene, BoxDistances) {
  const EmbreeScene scene(worldOf({box({10, 0, 0}, {2, 4, 6})}));
  EXPECT_EQ(scene.primitiveCount(), 1u);
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  EXPECT_NEAR(scene.castRay(o, Eigen::Vector3d::UnitX()), 9.0, kTol);
  // t is in units of |direction|.
  EXPECT_NEAR(scene.castRay(o, Eigen::Vector3d(2, 0, 0)), 4.5, kTol);
  // Oblique ray to the face x = 9 at y = 1.5: t = |(9, 1.5, 0)|.
  EXPECT_NEAR(scene.castRay(o, Eigen::Vector3d(9, 1.5, 0).normalized()), std::hypot(9.0, 1.5),
              kTol);
  // Just past the face's edge at y = 2 the ray misses (it would reach x = 11 at y > 2).
  EXPECT_EQ(scene.castRay(o, Eigen::Vector3d(9, 2.01, 0).normalized()), kInf);
  EXPECT_EQ(scene.castRay(o, Eigen::Vector3d::UnitY()), kInf);
  EXPECT_EQ(scene.castRay(o, -Eigen::Vector3d::UnitX()), kInf);
  // t_far and t_near limit the hit.
  EXPECT_EQ(scene.castRay(o, Eigen::Vector3d::UnitX(), 0.0, 8.9), kInf);
  EXPECT_NEAR(scene.castRay(o, Eigen::Vector3d::UnitX(), 9.5), 11.0, kTol);  // far face
}

TEST(EmbreeScene, RotatedBoxCornerIsHit) {
  // A 2 m cube yawed 45 deg presents its vertical edge at x = 10 - sqrt(2); the ray along it
  // must not slip between the two faces meeting there.
  const EmbreeScene scene(worldOf({box({10, 0, 0}, {2, 2, 2}, std::numbers::pi / 4)}));
  EXPECT_NEAR(scene.castRay(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()),
              10.0 - std::sqrt(2.0), kTol);
  // Off the edge by 0.5 m the face x + y = 10 - sqrt(2) + ... : hit at x = 10 - sqrt(2) + 0.5.
  EXPECT_NEAR(scene.castRay(Eigen::Vector3d(0, 0.5, 0), Eigen::Vector3d::UnitX()),
              10.0 - std::sqrt(2.0) + 0.5, kTol);
}

TEST(EmbreeScene, CylinderIsAnalytic) {
  const Eigen::Isometry3d upright(Eigen::Translation3d(5, 0, 0));
  const EmbreeScene scene(worldOf({cylinder(upright, 1.0, 2.0)}));
  EXPECT_EQ(scene.primitiveCount(), 1u);
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  EXPECT_NEAR(scene.castRay(o, Eigen::Vector3d::UnitX()), 4.0, kTol);
  // Near-tangent ray at y = 0.99: hits the side at x = 5 - sqrt(1 - 0.99^2); a 64-segment
  // polygon would be off by up to r (1 - cos(pi / 64)) = 1.2 mm radially, much more here.
  EXPECT_NEAR(scene.castRay(Eigen::Vector3d(0, 0.99, 0), Eigen::Vector3d::UnitX()),
              5.0 - std::sqrt(1.0 - 0.99 * 0.99), kTol);
  EXPECT_EQ(scene.castRay(Eigen::Vector3d(0, 1.01, 0), Eigen::Vector3d::UnitX()), kInf);
  // Top cap from above, and a ray passing over the cap.
  EXPECT_NEAR(scene.castRay(Eigen::Vector3d(5.5, 0, 10), -Eigen::Vector3d::UnitZ()), 9.0, kTol);
  EXPECT_EQ(scene.castRay(Eigen::Vector3d(0, 0, 1.01), Eigen::Vector3d::UnitX()), kInf);

  // Lying along x (axis rotated onto x): the ray along x meets the cap at 5 - 2.
  const Eigen::Isometry3d lying = Eigen::Translation3d(5, 0, 0) *
                                  Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY());
  const EmbreeScene lying_scene(worldOf({cylinder(lying, 1.0, 4.0)}));
  EXPECT_NEAR(lying_scene.castRay(o, Eigen::Vector3d::UnitX()), 3.0, kTol);
  EXPECT_NEAR(lying_scene.castRay(Eigen::Vector3d(5, 0, 10), -Eigen::Vector3d::UnitZ()), 9.0, kTol);
  EXPECT_EQ(lying_scene.castRay(Eigen::Vector3d(7.1, 0, 10), -Eigen::Vector3d::UnitZ()), kInf);
}

TEST(EmbreeScene, SphereAndPlane) {
  const Shape sphere = sphereAt({0, 5, 0}, 1.0);
  const Shape ground = groundAt(-1.0);
  Shape side;  // vertical plane x = -3 facing +x, given a 10 m visual size
  side.type = ShapeType::plane;
  side.pose = Eigen::Translation3d(-3, 0, 0) * Eigen::Isometry3d::Identity();
  side.plane_normal = Eigen::Vector3d::UnitX();
  side.plane_size = Eigen::Vector2d(10, 10);
  const EmbreeScene scene(worldOf({sphere, ground, side}));
  EXPECT_EQ(scene.primitiveCount(), 3u);
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  EXPECT_NEAR(scene.castRay(o, Eigen::Vector3d::UnitY()), 4.0, kTol);
  EXPECT_NEAR(scene.castRay(o, -Eigen::Vector3d::UnitZ()), 1.0, kTol);
  EXPECT_NEAR(scene.castRay(o, -Eigen::Vector3d::UnitX()), 3.0, kTol);
  // The ground is a square of kMinPlaneExtent: hit 400 m out, miss 600 m out.
  EXPECT_NEAR(scene.castRay(Eigen::Vector3d(400, 0, 9), -Eigen::Vector3d::UnitZ()), 10.0, 1e-4);
  EXPECT_EQ(scene.castRay(Eigen::Vector3d(600, 0, 9), -Eigen::Vector3d::UnitZ()), kInf);
  // The side plane's 10 m size is smaller than the minimum extent, so it is enlarged.
  EXPECT_NEAR(scene.castRay(Eigen::Vector3d(0, 100, 0), -Eigen::Vector3d::UnitX()), 3.0, kTol);
}

TEST(EmbreeScene, PacketMatchesSingleRays) {
  const EmbreeScene scene(
      worldOf({box({10, 0, 0}, {2, 4, 6}),
               cylinder(Eigen::Isometry3d(Eigen::Translation3d(0, 6, 0)), 1.0, 3.0)}));
  const Eigen::Vector3d o(0.1, -0.2, 0.3);
  const float org[3] = {0.1f, -0.2f, 0.3f};
  for (const int count : {16, 7}) {
    float dx[16];
    float dy[16];
    float dz[16];
    float t[16];
    for (int i = 0; i < count; ++i) {
      const double angle = 0.15 * i;  // sweeps from the box over empty space to the cylinder
      dx[i] = static_cast<float>(std::cos(angle));
      dy[i] = static_cast<float>(std::sin(angle));
      dz[i] = 0.0f;
    }
    scene.castPacket(org, dx, dy, dz, count, 100.0f, t);
    int hits = 0;
    for (int i = 0; i < count; ++i) {
      const double single = scene.castRay(o, Eigen::Vector3d(dx[i], dy[i], dz[i]), 0.0, 100.0);
      if (std::isinf(single)) {
        EXPECT_TRUE(std::isinf(t[i])) << i;
      } else {
        ++hits;
        EXPECT_NEAR(static_cast<double>(t[i]), single, 1e-6) << i;
      }
    }
    EXPECT_GT(hits, 0);
    EXPECT_LT(hits, count);
  }
}

// A fan of packets from near the origin over a scene of every primitive kind.
struct FanScene {
  World world = worldOf({box({10, 0, 0}, {2, 4, 6}), box({6, -5, 0}, {1, 3, 2}, 0.4),
                         cylinder(Eigen::Isometry3d(Eigen::Translation3d(4, 4, 0)), 1.0, 3.0)});
  FanScene() {
    world.shapes.push_back(sphereAt({7, 2.5, 1}, 0.7));
    world.shapes.push_back(groundAt(-1.5));
  }
  static constexpr float kOrigin[3] = {0.1f, -0.2f, 0.3f};
  // Packet p's ray i: yaw across the scene, pitch down onto the ground and up over the boxes.
  static void directions(int p, float dx[16], float dy[16], float dz[16]) {
    for (int i = 0; i < 16; ++i) {
      const double yaw = -0.9 + 0.003 * (16 * p + i);
      const double pitch = 0.07 * (i % 8) - 0.3;
      dx[i] = 1.0f;
      dy[i] = static_cast<float>(std::tan(yaw));
      dz[i] = static_cast<float>(std::tan(pitch));
    }
  }
  static constexpr int kPackets = 40;
};

// Every hit is the exact double-precision hit of ray_primitives, rounded to float once: the
// same bits whatever Embree computed in float on the way.
TEST(EmbreeScene, PacketHitsAreTheExactPrimitiveHits) {
  const FanScene fan;
  const EmbreeScene scene(fan.world);
  int hits = 0;
  for (int p = 0; p < FanScene::kPackets; ++p) {
    float dx[16], dy[16], dz[16], t[16];
    FanScene::directions(p, dx, dy, dz);
    scene.castPacket(FanScene::kOrigin, dx, dy, dz, 16, 15.0f, t);
    for (int i = 0; i < 16; ++i) {
      const Eigen::Vector3d o(FanScene::kOrigin[0], FanScene::kOrigin[1], FanScene::kOrigin[2]);
      const Eigen::Vector3d d(dx[i], dy[i], dz[i]);
      double nearest = kInf;
      for (const Shape& s : fan.world.shapes) {
        const double each = EmbreeScene(worldOf({s})).castRay(o, d, 0.0, 15.0);
        nearest = std::min(nearest, each);
      }
      const float expected = std::isinf(nearest) ? std::numeric_limits<float>::infinity()
                                                 : static_cast<float>(nearest);
      EXPECT_EQ(t[i], expected) << p << " " << i;
      hits += std::isinf(nearest) ? 0 : 1;
    }
  }
  EXPECT_GT(hits, 100);
  EXPECT_LT(hits, 16 * FanScene::kPackets);
}

// The ISAs of Embree's kernels this CPU can run.
std::vector<std::string> supportedEmbreeIsas() {
  std::vector<std::string> isas = {"sse2"};
  if (__builtin_cpu_supports("sse4.2")) isas.push_back("sse4.2");
  if (__builtin_cpu_supports("avx")) isas.push_back("avx");
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) isas.push_back("avx2");
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq"))
    isas.push_back("avx512");
  return isas;
}

// Embree's kernels differ by ISA (scripts/host_emulation.sh shows its own float hits do); the
// scene's hits must not.
TEST(EmbreeScene, HitsAreTheSameUnderEveryEmbreeIsa) {
  const FanScene fan;
  std::vector<float> reference;
  for (const std::string& isa : supportedEmbreeIsas()) {
    ::setenv(EmbreeScene::kIsaVariable, isa.c_str(), 1);
    const EmbreeScene scene(fan.world);
    ::unsetenv(EmbreeScene::kIsaVariable);
    std::vector<float> all;
    for (int p = 0; p < FanScene::kPackets; ++p) {
      float dx[16], dy[16], dz[16], t[16];
      FanScene::directions(p, dx, dy, dz);
      scene.castPacket(FanScene::kOrigin, dx, dy, dz, 16, 15.0f, t);
      all.insert(all.end(), t, t + 16);
    }
    if (reference.empty()) reference = all;
    EXPECT_EQ(all, reference) << "isa=" << isa;
  }
}

TEST(EmbreeScene, DeviceConfigTakesAForcedIsaAndRefusesAnUnknownOne) {
  ::setenv(EmbreeScene::kIsaVariable, "avx2", 1);
  EXPECT_EQ(EmbreeScene::deviceConfig(), "threads=1,verbose=0,isa=avx2");
  ::setenv(EmbreeScene::kIsaVariable, "avx3", 1);
  EXPECT_THROW(EmbreeScene::deviceConfig(), std::runtime_error);
  ::unsetenv(EmbreeScene::kIsaVariable);
  EXPECT_EQ(EmbreeScene::deviceConfig(), "threads=1,verbose=0");
}

TEST(EmbreeScene, RejectsBadShapes) {
  auto field = [](const Shape& s) -> std::string {
    try {
      EmbreeScene scene(worldOf({s}));
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "test.world");
      return e.field();
    }
    return "<no error>";
  };
  EXPECT_EQ(field(box({0, 0, 0}, {1, 0, 1})), "m::l::c.box_size.y");
  EXPECT_EQ(field(box({0, 0, 0}, {1, 1, std::nan("")})), "m::l::c.box_size.z");
  EXPECT_EQ(field(cylinder(Eigen::Isometry3d::Identity(), -1.0, 1.0)), "m::l::cyl.radius");
  EXPECT_EQ(field(cylinder(Eigen::Isometry3d::Identity(), 1.0, 0.0)), "m::l::cyl.length");
  Shape moved = box({0, 0, 0}, {1, 1, 1});
  moved.pose.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field(moved), "m::l::c.pose");
  Shape plane;
  plane.model = "g";
  plane.link = "l";
  plane.collision = "c";
  plane.type = ShapeType::plane;
  plane.plane_normal = Eigen::Vector3d::Zero();
  EXPECT_EQ(field(plane), "g::l::c.plane_normal");
}

TEST(EmbreeScene, MoveKeepsTheScene) {
  EmbreeScene a(worldOf({cylinder(Eigen::Isometry3d(Eigen::Translation3d(5, 0, 0)), 1.0, 2.0)}));
  EmbreeScene b = std::move(a);
  EXPECT_NEAR(b.castRay(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), 4.0, kTol);
  EmbreeScene c(World{});
  c = std::move(b);
  EXPECT_NEAR(c.castRay(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), 4.0, kTol);
}

}  // namespace
}  // namespace peacock::env
