#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <vector>

#include "env/world.hpp"

// Embree's opaque handles, declared here so users of the scene need not include rtcore.h.
struct RTCDeviceTy;
struct RTCSceneTy;

namespace peacock::env {

/// Analytic cylinder in the world frame (used by the Embree user-geometry callbacks).
struct SceneCylinder {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // cylinder frame in world frame
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double half_length = 0.0;  // along the cylinder's local z
};

/// An immutable Embree 3 ray-casting scene of a World's collision shapes.
///
/// - Boxes are 12 triangles each (exact).
/// - Cylinders are Embree user geometry with an analytic ray/cylinder test (side and caps), so
///   there is no chord error.
/// - Spheres are RTC_GEOMETRY_TYPE_SPHERE_POINT (Embree's analytic sphere).
/// - Planes are infinite in SDF; they become a square quad of side max(plane_size, 1000 m)
///   centred on the plane's origin, which covers any 15 m sensor anywhere near a 90 m world
///   while keeping float vertex coordinates small enough for sub-0.1 mm hit precision.
///
/// The device runs single-threaded ("threads=1"); building and casting are deterministic.
/// Casting is const and uses no mutable state, but one scene is meant for one thread.
class EmbreeScene {
 public:
  /// Side of the quad that stands in for an infinite plane when plane_size is smaller.
  static constexpr double kMinPlaneExtent = 1000.0;
  /// Rays per packet of castPacket().
  static constexpr int kPacketSize = 16;

  /// Builds the scene. Throws InputError (file = world.source_file, field names the shape) for
  /// non-finite or non-positive shape sizes, std::runtime_error if Embree fails.
  explicit EmbreeScene(const World& world);
  ~EmbreeScene();
  EmbreeScene(EmbreeScene&& other) noexcept;
  EmbreeScene& operator=(EmbreeScene&& other) noexcept;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// Smallest t in [t_near, t_far] with origin + t * direction on a surface, in units of
  /// |direction|; +infinity when there is none. direction need not be normalised.
  double castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                 double t_near = 0.0, double t_far = std::numeric_limits<double>::infinity()) const;

  /// Casts up to kPacketSize rays sharing one origin (coherent, as from a camera) with
  /// rtcIntersect16. dir_x/y/z hold `count` directions; t_out receives the hit parameter in
  /// units of |direction| or +infinity. Rays are cast over [0, t_far]. A packet that cannot
  /// reach any cylinder within t_far goes to a copy of the scene without them (same hits).
  void castPacket(const float origin[3], const float* dir_x, const float* dir_y, const float* dir_z,
                  int count, float t_far, float* t_out) const;

  std::size_t triangleCount() const { return triangle_count_; }
  std::size_t cylinderCount() const { return cylinders_.size(); }
  std::size_t sphereCount() const { return sphere_count_; }

 private:
  void release() noexcept;

  // The scene castPacket() casts a packet into: scene_without_cylinders_ when no ray of it can
  // reach a cylinder within t_far, else scene_.
  RTCSceneTy* sceneFor(const float origin[3], const float* dir_x, const float* dir_y,
                       const float* dir_z, int count, float t_far) const;

  RTCDeviceTy* device_ = nullptr;
  RTCSceneTy* scene_ = nullptr;
  RTCSceneTy* scene_without_cylinders_ = nullptr;  // null without cylinders
  std::vector<SceneCylinder> cylinders_;  // user data of the cylinder geometry; never resized
  // A sphere holding every cylinder.
  Eigen::Vector3d cylinders_centre_ = Eigen::Vector3d::Zero();
  double cylinders_radius_ = 0.0;
  std::size_t triangle_count_ = 0;
  std::size_t sphere_count_ = 0;
};

}  // namespace peacock::env
