#include "env/sensors/embree_scene.hpp"

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

#include "env/core/input_error.hpp"
#include "env/sensors/embree_packet.hpp"

namespace peacock::env {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string shapeName(const Shape& s) { return s.model + "::" + s.link + "::" + s.collision; }

void requirePositive(const World& world, const Shape& s, double value, const char* what) {
  requirePositiveNumber(world.source_file, 0, shapeName(s) + "." + what, value);
}

void requireFinitePose(const World& world, const Shape& s) {
  if (!s.pose.matrix().allFinite()) {
    throw InputError(world.source_file, 0, shapeName(s) + ".pose", "expected a finite pose");
  }
}

void checkDevice(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string("Embree error ") +
                             std::to_string(static_cast<int>(error)) + " in " + what);
  }
}

// Largest float <= x and smallest float >= x: bounds and ray intervals rounded outward.
float floatBelow(double x) {
  const auto f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity())
                                    : f;
}
float floatAbove(double x) {
  const auto f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

ScenePrimitive primitiveOf(const World& world, const Shape& s) {
  switch (s.type) {
    case ShapeType::mesh:
      break;  // appendPrimitives
    case ShapeType::box:
      requirePositive(world, s, s.box_size.x(), "box_size.x");
      requirePositive(world, s, s.box_size.y(), "box_size.y");
      requirePositive(world, s, s.box_size.z(), "box_size.z");
      return RayBox{s.pose.linear(), s.pose.translation(), 0.5 * s.box_size};
    case ShapeType::cylinder:
      requirePositive(world, s, s.radius, "radius");
      requirePositive(world, s, s.length, "length");
      return RayCylinder{s.pose.linear(), s.pose.translation(), s.radius, 0.5 * s.length};
    case ShapeType::sphere:
      requirePositive(world, s, s.radius, "radius");
      return RaySphere{s.pose.translation(), s.radius};
    case ShapeType::plane: {
      if (!s.plane_normal.allFinite() || s.plane_normal.norm() == 0.0) {
        throw InputError(world.source_file, 0, shapeName(s) + ".plane_normal",
                         "expected a finite non-zero normal");
      }
      const Eigen::Quaterniond tilt =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), s.plane_normal.normalized());
      const Eigen::Vector2d side(std::max(s.plane_size.x(), EmbreeScene::kMinPlaneExtent),
                                 std::max(s.plane_size.y(), EmbreeScene::kMinPlaneExtent));
      return RayRectangle{s.pose.linear() * tilt.toRotationMatrix(), s.pose.translation(),
                          0.5 * side};
    }
  }
  throw std::logic_error("unknown shape type");
}

// The primitives of one shape (one, or a mesh's triangles) appended to out.
void appendPrimitives(const World& world, const Shape& s, std::vector<ScenePrimitive>& out) {
  requireFinitePose(world, s);
  switch (s.type) {
    case ShapeType::mesh: {
      if (!s.mesh || s.mesh->triangles.empty()) {
        throw InputError(world.source_file, 0, shapeName(s) + ".mesh",
                         "expected a mesh with at least one triangle");
      }
      const std::vector<Eigen::Vector3d>& v = s.mesh->vertices;
      for (const Eigen::Vector3i& t : s.mesh->triangles) {
        out.push_back(makeRayTriangle(s.pose * v[static_cast<std::size_t>(t.x())],
                                      s.pose * v[static_cast<std::size_t>(t.y())],
                                      s.pose * v[static_cast<std::size_t>(t.z())]));
      }
      return;
    }
    default:
      out.push_back(primitiveOf(world, s));
      return;
  }
}

Eigen::Vector3d centreOf(const ScenePrimitive& p) {
  return std::visit([](const auto& shape) { return shape.centre; }, p);
}

Eigen::Vector3d halfExtentOf(const ScenePrimitive& p) {
  return std::visit([](const auto& shape) { return boundingHalfExtent(shape); }, p);
}

// Embree's intersect context, extended with each ray's nearest exact hit so far (by ray id).
// Embree passes the context it was given to every callback, so the callback can cast back.
struct ExactHitContext {
  RTCIntersectContext embree;
  double t_near = 0.0;
  double t_far = kInf;
  std::array<double, EmbreeScene::kPacketSize> best{};

