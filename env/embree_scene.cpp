#include "env/embree_scene.hpp"

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "env/input_error.hpp"

namespace peacock::env {
namespace {

std::string shapeName(const Shape& s) { return s.model + "::" + s.link + "::" + s.collision; }

void requirePositive(const World& world, const Shape& s, double value, const char* what) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError(world.source_file, 0, shapeName(s) + "." + what,
                     "expected a finite number > 0, got " + std::to_string(value));
  }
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

// Triangle mesh vertices and indices accumulated for boxes and plane quads.
struct Mesh {
  std::vector<float> vertices;        // xyz per vertex
  std::vector<unsigned int> indices;  // 3 per triangle

  unsigned int addVertex(const Eigen::Vector3d& v) {
    const auto index = static_cast<unsigned int>(vertices.size() / 3);
    vertices.push_back(static_cast<float>(v.x()));
    vertices.push_back(static_cast<float>(v.y()));
    vertices.push_back(static_cast<float>(v.z()));
    return index;
  }
  void addTriangle(unsigned int a, unsigned int b, unsigned int c) {
    indices.insert(indices.end(), {a, b, c});
  }
  std::size_t triangleCount() const { return indices.size() / 3; }
};

void addBox(Mesh& mesh, const Shape& s) {
  const Eigen::Vector3d half = 0.5 * s.box_size;
  std::array<unsigned int, 8> v{};
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                (i & 4) ? half.z() : -half.z());
    v[static_cast<std::size_t>(i)] = mesh.addVertex(s.pose * local);
  }
  // Two triangles per face; corner index bits are (x, y, z).
  constexpr std::array<std::array<unsigned int, 4>, 6> faces{{
      {0, 2, 6, 4},  // -x
      {1, 5, 7, 3},  // +x
      {0, 4, 5, 1},  // -y
      {2, 3, 7, 6},  // +y
      {0, 1, 3, 2},  // -z
      {4, 6, 7, 5},  // +z
  }};
  for (const auto& f : faces) {
    mesh.addTriangle(v[f[0]], v[f[1]], v[f[2]]);
    mesh.addTriangle(v[f[0]], v[f[2]], v[f[3]]);
  }
}

void addPlane(Mesh& mesh, const Shape& s) {
  const double sx = std::max(s.plane_size.x(), EmbreeScene::kMinPlaneExtent);
  const double sy = std::max(s.plane_size.y(), EmbreeScene::kMinPlaneExtent);
  const Eigen::Quaterniond tilt =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), s.plane_normal.normalized());
  std::array<unsigned int, 4> v{};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d local((i == 1 || i == 2) ? 0.5 * sx : -0.5 * sx,
                                (i >= 2) ? 0.5 * sy : -0.5 * sy, 0.0);
    v[static_cast<std::size_t>(i)] = mesh.addVertex(s.pose * (tilt * local));
  }
  mesh.addTriangle(v[0], v[1], v[2]);
  mesh.addTriangle(v[0], v[2], v[3]);
}

// Nearest t in (t_near, t_far) where the ray meets the cylinder (side or caps), or NaN.
double intersectCylinder(const SceneCylinder& c, const Eigen::Vector3d& org,
                         const Eigen::Vector3d& dir, double t_near, double t_far) {
  // Bounding-sphere rejection first: a lone cylinder's BVH is a single leaf, so Embree calls
  // this for every ray in the scene, and nearly all of them miss.
  const Eigen::Vector3d to_centre = c.centre - org;
  const double dd = dir.squaredNorm();
  const double along = to_centre.dot(dir);
  const double bound_sq = c.radius * c.radius + c.half_length * c.half_length;
  if (to_centre.squaredNorm() - along * along / dd > bound_sq * (1.0 + 1e-9)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const Eigen::Vector3d o = c.rotation.transpose() * (org - c.centre);
  const Eigen::Vector3d d = c.rotation.transpose() * dir;
  double best = std::numeric_limits<double>::quiet_NaN();
  auto consider = [&](double t) {
    if (t >= t_near && t <= t_far && !(t >= best)) best = t;
  };
  // Side: (o + t d)_xy on the circle, |z| within the half length.
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 0.0) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double cc = o.x() * o.x() + o.y() * o.y() - c.radius * c.radius;
    const double disc = b * b - a * cc;
    if (disc >= 0.0) {
      const double root = std::sqrt(disc);
      // Numerically stable pair of roots.
      const double q = -(b + std::copysign(root, b));
      for (const double t : {q / a, q != 0.0 ? cc / q : -b / a}) {
        if (std::abs(o.z() + t * d.z()) <= c.half_length) consider(t);
      }
    }
  }
  // Caps at z = +-half_length.
  if (d.z() != 0.0) {
    for (const double zc : {-c.half_length, c.half_length}) {
      const double t = (zc - o.z()) / d.z();
      const double x = o.x() + t * d.x();
      const double y = o.y() + t * d.y();
      if (x * x + y * y <= c.radius * c.radius) consider(t);
    }
  }
  return best;
}

