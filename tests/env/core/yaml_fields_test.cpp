#include "env/core/yaml_fields.hpp"

#include <gtest/gtest.h>

#include "tests/unique_temp_path.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "env/core/input_error.hpp"

namespace peacock::env {
namespace {

YamlFields fieldsOf(const std::string& text) { return YamlFields(YAML::Load(text), "test.yaml"); }

// Returns the message of the InputError thrown by f, or "" when nothing was thrown.
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlFields, ReadsTypedValuesAndKeepsDefaults) {
  YamlFields fields =
      fieldsOf("a: 1.5\nb: 3\nc: true\nd: text\ne: [1, 2, 3]\nf: 18446744073709551615\n");
  double a = 0;
  int b = 0;
  bool c = false;
  std::string d;
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  std::uint64_t f = 0;
  double absent = 7.0;
  fields.read("a", a);
  fields.read("b", b);
  fields.read("c", c);
  fields.read("d", d);
  fields.read("e", e);
  fields.read("f", f);
  fields.read("absent", absent);
  EXPECT_EQ(a, 1.5);
  EXPECT_EQ(b, 3);
  EXPECT_TRUE(c);
  EXPECT_EQ(d, "text");
  EXPECT_EQ(e, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(f, 18446744073709551615ULL);
  EXPECT_EQ(absent, 7.0);
  EXPECT_NO_THROW(fields.finish());
}

TEST(YamlFields, ResolvedYamlListsEveryReadKeyWithItsValueDefaultsIncluded) {
  YamlFields fields = fieldsOf("a: 0.30000000000000004\nb: 3\nd: 'say \"hi\"'\n");
  double a = 0;
  int b = 0;
  unsigned count = 9;
  bool flag = true;
  std::string d;
  Eigen::Vector3d v(1, -2.5, 3);
  std::vector<std::string> names{"x", "y z"};
  double nan_default = std::nan("");
  fields.read("a", a);
  fields.read("b", b);
  fields.read("count", count);
  fields.read("flag", flag);
  fields.read("d", d);
  fields.read("v", v);
  fields.read("names", names);
  fields.read("nan_default", nan_default);
  fields.read("a", a);  // a second read lists the key once
  EXPECT_EQ(fields.resolvedYaml(),
            "a: 0.30000000000000004\nb: 3\ncount: 9\nflag: true\nd: \"say \\\"hi\\\"\"\n"
            "v: [1, -2.5, 3]\nnames: [\"x\", \"y z\"]\nnan_default: .nan\n");
  // It reads back to the same values.
  YamlFields back = fieldsOf(fields.resolvedYaml());
  double a2 = 0;
  std::string d2;
  std::vector<std::string> names2;
  back.read("a", a2);
  back.read("d", d2);
  back.read("names", names2);
  EXPECT_EQ(a2, a);
  EXPECT_EQ(d2, "say \"hi\"");
  EXPECT_EQ(names2, names);
}

// Issue 27 item 6: a scenario name with the bytes \xe9\xff reached episode.json raw (not JSON),
// and every report then refused its own output. (YAML's escapes always give UTF-8: yaml-cpp
// encodes "\xe9" as U+00E9 and refuses a lone surrogate as a syntax error.)
TEST(YamlFields, StringsThatAreNotUtf8AreRefusedWithLineAndField) {
  const std::filesystem::path file = testing::uniqueTempPath("peacock_utf8", ".yaml");
  const auto errorIn = [&](const std::string& text) {
    std::ofstream(file) << text;
    return errorOf([&] { loadYamlFile(file.string()); });
  };
  EXPECT_EQ(errorIn("name: caf\xC3\xA9\nlabels: [\"\\u00e9\", \"\\xe9\"]\n"), "");
  const std::string raw = errorIn("speed: 3\nname: ok\xE9\xFF\n");
  EXPECT_NE(raw.find(":2: field 'name': expected UTF-8 text, got the byte 0xE9 at offset 2"),
            std::string::npos)
      << raw;
  EXPECT_NE(errorIn("a:\n  b: [1, \"x\xC3\"]\n").find(":2: field 'a.b[1]'"), std::string::npos);
  EXPECT_NE(errorIn("k\xFF: 1\n").find("expected UTF-8 text"), std::string::npos);  // a key
  std::filesystem::remove(file);
  EXPECT_NE(errorOf([] {
              requireUtf8Scalars(YAML::Load("{speed: \"\xC0\xAF\"}"), "--inline");
            }).find("--inline:1: field 'speed'"),
            std::string::npos);
}

TEST(YamlFields, UnknownKeyNamesLineAndField) {
  YamlFields root = fieldsOf("map:\n  resolution: 0.5\n  resolutoin: 0.4\n");
  YamlFields map = root.child("map");
  double resolution = 0;
  map.read("resolution", resolution);
  EXPECT_EQ(errorOf([&] { map.finish(); }), "test.yaml:3: field 'map.resolutoin': unknown key");
}

TEST(YamlFields, WrongTypeNamesLineAndField) {
  YamlFields fields = fieldsOf("x: 1\nspeed: fast\n");
  double speed = 0;
  EXPECT_EQ(errorOf([&] { fields.read("speed", speed); }),
            "test.yaml:2: field 'speed': expected a finite number, got 'fast'");
  int count = 0;
  YamlFields ints = fieldsOf("count: 2.5\n");
  EXPECT_NE(errorOf([&] { ints.read("count", count); }).find("expected an integer"),
            std::string::npos);
  unsigned depth = 0;
  YamlFields negative = fieldsOf("depth: -1\n");
  EXPECT_NE(errorOf([&] { negative.read("depth", depth); }).find("non-negative integer"),
            std::string::npos);
  Eigen::Vector3d v;
  YamlFields vec = fieldsOf("v: [1, 2]\n");
  EXPECT_NE(errorOf([&] { vec.read("v", v); }).find("three numbers"), std::string::npos);
  double nan_value = 0;
  YamlFields nan = fieldsOf("n: .nan\n");
  EXPECT_NE(errorOf([&] { nan.read("n", nan_value); }).find("finite number"), std::string::npos);
}

TEST(YamlFields, RequireReportsMissingKey) {
  YamlFields fields = fieldsOf("a: 1\n");
  double world = 0;
  EXPECT_EQ(errorOf([&] { fields.require("world", world); }),
            "test.yaml:1: field 'world': required key is missing");
}

TEST(YamlFields, NonMappingIsRejected) {
  EXPECT_NE(errorOf([] { fieldsOf("- 1\n- 2\n"); }).find("expected a mapping"), std::string::npos);
}

TEST(YamlFields, ChildrenIndexTheirFields) {
  YamlFields root = fieldsOf("boxes:\n  - {min: 1}\n  - {mni: 2}\n");
  auto boxes = root.children("boxes");
  ASSERT_EQ(boxes.size(), 2u);
  double m = 0;
  boxes[1].read("min", m);
  EXPECT_EQ(errorOf([&] { boxes[1].finish(); }), "test.yaml:3: field 'boxes[1].mni': unknown key");
}

TEST(YamlFile, MissingAndMalformedFilesAreInputErrors) {
  EXPECT_EQ(errorOf([] { loadYamlFile("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: file not found or not a regular file");
  const auto path = testing::uniqueTempPath("peacock_yaml_fields_bad", ".yaml");
  std::ofstream(path) << "a: [1, 2\nb: 3\n";
  const std::string message = errorOf([&] { loadYamlFile(path.string()); });
  EXPECT_NE(message.find(path.string() + ":"), std::string::npos) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace peacock::env
