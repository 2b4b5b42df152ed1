#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "env/map/occupancy_map.hpp"
#include "planners/common/vehicle_validity.hpp"
#include "planners/planner.hpp"

namespace peacock::planners::common {

/// Once per process (idempotent): OMPL's INFO line per solve is noise; warnings stay.
void silenceOmplLogging();

/// A 32-bit seed for ompl::RNG::setLocalSeed from a 64-bit seed and a stream index
/// (SplitMix64 of both, so nearby inputs give unrelated seeds).
std::uint32_t derivedSeed(std::uint64_t seed, std::uint64_t stream);

/// The box OMPL samples in: the flight volume's bounding box (the map bounds if the flight
/// volume is empty) intersected with the map bounds.
env::Aabb samplingBox(const PlannerContext& context);

/// An OMPL problem over the flight volume: RealVectorStateSpace(3) bounded by samplingBox(),
/// the validity checker is validity.positionValid on `map`, the motion validator is
/// validity.motionValid (its motion_step spacing, never OMPL's 1%-of-extent default), and
/// state samplers are seeded per sampler with RNG::setLocalSeed(derivedSeed(seed, n)) for the
/// n-th sampler allocated, never from OMPL's process-global seed. `map` and `validity` must
/// outlive the returned object. Throws std::invalid_argument for an empty sampling box.
ompl::base::SpaceInformationPtr makeSpaceInformation(const PlannerContext& context,
                                                     const VehicleValidity& validity,
                                                     const env::OccupancyMap& map,
                                                     std::uint64_t seed);

struct PathPlanOptions {
  std::string planner = "rrtconnect";  // "rrtconnect" or "rrtstar"
  unsigned iterations = 2000;          // planner loop iterations (counted termination)
  double range = 0.0;                  // m, maximum extension; 0 = OMPL's default
  unsigned simplify_rounds = 2;        // greedy shortcut passes (0 = none)
};

/// What one planPath call used.
struct PathPlanStats {
  // Termination-condition evaluations that let the planner go on: one per loop iteration
  // (RRTConnect also asks once while taking its goal state), at most options.iterations.
  std::uint64_t iterations = 0;
  bool solved = false;                // an exact solution was found
  std::uint64_t shortcut_checks = 0;  // motions checked by the shortcutting
};

/// OMPL path between two points through the space `si` describes, deterministic for a seed:
/// - the planner runs for exactly `iterations` loop iterations (a counting termination
///   condition, never seconds), on a NearestNeighborsLinear structure (insertion order only);
/// - RRT*'s goal bias draws from a generator seeded from `seed`, and the space's sampler
///   allocator is re-seeded from `seed` (what ran before on `si` does not matter);
/// - then greedy shortcutting: from each waypoint, jump to the farthest later one the motion
///   validator accepts.
/// Returns the waypoints from `from` to `to`, or empty when either end is invalid, no exact
/// solution is found or the planner type is unknown. `stats`, if given, is overwritten with
/// what the call used (all zero when it returns before planning).
std::vector<Eigen::Vector3d> planPath(const ompl::base::SpaceInformationPtr& si,
                                      const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                      const PathPlanOptions& options, std::uint64_t seed,
                                      PathPlanStats* stats = nullptr);

/// A termination condition that becomes true on its (budget + 1)-th evaluation: OMPL's RRT
/// loops evaluate it once per iteration, so it allows exactly `budget` iterations.
ompl::base::PlannerTerminationCondition countingTermination(std::uint64_t budget);

}  // namespace peacock::planners::common
