#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "bench/sim/scenario_overrides.hpp"

namespace peacock::bench {

/// One episode of a suite: a pure function of these values and the build.
struct EpisodeSpec {
  std::string id;             // its folder's name under DIR/episodes (filesystem-safe)
  std::string scenario_file;  // absolute
  std::string scenario_name;
  std::string planner;  // registry name; "python" for a Python planner
  // A Python planner (docs/python.md "Suites"): "package.module:Class", and the folder it is
  // imported from (the suite file's); both "" for a registered planner.
  std::string python_class;
  std::string python_path;
  std::string label;        // the planner entry's label (default: its name)
  std::string variant;      // "key=value,..." of the entry's grid point; "" without a grid
  std::string params_yaml;  // the variant's parameters, one-line flow YAML mapping
  std::string mode;         // kinematic | dynamic
  std::uint64_t seed = 0;
  ScenarioOverrides overrides;
  std::string spec_hash;  // of everything above but the paths, and the scenario's text

  /// `peacock-bench run` arguments (without the leading "run" and without --out).
  std::vector<std::string> runArgs() const;
};

/// A suite file (docs/suites.md), expanded: scenarios x planner variants x modes x seeds.
struct SuiteFile {
  std::string file;
  std::string name;
  double episode_wall_limit_s = 0.0;  // 0: no guard
  std::vector<EpisodeSpec> episodes;  // scenario-major, then planner, variant, mode, seed
};

/// Reads and expands a suite file. Every problem is an InputError naming the file, line and
/// key: unknown keys, no scenarios or planners, a planner name not in the registry, duplicate
/// labels, a bad mode, seeds <= 0, overrides out of range, a scenario that fails to load.
/// A list value inside a planner's params is a grid axis: one variant per combination, in
/// the order of the keys, the last key varying fastest.
SuiteFile loadSuiteFile(const std::filesystem::path& file);

/// The expensive checks, before any episode runs: every scenario's world loads, every seed's
/// (jittered) start is valid, every planner variant's parameters are accepted and its setup
/// accepts each scenario. Throws InputError on the first problem. With `progress`, a line
/// every few seconds says how far the checks are (a large grid sets up thousands of variants).
void checkSuite(const SuiteFile& suite, std::ostream* progress = nullptr);

/// Above this many episodes `suite run` and `suite plan` ask for --large (issue 27: a 10^5
/// grid ran silently for minutes and then estimated 21 hours).
inline constexpr std::size_t kLargeSuiteEpisodes = 10000;

/// Throws InputError for a suite above kLargeSuiteEpisodes unless `large` (--large).
void requireSizeAllowed(const SuiteFile& suite, bool large);

/// 64-bit FNV-1a as 16 hex digits: the spec hash.
std::string fnv1aHex(const std::string& text);

}  // namespace peacock::bench
