#include "planners/param_problem.hpp"

#include "env/core/input_error.hpp"

#include <cmath>

namespace peacock::planners {

void requirePositive(std::vector<ParamProblem>& out, const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    out.push_back({field, "expected a finite number > 0, got " + std::to_string(value)});
  }
}

void requireNonNegative(std::vector<ParamProblem>& out, const char* field, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    out.push_back({field, "expected a finite number >= 0, got " + std::to_string(value)});
  }
}

void requireAtLeast(std::vector<ParamProblem>& out, const char* field, int value, int least) {
  if (value < least) {
    out.push_back({field, "expected an integer >= " + std::to_string(least) + ", got " +
                              std::to_string(value)});
  }
}

void requireAtMost(std::vector<ParamProblem>& out, const char* field, double value, double most) {
  if (value > most) {
    out.push_back(
        {field, "expected at most " + env::numberText(most) + ", got " + env::numberText(value)});
  }
}

std::string describe(const std::vector<ParamProblem>& problems) {
  std::string text;
  for (const ParamProblem& problem : problems) {
    if (!text.empty()) text += "; ";
    text += problem.field + ": " + problem.message;
  }
  return text;
}

void failOnProblems(const env::YamlFields& fields, const std::vector<ParamProblem>& problems) {
  if (problems.empty()) return;
  std::string message;
  for (const ParamProblem& problem : problems) {
    if (!message.empty()) message += "; ";
    message += fields.fieldName(problem.field) + ": " + problem.message;
  }
  fields.fail(problems.front().field, message);
}

}  // namespace peacock::planners
