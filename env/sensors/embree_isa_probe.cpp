#include "env/sensors/embree_isa_probe.hpp"

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <array>
#include <stdexcept>
#include <vector>

#include "env/core/probe_hash.hpp"
#include "env/sensors/embree_packet.hpp"
#include "env/sensors/embree_scene.hpp"

namespace peacock::env {
namespace {

constexpr int kPackets = 2048;  // of 16 rays
constexpr int kPacket = EmbreeScene::kPacketSize;

// Ray k of the fixed set: from near the origin into the scene, every direction.
void rayPacket(ProbeRandom& rng, float origin[3], std::array<float, kPacket>& dx,
               std::array<float, kPacket>& dy, std::array<float, kPacket>& dz) {
  for (int a = 0; a < 3; ++a) origin[a] = static_cast<float>(rng.uniform(-1.0, 1.0));
  const Eigen::Vector3d axis =
      Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
  for (int i = 0; i < kPacket; ++i) {
    const Eigen::Vector3d d =
        (axis + 0.2 * Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)))
            .normalized();
    dx[static_cast<std::size_t>(i)] = static_cast<float>(d.x());
    dy[static_cast<std::size_t>(i)] = static_cast<float>(d.y());
    dz[static_cast<std::size_t>(i)] = static_cast<float>(d.z());
  }
}

}  // namespace

std::uint64_t embreeNativeHitHash() {
  RTCDevice device = rtcNewDevice(EmbreeScene::deviceConfig().c_str());
  if (device == nullptr) throw std::runtime_error("Embree probe: rtcNewDevice failed");
  RTCScene scene = rtcNewScene(device);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  constexpr unsigned int kTriangles = 4000;
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * kTriangles));
  auto* index = static_cast<unsigned int*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned int), kTriangles));
  ProbeRandom rng(0x9E3779B97F4A7C15ull);
  for (unsigned int t = 0; t < kTriangles; ++t) {
    const Eigen::Vector3d centre(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20));
    for (unsigned int k = 0; k < 3; ++k) {
      for (int a = 0; a < 3; ++a)
        v[9 * t + 3 * k + a] = static_cast<float>(centre[a] + rng.uniform(-1.5, 1.5));
      index[3 * t + k] = 3 * t + k;
    }
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);

  ProbeHash hash;
  std::array<float, kPacket> dx{}, dy{}, dz{};
  float origin[3];
  for (int p = 0; p < kPackets; ++p) {
    rayPacket(rng, origin, dx, dy, dz);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    EmbreePacket packet(origin, dx.data(), dy.data(), dz.data(), kPacket, 100.0f);
    rtcIntersect16(packet.valid, scene, &context, &packet.rays);
    for (int i = 0; i < kPacket; ++i) {
      hash.add(packet.hit(i) ? packet.rays.ray.tfar[i] : -1.0f);
      hash.add(packet.hit(i) ? packet.rays.hit.u[i] : -1.0f);
    }
  }
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  return hash.value();
}

std::uint64_t exactSceneHitHash() {
  ProbeRandom rng(0x9E3779B97F4A7C15ull);
  World world;
  world.source_file = "embree_isa_probe";
  for (int k = 0; k < 400; ++k) {
    Shape s;
    s.model = "probe";
    s.link = "l";
    s.collision = std::to_string(k);
    s.pose =
        Eigen::Translation3d(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20)) *
        Eigen::AngleAxisd(rng.uniform(0, 3),
                          Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), 1).normalized());
    s.type = static_cast<ShapeType>(k % 3);  // box, cylinder, sphere
    s.box_size = Eigen::Vector3d(rng.uniform(0.2, 3), rng.uniform(0.2, 3), rng.uniform(0.2, 3));
    s.radius = rng.uniform(0.1, 1.5);
    s.length = rng.uniform(0.2, 3);
    world.shapes.push_back(s);
  }
  Shape ground;
  ground.model = "probe";
  ground.link = "ground";
  ground.collision = "plane";
  ground.type = ShapeType::plane;
  ground.pose = Eigen::Translation3d(0, 0, -21) * Eigen::Isometry3d::Identity();
  world.shapes.push_back(ground);
  const EmbreeScene scene(world);

  ProbeHash hash;
  std::array<float, kPacket> dx{}, dy{}, dz{};
  std::array<float, kPacket> t{};
  float origin[3];
  for (int p = 0; p < kPackets; ++p) {
    rayPacket(rng, origin, dx, dy, dz);
    scene.castPacket(origin, dx.data(), dy.data(), dz.data(), kPacket, 100.0f, t.data());
    for (const float value : t) hash.add(value);
  }
  return hash.value();
}

}  // namespace peacock::env
