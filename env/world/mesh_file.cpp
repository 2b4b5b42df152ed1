#include "env/world/mesh_file.hpp"

#include <assimp/MemoryIOWrapper.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"

namespace peacock::env {
namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  // assimp's matrices are float (ai_real); each entry widens exactly to double.
  Eigen::Matrix4d out;
  for (unsigned row = 0; row < 4; ++row)
    for (unsigned col = 0; col < 4; ++col) out(row, col) = static_cast<double>(m[row][col]);
  return out;
}

// Every triangle corner of the selected meshes, in node-tree order (depth first, a node's
// meshes before its children), placed by the accumulated node transforms.
struct CornerCollector {
  const aiScene& scene;
  const std::string& submesh;
  std::vector<Eigen::Vector3d> corners;
  bool found = false;

  void visit(const aiNode& node, const Eigen::Matrix4d& parent, int depth) {
    if (depth > 256) throw MeshFileError("node tree deeper than 256 levels");
    const Eigen::Matrix4d transform = parent * toEigen(node.mTransformation);
    for (unsigned int k = 0; k < node.mNumMeshes; ++k) {
      const unsigned int index = node.mMeshes[k];
      if (index >= scene.mNumMeshes) throw MeshFileError("a node names a mesh the file lacks");
      const aiMesh& mesh = *scene.mMeshes[index];
      if (!submesh.empty() && submesh != mesh.mName.C_Str()) continue;
      found = true;
      for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines: no surface
        for (unsigned int c = 0; c < 3; ++c) {
          const unsigned int v = face.mIndices[c];
          if (v >= mesh.mNumVertices) throw MeshFileError("a face names a vertex the mesh lacks");
          const aiVector3D& p = mesh.mVertices[v];
          const Eigen::Vector4d q =
              transform * Eigen::Vector4d(static_cast<double>(p.x), static_cast<double>(p.y),
                                          static_cast<double>(p.z), 1.0);
          if (!q.allFinite() || q.w() != 1.0) {
            if (!q.allFinite())
              throw MeshFileError("vertex " + std::to_string(v) + " of mesh '" +
                                  mesh.mName.C_Str() + "' is not finite");
            throw MeshFileError("a node transform is not affine");
          }
          corners.push_back(q.head<3>());
        }
      }
    }
    for (unsigned int k = 0; k < node.mNumChildren; ++k)
      visit(*node.mChildren[k], transform, depth + 1);
  }
};

// Numbers the COLLADA prechecks read are capped here: every bound they test is far below.
constexpr std::uint64_t kNumberCap = 1ull << 40;

// The whole number whose digits begin at text[i], with i moved past them, saturating at
// kNumberCap; nothing (and i unmoved) when text[i] is not a digit.
std::optional<std::uint64_t> wholeNumberAt(std::string_view text, std::size_t& i) {
  if (i >= text.size() || text[i] < '0' || text[i] > '9') return std::nullopt;
  std::uint64_t value = 0;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i)
    value = std::min(value * 10 + static_cast<std::uint64_t>(text[i] - '0'), kNumberCap);
  return value;
}

// assimp's COLLADA parser sizes its arrays by the count attributes before reading what they
// count: a 3 kB file that says count="2214592512" asked for 2.2 GB (found by the fuzz target).
// Each counted item takes at least two bytes of text ("0 "), so a count above half the file's
// size is a lie; a stride above 64 (a 4 x 4 matrix is 16) too.
void checkColladaCounts(std::string_view bytes) {
  const std::uint64_t most = bytes.size() / 2 + 1;
  for (const std::string_view attribute : {"count=", "stride="}) {
    for (std::size_t at = bytes.find(attribute); at != std::string_view::npos;
         at = bytes.find(attribute, at + 1)) {
      std::size_t i = at + attribute.size();
      if (i >= bytes.size() || (bytes[i] != '"' && bytes[i] != '\'')) continue;
      ++i;
      const std::optional<std::uint64_t> number = wholeNumberAt(bytes, i);
      const std::uint64_t value = number.value_or(0);
      const std::uint64_t limit = attribute == "stride=" ? 64 : most;
      if (number && value > limit) {
        const auto line =
            1 + std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(at), '\n');
        throw MeshFileError("COLLADA " + std::string(attribute) + std::to_string(value) +
                            (value >= kNumberCap ? "..." : "") + " on line " +
                            std::to_string(line) + " is more than a file of " +
                            std::to_string(bytes.size()) + " bytes can hold (at most " +
                            std::to_string(limit) + ")");
      }
    }
  }
}

