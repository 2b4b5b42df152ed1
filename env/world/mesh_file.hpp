#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "env/world/triangle_mesh.hpp"

namespace peacock::env {

/// A mesh file that cannot be used; what() says why (the world loader adds the SDF file, line
/// and field and turns it into an InputError).
class MeshFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a `<mesh>` is read: the SDF's `<scale>` and `<submesh>`.
struct MeshOptions {
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // each component finite and > 0
  std::string submesh;          // the file's mesh of this name only; empty: every mesh
  bool center_submesh = false;  // move that submesh's bounds centre to the origin (Gazebo's)
};

/// Caps that bound what a mesh may cost before it is allocated (docs/bad_input.md "Bad input").
inline constexpr std::uintmax_t kMaxMeshFileBytes = 256u << 20;  // 256 MiB per file
// About 1 kB of peak memory per triangle (assimp's scene, the cleaning, Embree, FCL's BVH and
// the containment grid): 1,000,000 triangles took 975 MB and 7.5 s to start, 2,000,000 (the
// former per-mesh cap) 2.0 GB (issue 27's audit, docs/bad_input.md).
inline constexpr std::size_t kMaxMeshTriangles = 1'000'000;       // per <mesh>, as read
inline constexpr std::size_t kMaxWorldMeshTriangles = 1'000'000;  // per world, every <mesh>

/// The formats read, by file extension (case-insensitive): STL (binary and ASCII), OBJ and
/// COLLADA (.dae). Others are refused by name rather than left to assimp's 40 importers.
bool supportedMeshExtension(std::string_view extension);

/// Reads a mesh file with assimp: every triangle of every mesh (or of `submesh`) of the
/// file's node tree, placed by the nodes' transforms (which carry COLLADA's `<unit meter>`),
/// polygons triangulated, points and lines ignored, then scaled and cleaned by
/// makeTriangleMesh. COLLADA's `<up_axis>` is not applied: coordinates are used as written,
/// with z up, as Gazebo's Z_UP files are (docs/scenarios.md "Worlds"). Throws MeshFileError for a
/// missing or unreadable file, a file above kMaxMeshFileBytes, an unsupported extension, what
/// assimp cannot parse, more than kMaxMeshTriangles triangles, a non-finite vertex, an unknown
/// submesh, a bad scale, or no triangle left.
TriangleMesh loadMeshFile(const std::filesystem::path& file, const MeshOptions& options = {});

/// MeshFileError unless every <scale> component is finite and > 0 (what loadMeshFile checks
/// first; a loader calls it itself to point the error at <scale>).
void checkMeshOptions(const MeshOptions& options);

/// The same from bytes already in memory; extension ("stl", "obj", "dae") names the format.
TriangleMesh parseMeshBytes(std::string_view bytes, std::string_view extension,
                            const MeshOptions& options = {});

}  // namespace peacock::env
