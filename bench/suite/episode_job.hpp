#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/report/suite_episode.hpp"

namespace peacock::bench {

/// One suite episode as a self-contained job: `peacock-bench suite episode` runs it.
struct EpisodeJob {
  std::filesystem::path out;          // the episode's final folder
  metrics::SuiteEpisodeMeta meta;     // written as suite_episode.json
  std::vector<std::string> run_args;  // `peacock-bench run` arguments, without "run" and --out
  double wall_limit_s = 0.0;          // 0: no wall-clock guard
  std::string executable;             // runs "<executable> run ..."; "" = this program
};

/// Runs the episode as a child process into "<out>.partial.<pid>" and renames that folder to
/// out once it is complete, so out is either absent, or a whole episode: its files (or, for a
/// child that died by a signal, was killed at the wall limit, or exited non-zero, an
/// episode.json with status process_crashed, wall_limit or process_failed and the reason),
/// suite_episode.json and run.log (the child's output). An earlier out is replaced. Returns
/// the recorded status ("ok" when the child finished its episode).
std::string runEpisodeJob(const EpisodeJob& job);

/// The `peacock-bench suite episode ...` arguments (after the program name) for job.
std::vector<std::string> episodeJobArgs(const EpisodeJob& job);

/// Quotes text for a POSIX shell when it needs it.
std::string shellQuoted(const std::string& text);

}  // namespace peacock::bench
