#include "env/world/sdf_census.hpp"

#include <tinyxml2.h>
#include <sdf/sdf.hh>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"

namespace peacock::env {
namespace fs = std::filesystem;
namespace {

// The file's bytes, refused above limits::kMaxWorldFileBytes before they are read.
std::string readCapped(const fs::path& file) {
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(file, ec);
  if (!ec && bytes > limits::kMaxWorldFileBytes) {
    throw InputError(
        file.string(), 0, "file",
        "expected an SDF file of at most 64 MiB, got " + std::to_string(bytes) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// "1.9" -> {1, 9}; {-1, -1} when it is not major.minor.
std::pair<int, int> versionOf(const std::string& text) {
  static const std::regex pattern(R"(^\s*(\d{1,4})\.(\d{1,4})\s*$)");
  std::smatch match;
  if (!std::regex_match(text, match, pattern)) return {-1, -1};
  return {std::stoi(match[1].str()), std::stoi(match[2].str())};
}

std::string trimmed(const char* text) {
  std::string value = text ? text : "";
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  while (!value.empty() && space(static_cast<unsigned char>(value.back()))) value.pop_back();
  std::size_t first = 0;
  while (first < value.size() && space(static_cast<unsigned char>(value[first]))) ++first;
  return value.substr(first);
}

// The model file sdformat takes from a model folder: of model.config's <sdf> entries the one
// with the highest version this libsdformat reads (the first when none says), as sdformat's
// getBestSupportedModelVersion picks; model.sdf when there is no model.config. "" if none.
fs::path modelFileOfFolder(const fs::path& folder) {
  std::error_code ec;
  const fs::path config = folder / "model.config";
  if (!fs::is_regular_file(config, ec)) {
    const fs::path fallback = folder / "model.sdf";
    return fs::is_regular_file(fallback, ec) ? fallback : fs::path();
  }
  tinyxml2::XMLDocument document;
  const std::string text = readCapped(config);
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) return {};
  const tinyxml2::XMLElement* model = document.FirstChildElement("model");
  if (model == nullptr) return {};
  const std::pair<int, int> supported = versionOf(sdf::SDF::Version());
  const tinyxml2::XMLElement* best = model->FirstChildElement("sdf");
  std::pair<int, int> best_version{0, 0};
  for (const tinyxml2::XMLElement* entry = best; entry != nullptr;
       entry = entry->NextSiblingElement("sdf")) {
    const char* attribute = entry->Attribute("version");
    if (attribute == nullptr) continue;
    const std::pair<int, int> version = versionOf(attribute);
    if (version > best_version && version <= supported) {
      best = entry;
      best_version = version;
    }
  }
  if (best == nullptr) return {};
  const fs::path file = folder / trimmed(best->GetText());
  return fs::is_regular_file(file, ec) ? file : fs::path();
}

// Every element of the document, depth first in document order, without recursion (tinyxml2
// itself refuses documents nested deeper than 100 elements).
template <typename Visit>
void forEachElement(const tinyxml2::XMLElement* root, Visit&& visit) {
  std::vector<const tinyxml2::XMLElement*> pending{root};
  while (!pending.empty()) {
    const tinyxml2::XMLElement* element = pending.back();
    pending.pop_back();
    visit(*element);
    std::vector<const tinyxml2::XMLElement*> children;
    for (const tinyxml2::XMLElement* child = element->FirstChildElement(); child != nullptr;
         child = child->NextSiblingElement())
      children.push_back(child);
    pending.insert(pending.end(), children.rbegin(), children.rend());
  }
}

// Counts the document the way sdformat will build it: parsed by tinyxml2, sdformat's own XML
// parser (so comments, CDATA and character references such as `model&#58;//a` read as they
// do for sdformat), each <include><uri> resolved by sdf::findFile with the loader's find
// callback, the call sdformat itself makes, so no URI form it accepts escapes the count.
class Census {
 public:
  explicit Census(const UriResolver& resolve) { config_.SetFindCallback(resolve); }

  SdfCensus of(const fs::path& file) {
    std::error_code ec;
    const fs::path key = fs::weakly_canonical(file, ec);
    if (const auto done = finished_.find(key); done != finished_.end()) return done->second;
    const std::string text = readCapped(file);
    tinyxml2::XMLDocument document;
    // Malformed XML is sdformat's to report (with its line); nothing is counted.
    if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) return {};
    const tinyxml2::XMLElement* root = document.RootElement();
    if (root == nullptr) return {};
    checkVersion(*root, file);

    SdfCensus census;
    std::vector<const tinyxml2::XMLElement*> includes;
    forEachElement(root, [&](const tinyxml2::XMLElement& element) {
      const std::string_view name = element.Name();
      if (name == "model") ++census.models;
      if (name == "collision") ++census.collisions;
      if (name == "include") includes.push_back(&element);
    });
    checkTotals(census, file, 0);
    chain_.push_back(key);
    for (const tinyxml2::XMLElement* include : includes) {
      const tinyxml2::XMLElement* uri_element = include->FirstChildElement("uri");
      if (uri_element == nullptr) continue;  // sdformat reports it
      const std::string uri = trimmed(uri_element->GetText());
      const int line = uri_element->GetLineNum();
      const fs::path included = includedFile(uri);
      if (included.empty()) continue;  // sdformat reports the URI
      const fs::path included_key = fs::weakly_canonical(included, ec);
      uris_.push_back(uri);
      if (std::find(chain_.begin(), chain_.end(), included_key) != chain_.end()) {
        throw InputError(file.string(), line, "include/uri",
                         "include cycle: " + chainText() + " leads back to a model it is in");
      }
      if (static_cast<int>(uris_.size()) > limits::kMaxIncludeDepth) {
        throw InputError(file.string(), line, "include/uri",
                         "includes nested deeper than " + std::to_string(limits::kMaxIncludeDepth) +
                             ": " + chainText());
      }
      const SdfCensus inner = of(included);
      uris_.pop_back();
      census.models += inner.models;
      census.collisions += inner.collisions;
      checkTotals(census, file, line);
    }
    chain_.pop_back();
    finished_[key] = census;
    return census;
  }

 private:
  fs::path includedFile(const std::string& uri) const {
    if (uri.empty()) return {};
    const std::string found = sdf::findFile(uri, true, true, config_);
    if (found.empty()) return {};
    std::error_code ec;
    if (fs::is_directory(found, ec)) return modelFileOfFolder(found);
    return fs::is_regular_file(found, ec) ? fs::path(found) : fs::path();
  }

  std::string chainText() const {
    std::string out;
    for (const std::string& uri : uris_) out += (out.empty() ? "" : " -> ") + uri;
    return out;
  }

  static void checkVersion(const tinyxml2::XMLElement& root, const fs::path& file) {
    if (std::string_view(root.Name()) != "sdf") return;
    const char* attribute = root.Attribute("version");
    if (attribute == nullptr) {
      throw InputError(file.string(), root.GetLineNum(), "sdf/version",
                       "expected <sdf version=\"major.minor\">, got no version");
    }
    const auto [major, minor] = versionOf(attribute);
    const auto [max_major, max_minor] = versionOf(sdf::SDF::Version());
    if (major < 0) {
      throw InputError(file.string(), root.GetLineNum(), "sdf/version",
                       std::string("expected a version major.minor, got '") + attribute + "'");
    }
    if (std::pair(major, minor) > std::pair(max_major, max_minor)) {
      throw InputError(file.string(), root.GetLineNum(), "sdf/version",
                       std::string("SDFormat ") + attribute +
                           " is newer than this libsdformat reads (" + sdf::SDF::Version() + ")");
    }
  }

  void checkTotals(const SdfCensus& census, const fs::path& file, int line) const {
    if (census.models > limits::kMaxWorldModels) {
      throw InputError(file.string(), line, "model",
                       "more than " + std::to_string(limits::kMaxWorldModels) +
                           " models (with includes): sdformat needs about 2.4 MB per model");
    }
    if (census.collisions > limits::kMaxWorldCollisions) {
      throw InputError(file.string(), line, "collision",
                       "more than " + std::to_string(limits::kMaxWorldCollisions) +
                           " collisions (with includes): sdformat needs about 170 kB per "
                           "collision");
    }
    const double estimate =
        limits::kSdformatBytesPerModel * static_cast<double>(census.models) +
        limits::kSdformatBytesPerCollision * static_cast<double>(census.collisions);
    if (estimate > limits::kMaxWorldLoadBytes) {
      throw InputError(
          file.string(), line, "model",
          std::to_string(census.models) + " models and " + std::to_string(census.collisions) +
              " collisions (with includes) would take sdformat about " +
              std::to_string(static_cast<long long>(estimate / 1e6)) +
              " MB to load (2.4 MB per model, 0.17 MB per collision); at most 1000 MB");
    }
  }

  sdf::ParserConfig config_;
  std::vector<fs::path> chain_;    // files being scanned, outermost first
  std::vector<std::string> uris_;  // the include URIs that led to them
  std::map<fs::path, SdfCensus> finished_;
};

}  // namespace

SdfCensus checkSdfCensus(const fs::path& file, const UriResolver& resolve) {
  return Census(resolve).of(file);
}

}  // namespace peacock::env