  ExactHitContext(double near, double far, RTCIntersectContextFlags flags)
      : t_near(near), t_far(far) {
    rtcInitIntersectContext(&embree);
    embree.flags = flags;
    best.fill(kInf);
  }
};
static_assert(offsetof(ExactHitContext, embree) == 0);

void primitiveBounds(const RTCBoundsFunctionArguments* args) {
  const auto* primitives = static_cast<const ScenePrimitive*>(args->geometryUserPtr);
  const ScenePrimitive& p = primitives[args->primID];
  const Eigen::Vector3d centre = centreOf(p);
  const Eigen::Vector3d half = halfExtentOf(p);
  // Padded beyond the outward rounding, so Embree's float traversal can never cull a
  // primitive the exact test would hit (its robust box test is conservative too).
  const Eigen::Vector3d pad =
      Eigen::Vector3d::Constant(1e-4 + 1e-6 * (centre.norm() + half.norm()));
  const Eigen::Vector3d lo = centre - half - pad;
  const Eigen::Vector3d hi = centre + half + pad;
  RTCBounds* b = args->bounds_o;
  b->lower_x = floatBelow(lo.x());
  b->lower_y = floatBelow(lo.y());
  b->lower_z = floatBelow(lo.z());
  b->upper_x = floatAbove(hi.x());
  b->upper_y = floatAbove(hi.y());
  b->upper_z = floatAbove(hi.z());
}

void primitiveIntersect(const RTCIntersectFunctionNArguments* args) {
  const auto* primitives = static_cast<const ScenePrimitive*>(args->geometryUserPtr);
  const ScenePrimitive& p = primitives[args->primID];
  auto* context = reinterpret_cast<ExactHitContext*>(args->context);
  const unsigned int n = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, n);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, n);
  for (unsigned int i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned int id = RTCRayN_id(ray, n, i);
    if (id >= context->best.size()) continue;  // not one of ours (cannot happen)
    double& best = context->best[id];
    // Embree's rays are float; each coordinate widens exactly.
    const Eigen::Vector3d org(static_cast<double>(RTCRayN_org_x(ray, n, i)),
                              static_cast<double>(RTCRayN_org_y(ray, n, i)),
                              static_cast<double>(RTCRayN_org_z(ray, n, i)));
    const Eigen::Vector3d dir(static_cast<double>(RTCRayN_dir_x(ray, n, i)),
                              static_cast<double>(RTCRayN_dir_y(ray, n, i)),
                              static_cast<double>(RTCRayN_dir_z(ray, n, i)));
    const double t_far = std::min(best, context->t_far);
    const double t = std::visit(
        [&](const auto& shape) { return intersect(shape, org, dir, context->t_near, t_far); }, p);
    // The minimum over every primitive tested, whatever order Embree tests them in.
    if (std::isnan(t) || !(t < best)) continue;
    best = t;
    // Embree culls by its float tfar: rounded up, it keeps every primitive that could still
    // give a nearer exact hit.
    RTCRayN_tfar(ray, n, i) = floatAbove(t);
    RTCHitN_Ng_x(hit, n, i) = 0.0f;  // normals are not used by the sensors
    RTCHitN_Ng_y(hit, n, i) = 0.0f;
    RTCHitN_Ng_z(hit, n, i) = 0.0f;
    RTCHitN_u(hit, n, i) = 0.0f;
    RTCHitN_v(hit, n, i) = 0.0f;
    RTCHitN_primID(hit, n, i) = args->primID;
    RTCHitN_geomID(hit, n, i) = args->geomID;
    RTCHitN_instID(hit, n, i, 0) = args->context->instID[0];
  }
}

const std::array<const char*, 5> kEmbreeIsas = {"sse2", "sse4.2", "avx", "avx2", "avx512"};

}  // namespace

