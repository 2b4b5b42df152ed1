#include "bench/suite/suite.hpp"

#include "bench/sim/episode_files.hpp"
#include "bench/sim/episode_runner.hpp"
#include "bench/sim/planner_context.hpp"
#include "metrics/io/atomic_file.hpp"
#include "metrics/report/suite_report.hpp"

namespace peacock::bench {

std::vector<metrics::EpisodeRecord> runSuite(const SimulatedWorld& world, const SuiteSpec& spec,
                                             const std::filesystem::path& out_dir) {
  // Bad input fails before any flight: every seed's start, and the planner against the
  // scenario (setup checks the context).
  for (const std::uint64_t seed : spec.seeds) episodeStart(world, seed);
  checkPlannerSetup(*spec.make_planner(), world.scenario, spec.planner_params_label);
  for (const env::VehicleMode mode : spec.modes)
    for (const std::uint64_t seed : spec.seeds)
      checkEpisodeFolder(out_dir / toString(mode) / ("seed_" + std::to_string(seed)), "--out");

  std::vector<metrics::EpisodeRecord> records;
  for (const env::VehicleMode mode : spec.modes) {
    for (const std::uint64_t seed : spec.seeds) {
      const std::unique_ptr<planners::Planner> planner = spec.make_planner();
      EpisodeOptions options;
      options.mode = mode;
      options.seed = seed;
      options.planner_params_yaml = spec.planner_params_yaml;
      const EpisodeOutput output = runEpisode(world, *planner, options);
      writeEpisodeFiles(out_dir / toString(mode) / ("seed_" + std::to_string(seed)), output);
      records.push_back(output.record);
    }
  }
  metrics::writeFileAtomically(out_dir / "suite.md", metrics::suiteMarkdown(records));
  metrics::writeFileAtomically(out_dir / "suite.csv", metrics::suiteCsv(records));
  return records;
}

}  // namespace peacock::bench
