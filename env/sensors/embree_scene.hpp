#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "env/sensors/ray_primitives.hpp"
#include "env/world/world.hpp"

// Embree's opaque handles, declared here so users of the scene need not include rtcore.h.
struct RTCDeviceTy;
struct RTCSceneTy;

namespace peacock::env {

/// One primitive of the scene, tested exactly (env/sensors/ray_primitives.hpp).
using ScenePrimitive = std::variant<RayBox, RayCylinder, RaySphere, RayRectangle, RayTriangle>;

/// An immutable ray-casting scene of a World's collision shapes: Embree 3 traverses, and every
/// hit distance comes from the exact double-precision tests of env/sensors/ray_primitives.hpp.
///
/// Embree picks its kernels by the CPU (SSE2 to AVX-512) and its float intersectors use the
/// CPU's reciprocal estimates, so its own hits differ from host to host in their last bits,
/// and near edges even in hit or miss. Here every shape is Embree user geometry whose bounds
/// are the exact shape's, rounded outward and padded, and whose callback runs the exact test.
/// Embree only decides which primitives a ray is tested against; that set always holds every
/// primitive the exact test hits first, so the nearest exact hit, and with it every result,
/// is the same on every x86-64 host whatever kernels Embree chose (docs/determinism.md
/// "Determinism").
///
/// - Boxes are analytic oriented boxes (slab test); cylinders analytic (side and caps);
///   spheres analytic; a mesh is one primitive per triangle, posed in the world frame
///   (double-precision Moller-Trumbore, both faces).
/// - Planes are infinite in SDF; they become a square of side max(plane_size, 1000 m) centred
///   on the plane's origin, which covers any 15 m sensor anywhere near a 90 m world.
///
/// The device runs single-threaded ("threads=1"). Casting is const and uses no mutable state,
/// but one scene is meant for one thread.
class EmbreeScene {
 public:
  /// Side of the square that stands in for an infinite plane when plane_size is smaller.
  static constexpr double kMinPlaneExtent = 1000.0;
  /// Rays per packet of castPacket().
  static constexpr int kPacketSize = 16;
  /// Environment variable that forces Embree's kernels (its `isa=` config: sse2, sse4.2, avx,
  /// avx2 or avx512), so a test can emulate another host's Embree on this one.
  static constexpr const char* kIsaVariable = "PEACOCK_EMBREE_ISA";

  /// Builds the scene. Throws InputError (file = world.source_file, field names the shape) for
  /// non-finite or non-positive shape sizes, std::runtime_error if Embree fails or
  /// PEACOCK_EMBREE_ISA names no ISA.
  explicit EmbreeScene(const World& world);
  ~EmbreeScene();
  EmbreeScene(EmbreeScene&& other) noexcept;
  EmbreeScene& operator=(EmbreeScene&& other) noexcept;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// Smallest t in [t_near, t_far] with origin + t * direction on a surface, in units of
  /// |direction|; +infinity when there is none. direction need not be normalised. The ray is
  /// rounded to float as Embree's rays are, then tested exactly.
  double castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                 double t_near = 0.0, double t_far = std::numeric_limits<double>::infinity()) const;

  /// Casts up to kPacketSize rays sharing one origin (coherent, as from a camera) with
  /// rtcIntersect16. dir_x/y/z hold `count` directions; t_out receives the hit parameter in
  /// units of |direction| (the exact double hit rounded to float) or +infinity. Rays are cast
  /// over [0, t_far].
  void castPacket(const float origin[3], const float* dir_x, const float* dir_y, const float* dir_z,
                  int count, float t_far, float* t_out) const;

  std::size_t primitiveCount() const { return primitives_.size(); }

  /// Embree's device configuration: "threads=1,verbose=0" (verbose=1 when
  /// PEACOCK_EMBREE_VERBOSE=1), plus "isa=..." when PEACOCK_EMBREE_ISA is set. Throws
  /// std::runtime_error for an unknown ISA name.
  static std::string deviceConfig();

 private:
  void release() noexcept;

  RTCDeviceTy* device_ = nullptr;
  RTCSceneTy* scene_ = nullptr;
  // User data of the geometry; never resized, so its buffer is a stable pointer across moves.
  std::vector<ScenePrimitive> primitives_;
};

}  // namespace peacock::env
