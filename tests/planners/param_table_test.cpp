#include "planners/param_table.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <string>

namespace peacock::planners {
namespace {

enum class Shape { round, square };

struct Example {
  double length = 2.0;
  int count = 3;
  unsigned depth = 4;
  bool on = true;
  Shape shape = Shape::round;
  double free = 0.5;
};

std::vector<ParamProblem> checkOnly(const Example& p);

const ParamTable<Example>& exampleTable() {
  static const ParamTable<Example> table = {
      number("length", &Example::length, Bounds::positive(10.0), "m, a length"),
      integer("count", &Example::count, Bounds::atLeast(1), "a count"),
      integer("depth", &Example::depth, Bounds::atLeast(1, 16), "a depth"),
      flag("on", &Example::on, "a switch"),
      choice("shape", &Example::shape, {{"round", Shape::round}, {"square", Shape::square}},
             "a shape"),
      allowing("[0, 1]", number("free", &Example::free, Bounds::any(), "a fraction")),
  };
  return table;
}

std::vector<ParamProblem> checkOnly(const Example& p) { return checkParams(exampleTable(), p); }

Example read(const std::string& yaml) {
  env::YamlFields fields(YAML::Load(yaml), "p.yaml");
  return readParams(exampleTable(), fields, &checkOnly);
}

std::string messageOf(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const env::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParamTable, ReadsEveryKeyAndKeepsDefaultsForAbsentOnes) {
  const Example p = read("length: 3.5\nshape: square\non: false\n");
  EXPECT_EQ(p.length, 3.5);
  EXPECT_EQ(p.shape, Shape::square);
  EXPECT_FALSE(p.on);
  EXPECT_EQ(p.count, 3);
  EXPECT_EQ(p.depth, 4u);
}

TEST(ParamTable, RejectsUnknownKeysBadChoicesAndOutOfRangeValues) {
  EXPECT_NE(messageOf("lenght: 3\n").find("lenght"), std::string::npos);
  EXPECT_NE(messageOf("shape: oval\n").find("field 'shape': expected round or square, got 'oval'"),
            std::string::npos)
      << messageOf("shape: oval\n");
  const std::string over = messageOf("length: 11\n");
  EXPECT_NE(over.find("field 'length'"), std::string::npos) << over;
  EXPECT_NE(over.find("expected at most 10, got 11"), std::string::npos) << over;
  Example not_a_number;
  not_a_number.length = std::nan("");
  const std::vector<ParamProblem> nan_problems = checkOnly(not_a_number);
  ASSERT_EQ(nan_problems.size(), 1u);
  EXPECT_EQ(nan_problems[0].message.rfind("expected a finite number > 0", 0), 0u);
  EXPECT_NE(messageOf("count: 0\n").find("expected an integer >= 1, got 0"), std::string::npos);
  EXPECT_NE(messageOf("depth: 17\n").find("expected at most 16, got 17"), std::string::npos);
  EXPECT_EQ(messageOf("free: -5\n"), "");  // any: the range is validate()'s rule, not the table's
}

TEST(ParamTable, ChecksAChoiceSetInCodeToo) {
  Example p;
  p.shape = static_cast<Shape>(7);
  const std::vector<ParamProblem> problems = checkParams(exampleTable(), p);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].field, "shape");
  EXPECT_EQ(problems[0].message, "expected round or square, got 'unknown'");
}

TEST(ParamTable, BoundsPrintWhatTheyCheck) {
  EXPECT_EQ(Bounds::any().text(), "any");
  EXPECT_EQ(Bounds::positive().text(), "> 0");
  EXPECT_EQ(Bounds::nonNegative(2.0).text(), ">= 0, <= 2");
  EXPECT_EQ(Bounds::atLeast(1, 1e6).text(), ">= 1, <= 1e+06");
  std::vector<ParamProblem> out;
  Bounds::nonNegative(2.0).check(out, "x", 2.0);
  Bounds::nonNegative(2.0).check(out, "x", 0.0);
  EXPECT_TRUE(out.empty());
  Bounds::nonNegative(2.0).check(out, "x", -std::numeric_limits<double>::infinity());
  EXPECT_EQ(out.size(), 1u);
}

TEST(ParamTable, MarkdownHasOneRowPerParameterWithItsDefault) {
  const std::string md = paramTableMarkdown(exampleTable());
  EXPECT_EQ(md.rfind("| key | default | allowed | meaning |\n|---|---|---|---|\n", 0), 0u);
  EXPECT_NE(md.find("| `length` | 2 | > 0, <= 10 | m, a length |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| `count` | 3 | integer >= 1 | a count |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| `on` | true | true, false | a switch |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| `shape` | round | round, square | a shape |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| `free` | 0.5 | [0, 1] | a fraction |\n"), std::string::npos) << md;
}

}  // namespace
}  // namespace peacock::planners
