#include "env/world/world_loader.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include <sdf/sdf.hh>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"
#include "env/core/utf8.hpp"
#include "env/world/mesh_file.hpp"
#include "env/world/sdf_census.hpp"
#include "env/world/world_cache.hpp"

namespace peacock::env {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kModelScheme = "model://";

// The first `dir/NAME[/rest]` that exists for a `model://NAME[/rest]` URI, else "" (sdformat
// then reports the URI as unresolvable, with the line of the <uri>).
std::string resolveModelUri(const std::string& uri, const std::vector<fs::path>& dirs) {
  if (!uri.starts_with(kModelScheme)) return {};
  const std::string rest = uri.substr(kModelScheme.size());
  if (rest.empty()) return {};
  for (const fs::path& dir : dirs) {
    const fs::path candidate = dir / rest;
    std::error_code ec;
    if (fs::exists(candidate, ec)) return candidate.string();
  }
  return {};
}

// sdformat 12 resolves includes nested inside included models through the global parser
// config rather than the one handed to Root::Load, so both are pointed at the same callback.
// The guard restores the previous global config; the mutex keeps concurrent loads apart.
class GlobalConfigGuard {
 public:
  explicit GlobalConfigGuard(const std::function<std::string(const std::string&)>& find)
      : lock_(mutex()), saved_(sdf::ParserConfig::GlobalConfig()) {
    sdf::ParserConfig::GlobalConfig().SetFindCallback(find);
  }
  ~GlobalConfigGuard() { sdf::ParserConfig::GlobalConfig() = saved_; }
  GlobalConfigGuard(const GlobalConfigGuard&) = delete;
  GlobalConfigGuard& operator=(const GlobalConfigGuard&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  sdf::ParserConfig saved_;
};

// sdformat's console writes to std::cerr (sdf::Console keeps a pointer to it). The capture
// keeps that text so the line of malformed XML can be recovered; loadWorld forwards it only
// when the world loads, so a bad world prints one message, not sdformat's (and its URDF
// fallback's) lines before it.
class CerrCapture {
 public:
  CerrCapture() : previous_(std::cerr.rdbuf(buffer_.rdbuf())) {}
  ~CerrCapture() { release(); }
  CerrCapture(const CerrCapture&) = delete;
  CerrCapture& operator=(const CerrCapture&) = delete;

  // Restores std::cerr and returns what was captured.
  std::string release() {
    if (previous_ != nullptr) {
      std::cerr.rdbuf(previous_);
      previous_ = nullptr;
      text_ = buffer_.str();
    }
    return text_;
  }

