#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "env/world/triangle_mesh.hpp"

namespace peacock::env {

/// Collision primitive kinds we import from SDF.
enum class ShapeType { box, cylinder, sphere, plane, mesh };

/// One collision element of the world in the world frame (model -> link -> collision
/// poses already composed). Only the fields of its type are meaningful.
struct Shape {
  std::string model;      // scoped model name, e.g. "easy_maze_3d::w1"
  std::string link;       // link name
  std::string collision;  // collision element name
  ShapeType type = ShapeType::box;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();   // shape frame in world frame
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();       // box: full edge lengths
  double radius = 0.0;                                      // cylinder, sphere
  double length = 0.0;                                      // cylinder: along its local z
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();  // plane: normal in shape frame
  Eigen::Vector2d plane_size =
      Eigen::Vector2d::Zero();               // plane: visual extent (collision is infinite)
  std::shared_ptr<const TriangleMesh> mesh;  // mesh: triangles in the shape frame, scaled
  std::string mesh_file;                     // mesh: the file it was read from
};

/// The static truth of a simulated world: every collision shape, immutable after load.
struct World {
  std::string source_file;
  std::vector<Shape> shapes;
};

}  // namespace peacock::env
