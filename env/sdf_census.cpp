#include "env/sdf_census.hpp"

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

#include "env/input_error.hpp"
#include "env/resource_limits.hpp"

namespace peacock::env {
namespace fs = std::filesystem;
namespace {

// The file's text with XML comments blanked out (newlines kept, so offsets keep their lines).
std::string readWithoutComments(const fs::path& file) {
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
  std::string text = buffer.str();
  for (std::size_t start = text.find("<!--"); start != std::string::npos;
       start = text.find("<!--", start)) {
    std::size_t end = text.find("-->", start + 4);
    end = end == std::string::npos ? text.size() : end + 3;
    for (std::size_t i = start; i < end; ++i)
      if (text[i] != '\n') text[i] = ' ';
    start = end;
  }
  return text;
}

int lineAt(const std::string& text, std::size_t offset) {
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

// Offsets of every start tag <name ...>, <name>, <name/> (not <name_other>).
std::vector<std::size_t> startTags(const std::string& text, std::string_view name) {
  std::vector<std::size_t> found;
  const std::string open = "<" + std::string(name);
  for (std::size_t at = text.find(open); at != std::string::npos;
       at = text.find(open, at + open.size())) {
    const std::size_t next = at + open.size();
    if (next >= text.size()) break;
    const char c = text[next];
    if (std::isspace(static_cast<unsigned char>(c)) || c == '>' || c == '/') found.push_back(at);
  }
  return found;
}

// "1.9" -> {1, 9}; {-1, -1} when it is not major.minor.
std::pair<int, int> versionOf(const std::string& text) {
  static const std::regex pattern(R"(^\s*(\d{1,4})\.(\d{1,4})\s*$)");
  std::smatch match;
  if (!std::regex_match(text, match, pattern)) return {-1, -1};
  return {std::stoi(match[1].str()), std::stoi(match[2].str())};
}

// The SDF file a resolved include names: a file as is, a model folder's model.config <sdf>
// entry (the first), else its model.sdf. "" when there is none.
fs::path modelFileOf(const fs::path& target) {
  std::error_code ec;
  if (fs::is_regular_file(target, ec)) return target;
  if (!fs::is_directory(target, ec)) return {};
  const fs::path config = target / "model.config";
  if (fs::is_regular_file(config, ec)) {
    const std::string text = readWithoutComments(config);
    static const std::regex entry(R"(<sdf[^>]*>\s*([^<]*?)\s*</sdf>)");
    std::smatch match;
    if (std::regex_search(text, match, entry)) {
      const fs::path file = target / match[1].str();
      if (fs::is_regular_file(file, ec)) return file;
    }
  }
  const fs::path fallback = target / "model.sdf";
  return fs::is_regular_file(fallback, ec) ? fallback : fs::path();
}

class Census {
 public:
  explicit Census(const UriResolver& resolve) : resolve_(resolve) {}

  SdfCensus of(const fs::path& file) {
    std::error_code ec;
    const fs::path key = fs::weakly_canonical(file, ec);
    if (const auto done = finished_.find(key); done != finished_.end()) return done->second;
    const std::string text = readWithoutComments(file);
    checkVersion(text, file);

    SdfCensus census;
    census.models = static_cast<std::int64_t>(startTags(text, "model").size());
    census.collisions = static_cast<std::int64_t>(startTags(text, "collision").size());
    checkTotals(census, file, 0);
    chain_.push_back(key);
    for (const std::size_t at : startTags(text, "include")) {
      const std::size_t end = text.find("</include>", at);
      const std::string body = text.substr(at, end == std::string::npos ? end : end - at);
      static const std::regex uri_pattern(R"(<uri>\s*([^<]*?)\s*</uri>)");
      std::smatch match;
      if (!std::regex_search(body, match, uri_pattern)) continue;
      const std::string uri = match[1].str();
      const int line = lineAt(text, at + static_cast<std::size_t>(match.position(0)));
      const fs::path included = includedFile(uri, file);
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
  fs::path includedFile(const std::string& uri, const fs::path& from) const {
    if (uri.starts_with("model://")) {
      const std::string target = resolve_(uri);
      return target.empty() ? fs::path() : modelFileOf(target);
    }
    if (uri.find("://") != std::string::npos) return {};
    const fs::path path(uri);
    return modelFileOf(path.is_absolute() ? path : from.parent_path() / path);
  }

  std::string chainText() const {
    std::string out;
    for (const std::string& uri : uris_) out += (out.empty() ? "" : " -> ") + uri;
    return out;
  }

  static void checkVersion(const std::string& text, const fs::path& file) {
    static const std::regex pattern(R"(<sdf\b[^>]*\bversion\s*=\s*["']([^"']*)["'])");
    std::smatch match;
    if (!std::regex_search(text, match, pattern)) return;  // sdformat reports a missing one
    const auto [major, minor] = versionOf(match[1].str());
    const auto [max_major, max_minor] = versionOf(sdf::SDF::Version());
    const int line = lineAt(text, static_cast<std::size_t>(match.position(0)));
    if (major < 0) {
      throw InputError(file.string(), line, "sdf/version",
                       "expected a version major.minor, got '" + match[1].str() + "'");
    }
    if (std::pair(major, minor) > std::pair(max_major, max_minor)) {
      throw InputError(file.string(), line, "sdf/version",
                       "SDFormat " + match[1].str() + " is newer than this libsdformat reads (" +
                           sdf::SDF::Version() + ")");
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
  }

  const UriResolver& resolve_;
  std::vector<fs::path> chain_;    // files being scanned, outermost first
  std::vector<std::string> uris_;  // the include URIs that led to them
  std::map<fs::path, SdfCensus> finished_;
};

}  // namespace

SdfCensus checkSdfCensus(const fs::path& file, const UriResolver& resolve) {
  return Census(resolve).of(file);
}

}  // namespace peacock::env
