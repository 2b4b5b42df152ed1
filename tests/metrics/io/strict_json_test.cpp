#include "metrics/io/strict_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "env/core/input_error.hpp"
#include "tests/unique_temp_path.hpp"

namespace peacock::metrics {
namespace {

class StrictJsonFile : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove(file_); }
  StrictJson read(const std::string& text) {
    std::ofstream(file_, std::ios::trunc) << text;
    return StrictJson(file_);
  }
  // The field named by the InputError that reading path as kind throws, or "no error".
  template <typename Read>
  std::string refusal(const std::string& text, Read read_value) {
    try {
      read_value(read(text));
      return "no error";
    } catch (const env::InputError& e) {
      EXPECT_EQ(e.file(), file_.string()) << e.what();
      return e.field();
    }
  }
  std::filesystem::path file_ = peacock::testing::uniqueTempPath("peacock_strict_json", ".json");
};

TEST_F(StrictJsonFile, ReadsTypedValuesByPath) {
  const StrictJson j = read(R"({"a": {"b": 2.5, "n": 7, "s": "x", "z": null}, "c": {"k": {}}})");
  EXPECT_EQ(j.finite({"a", "b"}), 2.5);
  EXPECT_EQ(j.count({"a", "n"}), 7u);
  EXPECT_EQ(j.text({"a", "s"}), "x");
  EXPECT_TRUE(std::isnan(j.numberOrNull({"a", "z"})));
  EXPECT_TRUE(j.has({"a", "b"}));
  EXPECT_FALSE(j.has({"a", "b", "c"}));
  EXPECT_EQ(j.keys({"c"}), std::vector<std::string>{"k"});
}

TEST_F(StrictJsonFile, EveryProblemNamesTheFileAndTheDottedField) {
  const auto finite = [](const StrictJson& j) { j.finite({"a", "b"}); };
  EXPECT_EQ(refusal(R"({"a": {"b": "2"}})", finite), "a.b");   // wrong type
  EXPECT_EQ(refusal(R"({"a": {}})", finite), "a.b");           // missing
  EXPECT_EQ(refusal(R"({"a": 3})", finite), "a");              // not an object
  EXPECT_EQ(refusal(R"({"a": {"b": null}})", finite), "a.b");  // null where finite
  EXPECT_EQ(refusal(R"({"a": {"b": 1e999}})", finite), "");    // overflows: not JSON to nlohmann
  EXPECT_EQ(refusal(R"({"a": {"b": NaN}})", finite), "");      // not JSON
  EXPECT_EQ(refusal(R"({"a": {"b": 2)", finite), "");          // truncated
  EXPECT_EQ(refusal(R"([1, 2])", finite), "");                 // not an object
  const auto count = [](const StrictJson& j) { j.count({"n"}); };
  EXPECT_EQ(refusal(R"({"n": -1})", count), "n");
  EXPECT_EQ(refusal(R"({"n": 1.5})", count), "n");
  const auto non_negative = [](const StrictJson& j) { j.nonNegative({"v"}); };
  EXPECT_EQ(refusal(R"({"v": -0.5})", non_negative), "v");
  EXPECT_THROW(StrictJson("/nonexistent/episode.json"), env::InputError);
}

}  // namespace
}  // namespace peacock::metrics
