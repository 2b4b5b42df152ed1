#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "env/core/input_error.hpp"
#include "env/core/yaml_fields.hpp"
#include "planners/param_problem.hpp"

namespace peacock::planners {

/// The range a numeric parameter must lie in. check() reports with the shared messages of
/// param_problem.hpp; text() is what the docs' parameter tables print.
struct Bounds {
  enum class Floor { none, positive, non_negative, at_least };
  Floor floor = Floor::none;
  int least = 0;                                          // Floor::at_least (integers)
  double most = std::numeric_limits<double>::infinity();  // inclusive; infinity: no bound

  static Bounds any() { return {}; }
  static Bounds positive(double most = kNone) { return {Floor::positive, 0, most}; }
  static Bounds nonNegative(double most = kNone) { return {Floor::non_negative, 0, most}; }
  static Bounds atLeast(int least, double most = kNone) { return {Floor::at_least, least, most}; }

  void check(std::vector<ParamProblem>& out, const char* key, double value) const;
  std::string text() const;

 private:
  static constexpr double kNone = std::numeric_limits<double>::infinity();
};

/// One parameter of a planner's parameter struct P: its YAML key, how it is read into P and
/// checked, how its value prints, and the one line the docs show. A planner declares each of
/// its parameters once, in its table (ParamTable), and the table drives the reader, the range
/// checks, the resolved record (YamlFields lists what the reader read) and the docs.
template <typename P>
struct Param {
  std::string key;
  std::string allowed;  // the docs' "allowed" cell
  std::string doc;      // the docs' meaning cell
  std::function<void(env::YamlFields&, P&)> read;
  std::function<void(const P&, std::vector<ParamProblem>&)> check;
  std::function<std::string(const P&)> value_text;
};

template <typename P>
using ParamTable = std::vector<Param<P>>;

/// A real number in bounds.
template <typename P>
Param<P> number(const char* key, double P::*member, Bounds bounds, const char* doc) {
  return {key,
          bounds.text(),
          doc,
          [key, member](env::YamlFields& f, P& p) { f.read(key, p.*member); },
          [key, member, bounds](const P& p, std::vector<ParamProblem>& out) {
            bounds.check(out, key, p.*member);
          },
          [member](const P& p) { return env::numberText(p.*member); }};
}

/// An integer (int or unsigned) in bounds.
template <typename P, typename I>
requires std::is_integral_v<I> Param<P> integer(const char* key, I P::*member, Bounds bounds,
                                                const char* doc) {
  return {key,
          (bounds.floor == Bounds::Floor::none ? "integer" : "integer " + bounds.text()),
          doc,
          [key, member](env::YamlFields& f, P& p) { f.read(key, p.*member); },
          [key, member, bounds](const P& p, std::vector<ParamProblem>& out) {
            bounds.check(out, key, static_cast<double>(p.*member));
          },
          [member](const P& p) { return env::numberText(p.*member); }};
}

/// true or false.
template <typename P>
Param<P> flag(const char* key, bool P::*member, const char* doc) {
  return {key, "true, false",
          doc, [key, member](env::YamlFields& f, P& p) { f.read(key, p.*member); },
          {},  [member](const P& p) { return std::string(p.*member ? "true" : "false"); }};
}

/// One of named values of an enum.
template <typename P, typename E>
Param<P> choice(const char* key, E P::*member, std::vector<std::pair<std::string, E>> names,
                const char* doc) {
  std::string listed;  // "a or b", "a, b or c"
  std::string allowed;
  for (std::size_t i = 0; i < names.size(); ++i) {
    listed += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i].first;
    allowed += (i == 0 ? "" : ", ") + names[i].first;
  }
  const auto name_of = [names](E value) {
    for (const auto& [name, v] : names)
      if (v == value) return name;
    if constexpr (std::is_same_v<E, std::string>) return value;  // a string names itself
    return std::string("unknown");
  };
  return {key,
          allowed,
          doc,
          [key, member, names, listed, name_of](env::YamlFields& f, P& p) {
            std::string text = name_of(p.*member);
            f.read(key, text);
            for (const auto& [name, v] : names) {
              if (name == text) {
                p.*member = v;
                return;
              }
            }
            f.fail(key, "expected " + listed + ", got '" + text + "'");
          },
          [key, member, names, listed, name_of](const P& p, std::vector<ParamProblem>& out) {
            for (const auto& [name, v] : names)
              if (v == p.*member) return;
            out.push_back({key, "expected " + listed + ", got '" + name_of(p.*member) + "'"});
          },
          [member, name_of](const P& p) { return name_of(p.*member); }};
}

/// param with the docs' "allowed" cell replaced, for a rule validate() checks beyond a range.
template <typename P>
Param<P> allowing(std::string allowed, Param<P> param) {
  param.allowed = std::move(allowed);
  return param;
}

/// Every range problem of p, in table order.
template <typename P>
std::vector<ParamProblem> checkParams(const ParamTable<P>& table, const P& p) {
  std::vector<ParamProblem> out;
  for (const Param<P>& param : table)
    if (param.check) param.check(p, out);
  return out;
}

/// Reads every parameter of the table from fields (absent keys keep P's defaults), rejects
/// unknown keys (fields.finish()), then reports every problem of validate (the range checks of
/// the table and the rules between parameters) as one InputError at the first problem's key.
template <typename P>
P readParams(const ParamTable<P>& table, env::YamlFields& fields,
             std::vector<ParamProblem> (*validate)(const P&)) {
  P p;
  for (const Param<P>& param : table) param.read(fields, p);
  fields.finish();
  failOnProblems(fields, validate(p));
  return p;
}

/// The table as Markdown: key, default, allowed values and meaning, one row per parameter.
template <typename P>
std::string paramTableMarkdown(const ParamTable<P>& table) {
  const P defaults;
  std::string out = "| key | default | allowed | meaning |\n|---|---|---|---|\n";
  for (const Param<P>& param : table) {
    out += "| `" + param.key + "` | " + param.value_text(defaults) + " | " + param.allowed + " | " +
           param.doc + " |\n";
  }
  return out;
}

}  // namespace peacock::planners