 private:
  std::ostringstream buffer_;
  std::streambuf* previous_;
  std::string text_;
};

// sdformat returns malformed XML as "Unable to read file" without a line; its console output
// carries tinyxml2's "Line number=N". 0 when absent.
int xmlErrorLine(const std::string& console) {
  static const std::regex pattern(R"(Error parsing XML in file[^\n]*Line number=(\d+))");
  std::smatch match;
  if (std::regex_search(console, match, pattern)) return std::stoi(match[1].str());
  return 0;
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

[[noreturn]] void throwSdfError(const sdf::Error& error, const std::string& file,
                                const std::string& console) {
  std::string message = trimmed(error.Message());
  const std::string where = error.FilePath().value_or(file);
  int line = error.LineNumber().value_or(0);
  std::string field = error.XmlPath().value_or("");
  if (line == 0 && error.Code() == sdf::ErrorCode::FILE_READ) {
    line = xmlErrorLine(console);
    if (line > 0) {
      message = "malformed XML (" + message + ")";
      if (field.empty()) field = "xml";
    }
  }
  if (field.empty() && error.Code() == sdf::ErrorCode::URI_LOOKUP) field = "include/uri";
  throw InputError(where.empty() ? file : where, line, field, "sdformat: " + message);
}

// A located description of where in the document an element lives.
struct Context {
  std::string file;  // file that holds the element (an included model's own file)
  int line = 0;
  std::string field;  // model[..]/link[..]/collision[..]/...
};

Context locate(const sdf::ElementPtr& element, const std::string& fallback_file,
               std::string field) {
  Context context{fallback_file, 0, std::move(field)};
  if (element) {
    if (!element->FilePath().empty()) context.file = element->FilePath();
    context.line = element->LineNumber().value_or(0);
  }
  return context;
}

[[noreturn]] void fail(const Context& context, const std::string& message) {
  throw InputError(context.file, context.line, context.field, message);
}

Eigen::Isometry3d toEigen(const ignition::math::Pose3d& pose) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.translation() = Eigen::Vector3d(pose.Pos().X(), pose.Pos().Y(), pose.Pos().Z());
  const Eigen::Quaterniond q(pose.Rot().W(), pose.Rot().X(), pose.Rot().Y(), pose.Rot().Z());
  result.linear() = q.normalized().toRotationMatrix();
  return result;
}

// Pose of an element in its parent frame (link in model, collision in link, nested model in
// its parent model, top model in world) resolved by sdformat's pose graph. When the graph
// cannot resolve it and the pose has no relative_to, the raw pose already is parent-relative.
template <typename T>
Eigen::Isometry3d poseInParent(const T& element, const Context& context) {
  ignition::math::Pose3d pose;
  const sdf::Errors errors = element.SemanticPose().Resolve(pose);
  if (errors.empty()) return toEigen(pose);
  if (element.PoseRelativeTo().empty()) return toEigen(element.RawPose());
  fail(context, "cannot resolve pose relative_to '" + element.PoseRelativeTo() +
                    "': " + trimmed(errors.front().Message()));
}

bool finite(double value) { return std::isfinite(value); }

const char* geometryName(sdf::GeometryType type) {
  switch (type) {
    case sdf::GeometryType::EMPTY:
      return "empty";
    case sdf::GeometryType::BOX:
      return "box";
    case sdf::GeometryType::CYLINDER:
      return "cylinder";
    case sdf::GeometryType::PLANE:
      return "plane";
    case sdf::GeometryType::SPHERE:
      return "sphere";
    case sdf::GeometryType::MESH:
      return "mesh";
    case sdf::GeometryType::HEIGHTMAP:
      return "heightmap";
    case sdf::GeometryType::CAPSULE:
      return "capsule";
    case sdf::GeometryType::ELLIPSOID:
      return "ellipsoid";
  }
  return "unknown";
}

// Where a child field (e.g. <size> of <box>) is written, for error messages.
Context childContext(const sdf::ElementPtr& geometry, const std::string& shape,
                     const std::string& child, const Context& collision) {
  sdf::ElementPtr element;
  if (geometry && geometry->HasElement(shape)) {
    const sdf::ElementPtr shape_element = geometry->FindElement(shape);
    element = shape_element;
    if (shape_element && shape_element->HasElement(child))
      element = shape_element->FindElement(child);
  }
  Context context = locate(element ? element : geometry, collision.file,
                           collision.field + "/geometry/" + shape + "/" + child);
  if (context.line == 0) context.line = collision.line;
  return context;
}

// A size: > 0, finite and within the world's extent (limits::kMaxWorldCoordinate).
void requireSize(double value, const std::string& what, const Context& context) {
  if (!finite(value) || value <= 0.0)
    fail(context, "expected " + what + " > 0 and finite, got " + roundedText(value));
  if (value > limits::kMaxWorldCoordinate)
    fail(context, "expected " + what + " at most 1e5 m, got " + roundedText(value));
}

// What every <collision> of one load shares: the model folders and the world's triangle count.
struct LoadState {
  std::vector<fs::path> dirs;
  std::size_t mesh_triangles = 0;  // of every <mesh> so far, against kMaxWorldMeshTriangles
};

// The file a <mesh><uri> names: model://NAME/... in the model folders, file://PATH or a bare
// path (relative to the folder of the SDF file that holds it). Other schemes are refused.
fs::path resolveMeshUri(const std::string& uri, const std::string& sdf_file, const LoadState& state,
                        const Context& where) {
  if (uri.empty()) fail(where, "expected a mesh <uri>, got none");
  if (uri.starts_with(kModelScheme)) {
    const std::string found = resolveModelUri(uri, state.dirs);
    if (found.empty())
      fail(where,
           "mesh uri '" + uri +
               "' is in no model folder (the scenario's model_paths, then GAZEBO_MODEL_PATH)");
    return found;
  }
  std::string path = uri;
  constexpr std::string_view kFileScheme = "file://";
  if (path.starts_with(kFileScheme)) {
    path.erase(0, kFileScheme.size());
  } else if (const std::size_t scheme = path.find("://"); scheme != std::string::npos) {
    fail(where,
         "mesh uri '" + uri + "': unsupported scheme (supported: model://, file://, a path)");
  }
  const fs::path file(path);
  if (file.is_absolute()) return file;
  return fs::path(sdf_file).parent_path() / file;
}

// Reads a <mesh> into shape, with every failure as one InputError naming the SDF file, line and
// field, and the mesh file.
void readMesh(const sdf::Geometry& geometry, const sdf::ElementPtr& geometry_element,
              const Context& context, LoadState& state, Shape& shape) {
  const sdf::Mesh& mesh = *geometry.MeshShape();
  const Context where = childContext(geometry_element, "mesh", "uri", context);
  const std::string holder = mesh.FilePath().empty() ? where.file : mesh.FilePath();
  const fs::path file = resolveMeshUri(mesh.Uri(), holder, state, where);
  MeshOptions options;
  const ignition::math::Vector3d scale = mesh.Scale();
  options.scale = Eigen::Vector3d(scale.X(), scale.Y(), scale.Z());
  options.submesh = mesh.Submesh();
  options.center_submesh = mesh.CenterSubmesh();
  try {
    checkMeshOptions(options);
  } catch (const MeshFileError& e) {
    fail(childContext(geometry_element, "mesh", "scale", context),
         "mesh file '" + file.string() + "': " + e.what());
  }
  try {
    shape.mesh = std::make_shared<const TriangleMesh>(loadMeshFile(file, options));
  } catch (const MeshFileError& e) {
    fail(where, "mesh file '" + file.string() + "': " + e.what());
  }
  state.mesh_triangles += shape.mesh->triangles.size();
  if (state.mesh_triangles > kMaxWorldMeshTriangles)
    fail(where, "mesh file '" + file.string() + "' brings the world to " +
                    std::to_string(state.mesh_triangles) + " mesh triangles, above the cap of " +
                    std::to_string(kMaxWorldMeshTriangles) + " per world");
  shape.mesh_file = file.string();
}

// Converts one <collision> into a Shape, validating its geometry.
Shape toShape(const sdf::Collision& collision, const std::string& model, const std::string& link,
              const Eigen::Isometry3d& link_in_world, const Context& model_context,
              LoadState& state) {
  const std::string field =
      model_context.field + "/link[" + link + "]/collision[" + collision.Name() + "]";
  const Context context = locate(collision.Element(), model_context.file, field);
  // Names reach the JSON records (the obstacle a crash hit): they must be text.
  const std::string collision_name = collision.Name();
  for (const std::string_view name :
       {std::string_view(model), std::string_view(link), std::string_view(collision_name)})
    if (firstInvalidUtf8(name) != std::string::npos)
      fail(context, "expected model, link and collision names in UTF-8, got bytes that are not");

  Shape shape;
  shape.model = model;
  shape.link = link;
  shape.collision = collision.Name();
  shape.pose = link_in_world * poseInParent(collision, context);

  const sdf::Geometry* geometry = collision.Geom();
  const sdf::ElementPtr geometry_element = geometry ? geometry->Element() : nullptr;
  const sdf::GeometryType type = geometry ? geometry->Type() : sdf::GeometryType::EMPTY;
  switch (type) {
    case sdf::GeometryType::BOX: {
      shape.type = ShapeType::box;
      const ignition::math::Vector3d size = geometry->BoxShape()->Size();
      shape.box_size = Eigen::Vector3d(size.X(), size.Y(), size.Z());
      const Context where = childContext(geometry_element, "box", "size", context);
      for (int i = 0; i < 3; ++i)
        if (!finite(shape.box_size[i]) || shape.box_size[i] <= 0.0 ||
            shape.box_size[i] > limits::kMaxWorldCoordinate)
          fail(where, "expected box size components > 0 and at most 1e5 m, got " +
                          roundedText(size.X()) + " " + roundedText(size.Y()) + " " +
                          roundedText(size.Z()));
      break;
    }
    case sdf::GeometryType::CYLINDER: {
      shape.type = ShapeType::cylinder;
      shape.radius = geometry->CylinderShape()->Radius();
      shape.length = geometry->CylinderShape()->Length();
      requireSize(shape.radius, "cylinder radius",
                  childContext(geometry_element, "cylinder", "radius", context));
      requireSize(shape.length, "cylinder length",
                  childContext(geometry_element, "cylinder", "length", context));
      break;
    }
    case sdf::GeometryType::SPHERE: {
      shape.type = ShapeType::sphere;
      shape.radius = geometry->SphereShape()->Radius();
      requireSize(shape.radius, "sphere radius",
                  childContext(geometry_element, "sphere", "radius", context));
      break;
    }
    case sdf::GeometryType::PLANE: {
      shape.type = ShapeType::plane;
      const ignition::math::Vector3d normal = geometry->PlaneShape()->Normal();
      const ignition::math::Vector2d size = geometry->PlaneShape()->Size();
      const Eigen::Vector3d n(normal.X(), normal.Y(), normal.Z());
      if (!n.allFinite() || n.norm() <= 0.0)
        fail(childContext(geometry_element, "plane", "normal", context),
             "expected a finite non-zero plane normal");
      shape.plane_normal = n.normalized();
      shape.plane_size = Eigen::Vector2d(size.X(), size.Y());
      if (!shape.plane_size.allFinite() || (shape.plane_size.array() < 0.0).any() ||
          (shape.plane_size.array() > limits::kMaxWorldCoordinate).any())
        fail(childContext(geometry_element, "plane", "size", context),
             "expected plane size components >= 0 and at most 1e5 m, got " + roundedText(size.X()) +
                 " " + roundedText(size.Y()));
      break;
    }
    case sdf::GeometryType::MESH: {
      shape.type = ShapeType::mesh;
      readMesh(*geometry, geometry_element, context, state, shape);
      break;
    }
    default: {
      Context where = locate(geometry_element, context.file, field + "/geometry");
      if (where.line == 0) where.line = context.line;
      std::string what = geometryName(type);
      if (type == sdf::GeometryType::EMPTY) {
        // sdformat keeps an element it does not know as a child: name it, not "empty".
        what = "none given";
        if (geometry_element && geometry_element->GetFirstElement())
          what = "<" + geometry_element->GetFirstElement()->GetName() + ">";
      }
      fail(where, "unsupported geometry: " + what + " in model " + model +
                      " (supported: box, cylinder, sphere, plane, mesh)");
    }
  }
  if (!shape.pose.matrix().allFinite()) fail(context, "pose is not finite");
  const Eigen::Vector3d& at = shape.pose.translation();
  if (at.cwiseAbs().maxCoeff() > limits::kMaxWorldCoordinate)
    fail(context,
         "expected every collision within 1e5 m of the world's origin on each axis, got (" +
             roundedText(at.x()) + ", " + roundedText(at.y()) + ", " + roundedText(at.z()) +
             ") for model " + model + " (its <pose> and its model's)");
  return shape;
}

// Appends the shapes of `model` and of its nested models (links first, then nested models,
// each in document order).
void collectModel(const sdf::Model& model, const std::string& scoped_name,
                  const Eigen::Isometry3d& model_in_world, const std::string& file,
                  LoadState& state, std::vector<Shape>& shapes) {
  const Context context = locate(model.Element(), file, "model[" + scoped_name + "]");
  for (uint64_t l = 0; l < model.LinkCount(); ++l) {
    const sdf::Link& link = *model.LinkByIndex(l);
    const Context link_context =
        locate(link.Element(), context.file, context.field + "/link[" + link.Name() + "]");
    const Eigen::Isometry3d link_in_world = model_in_world * poseInParent(link, link_context);
    for (uint64_t c = 0; c < link.CollisionCount(); ++c)
      shapes.push_back(toShape(*link.CollisionByIndex(c), scoped_name, link.Name(), link_in_world,
                               context, state));
  }
  for (uint64_t m = 0; m < model.ModelCount(); ++m) {
    const sdf::Model& nested = *model.ModelByIndex(m);
    const std::string nested_name = scoped_name + "::" + nested.Name();
    const Context nested_context =
        locate(nested.Element(), context.file, "model[" + nested_name + "]");
    collectModel(nested, nested_name, model_in_world * poseInParent(nested, nested_context), file,
                 state, shapes);
  }
}

}  // namespace

std::vector<fs::path> modelPathsFromEnvironment() {
  std::vector<fs::path> paths;
  const char* value = std::getenv("GAZEBO_MODEL_PATH");
  if (value == nullptr) return paths;
  std::string_view rest(value);
  while (!rest.empty()) {
    const size_t colon = rest.find(':');
    const std::string_view entry = rest.substr(0, colon);
    if (!entry.empty()) paths.emplace_back(std::string(entry));
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return paths;
}

World loadWorld(const fs::path& file, const std::vector<fs::path>& model_paths) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(name, 0, "file", "world file does not exist");
  if (!fs::is_regular_file(file, ec))
    throw InputError(name, 0, "file", "world path is not a regular file");

  std::vector<fs::path> dirs;
  for (const fs::path& dir : model_paths) dirs.push_back(fs::absolute(dir, ec));
  for (const fs::path& dir : modelPathsFromEnvironment()) dirs.push_back(fs::absolute(dir, ec));
  const auto find = [dirs](const std::string& uri) { return resolveModelUri(uri, dirs); };
  checkSdfCensus(file, find);  // bounded before sdformat allocates anything

  // sdformat's parse is most of a short episode's start-up: a world loaded before comes from
  // the cache, the same shapes to the bit (docs/performance.md "Map insertion").
  const WorldCache cache = WorldCache::fromEnvironment();
  std::uint64_t cache_key = 0;
  bool use_cache = false;
  if (cache.enabled()) {
    if (const std::optional<std::uint64_t> key = WorldCache::keyOfFile(file)) {
      cache_key = *key;
      use_cache = true;
    }
  }
  if (use_cache) {
    if (std::optional<CachedWorld> cached = cache.find(cache_key)) {
      std::cerr << cached->console;
      return World{name, std::move(cached->shapes)};
    }
  }

  sdf::Root root;
  sdf::Errors errors;
  std::string console;
  {
    const GlobalConfigGuard guard(find);
    CerrCapture capture;
    sdf::ParserConfig config;
    config.SetFindCallback(find);
    errors = root.Load(name, config);
    console = capture.release();
  }
  if (!errors.empty()) throwSdfError(errors.front(), name, console);

  World world;
  world.source_file = name;
  LoadState state{dirs, 0};
  if (root.WorldCount() > 0) {
    if (root.WorldCount() > 1)
      throw InputError(name, 0, "world",
                       "expected exactly one <world>, got " + std::to_string(root.WorldCount()));
    const sdf::World& sdf_world = *root.WorldByIndex(0);
    for (uint64_t m = 0; m < sdf_world.ModelCount(); ++m) {
      const sdf::Model& model = *sdf_world.ModelByIndex(m);
      const Context context = locate(model.Element(), name, "model[" + model.Name() + "]");
      collectModel(model, model.Name(), poseInParent(model, context), name, state, world.shapes);
    }
  } else if (root.Model() != nullptr) {
    // A bare model file: placed at its own <pose> in the world frame, as Gazebo spawns it.
    collectModel(*root.Model(), root.Model()->Name(), toEigen(root.Model()->RawPose()), name, state,
                 world.shapes);
  } else {
    throw InputError(name, 0, "sdf", "expected a <world> or a <model>");
  }
  std::cerr << console;  // sdformat's warnings about a world that loaded
  if (use_cache) cache.store(cache_key, CachedWorld{world.shapes, console});
  return world;
}

}  // namespace peacock::env