void cylinderBounds(const RTCBoundsFunctionArguments* args) {
  const auto* cylinders = static_cast<const SceneCylinder*>(args->geometryUserPtr);
  const SceneCylinder& c = cylinders[args->primID];
  // Extent of a posed cylinder along world axis i: |R_i2| h + r sqrt(1 - R_i2^2).
  Eigen::Vector3d extent;
  for (int i = 0; i < 3; ++i) {
    const double axial = std::abs(c.rotation(i, 2));
    extent[i] = axial * c.half_length + c.radius * std::sqrt(std::max(0.0, 1.0 - axial * axial));
  }
  extent.array() += 1e-4;  // float rounding margin
  const Eigen::Vector3d lo = c.centre - extent;
  const Eigen::Vector3d hi = c.centre + extent;
  RTCBounds* b = args->bounds_o;
  b->lower_x = static_cast<float>(lo.x());
  b->lower_y = static_cast<float>(lo.y());
  b->lower_z = static_cast<float>(lo.z());
  b->upper_x = static_cast<float>(hi.x());
  b->upper_y = static_cast<float>(hi.y());
  b->upper_z = static_cast<float>(hi.z());
}

void cylinderIntersect(const RTCIntersectFunctionNArguments* args) {
  const auto* cylinders = static_cast<const SceneCylinder*>(args->geometryUserPtr);
  const SceneCylinder& c = cylinders[args->primID];
  const unsigned int n = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, n);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, n);
  for (unsigned int i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const Eigen::Vector3d org(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i),
                              RTCRayN_org_z(ray, n, i));
    const Eigen::Vector3d dir(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i),
                              RTCRayN_dir_z(ray, n, i));
    const double t =
        intersectCylinder(c, org, dir, RTCRayN_tnear(ray, n, i), RTCRayN_tfar(ray, n, i));
    if (std::isnan(t)) continue;
    RTCRayN_tfar(ray, n, i) = static_cast<float>(t);
    RTCHitN_Ng_x(hit, n, i) = 0.0f;  // normals are not used by the camera
    RTCHitN_Ng_y(hit, n, i) = 0.0f;
    RTCHitN_Ng_z(hit, n, i) = 0.0f;
    RTCHitN_u(hit, n, i) = 0.0f;
    RTCHitN_v(hit, n, i) = 0.0f;
    RTCHitN_primID(hit, n, i) = args->primID;
    RTCHitN_geomID(hit, n, i) = args->geomID;
    RTCHitN_instID(hit, n, i, 0) = args->context->instID[0];
  }
}

void cylinderOccluded(const RTCOccludedFunctionNArguments* args) {
  const auto* cylinders = static_cast<const SceneCylinder*>(args->geometryUserPtr);
  const SceneCylinder& c = cylinders[args->primID];
  const unsigned int n = args->N;
  for (unsigned int i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const Eigen::Vector3d org(RTCRayN_org_x(args->ray, n, i), RTCRayN_org_y(args->ray, n, i),
                              RTCRayN_org_z(args->ray, n, i));
    const Eigen::Vector3d dir(RTCRayN_dir_x(args->ray, n, i), RTCRayN_dir_y(args->ray, n, i),
                              RTCRayN_dir_z(args->ray, n, i));
    const double t = intersectCylinder(c, org, dir, RTCRayN_tnear(args->ray, n, i),
                                       RTCRayN_tfar(args->ray, n, i));
    if (!std::isnan(t)) RTCRayN_tfar(args->ray, n, i) = -std::numeric_limits<float>::infinity();
  }
}

// Radius of the sphere about the cylinder's centre that holds it.
double boundingRadius(const SceneCylinder& c) {
  return std::sqrt(c.radius * c.radius + c.half_length * c.half_length);
}

