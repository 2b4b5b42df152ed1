#include "planners/param_problem.hpp"

namespace peacock::planners {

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