std::string EmbreeScene::deviceConfig() {
  // One worker thread: builds stay on the caller's core. PEACOCK_EMBREE_VERBOSE=1 prints
  // Embree's banner, whose Config ISA line shows what a forced ISA selected.
  const char* verbose = std::getenv("PEACOCK_EMBREE_VERBOSE");
  std::string config = std::string("threads=1,verbose=") +
                       (verbose != nullptr && std::string(verbose) == "1" ? "1" : "0");
  const char* isa = std::getenv(kIsaVariable);
  if (isa != nullptr && *isa != '\0') {
    if (std::find_if(kEmbreeIsas.begin(), kEmbreeIsas.end(), [&](const char* known) {
          return std::string(known) == isa;
        }) == kEmbreeIsas.end()) {
      throw std::runtime_error(std::string(kIsaVariable) + "=" + isa +
                               ": expected one of sse2, sse4.2, avx, avx2, avx512");
    }
    config += std::string(",isa=") + isa;
  }
  return config;
}

EmbreeScene::EmbreeScene(const World& world) {
  std::size_t count = 0;
  for (const Shape& s : world.shapes)
    count += s.type == ShapeType::mesh && s.mesh ? s.mesh->triangles.size() : 1;
  primitives_.reserve(count);
  for (const Shape& s : world.shapes) appendPrimitives(world, s, primitives_);

  device_ = rtcNewDevice(deviceConfig().c_str());
  if (device_ == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
  try {
    scene_ = rtcNewScene(device_);
    checkDevice(device_, "rtcNewScene");
    // Robust traversal: conservative node tests, which the exactness above relies on.
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    if (!primitives_.empty()) {
      RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned int>(primitives_.size()));
      auto* data = primitives_.data();
      rtcSetGeometryUserData(geom, data);
      rtcSetGeometryBoundsFunction(geom, primitiveBounds, data);
      rtcSetGeometryIntersectFunction(geom, primitiveIntersect);
      rtcCommitGeometry(geom);
      rtcAttachGeometry(scene_, geom);
      rtcReleaseGeometry(geom);
    }
    rtcCommitScene(scene_);
    checkDevice(device_, "rtcCommitScene");
  } catch (...) {
    release();
    throw;
  }
}

EmbreeScene::~EmbreeScene() { release(); }

void EmbreeScene::release() noexcept {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
  if (device_ != nullptr) rtcReleaseDevice(device_);
  scene_ = nullptr;
  device_ = nullptr;
}

EmbreeScene::EmbreeScene(EmbreeScene&& other) noexcept
    : device_(std::exchange(other.device_, nullptr)),
      scene_(std::exchange(other.scene_, nullptr)),
      primitives_(std::move(other.primitives_)) {}

EmbreeScene& EmbreeScene::operator=(EmbreeScene&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, nullptr);
    scene_ = std::exchange(other.scene_, nullptr);
    primitives_ = std::move(other.primitives_);
  }
  return *this;
}

double EmbreeScene::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double t_near, double t_far) const {
  ExactHitContext context(t_near, t_far, RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin.x());
  rh.ray.org_y = static_cast<float>(origin.y());
  rh.ray.org_z = static_cast<float>(origin.z());
  rh.ray.dir_x = static_cast<float>(direction.x());
  rh.ray.dir_y = static_cast<float>(direction.y());
  rh.ray.dir_z = static_cast<float>(direction.z());
  rh.ray.tnear = std::max(0.0f, floatBelow(t_near));
  rh.ray.tfar = std::isinf(t_far) ? std::numeric_limits<float>::infinity() : floatAbove(t_far);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.time = 0.0f;
  rh.ray.id = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context.embree, &rh);
  return context.best[0];
}

void EmbreeScene::castPacket(const float origin[3], const float* dir_x, const float* dir_y,
                             const float* dir_z, int count, float t_far, float* t_out) const {
  ExactHitContext context(0.0, static_cast<double>(t_far), RTC_INTERSECT_CONTEXT_FLAG_COHERENT);
  EmbreePacket packet(origin, dir_x, dir_y, dir_z, count, t_far);
  rtcIntersect16(packet.valid, scene_, &context.embree, &packet.rays);
  for (int i = 0; i < count; ++i) {
    const double t = context.best[static_cast<std::size_t>(i)];
    t_out[i] = std::isinf(t) ? std::numeric_limits<float>::infinity() : static_cast<float>(t);
  }
}

}  // namespace peacock::env
