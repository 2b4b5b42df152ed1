#include "planners/common/ompl_space.hpp"

#include <memory>
#include <mutex>
#include <stdexcept>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "env/core/seed_stream.hpp"

namespace peacock::planners::common {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Eigen::Vector3d toVector(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1], s->values[2]};
}

void setState(ob::State* state, const Eigen::Vector3d& p) {
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < 3; ++i) s->values[i] = p[i];
}

// RealVectorStateSampler whose generator is seeded explicitly (OMPL's default seeds every RNG
// from one process-global sequence, so results would depend on what ran before).
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// RRTstar whose goal-bias generator is seeded explicitly.
class SeededRrtStar : public og::RRTstar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, std::uint32_t seed) : RRTstar(si) {
    rng_.setLocalSeed(seed);
  }
};

// Straight motions checked by VehicleValidity at its motion_step spacing.
class VehicleMotionValidator : public ob::MotionValidator {
 public:
  VehicleMotionValidator(const ob::SpaceInformationPtr& si, const VehicleValidity& validity,
                         const env::OccupancyMap& map)
      : MotionValidator(si), validity_(validity), map_(map) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool valid = validity_.motionValid(map_, toVector(s1), toVector(s2));
    if (valid) {
      ++valid_;
    } else {
      ++invalid_;
    }
    return valid;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const Eigen::Vector3d a = toVector(s1);
    const Eigen::Vector3d b = toVector(s2);
    const double fraction = validity_.validFraction(map_, a, b);
    if (fraction >= 1.0) {
      ++valid_;
      return true;
    }
    if (last_valid.first != nullptr) setState(last_valid.first, a + fraction * (b - a));
    last_valid.second = fraction;
    ++invalid_;
    return false;
  }

 private:
  const VehicleValidity& validity_;
  const env::OccupancyMap& map_;
};

}  // namespace

void silenceOmplLogging() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

std::uint32_t derivedSeed(std::uint64_t seed, std::uint64_t stream) {
  auto mix = [](std::uint64_t z) { return env::splitMix64Finalize(z + env::kGoldenGamma); };
  const std::uint64_t mixed = mix(mix(seed) ^ (stream + 0x632be59bd9b4e019ULL));
  return static_cast<std::uint32_t>(mixed >> 32);
}

env::Aabb samplingBox(const PlannerContext& context) {
  if (context.flight_volume.empty()) return context.map_bounds;
  env::Aabb box = context.flight_volume.front();
  for (const env::Aabb& b : context.flight_volume) {
    box.min = box.min.cwiseMin(b.min);
    box.max = box.max.cwiseMax(b.max);
  }
  box.min = box.min.cwiseMax(context.map_bounds.min);
  box.max = box.max.cwiseMin(context.map_bounds.max);
  return box;
}

ob::SpaceInformationPtr makeSpaceInformation(const PlannerContext& context,
                                             const VehicleValidity& validity,
                                             const env::OccupancyMap& map, std::uint64_t seed) {
  silenceOmplLogging();
  const env::Aabb box = samplingBox(context);
  if (!box.valid()) {
    throw std::invalid_argument(
        "makeSpaceInformation: the flight volume and map bounds do not "
        "overlap");
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, box.min[i]);
    bounds.setHigh(i, box.max[i]);
  }
  space->setBounds(bounds);
  auto counter = std::make_shared<std::uint64_t>(0);
  space->setStateSamplerAllocator([seed, counter](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, derivedSeed(seed, (*counter)++));
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&validity, &map](const ob::State* state) {
    return validity.positionValid(map, toVector(state));
  });
  // OMPL's own interpolation resolution (used by e.g. path interpolation) matches too.
  si->setStateValidityCheckingResolution(
      std::min(1.0, validity.motionStep() / space->getMaximumExtent()));
  si->setMotionValidator(std::make_shared<VehicleMotionValidator>(si, validity, map));
  si->setup();
  return si;
}

ob::PlannerTerminationCondition countingTermination(std::uint64_t budget) {
  auto evaluations = std::make_shared<std::uint64_t>(0);
  return ob::PlannerTerminationCondition(
      [evaluations, budget] { return (*evaluations)++ >= budget; });
}

std::vector<Eigen::Vector3d> planPath(const ob::SpaceInformationPtr& si,
                                      const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                      const PathPlanOptions& options, std::uint64_t seed,
                                      PathPlanStats* stats) {
  silenceOmplLogging();
  PathPlanStats local;
  PathPlanStats& used = stats != nullptr ? *stats : local;
  used = {};
  ob::ScopedState<> start(si->getStateSpace());
  ob::ScopedState<> goal(si->getStateSpace());
  setState(start.get(), from);
  setState(goal.get(), to);
  if (!si->satisfiesBounds(start.get()) || !si->satisfiesBounds(goal.get()) ||
      !si->isValid(start.get()) || !si->isValid(goal.get())) {
    return {};
  }
  // The samplers a planner allocates draw from the space's seeded allocator; re-seed that
  // sequence per call so the same (si, seed) gives the same path whatever ran before.
  auto space = si->getStateSpace();
  auto counter = std::make_shared<std::uint64_t>(0);
  space->setStateSamplerAllocator([seed, counter](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, derivedSeed(seed, (*counter)++));
  });

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, 1e-6);
  ob::PlannerPtr planner;
  if (options.planner == "rrtconnect") {
    auto p = std::make_shared<og::RRTConnect>(si);
    p->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    if (options.range > 0.0) p->setRange(options.range);
    planner = p;
  } else if (options.planner == "rrtstar") {
    // Its goal bias (OMPL's 5%: how RRT* reaches a goal state exactly) draws from the
    // planner's own generator, seeded here.
    auto p = std::make_shared<SeededRrtStar>(si, derivedSeed(seed, 1u << 20));
    p->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    if (options.range > 0.0) p->setRange(options.range);
    planner = p;
  } else {
    return {};
  }
  planner->setProblemDefinition(pdef);
  // countingTermination's rule, with the count kept for the stats.
  const std::uint64_t budget = options.iterations;
  std::uint64_t& iterations = used.iterations;
  const ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition([&] {
    if (iterations >= budget) return true;
    ++iterations;
    return false;
  }));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return {};
  used.solved = true;
  const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  if (!path) return {};
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < path->getStateCount(); ++i)
    points.push_back(toVector(path->getState(i)));
  // Greedy shortcutting: deterministic (OMPL's PathSimplifier draws random vertex pairs).
  const auto& validator = *si->getMotionValidator();
  for (unsigned round = 0; round < options.simplify_rounds && points.size() > 2; ++round) {
    std::vector<Eigen::Vector3d> shortcut{points.front()};
    std::size_t i = 0;
    while (i + 1 < points.size()) {
      std::size_t j = points.size() - 1;
      for (; j > i + 1; --j) {
        setState(start.get(), points[i]);
        setState(goal.get(), points[j]);
        ++used.shortcut_checks;
        if (validator.checkMotion(start.get(), goal.get())) break;
      }
      shortcut.push_back(points[j]);
      i = j;
    }
    if (shortcut.size() == points.size()) break;
    points = std::move(shortcut);
  }
  return points;
}

}  // namespace peacock::planners::common
