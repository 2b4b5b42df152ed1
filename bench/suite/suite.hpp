#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench/sim/simulated_world.hpp"
#include "env/vehicle/vehicle_simulator.hpp"
#include "metrics/io/episode_record.hpp"
#include "planners/planner.hpp"

namespace peacock::bench {

/// What a suite runs: every mode x every seed, each with a fresh planner.
struct SuiteSpec {
  std::vector<env::VehicleMode> modes;
  std::vector<std::uint64_t> seeds;
  std::function<std::unique_ptr<planners::Planner>()> make_planner;
  std::string planner_params_yaml = "{}";                 // recorded with every episode
  std::string planner_params_label = "--planner-params";  // names the parameters in errors
};

/// Checks every seed's start, the planner's setup and every episode folder first (InputError
/// before any flight),
/// then runs the suite in order (mode-major, then seed), writing each episode's files to
/// out_dir/<mode>/seed_<N>/ (writeEpisodeFiles), then out_dir/suite.md (suiteMarkdown) and
/// out_dir/suite.csv. Deterministic: the same spec and world give the same records.
std::vector<metrics::EpisodeRecord> runSuite(const SimulatedWorld& world, const SuiteSpec& spec,
                                             const std::filesystem::path& out_dir);

}  // namespace peacock::bench
