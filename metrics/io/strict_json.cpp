#include "metrics/io/strict_json.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "env/core/input_error.hpp"

namespace peacock::metrics {
namespace {

std::string dotted(const std::vector<std::string>& path) {
  std::string out;
  for (const std::string& part : path) out += (out.empty() ? "" : ".") + part;
  return out;
}

std::string typeName(const nlohmann::json& j) { return j.type_name(); }

}  // namespace

StrictJson::StrictJson(const std::filesystem::path& file) : file_(file.string()) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw env::InputError(file_, 0, "", "missing or unreadable");
  std::stringstream text;
  text << in.rdbuf();
  try {
    root_ = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw env::InputError(file_, 0, "",
                          std::string("not valid JSON (truncated or hand-edited?): ") + e.what());
  }
  if (!root_.is_object())
    throw env::InputError(file_, 0, "", "expected a JSON object, got " + typeName(root_));
}

bool StrictJson::has(const std::vector<std::string>& path) const {
  const nlohmann::json* node = &root_;
  for (const std::string& key : path) {
    if (!node->is_object() || !node->contains(key)) return false;
    node = &(*node)[key];
  }
  return true;
}

const nlohmann::json& StrictJson::at(const std::vector<std::string>& path) const {
  const nlohmann::json* node = &root_;
  std::vector<std::string> walked;
  for (const std::string& key : path) {
    if (!node->is_object()) fail(walked, "expected an object, got " + typeName(*node));
    walked.push_back(key);
    if (!node->contains(key)) fail(walked, "missing");
    node = &(*node)[key];
  }
  return *node;
}

std::string StrictJson::text(const std::vector<std::string>& path) const {
  const nlohmann::json& j = at(path);
  if (!j.is_string()) fail(path, "expected a string, got " + typeName(j));
  return j.get<std::string>();
}

double StrictJson::finite(const std::vector<std::string>& path) const {
  const nlohmann::json& j = at(path);
  if (!j.is_number()) fail(path, "expected a finite number, got " + typeName(j));
  const double value = j.get<double>();
  if (!std::isfinite(value)) fail(path, "expected a finite number");  // 1e999 parses as inf
  return value;
}

double StrictJson::nonNegative(const std::vector<std::string>& path) const {
  const double value = finite(path);
  if (value < 0.0) fail(path, "expected a number >= 0, got " + at(path).dump());
  return value;
}

double StrictJson::numberOrNull(const std::vector<std::string>& path) const {
  if (at(path).is_null()) return std::numeric_limits<double>::quiet_NaN();
  return finite(path);
}

std::uint64_t StrictJson::count(const std::vector<std::string>& path) const {
  const nlohmann::json& j = at(path);
  if (!j.is_number_unsigned())
    fail(path, "expected an integer >= 0, got " + (j.is_number() ? j.dump() : typeName(j)));
  return j.get<std::uint64_t>();
}

std::vector<std::string> StrictJson::keys(const std::vector<std::string>& path) const {
  const nlohmann::json& j = at(path);
  if (!j.is_object()) fail(path, "expected an object, got " + typeName(j));
  std::vector<std::string> out;
  for (const auto& item : j.items()) out.push_back(item.key());
  return out;
}

void StrictJson::fail(const std::vector<std::string>& path, const std::string& message) const {
  throw env::InputError(file_, 0, dotted(path), message);
}

}  // namespace peacock::metrics
