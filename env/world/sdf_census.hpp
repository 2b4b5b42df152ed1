#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace peacock::env {

/// How much an SDF document asks sdformat to build, counted over the document and every
/// include it reaches (an include counted as often as it appears).
struct SdfCensus {
  std::int64_t models = 0;      // <model> elements
  std::int64_t collisions = 0;  // <collision> elements
};

/// Resolves an include URI to a model folder or file ("" when it cannot: sdformat then
/// reports the URI itself).
using UriResolver = std::function<std::string(const std::string&)>;

/// A pre-scan of an SDF file and its includes, before sdformat loads them: sdformat needs
/// megabytes per model and follows an include cycle until memory runs out. The files are read
/// as sdformat reads them (tinyxml2, so XML character references and CDATA decode alike) and
/// every include resolved by sdf::findFile with `resolve` as the find callback (every URI form
/// sdformat accepts: model://, file://, absolute and relative paths). Throws InputError
/// (naming the file, the line and the field) for a file larger than
/// limits::kMaxWorldFileBytes, an `<sdf>` without a version or newer than the linked
/// libsdformat reads, an include cycle (with the chain of URIs), includes nested deeper than
/// limits::kMaxIncludeDepth, more models or collisions than limits::kMaxWorldModels /
/// kMaxWorldCollisions, and more estimated loading memory than limits::kMaxWorldLoadBytes.
/// Malformed XML is left to sdformat to report.
SdfCensus checkSdfCensus(const std::filesystem::path& file, const UriResolver& resolve);

}  // namespace peacock::env
