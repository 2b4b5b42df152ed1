#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "env/map/occupancy_map.hpp"
#include "env/trajectory/trajectory.hpp"
#include "env/trajectory/vehicle_state.hpp"

namespace peacock::bench {

/// One planning cycle's inputs captured during an episode (`run --snapshot-at T`): the map as
/// the planner saw it and the vehicle state and reference it was given. Stored as
/// snapshot.yaml + snapshot.ot, it lets a benchmark replay a realistic cycle without flying
/// (BM_PeacockScoreCycle; bench/data/ holds one made by scripts/make_bench_assets.sh).
struct PlanSnapshot {
  double time_s = 0.0;  // episode time of the cycle
  env::VehicleState state;
  bool has_reference = false;
  env::ReferenceSample reference;
  env::MapParams map_params;
  std::string map_serialized;  // OccupancyMap::serialized()
  std::uint64_t map_hash = 0;  // OccupancyMap::hash() of that map
  std::string source;          // what made it: scenario, planner, mode, seed, commit
};

/// Writes dir/snapshot.yaml and dir/snapshot.ot (each to a temporary name, then renamed).
void writePlanSnapshot(const std::filesystem::path& dir, const PlanSnapshot& snapshot);

/// A snapshot read back, with its map.
struct LoadedPlanSnapshot {
  PlanSnapshot snapshot;  // map_serialized left empty
  env::OccupancyMap map;
};

/// Reads snapshot.yaml (strict: unknown keys and missing ones are InputErrors naming file,
/// line and field) and the .ot file it names (relative to it), and checks the map's hash
/// against the recorded one (field "map_hash": a stale or corrupted map is an error).
LoadedPlanSnapshot loadPlanSnapshot(const std::filesystem::path& yaml_file);

}  // namespace peacock::bench