// A committed scene of the mesh, the spheres (x, y, z, r each) and the cylinders (user
// geometry whose user data is the vector's buffer, which must outlive the scene).
RTCScene newScene(RTCDevice device, const Mesh& mesh, const std::vector<float>& spheres,
                  const std::vector<SceneCylinder>& cylinders) {
  RTCScene scene = rtcNewScene(device);
  checkDevice(device, "rtcNewScene");
  try {
    // Robust traversal: no rays slip through shared triangle edges (box corners, wall joints).
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);

    if (!mesh.indices.empty()) {
      RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                            RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                            mesh.vertices.size() / 3));
      auto* idx = static_cast<unsigned int*>(
          rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                  3 * sizeof(unsigned int), mesh.triangleCount()));
      checkDevice(device, "triangle buffers");
      std::copy(mesh.vertices.begin(), mesh.vertices.end(), v);
      std::copy(mesh.indices.begin(), mesh.indices.end(), idx);
      rtcCommitGeometry(geom);
      rtcAttachGeometry(scene, geom);
      rtcReleaseGeometry(geom);
    }
    if (!spheres.empty()) {
      RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      auto* p = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                            RTC_FORMAT_FLOAT4, 4 * sizeof(float),
                                                            spheres.size() / 4));
      checkDevice(device, "sphere buffer");
      std::copy(spheres.begin(), spheres.end(), p);
      rtcCommitGeometry(geom);
      rtcAttachGeometry(scene, geom);
      rtcReleaseGeometry(geom);
    }
    if (!cylinders.empty()) {
      RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned int>(cylinders.size()));
      // The vector's buffer survives moves of the scene, so its address is a stable user ptr.
      auto* data = const_cast<SceneCylinder*>(cylinders.data());
      rtcSetGeometryUserData(geom, data);
      rtcSetGeometryBoundsFunction(geom, cylinderBounds, data);
      rtcSetGeometryIntersectFunction(geom, cylinderIntersect);
      rtcSetGeometryOccludedFunction(geom, cylinderOccluded);
      rtcCommitGeometry(geom);
      rtcAttachGeometry(scene, geom);
      rtcReleaseGeometry(geom);
    }
    rtcCommitScene(scene);
    checkDevice(device, "rtcCommitScene");
  } catch (...) {
    rtcReleaseScene(scene);
    throw;
  }
  return scene;
}

}  // namespace

EmbreeScene::EmbreeScene(const World& world) {
  Mesh mesh;
  std::vector<float> spheres;  // x, y, z, r per sphere
  for (const Shape& s : world.shapes) {
    requireFinitePose(world, s);
    switch (s.type) {
      case ShapeType::box:
        requirePositive(world, s, s.box_size.x(), "box_size.x");
        requirePositive(world, s, s.box_size.y(), "box_size.y");
        requirePositive(world, s, s.box_size.z(), "box_size.z");
        addBox(mesh, s);
        break;
      case ShapeType::cylinder: {
        requirePositive(world, s, s.radius, "radius");
        requirePositive(world, s, s.length, "length");
        SceneCylinder c;
        c.rotation = s.pose.linear();
        c.centre = s.pose.translation();
        c.radius = s.radius;
        c.half_length = 0.5 * s.length;
        cylinders_.push_back(c);
        break;
      }
      case ShapeType::sphere: {
        requirePositive(world, s, s.radius, "radius");
        const Eigen::Vector3d c = s.pose.translation();
        spheres.insert(spheres.end(), {static_cast<float>(c.x()), static_cast<float>(c.y()),
                                       static_cast<float>(c.z()), static_cast<float>(s.radius)});
        break;
      }
      case ShapeType::plane:
        if (!s.plane_normal.allFinite() || s.plane_normal.norm() == 0.0) {
          throw InputError(world.source_file, 0, shapeName(s) + ".plane_normal",
                           "expected a finite non-zero normal");
        }
        addPlane(mesh, s);
        break;
    }
  }
  triangle_count_ = mesh.triangleCount();
  sphere_count_ = spheres.size() / 4;

  // One worker thread: builds and traversal stay on the caller's core and are reproducible.
  device_ = rtcNewDevice("threads=1,verbose=0");
  if (device_ == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
  try {
    scene_ = newScene(device_, mesh, spheres, cylinders_);
    if (!cylinders_.empty()) {
      // The same triangles and spheres without the cylinders, for packets that cannot reach
      // any: Embree calls a lone user primitive's callback for every ray (its BVH is one leaf).
      scene_without_cylinders_ = newScene(device_, mesh, spheres, {});
      Eigen::Vector3d lo = cylinders_.front().centre;
      Eigen::Vector3d hi = lo;
      for (const SceneCylinder& c : cylinders_) {
        lo = lo.cwiseMin(c.centre);
        hi = hi.cwiseMax(c.centre);
      }
      cylinders_centre_ = 0.5 * (lo + hi);
      for (const SceneCylinder& c : cylinders_) {
        cylinders_radius_ =
            std::max(cylinders_radius_, (c.centre - cylinders_centre_).norm() + boundingRadius(c));
      }
    }
  } catch (...) {
    release();
    throw;
  }
}

EmbreeScene::~EmbreeScene() { release(); }

void EmbreeScene::release() noexcept {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
  if (scene_without_cylinders_ != nullptr) rtcReleaseScene(scene_without_cylinders_);
  if (device_ != nullptr) rtcReleaseDevice(device_);
  scene_ = nullptr;
  scene_without_cylinders_ = nullptr;
  device_ = nullptr;
}

EmbreeScene::EmbreeScene(EmbreeScene&& other) noexcept
    : device_(std::exchange(other.device_, nullptr)),
      scene_(std::exchange(other.scene_, nullptr)),
      scene_without_cylinders_(std::exchange(other.scene_without_cylinders_, nullptr)),
      cylinders_(std::move(other.cylinders_)),
      cylinders_centre_(other.cylinders_centre_),
      cylinders_radius_(other.cylinders_radius_),
      triangle_count_(other.triangle_count_),
      sphere_count_(other.sphere_count_) {}

EmbreeScene& EmbreeScene::operator=(EmbreeScene&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, nullptr);
    scene_ = std::exchange(other.scene_, nullptr);
    scene_without_cylinders_ = std::exchange(other.scene_without_cylinders_, nullptr);
    cylinders_ = std::move(other.cylinders_);
    cylinders_centre_ = other.cylinders_centre_;
    cylinders_radius_ = other.cylinders_radius_;
    triangle_count_ = other.triangle_count_;
    sphere_count_ = other.sphere_count_;
  }
  return *this;
}

