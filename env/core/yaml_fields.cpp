#include "env/core/yaml_fields.hpp"

#include <yaml-cpp/depthguard.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "env/core/input_error.hpp"
#include "env/core/resource_limits.hpp"
#include "env/core/utf8.hpp"

namespace peacock::env {
namespace {

// yaml-cpp marks are 0-based; -1 means unknown.
int lineOfNode(const YAML::Node& node) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : 0;
}

std::string describe(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

// Shortest text that reads back to the same double, in YAML (.nan, .inf).
std::string yamlNumberText(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

// A YAML double-quoted scalar: reads back as exactly this string, whatever it holds.
std::string quotedText(const std::string& value) {
  std::string out = "\"";
  for (const char c : value) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string vectorText(const Eigen::Vector3d& v) {
  return "[" + yamlNumberText(v.x()) + ", " + yamlNumberText(v.y()) + ", " + yamlNumberText(v.z()) +
         "]";
}

std::string listText(const std::vector<std::string>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + quotedText(values[i]);
  return out + "]";
}

}  // namespace

YamlFields::YamlFields(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw InputError(file_, lineOfNode(node_), path_,
                     "expected a mapping of keys, got " + describe(node_));
  }
}

std::string YamlFields::fieldName(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool YamlFields::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

std::vector<std::string> YamlFields::keys() const {
  std::vector<std::string> out;
  if (node_ && node_.IsMap()) {
    for (const auto& entry : node_) out.push_back(entry.first.Scalar());
  }
  return out;
}

bool YamlFields::isMapping(const std::string& key) const { return has(key) && node_[key].IsMap(); }

int YamlFields::lineOf(const std::string& key) const {
  if (node_ && node_.IsMap()) {
    for (const auto& entry : node_) {
      if (entry.first.Scalar() == key) return lineOfNode(entry.first);
    }
  }
  return node_ ? lineOfNode(node_) : 0;
}

void YamlFields::fail(const std::string& key, const std::string& message) const {
  throw InputError(file_, lineOf(key), fieldName(key), message);
}

void YamlFields::failMissing(const std::string& key) const { fail(key, "required key is missing"); }

YAML::Node YamlFields::valueOf(const std::string& key) {
  consumed_.insert(key);
  return node_[key];
}

void YamlFields::read(const std::string& key, double& value) {
  if (!has(key)) {
    consumed_.insert(key);
    resolve(key, yamlNumberText(value));
    return;
  }
  const YAML::Node v = valueOf(key);
  double parsed = 0.0;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, parsed) || !std::isfinite(parsed)) {
    fail(key, "expected a finite number, got " + describe(v));
  }
  value = parsed;
  resolve(key, yamlNumberText(value));
}

void YamlFields::read(const std::string& key, int& value) {
  double number = value;
  read(key, number);
  if (number != std::floor(number) || std::abs(number) > std::numeric_limits<int>::max()) {
    fail(key, "expected an integer, got " + describe(node_[key]));
  }
  value = static_cast<int>(number);
  resolve(key, std::to_string(value));
}

void YamlFields::read(const std::string& key, unsigned& value) {
  double number = value;
  read(key, number);
  if (number != std::floor(number) || number < 0 || number > std::numeric_limits<unsigned>::max()) {
    fail(key, "expected a non-negative integer, got " + describe(node_[key]));
  }
  value = static_cast<unsigned>(number);
  resolve(key, std::to_string(value));
}

void YamlFields::read(const std::string& key, std::uint64_t& value) {
  if (!has(key)) {
    consumed_.insert(key);
    resolve(key, std::to_string(value));
    return;
  }
  const YAML::Node v = valueOf(key);
  std::uint64_t parsed = 0;
  const bool negative = v.IsScalar() && !v.Scalar().empty() && v.Scalar()[0] == '-';
  if (!v.IsScalar() || negative || !YAML::convert<std::uint64_t>::decode(v, parsed)) {
    fail(key, "expected a non-negative integer, got " + describe(v));
  }
  value = parsed;
  resolve(key, std::to_string(value));
}

void YamlFields::read(const std::string& key, bool& value) {
  if (!has(key)) {
    consumed_.insert(key);
    resolve(key, value ? "true" : "false");
    return;
  }
  const YAML::Node v = valueOf(key);
  bool parsed = false;
  if (!v.IsScalar() || !YAML::convert<bool>::decode(v, parsed)) {
    fail(key, "expected true or false, got " + describe(v));
  }
  value = parsed;
  resolve(key, value ? "true" : "false");
}

void YamlFields::read(const std::string& key, std::string& value) {
  if (!has(key)) {
    consumed_.insert(key);
    resolve(key, quotedText(value));
    return;
  }
  const YAML::Node v = valueOf(key);
  if (!v.IsScalar()) fail(key, "expected a string, got " + describe(v));
  value = v.Scalar();
  resolve(key, quotedText(value));
}

void YamlFields::read(const std::string& key, Eigen::Vector3d& value) {
  if (!has(key)) {
    consumed_.insert(key);
    resolve(key, vectorText(value));
    return;
  }
  const YAML::Node v = valueOf(key);
  if (!v.IsSequence() || v.size() != 3) {
    fail(key, "expected a sequence of three numbers [x, y, z], got " + describe(v));
  }
  Eigen::Vector3d parsed;
  for (int i = 0; i < 3; ++i) {
    double component = 0.0;
    if (!v[i].IsScalar() || !YAML::convert<double>::decode(v[i], component) ||
        !std::isfinite(component)) {
      fail(key, "expected a sequence of three finite numbers, element " + std::to_string(i) +
                    " is " + describe(v[i]));
    }
    parsed[i] = component;
  }
  value = parsed;
  resolve(key, vectorText(value));
}

void YamlFields::read(const std::string& key, std::vector<std::string>& value) {
  if (!has(key)) {
    consumed_.insert(key);
    resolve(key, listText(value));
    return;
  }
  const YAML::Node v = valueOf(key);
  if (!v.IsSequence()) fail(key, "expected a sequence of strings, got " + describe(v));
  std::vector<std::string> parsed;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].IsScalar()) {
      fail(key, "expected a sequence of strings, element " + std::to_string(i) + " is " +
                    describe(v[i]));
    }
    parsed.push_back(v[i].Scalar());
  }
  value = parsed;
  resolve(key, listText(value));
}

