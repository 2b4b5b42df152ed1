#include "metrics/io/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace peacock::metrics {
namespace {

TEST(JsonWriter, NestedDocumentIsFormattedDeterministically) {
  JsonWriter json;
  json.beginObject();
  json.key("a").value(0.1);
  json.key("b").beginArray().value(1).value(std::uint64_t{18446744073709551615ULL}).endArray();
  json.key("c").beginObject().endObject();
  json.key("d").value(true);
  json.key("e").value(std::numeric_limits<double>::quiet_NaN());
  json.endObject();
  EXPECT_EQ(json.str(),
            "{\n  \"a\": 0.1,\n  \"b\": [\n    1,\n    18446744073709551615\n  ],\n"
            "  \"c\": {},\n  \"d\": true,\n  \"e\": null\n}\n");
}

TEST(JsonWriter, DoublesRoundTripExactly) {
  const double value = 27712.125000000004;
  JsonWriter json;
  json.value(value);
  EXPECT_EQ(std::stod(json.str()), value);
}

TEST(JsonQuoted, EscapesControlCharactersAndQuotes) {
  EXPECT_EQ(jsonQuoted("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
}

// Issue 27 item 6: raw non-UTF-8 bytes made episode.json invalid JSON. Text no input check
// covers (a path, a host name) is written with U+FFFD in place of each bad byte.
TEST(JsonQuoted, NeverWritesInvalidUtf8) {
  EXPECT_EQ(jsonQuoted("caf\xC3\xA9"), "\"caf\xC3\xA9\"");
  EXPECT_EQ(jsonQuoted("/tmp/\xE9\xFF/x"), "\"/tmp/\xEF\xBF\xBD\xEF\xBF\xBD/x\"");
}

}  // namespace
}  // namespace peacock::metrics
