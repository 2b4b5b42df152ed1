#include "env/core/utf8.hpp"

#include <gtest/gtest.h>

namespace peacock::env {
namespace {

constexpr std::size_t kValid = std::string_view::npos;

TEST(Utf8, AcceptsWellFormedTextOfEveryLength) {
  EXPECT_EQ(firstInvalidUtf8(""), kValid);
  EXPECT_EQ(firstInvalidUtf8("maze wall_12"), kValid);
  EXPECT_EQ(firstInvalidUtf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\x81"), kValid);  // é € 🚁
  EXPECT_EQ(firstInvalidUtf8("\xEF\xBF\xBF\xF4\x8F\xBF\xBF"), kValid);  // U+FFFF, U+10FFFF
}

TEST(Utf8, FindsTheFirstBadByte) {
  EXPECT_EQ(firstInvalidUtf8("ok\xE9\xFF"), 2u);        // the model name
  EXPECT_EQ(firstInvalidUtf8("\xC0\xAF"), 0u);          // overlong '/'
  EXPECT_EQ(firstInvalidUtf8("\xE0\x80\xAF"), 0u);      // overlong, 3 bytes
  EXPECT_EQ(firstInvalidUtf8("a\xED\xA0\x80"), 1u);     // a surrogate
  EXPECT_EQ(firstInvalidUtf8("\xF4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(firstInvalidUtf8("\xF5\x80\x80\x80"), 0u);
  EXPECT_EQ(firstInvalidUtf8("ab\xE2\x82"), 2u);  // cut short
  EXPECT_EQ(firstInvalidUtf8("\x80"), 0u);        // a lone continuation byte
  EXPECT_EQ(firstInvalidUtf8("\xC3\xA9\xC3"), 2u);
}

TEST(Utf8, ReplacesEachBadByteAndKeepsTheRest) {
  EXPECT_EQ(validUtf8("ok\xE9\xFF!"), "ok\xEF\xBF\xBD\xEF\xBF\xBD!");
  EXPECT_EQ(validUtf8("caf\xC3\xA9"), "caf\xC3\xA9");
  EXPECT_EQ(firstInvalidUtf8(validUtf8("\xED\xA0\x80\xC0")), kValid);
}

}  // namespace
}  // namespace peacock::env
