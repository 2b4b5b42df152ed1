#pragma once

#include <string>
#include <vector>

#include "env/core/yaml_fields.hpp"

namespace peacock::planners {

/// One problem a planner's validate() found: the field (YAML key) and what was expected.
/// Every planner's parameter struct reports its problems this way.
struct ParamProblem {
  std::string field;
  std::string message;
};

/// Adds a problem unless `value` is finite and > 0 ("expected a finite number > 0, got v").
void requirePositive(std::vector<ParamProblem>& out, const char* field, double value);
/// Adds a problem unless `value` is finite and >= 0.
void requireNonNegative(std::vector<ParamProblem>& out, const char* field, double value);
/// Adds a problem when the integer `value` is below `least`.
void requireAtLeast(std::vector<ParamProblem>& out, const char* field, int value, int least);

/// Adds a problem when `value` is above `most`: the upper bounds that keep one planning cycle
/// finite in memory and time (docs/bad_input.md).
void requireAtMost(std::vector<ParamProblem>& out, const char* field, double value, double most);

/// "field: message; field: message", for exceptions outside a YAML file.
std::string describe(const std::vector<ParamProblem>& problems);

/// Throws env::InputError at the first problem's key (its file and line), naming every
/// problem with its dotted field name; returns when there is none.
void failOnProblems(const env::YamlFields& fields, const std::vector<ParamProblem>& problems);

}  // namespace peacock::planners
