#include "env/map/octree_file_check.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

constexpr int kTreeDepth = 16;  // OctoMap's fixed depth: leaves at depth 16

struct Header {
  std::string id;
  std::uint64_t size = 0;
  double resolution = 0.0;
  bool has_size = false;
  bool has_resolution = false;
};

// Walks the node stream of one format, counting nodes; false at the first byte that cannot be.
class NodeWalker {
 public:
  NodeWalker(std::string_view data, OctreeFormat format) : data_(data), format_(format) {}

  // The node at depth (root: 0) and everything below it.
  bool node(int depth, std::string& problem) {
    ++nodes_;
    if (format_ == OctreeFormat::full) {
      if (data_.size() - at_ < 5) return truncated(problem);
      float log_odds = 0.0f;
      std::memcpy(&log_odds, data_.data() + at_, sizeof log_odds);
      const auto children = static_cast<unsigned char>(data_[at_ + 4]);
      at_ += 5;
      if (!std::isfinite(log_odds)) {
        problem = "a node's log-odds is not a finite number at byte " + std::to_string(at_ - 5);
        return false;
      }
      if (children != 0 && depth >= kTreeDepth) return tooDeep(problem);
      for (int i = 0; i < 8; ++i)
        if ((children >> i) & 1u)
          if (!node(depth + 1, problem)) return false;
      return true;
    }
    if (data_.size() - at_ < 2) return truncated(problem);
    const auto low = static_cast<unsigned char>(data_[at_]);
    const auto high = static_cast<unsigned char>(data_[at_ + 1]);
    at_ += 2;
    // Two bits per child (OccupancyOcTreeBase::readBinaryNode): 10 free leaf, 01 occupied
    // leaf, 11 inner node (read next, depth first), 00 unknown.
    int inner_count = 0;
    for (int i = 0; i < 8; ++i) {
      const unsigned bits = ((i < 4 ? low : high) >> ((i % 4) * 2)) & 3u;
      if (bits == 0u) continue;
      if (bits == 3u) {
        ++inner_count;
      } else {
        ++nodes_;
      }
    }
    if (inner_count > 0 && depth + 1 >= kTreeDepth) return tooDeep(problem);
    for (int k = 0; k < inner_count; ++k)
      if (!node(depth + 1, problem)) return false;
    return true;
  }

  std::uint64_t nodes() const { return nodes_; }
  std::size_t consumed() const { return at_; }

 private:
  bool truncated(std::string& problem) const {
    problem = "the node stream ends early (truncated) after " + std::to_string(at_) + " bytes";
    return false;
  }
  bool tooDeep(std::string& problem) const {
    problem = "a node below the tree's 16 levels at byte " + std::to_string(at_);
    return false;
  }

  std::string_view data_;
  OctreeFormat format_;
  std::size_t at_ = 0;
  std::uint64_t nodes_ = 0;
};

bool parseUnsigned(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 19)
    return false;
  value = std::stoull(text);
  return true;
}

}  // namespace

void checkOctreeFile(const std::filesystem::path& file, OctreeFormat format) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(name, 0, "", "not found or not a regular file");
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (ec || bytes > kMaxOctreeFileBytes) {
    throw InputError(
        name, 0, "",
        "expected an OctoMap file of at most 1 GiB, got " + std::to_string(bytes) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (!in && !in.eof()) throw InputError(name, 0, "", "cannot be read");

  const std::string first_line =
      format == OctreeFormat::full ? "# Octomap OcTree file" : "# Octomap OcTree binary file";
  std::size_t at = 0;
  int line_number = 0;
  Header header;
  bool has_data = false;
  while (!has_data) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos)
      throw InputError(name, line_number + 1, "data", "the header ends before its 'data' line");
    std::string line = text.substr(at, end - at);
    at = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1) {
      if (line.rfind(first_line, 0) != 0)
        throw InputError(name, 1, "", "expected the first line '" + first_line + "'");
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    const std::size_t space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
    if (key == "data") {
      has_data = true;
    } else if (key == "id") {
      header.id = value;
    } else if (key == "size") {
      if (!parseUnsigned(value, header.size))
        throw InputError(name, line_number, "size", "expected a node count, got '" + value + "'");
      header.has_size = true;
    } else if (key == "res") {
      char* parsed_end = nullptr;
      header.resolution = std::strtod(value.c_str(), &parsed_end);
      if (value.empty() || parsed_end != value.c_str() + value.size() ||
          !std::isfinite(header.resolution) || header.resolution <= 0.0)
        throw InputError(name, line_number, "res",
                         "expected a finite resolution > 0 m, got '" + value + "'");
      header.has_resolution = true;
    } else {
      throw InputError(name, line_number, key, "unknown header line '" + line + "'");
    }
  }
  if (header.id != "OcTree")
    throw InputError(name, 0, "id", "expected 'id OcTree', got '" + header.id + "'");
  if (!header.has_size) throw InputError(name, 0, "size", "the header has no 'size' line");
  if (!header.has_resolution) throw InputError(name, 0, "res", "the header has no 'res' line");

  const std::string_view data = std::string_view(text).substr(at);
  if (header.size == 0) {
    if (!data.empty())
      throw InputError(name, 0, "data", "an empty tree ('size 0') followed by node bytes");
    return;
  }
  NodeWalker walker(data, format);
  std::string problem;
  if (!walker.node(0, problem)) throw InputError(name, 0, "data", problem);
  if (walker.consumed() != data.size()) {
    throw InputError(name, 0, "data",
                     std::to_string(data.size() - walker.consumed()) +
                         " bytes after the last node (edited or appended to)");
  }
  if (walker.nodes() != header.size) {
    throw InputError(name, 0, "size",
                     "the header says " + std::to_string(header.size) + " nodes, the data holds " +
                         std::to_string(walker.nodes()));
  }
}

}  // namespace peacock::env
