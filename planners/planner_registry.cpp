#include "planners/planner_registry.hpp"

#include "env/core/input_error.hpp"
#include "planners/frontier/frontier_params.hpp"
#include "planners/frontier/frontier_planner.hpp"
#include "planners/mbp/mbp_params.hpp"
#include "planners/mbp/mbp_planner.hpp"
#include "planners/peacock/peacock_params.hpp"
#include "planners/peacock/peacock_planner.hpp"
#include "planners/rrt/rrt_params.hpp"
#include "planners/rrt/rrt_planner.hpp"

namespace peacock::planners {

std::vector<std::string> plannerNames() { return {"peacock", "rrt", "rrtstar", "frontier", "mbp"}; }

std::unique_ptr<Planner> createPlanner(const std::string& name, env::YamlFields& params) {
  if (name == "peacock") return std::make_unique<PeacockPlanner>(peacockParamsFromYaml(params));
  if (name == "rrt") return std::make_unique<RrtPlanner>(rrtParamsFromYaml(params), TreeKind::rrt);
  if (name == "rrtstar") {
    return std::make_unique<RrtPlanner>(rrtParamsFromYaml(params), TreeKind::rrtstar);
  }
  if (name == "frontier") return std::make_unique<FrontierPlanner>(frontierParamsFromYaml(params));
  if (name == "mbp") return std::make_unique<MbpPlanner>(mbpParamsFromYaml(params));
  std::string known;
  for (const std::string& n : plannerNames()) known += (known.empty() ? "" : ", ") + n;
  throw env::InputError(params.file(), 0, "planner",
                        "unknown planner '" + name + "'; known planners: " + known);
}

}  // namespace peacock::planners