// assimp's COLLADA number lists loop without advancing on a character that is not part of a
// number: "<p>... 33,34 ...</p>" appended indices until it ran out of memory (the fuzz target's
// second finding). The lists that hold numbers may hold only digits, signs, '.', 'e', 'E' and
// white space.
void checkColladaNumberLists(std::string_view bytes) {
  static constexpr std::string_view kLists[] = {"<p>", "<p ",          "<vcount>",  "<h>",
                                                "<v>", "<float_array", "<int_array"};
  const auto numeric = [](char c) {
    return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E' ||
           c == ' ' || c == '\t' || c == '\n' || c == '\r';
  };
  for (const std::string_view tag : kLists) {
    for (std::size_t at = bytes.find(tag); at != std::string_view::npos;
         at = bytes.find(tag, at + 1)) {
      const std::size_t open_end = bytes.find('>', at);
      if (open_end == std::string_view::npos) break;
      if (bytes[open_end - 1] == '/') continue;  // an empty element
      for (std::size_t i = open_end + 1; i < bytes.size() && bytes[i] != '<'; ++i) {
        if (numeric(bytes[i])) continue;
        const auto line =
            1 + std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(i), '\n');
        std::string name(tag.substr(1));
        while (!name.empty() && (name.back() == '>' || name.back() == ' ')) name.pop_back();
        throw MeshFileError("COLLADA <" + name + "> on line " + std::to_string(line) +
                            " holds a character that is not part of a number");
      }
    }
  }
}

