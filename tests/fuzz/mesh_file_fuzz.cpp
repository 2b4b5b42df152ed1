// libFuzzer target: mesh files (env::parseMeshBytes through assimp). The first byte picks the
// format (0 STL, 1 OBJ, 2 COLLADA, by its value mod 3), the rest is the file. Built with
// -DPEACOCK_FUZZ=ON (clang). Any outcome but a mesh or an env::MeshFileError is a finding, and
// so is a mesh that breaks what every consumer relies on.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "env/world/mesh_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static constexpr const char* kFormats[] = {"stl", "obj", "dae"};
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const peacock::env::TriangleMesh mesh =
        peacock::env::parseMeshBytes(bytes, kFormats[data[0] % 3]);
    if (mesh.triangles.empty() || mesh.triangles.size() > peacock::env::kMaxMeshTriangles)
      std::abort();
    for (const Eigen::Vector3d& v : mesh.vertices)
      if (!v.allFinite()) std::abort();
    for (const Eigen::Vector3i& t : mesh.triangles)
      for (int k = 0; k < 3; ++k)
        if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= mesh.vertices.size()) std::abort();
  } catch (const peacock::env::MeshFileError&) {
  }
  return 0;
}
