#include "planners/planner_registry.hpp"

#include <algorithm>
#include <array>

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
namespace {

// The one list of planners: a name and how to build it from its parameters.
struct RegisteredPlanner {
  const char* name;
  std::unique_ptr<Planner> (*make)(env::YamlFields& params);
  std::string (*parameter_table)();
  const char* doc;
};

constexpr std::array kPlanners{
    RegisteredPlanner{"peacock",
                      [](env::YamlFields& p) -> std::unique_ptr<Planner> {
                        return std::make_unique<PeacockPlanner>(peacockParamsFromYaml(p));
                      },
                      [] { return paramTableMarkdown(peacockParamTable()); },
                      "docs/planners/peacock.md"},
    RegisteredPlanner{"rrt",
                      [](env::YamlFields& p) -> std::unique_ptr<Planner> {
                        return std::make_unique<RrtPlanner>(rrtParamsFromYaml(p), TreeKind::rrt);
                      },
                      [] { return paramTableMarkdown(rrtParamTable()); }, "docs/planners/rrt.md"},
    RegisteredPlanner{"rrtstar",
                      [](env::YamlFields& p) -> std::unique_ptr<Planner> {
                        return std::make_unique<RrtPlanner>(rrtParamsFromYaml(p),
                                                            TreeKind::rrtstar);
                      },
                      [] { return paramTableMarkdown(rrtParamTable()); }, "docs/planners/rrt.md"},
    RegisteredPlanner{"frontier",
                      [](env::YamlFields& p) -> std::unique_ptr<Planner> {
                        return std::make_unique<FrontierPlanner>(frontierParamsFromYaml(p));
                      },
                      [] { return paramTableMarkdown(frontierParamTable()); },
                      "docs/planners/frontier.md"},
    RegisteredPlanner{"mbp",
                      [](env::YamlFields& p) -> std::unique_ptr<Planner> {
                        return std::make_unique<MbpPlanner>(mbpParamsFromYaml(p));
                      },
                      [] { return paramTableMarkdown(mbpParamTable()); }, "docs/planners/mbp.md"},
};

const RegisteredPlanner* find(const std::string& name) {
  const auto* found = std::find_if(kPlanners.begin(), kPlanners.end(),
                                   [&](const RegisteredPlanner& p) { return name == p.name; });
  return found == kPlanners.end() ? nullptr : found;
}

}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const RegisteredPlanner& p : kPlanners) names.emplace_back(p.name);
  return names;
}

std::unique_ptr<Planner> createPlanner(const std::string& name, env::YamlFields& params) {
  if (const RegisteredPlanner* found = find(name)) return found->make(params);
  throw env::InputError(params.file(), 0, "planner",
                        "unknown planner '" + name + "'; known planners: " + knownPlanners());
}

std::string knownPlanners() {
  std::string known;
  for (const std::string& n : plannerNames()) known += (known.empty() ? "" : ", ") + n;
  return known;
}

std::string plannerParameterTable(const std::string& name) {
  const RegisteredPlanner* found = find(name);
  if (!found)
    throw env::InputError("", 0, "planner",
                          "unknown planner '" + name + "'; known planners: " + knownPlanners());
  return found->parameter_table();
}

std::string plannerDoc(const std::string& name) {
  const RegisteredPlanner* found = find(name);
  return found ? found->doc : "";
}

}  // namespace peacock::planners