// assimp's COLLADA parser reads a <float_array> or <int_array> whose count attribute is missing
// as an empty array and then dereferences its null buffer (the fuzz target's fourth finding, a
// SEGV), and sizes the array by count, not by what it holds. Every such array must say how
// many numbers it holds, and hold that many. Returns the largest <float_array> count (nothing
// when the file has none), the bound of checkColladaIndexLists.
std::optional<std::uint64_t> checkColladaArrayCounts(std::string_view bytes) {
  std::optional<std::uint64_t> largest_float_array;
  for (const std::string_view tag :
       {std::string_view("<float_array"), std::string_view("<int_array")}) {
    for (std::size_t at = bytes.find(tag); at != std::string_view::npos;
         at = bytes.find(tag, at + 1)) {
      const std::size_t after_name = at + tag.size();
      if (after_name < bytes.size() && bytes[after_name] != ' ' && bytes[after_name] != '\t' &&
          bytes[after_name] != '\n' && bytes[after_name] != '\r' && bytes[after_name] != '>' &&
          bytes[after_name] != '/')
        continue;  // another element whose name begins alike
      const std::size_t open_end = bytes.find('>', at);
      const auto line = [&] {
        return std::to_string(
            1 + std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
      };
      const std::string name(tag.substr(1));
      if (open_end == std::string_view::npos)
        throw MeshFileError("COLLADA <" + name + "> on line " + line() + " is not closed");
      const std::string_view open = bytes.substr(at, open_end - at);
      std::optional<std::uint64_t> count;
      for (std::size_t c = open.find("count="); c != std::string_view::npos;
           c = open.find("count=", c + 1)) {
        const char before = open[c - 1];
        if (before != ' ' && before != '\t' && before != '\n' && before != '\r') continue;
        std::size_t i = c + 6;
        if (i >= open.size() || (open[i] != '"' && open[i] != '\'')) break;
        const char quote = open[i++];
        count = wholeNumberAt(open, i);
        if (!count || i >= open.size() || open[i] != quote)
          throw MeshFileError("COLLADA <" + name + "> on line " + line() +
                              " has a count that is not a whole number");
        break;
      }
      if (!count)
        throw MeshFileError("COLLADA <" + name + "> on line " + line() +
                            " has no count attribute (expected count=\"N\" with N the numbers it "
                            "holds)");
      std::uint64_t held = 0;
      if (open.back() != '/') {
        bool in_number = false;
        for (std::size_t i = open_end + 1; i < bytes.size() && bytes[i] != '<'; ++i) {
          const bool space =
              bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\n' || bytes[i] == '\r';
          if (!space && !in_number) ++held;
          in_number = !space;
        }
      }
      if (held != *count)
        throw MeshFileError("COLLADA <" + name + "> on line " + line() + " says count=\"" +
                            std::to_string(*count) + "\" but holds " + std::to_string(held));
      if (tag == "<float_array")
        largest_float_array = std::max(largest_float_array.value_or(0), *count);
    }
  }
  return largest_float_array;
}

// assimp's COLLADA index lists (<p>, <vcount>, <h>, <v>) are non-negative integers; assimp read
// "0.5 -4" in a <p> into an index it sized a 2.4 GB buffer by (the fuzz target's fifth
// finding). They may hold only digits and white space, and an index may not exceed the largest
// <float_array> count (an index names an element of a source, which no array this file holds
// would reach).
void checkColladaIndexLists(std::string_view bytes,
                            std::optional<std::uint64_t> largest_float_array) {
  static constexpr std::string_view kLists[] = {"<p>", "<p ", "<vcount>", "<h>", "<v>"};
  for (const std::string_view tag : kLists) {
    for (std::size_t at = bytes.find(tag); at != std::string_view::npos;
         at = bytes.find(tag, at + 1)) {
      const std::size_t open_end = bytes.find('>', at);
      if (open_end == std::string_view::npos) break;
      if (bytes[open_end - 1] == '/') continue;  // an empty element
      std::string name(tag.substr(1));
      while (!name.empty() && (name.back() == '>' || name.back() == ' ')) name.pop_back();
      const auto fail = [&](std::size_t i, const std::string& what) {
        const auto line =
            1 + std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(i), '\n');
        throw MeshFileError("COLLADA <" + name + "> on line " + std::to_string(line) + " " + what);
      };
      for (std::size_t i = open_end + 1; i < bytes.size() && bytes[i] != '<';) {
        if (const std::optional<std::uint64_t> index = wholeNumberAt(bytes, i)) {
          if (largest_float_array && tag != "<vcount>" && *index > *largest_float_array)
            fail(i, "holds the index " + std::to_string(*index) +
                        ", beyond every array of the file (the largest holds " +
                        std::to_string(*largest_float_array) + " numbers)");
          continue;
        }
        if (bytes[i] != ' ' && bytes[i] != '\t' && bytes[i] != '\n' && bytes[i] != '\r')
          fail(i, "holds a character that is not part of a whole number >= 0 (an index list)");
        ++i;
      }
    }
  }
}

}  // namespace

void checkMeshOptions(const MeshOptions& options) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(options.scale[i]) || options.scale[i] <= 0.0)
      throw MeshFileError("expected every <scale> component finite and > 0, got " +
                          roundedText(options.scale.x()) + " " + roundedText(options.scale.y()) +
                          " " + roundedText(options.scale.z()));
  }
}

bool supportedMeshExtension(std::string_view extension) {
  const std::string e = lower(extension);
  return e == "stl" || e == "obj" || e == "dae";
}