void YamlFields::resolve(const std::string& key, std::string text) {
  // int and unsigned reads go through the double read: the last, typed text wins.
  for (auto& [name, resolved] : resolved_) {
    if (name == key) {
      resolved = std::move(text);
      return;
    }
  }
  resolved_.emplace_back(key, std::move(text));
}

std::string YamlFields::resolvedYaml() const {
  std::string out;
  for (const auto& [name, text] : resolved_) out += name + ": " + text + "\n";
  return out;
}

YamlFields YamlFields::child(const std::string& key) {
  consumed_.insert(key);
  if (!has(key)) return YamlFields(YAML::Node(), file_, fieldName(key));
  return YamlFields(node_[key], file_, fieldName(key));
}

std::vector<YamlFields> YamlFields::children(const std::string& key) {
  consumed_.insert(key);
  std::vector<YamlFields> result;
  if (!has(key)) return result;
  const YAML::Node v = node_[key];
  if (!v.IsSequence()) fail(key, "expected a sequence of mappings, got " + describe(v));
  for (std::size_t i = 0; i < v.size(); ++i) {
    result.emplace_back(v[i], file_, fieldName(key) + "[" + std::to_string(i) + "]");
  }
  return result;
}

void YamlFields::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (!consumed_.contains(key)) {
      throw InputError(file_, lineOfNode(entry.first), fieldName(key), "unknown key");
    }
  }
}

YAML::Node loadYamlFile(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(file, 0, "", "file not found or not a regular file");
  }
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (!ec && bytes > limits::kMaxYamlFileBytes)
    throw InputError(file, 0, "file",
                     "expected a YAML file of at most 1 MiB, got " + std::to_string(bytes) +
                         " bytes (yaml-cpp needs about 150 bytes of memory per byte read)");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw InputError(file, 0, "", "cannot read the file");
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp reports its nesting limit with the message "bad file".
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                     "expected YAML nested less deeply: more than " + std::to_string(e.depth()) +
                         " levels of nested sequences or mappings");
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                     "YAML syntax error: " + e.msg);
  }
  requireUtf8Scalars(root, file);
  return root;
}

void requireUtf8Scalars(const YAML::Node& node, const std::string& file) {
  // Iterative: a deeply nested document must not exhaust the stack here.
  std::vector<std::pair<YAML::Node, std::string>> pending{{node, ""}};
  const auto check = [&](const YAML::Node& scalar, const std::string& field) {
    const std::string& text = scalar.Scalar();
    const std::size_t bad = firstInvalidUtf8(text);
    if (bad == std::string::npos) return;
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[bad]));
    throw InputError(file, scalar.Mark().line >= 0 ? scalar.Mark().line + 1 : 0, field,
                     std::string("expected UTF-8 text, got the byte ") + byte + " at offset " +
                         std::to_string(bad) + " of the string");
  };
  while (!pending.empty()) {
    const auto [current, field] = pending.back();
    pending.pop_back();
    if (current.IsScalar()) {
      check(current, field);
    } else if (current.IsSequence()) {
      for (std::size_t i = 0; i < current.size(); ++i)
        pending.emplace_back(current[i], field + "[" + std::to_string(i) + "]");
    } else if (current.IsMap()) {
      for (const auto& entry : current) {
        const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
        const std::string child = field.empty() ? key : field + "." + key;
        if (entry.first.IsScalar()) check(entry.first, child);
        pending.emplace_back(entry.second, child);
      }
    }
  }
}

}  // namespace peacock::env
