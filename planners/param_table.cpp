#include "planners/param_table.hpp"

namespace peacock::planners {

void Bounds::check(std::vector<ParamProblem>& out, const char* key, double value) const {
  switch (floor) {
    case Floor::none:
      break;
    case Floor::positive:
      requirePositive(out, key, value);
      break;
    case Floor::non_negative:
      requireNonNegative(out, key, value);
      break;
    case Floor::at_least:
      if (value < least) {
        out.push_back({key, "expected an integer >= " + env::numberText(least) + ", got " +
                                env::numberText(value)});
      }
      break;
  }
  if (std::isfinite(most)) requireAtMost(out, key, value, most);
}

std::string Bounds::text() const {
  std::string floor_text;
  switch (floor) {
    case Floor::none:
      floor_text = "any";
      break;
    case Floor::positive:
      floor_text = "> 0";
      break;
    case Floor::non_negative:
      floor_text = ">= 0";
      break;
    case Floor::at_least:
      floor_text = ">= " + env::numberText(least);
      break;
  }
  if (!std::isfinite(most)) return floor_text;
  return (floor == Floor::none ? std::string() : floor_text + ", ") + "<= " + env::numberText(most);
}

}  // namespace peacock::planners