TriangleMesh parseMeshBytes(std::string_view bytes, std::string_view extension,
                            const MeshOptions& options) {
  checkMeshOptions(options);
  if (!supportedMeshExtension(extension))
    throw MeshFileError("unsupported mesh format '" + std::string(extension) +
                        "' (supported: .stl, .obj, .dae)");
  if (bytes.size() > kMaxMeshFileBytes)
    throw MeshFileError("mesh file of " + std::to_string(bytes.size()) + " bytes is above the " +
                        std::to_string(kMaxMeshFileBytes) + "-byte cap");
  if (bytes.empty()) throw MeshFileError("mesh file is empty");
  if (lower(extension) == "dae") {
    checkColladaCounts(bytes);
    checkColladaNumberLists(bytes);
    checkColladaIndexLists(bytes, checkColladaArrayCounts(bytes));
  }
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // A COLLADA submesh is named by its <geometry name="...">, not by its id.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const std::string hint = lower(extension);
  const aiScene* scene = importer.ReadFileFromMemory(
      bytes.data(), bytes.size(),
      aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure,
      hint.c_str());
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string why = importer.GetErrorString();
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    // assimp names a file read from memory by a placeholder.
    const std::string placeholder = std::string(AI_MEMORYIO_MAGIC_FILENAME) + "." + hint;
    for (std::size_t at = why.find(placeholder); at != std::string::npos;
         at = why.find(placeholder))
      why.replace(at, placeholder.size(), "the file");
    throw MeshFileError("assimp cannot read it as ." + hint + (why.empty() ? "" : ": " + why));
  }
  // The cap before the corners are copied: assimp has already bounded its own allocation by
  // the file size.
  std::size_t triangles = 0;
  for (unsigned int m = 0; m < scene->mNumMeshes; ++m) triangles += scene->mMeshes[m]->mNumFaces;
  if (triangles > kMaxMeshTriangles)
    throw MeshFileError(std::to_string(triangles) + " faces, above the cap of " +
                        std::to_string(kMaxMeshTriangles) + " per mesh");
  CornerCollector collect{*scene, options.submesh, {}, false};
  collect.corners.reserve(3 * triangles);
  collect.visit(*scene->mRootNode, Eigen::Matrix4d::Identity(), 0);
  if (!options.submesh.empty() && !collect.found)
    throw MeshFileError("no submesh named '" + options.submesh + "'");
  if (options.center_submesh && !collect.corners.empty()) {
    Eigen::Vector3d lo = collect.corners.front();
    Eigen::Vector3d hi = lo;
    for (const Eigen::Vector3d& p : collect.corners) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Eigen::Vector3d centre = 0.5 * (lo + hi);
    for (Eigen::Vector3d& p : collect.corners) p -= centre;
  }
  for (Eigen::Vector3d& p : collect.corners) {
    p = p.cwiseProduct(options.scale);
    if (!p.allFinite()) throw MeshFileError("a scaled vertex is not finite");
    if (p.cwiseAbs().maxCoeff() > limits::kMaxWorldCoordinate)
      throw MeshFileError("a scaled vertex lies beyond 1e5 m of the mesh's origin on an axis");
  }
  TriangleMesh mesh = makeTriangleMesh(collect.corners);
  if (mesh.triangles.empty())
    throw MeshFileError("no triangle with area in it" +
                        (mesh.dropped_degenerate > 0
                             ? " (" + std::to_string(mesh.dropped_degenerate) + " degenerate)"
                             : std::string()));
  return mesh;
}

TriangleMesh loadMeshFile(const std::filesystem::path& file, const MeshOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw MeshFileError("mesh file does not exist");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw MeshFileError("cannot read the mesh file's size: " + ec.message());
  if (size > kMaxMeshFileBytes)
    throw MeshFileError("mesh file of " + std::to_string(size) + " bytes is above the " +
                        std::to_string(kMaxMeshFileBytes) + "-byte cap");
  std::ifstream in(file, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in || !in.read(bytes.data(), static_cast<std::streamsize>(size)))
    throw MeshFileError("cannot read the mesh file");
  std::string extension = file.extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  return parseMeshBytes(bytes, extension, options);
}

}  // namespace peacock::env
