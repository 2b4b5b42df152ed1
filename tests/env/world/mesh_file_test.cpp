#include "env/world/mesh_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace peacock::env {
namespace {

const std::string kMeshes = PEACOCK_SOURCE_DIR "/tests/env/data/meshes/";

// tolerance: COLLADA's unit scale is applied in assimp's float node transforms.
void expectUnitBox(const TriangleMesh& mesh,
                   const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(),
                   double tolerance = 1e-9) {
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(mesh.vertices.size(), 8u);  // identical corners joined
  EXPECT_TRUE(mesh.closed);
  EXPECT_TRUE(mesh.solidInside());
  EXPECT_NEAR(mesh.signed_volume, 2.0 * 1.0 * 0.5, 4 * tolerance);
  EXPECT_NEAR((mesh.min - (centre - Eigen::Vector3d(1.0, 0.5, 0.25))).norm(), 0.0, tolerance);
  EXPECT_NEAR((mesh.max - (centre + Eigen::Vector3d(1.0, 0.5, 0.25))).norm(), 0.0, tolerance);
}

TEST(MeshFile, EveryFormatReadsTheSameBox) {
  for (const char* file : {"box_binary.stl", "box_ascii.stl", "box_quads.obj"}) {
    SCOPED_TRACE(file);
    expectUnitBox(loadMeshFile(kMeshes + file));
  }
  expectUnitBox(loadMeshFile(kMeshes + "box_cm.dae"), Eigen::Vector3d::Zero(), 1e-7);
}

TEST(MeshFile, ColladaUnitScalesToMetres) {
  // box_cm.dae holds the box in centimetres (200 x 100 x 50) with <unit meter="0.01">.
  const TriangleMesh mesh = loadMeshFile(kMeshes + "box_cm.dae");
  EXPECT_NEAR(mesh.max.x(), 1.0, 1e-7);
  EXPECT_NEAR(mesh.min.z(), -0.25, 1e-7);
}

TEST(MeshFile, ScaleAppliesPerAxis) {
  MeshOptions options;
  options.scale = Eigen::Vector3d(2.0, 3.0, 4.0);
  const TriangleMesh mesh = loadMeshFile(kMeshes + "box_binary.stl", options);
  EXPECT_NEAR((mesh.max - Eigen::Vector3d(2.0, 1.5, 1.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(mesh.signed_volume, 24.0, 1e-9);
}

TEST(MeshFile, SubmeshSelectsByNameAndCentres) {
  const TriangleMesh both = loadMeshFile(kMeshes + "two_parts.dae");
  EXPECT_EQ(both.triangles.size(), 24u);
  EXPECT_NEAR(both.min.x(), -4.0, 1e-9);
  EXPECT_NEAR(both.max.x(), 4.0, 1e-9);
  MeshOptions right;
  right.submesh = "right";
  expectUnitBox(loadMeshFile(kMeshes + "two_parts.dae", right), Eigen::Vector3d(3.0, 0.0, 0.0));
  right.center_submesh = true;
  expectUnitBox(loadMeshFile(kMeshes + "two_parts.dae", right));
  MeshOptions missing;
  missing.submesh = "middle";
  EXPECT_THROW(
      {
        try {
          loadMeshFile(kMeshes + "two_parts.dae", missing);
        } catch (const MeshFileError& e) {
          EXPECT_NE(std::string(e.what()).find("no submesh named 'middle'"), std::string::npos);
          throw;
        }
      },
      MeshFileError);
}

TEST(MeshFile, OrientationAndClosednessDecideWhatIsSolid) {
  const TriangleMesh open = loadMeshFile(kMeshes + "open_sheet.obj");
  EXPECT_EQ(open.triangles.size(), 2u);
  EXPECT_FALSE(open.closed);
  const TriangleMesh cave = loadMeshFile(kMeshes + "inside_out.obj");
  EXPECT_TRUE(cave.closed);
  EXPECT_TRUE(cave.solidOutside());
  EXPECT_NEAR(cave.signed_volume, -1.0, 1e-9);
}

// The message of the MeshFileError that loading throws ("" when none is thrown).
std::string errorOf(const std::string& file, const MeshOptions& options = {}) {
  try {
    loadMeshFile(file, options);
  } catch (const MeshFileError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshFile, BadFilesAreRefusedWithAReason) {
  const auto contains = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };
  EXPECT_TRUE(contains(errorOf(kMeshes + "no_such.stl"), "does not exist"));
  EXPECT_TRUE(contains(errorOf(kMeshes + "box.ply"), "unsupported mesh format 'ply'"));
  EXPECT_TRUE(contains(errorOf(kMeshes + "not_collada.dae"), "says count=\"3\" but holds 2"));
  EXPECT_TRUE(contains(errorOf(kMeshes + "degenerate.stl"), "no triangle with area"));
  const std::string nan = errorOf(kMeshes + "nan_vertex.obj");
  EXPECT_TRUE(contains(nan, "not finite") || contains(nan, "assimp cannot read")) << nan;
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    MeshOptions options;
    options.scale = Eigen::Vector3d(1.0, bad, 1.0);
    EXPECT_TRUE(contains(errorOf(kMeshes + "box_binary.stl", options), "<scale>")) << bad;
  }
  EXPECT_TRUE(contains(errorOf(kMeshes), "does not exist"));  // a folder
  // Issue 27 item 17: finite but far beyond what single-precision Embree resolves.
  MeshOptions huge;
  huge.scale = Eigen::Vector3d(1.0, 1e200, 1.0);
  EXPECT_TRUE(contains(errorOf(kMeshes + "box_binary.stl", huge), "beyond 1e5 m")) << huge.scale;
}

TEST(MeshFile, CapsAreCheckedBeforeTheTrianglesAreCopied) {
  // A binary STL header that claims more faces than the cap, with no faces behind it: assimp
  // refuses the short file, and the cap is the first check on what it would have read.
  std::string bytes(80, ' ');
  const auto faces = static_cast<std::uint32_t>(kMaxMeshTriangles + 1);
  bytes.append(reinterpret_cast<const char*>(&faces), 4);
  bytes.append(static_cast<std::size_t>(faces) * 50, '\0');
  try {
    parseMeshBytes(bytes, "stl");
    FAIL() << "expected the triangle cap";
  } catch (const MeshFileError& e) {
    EXPECT_NE(std::string(e.what()).find("above the cap"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseMeshBytes(std::string(), "stl"), MeshFileError);
  // A COLLADA count that no file of this size could hold is refused before assimp sizes an
  // array by it (a 3 kB file asked assimp for 2.2 GB: the fuzz target's finding).
  std::ifstream in(kMeshes + "box_cm.dae");
  std::stringstream text;
  text << in.rdbuf();
  std::string dae = text.str();
  const std::size_t at = dae.find("count=\"108\"");
  ASSERT_NE(at, std::string::npos);
  dae.replace(at, 11, "count=\"2214592512\"");
  try {
    parseMeshBytes(dae, "dae");
    FAIL() << "expected the count check";
  } catch (const MeshFileError& e) {
    EXPECT_NE(std::string(e.what()).find("COLLADA count=2214592512 on line "), std::string::npos)
        << e.what();
  }
  // A comma in a number list made assimp append indices until it ran out of memory.
  dae = text.str();
  const std::size_t p = dae.find("<p>0 1 2");
  ASSERT_NE(p, std::string::npos);
  dae.replace(p + 4, 1, ",");
  try {
    parseMeshBytes(dae, "dae");
    FAIL() << "expected the number-list check";
  } catch (const MeshFileError& e) {
    EXPECT_NE(std::string(e.what()).find("COLLADA <p> on line "), std::string::npos) << e.what();
  }
  // A <float_array> without its count made assimp dereference a null buffer (a SEGV: the
  // fuzz target's fourth finding); one whose count is not what it holds is refused too, and the
  // unchanged file still loads.
  const auto contains = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  const auto arrayError = [&](const std::string& from, const std::string& to) {
    std::string edited = text.str();
    const std::size_t c = edited.find(from);
    EXPECT_NE(c, std::string::npos) << from;
    if (c == std::string::npos) return std::string();
    edited.replace(c, from.size(), to);
    try {
      parseMeshBytes(edited, "dae");
    } catch (const MeshFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_TRUE(contains(arrayError(" count=\"108\"", ""), "<float_array> on line "));
  EXPECT_TRUE(contains(arrayError(" count=\"108\"", ""), "has no count attribute"));
  EXPECT_TRUE(
      contains(arrayError("count=\"108\"", "count=\"107\""), "says count=\"107\" but holds 108"));
  EXPECT_TRUE(contains(arrayError("count=\"108\"", "count=\"1x8\""), "not a whole number"));
  // Index lists hold whole numbers within the arrays: "0.5 -4" in a <p> made assimp allocate
  // 2.4 GB (the fuzz target's fifth finding).
  EXPECT_TRUE(contains(arrayError("<p>0 1 2", "<p>0.5 1 2"), "not part of a whole number"));
  EXPECT_TRUE(contains(arrayError("<p>0 1 2", "<p>0 1 -2"), "COLLADA <p> on line "));
  EXPECT_TRUE(contains(arrayError("<p>0 1 2", "<p>0 1 109"),
                       "holds the index 109, beyond every array of the file (the largest holds "
                       "108 numbers)"));
  EXPECT_NO_THROW(parseMeshBytes(text.str(), "dae"));
  EXPECT_FALSE(supportedMeshExtension("fbx"));
  EXPECT_TRUE(supportedMeshExtension("STL"));
}

}  // namespace
}  // namespace peacock::env
