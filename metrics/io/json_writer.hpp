#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace peacock::metrics {

/// Minimal streaming JSON writer with deterministic number formatting (shortest round-trip
/// form via std::to_chars), so equal records give byte-identical files.
class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  /// Names the next value inside an object.
  JsonWriter& key(std::string_view name);
  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& value(double number);  // non-finite numbers are written as null
  JsonWriter& value(std::int64_t number);
  JsonWriter& value(std::uint64_t number);
  JsonWriter& value(int number) { return value(static_cast<std::int64_t>(number)); }
  JsonWriter& value(bool flag);
  JsonWriter& null();

  /// The document so far, with a trailing newline once the outermost value is closed.
  std::string str() const;

 private:
  void separate();
  void newline();
  void close(char bracket);

  std::string out_;
  // One entry per open container: true while no element has been written yet.
  std::vector<bool> first_in_container_;
  bool after_key_ = false;
};

/// Escapes a string for inclusion in JSON (quotes included).
std::string jsonQuoted(std::string_view text);

}  // namespace peacock::metrics
