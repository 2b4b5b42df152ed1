#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace peacock::metrics {

/// One JSON result file read back strictly (episode.json, timing.json, suite_episode.json):
/// every problem is an env::InputError naming the file and the field's dotted path, so a
/// truncated or hand-edited file is refused by name and never read as a default or a NaN.
class StrictJson {
 public:
  /// Reads and parses file: missing, unreadable or not JSON (a truncated file, a NaN literal)
  /// is an InputError naming it.
  explicit StrictJson(const std::filesystem::path& file);

  const std::string& file() const { return file_; }
  bool has(const std::vector<std::string>& path) const;
  /// The value at path (each part an object key); missing is an error naming the path.
  const nlohmann::json& at(const std::vector<std::string>& path) const;
  std::string text(const std::vector<std::string>& path) const;
  /// A finite number; null (how the writer stores a non-finite value) is an error.
  double finite(const std::vector<std::string>& path) const;
  /// A finite number >= 0.
  double nonNegative(const std::vector<std::string>& path) const;
  /// A finite number, or null read as NaN: for values the writer may store as null (a ratio
  /// over nothing, a volume at a time the episode did not reach).
  double numberOrNull(const std::vector<std::string>& path) const;
  /// A non-negative integer.
  std::uint64_t count(const std::vector<std::string>& path) const;
  /// The keys of the object at path, sorted.
  std::vector<std::string> keys(const std::vector<std::string>& path) const;

  [[noreturn]] void fail(const std::vector<std::string>& path, const std::string& message) const;

 private:
  std::string file_;
  nlohmann::json root_;
};

}  // namespace peacock::metrics