double EmbreeScene::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double t_near, double t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin.x());
  rh.ray.org_y = static_cast<float>(origin.y());
  rh.ray.org_z = static_cast<float>(origin.z());
  rh.ray.dir_x = static_cast<float>(direction.x());
  rh.ray.dir_y = static_cast<float>(direction.y());
  rh.ray.dir_z = static_cast<float>(direction.z());
  rh.ray.tnear = static_cast<float>(t_near);
  rh.ray.tfar =
      std::isinf(t_far) ? std::numeric_limits<float>::infinity() : static_cast<float>(t_far);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.time = 0.0f;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::numeric_limits<double>::infinity();
  return static_cast<double>(rh.ray.tfar);
}

void EmbreeScene::castPacket(const float origin[3], const float* dir_x, const float* dir_y,
                             const float* dir_z, int count, float t_far, float* t_out) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[kPacketSize];
  for (int i = 0; i < kPacketSize; ++i) {
    const bool active = i < count;
    valid[i] = active ? -1 : 0;
    rh.ray.org_x[i] = origin[0];
    rh.ray.org_y[i] = origin[1];
    rh.ray.org_z[i] = origin[2];
    rh.ray.dir_x[i] = active ? dir_x[i] : 1.0f;
    rh.ray.dir_y[i] = active ? dir_y[i] : 0.0f;
    rh.ray.dir_z[i] = active ? dir_z[i] : 0.0f;
    rh.ray.tnear[i] = 0.0f;
    rh.ray.tfar[i] = t_far;
    rh.ray.time[i] = 0.0f;
    rh.ray.mask[i] = 0xFFFFFFFFu;
    rh.ray.id[i] = static_cast<unsigned int>(i);
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, sceneFor(origin, dir_x, dir_y, dir_z, count, t_far), &context, &rh);
  for (int i = 0; i < count; ++i) {
    t_out[i] = rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID ? std::numeric_limits<float>::infinity()
                                                           : rh.ray.tfar[i];
  }
}

RTCSceneTy* EmbreeScene::sceneFor(const float origin[3], const float* dir_x, const float* dir_y,
                                  const float* dir_z, int count, float t_far) const {
  if (scene_without_cylinders_ == nullptr) return scene_;
  // A hit at t <= t_far lies within t_far |d| of the origin and within its cylinder's bounding
  // sphere, which lies inside the cylinders' common one: beyond both, no ray of the packet can
  // hit a cylinder, and the scene without them gives the same hits (the triangle and sphere
  // BVHs are built alike in both). The margin covers float rounding many times over.
  double max_dir_sq = 0.0;
  for (int i = 0; i < count; ++i) {
    const double dx = dir_x[i];
    const double dy = dir_y[i];
    const double dz = dir_z[i];
    max_dir_sq = std::max(max_dir_sq, dx * dx + dy * dy + dz * dz);
  }
  const Eigen::Vector3d o(origin[0], origin[1], origin[2]);
  const double distance = (cylinders_centre_ - o).norm();
  const double reach = double{t_far} * std::sqrt(max_dir_sq);
  const double margin = 1e-3 + 1e-6 * (distance + reach);
  return distance > cylinders_radius_ + reach + margin ? scene_without_cylinders_ : scene_;
}

}  // namespace peacock::env
