#pragma once

#include <filesystem>
#include <vector>

#include "env/world/world.hpp"

namespace peacock::env {

/// Loads the collision geometry of a Gazebo world (.world / .sdf holding a <world>) or of a
/// bare <model> file with libsdformat 12 into a World.
///
/// - `model://NAME[/...]` URIs (includes, also includes nested inside included models) are
///   resolved against `model_paths` first, then against modelPathsFromEnvironment(); the first
///   folder that holds a directory NAME wins.
/// - Every collision of every link of every (nested) model becomes one Shape in document
///   order, posed in the world frame (world -> model -> nested model ... -> link -> collision,
///   each level resolved with sdformat's SemanticPose). Model names are scoped with "::"
///   ("easy_maze_3d::w1"). Non-static models are accepted; all geometry is a static obstacle.
/// - Supported geometry: box, cylinder, sphere, plane and mesh (STL, OBJ, COLLADA through
///   env/world/mesh_file.hpp; `<uri>` as model://, file:// or a path relative to the SDF file that
///   holds it; `<scale>`, `<submesh>` with `<center>`). Anything else (capsule, heightmap, ...)
///   is an InputError, as are a missing file, malformed XML, an unresolvable URI, parse errors
///   reported by sdformat and non-positive / non-finite sizes. Errors name the file, the line
///   when known, and the field.
///
/// Not thread-safe against other sdformat users: sdformat 12 resolves includes nested inside
/// included models through the process-wide sdf::ParserConfig::GlobalConfig(), which this
/// function temporarily points at the same search paths (serialised with a mutex, restored
/// afterwards).
World loadWorld(const std::filesystem::path& file,
                const std::vector<std::filesystem::path>& model_paths = {});

/// The folders of the GAZEBO_MODEL_PATH environment variable (colon separated, empty entries
/// skipped, order kept). Empty when the variable is unset.
std::vector<std::filesystem::path> modelPathsFromEnvironment();

}  // namespace peacock::env
