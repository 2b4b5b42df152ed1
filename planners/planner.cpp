#include "planners/planner.hpp"

namespace peacock::planners {

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::ok:
      return "ok";
    case PlanStatus::recovery:
      return "recovery";
    case PlanStatus::no_informative_move:
      return "no_informative_move";
    case PlanStatus::no_feasible_move:
      return "no_feasible_move";
    case PlanStatus::failed:
      return "failed";
  }
  return "unknown";
}

}  // namespace peacock::planners
