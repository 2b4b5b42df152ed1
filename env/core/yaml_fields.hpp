#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace peacock::env {

/// Strict reader over one YAML mapping: typed reads with file/line/field in every error, and
/// finish() rejects any key that nothing read (a misspelt key is an error, never ignored).
/// Keys are optional unless read with require(); absent keys keep the caller's default.
class YamlFields {
 public:
  /// node must be a mapping (or null, meaning empty); path is the dotted prefix for messages.
  YamlFields(const YAML::Node& node, std::string file, std::string path = "");

  bool has(const std::string& key) const;
  /// The mapping's keys in file order (a mapping whose keys are data: names, not fields).
  std::vector<std::string> keys() const;
  /// Whether key holds a mapping (a field that takes a number or a mapping).
  bool isMapping(const std::string& key) const;

  void read(const std::string& key, double& value);
  void read(const std::string& key, int& value);
  void read(const std::string& key, unsigned& value);
  void read(const std::string& key, std::uint64_t& value);
  void read(const std::string& key, bool& value);
  void read(const std::string& key, std::string& value);
  /// A sequence of three numbers.
  void read(const std::string& key, Eigen::Vector3d& value);
  /// A sequence of strings.
  void read(const std::string& key, std::vector<std::string>& value);

  /// Like read() but the key must be present.
  template <typename T>
  void require(const std::string& key, T& value) {
    if (!has(key)) failMissing(key);
    read(key, value);
  }

  /// A nested mapping (empty if absent); it must be finished by the caller too.
  YamlFields child(const std::string& key);
  /// A nested sequence of mappings (empty if absent).
  std::vector<YamlFields> children(const std::string& key);

  /// Throws InputError for the first key that was never read.
  void finish() const;

  /// Every key read so far with the value it resolved to (the given one or the caller's
  /// default), one "key: value" line each in the order first read: what a parameter struct
  /// read from this mapping holds. Nested mappings (child(), children()) are not listed.
  std::string resolvedYaml() const;

  /// Throws InputError about key (its line when the key exists, else the mapping's line).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  const std::string& file() const { return file_; }
  std::string fieldName(const std::string& key) const;

 private:
  [[noreturn]] void failMissing(const std::string& key) const;
  YAML::Node valueOf(const std::string& key);
  int lineOf(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  void resolve(const std::string& key, std::string text);

  std::set<std::string> consumed_;
  std::vector<std::pair<std::string, std::string>> resolved_;  // in the order first read
};

/// Loads a YAML file as a mapping; missing file or syntax errors become InputError.
YAML::Node loadYamlFile(const std::string& file);

/// Throws InputError (file, line, the dotted field) for the first key or scalar of `node` that
/// is not valid UTF-8 once YAML's escapes are decoded ("\xe9" in a double-quoted string is a
/// byte, not a character): such a string would make every JSON record it reaches unreadable.
/// loadYamlFile checks every file it loads; inline YAML is checked by its reader.
void requireUtf8Scalars(const YAML::Node& node, const std::string& file);

}  // namespace peacock::env
