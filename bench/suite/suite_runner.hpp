#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "bench/suite/episode_job.hpp"
#include "bench/suite/suite_file.hpp"

namespace peacock::bench {

/// How `suite run` / `suite plan` run a suite's episodes.
struct SuiteRunOptions {
  std::filesystem::path out;
  int jobs = 1;                    // episode processes at once
  bool overwrite = false;          // clear a suite's own files from a DIR of another suite
  std::string bench_executable;    // runs `suite episode`; "" = this program
  std::string episode_executable;  // `suite episode --episode-exe`; "" = peacock-bench itself
};

/// Makes out the suite's folder: refuses (InputError, field --out) a file, a folder that holds
/// another suite's results (out/suite_name.txt names another suite) unless overwrite, and a
/// folder without a marker that holds files no suite wrote, even with overwrite. Overwrite
/// removes only what a suite writes (bench/suite/suite_folder.hpp), never the suite file itself.
/// Writes suite_name.txt, a copy of the suite file (suite.yaml) and episode_ids.txt.
void prepareSuiteDir(const SuiteFile& suite, const SuiteRunOptions& options);

/// The job of each episode (its folder is out/episodes/<id>).
std::vector<EpisodeJob> suiteJobs(const SuiteFile& suite, const SuiteRunOptions& options);

/// One shell command line per episode (`peacock-bench suite episode ...`), self-contained: run
/// them in any order, anywhere that sees the same paths, then `suite report`.
std::vector<std::string> planLines(const SuiteFile& suite, const SuiteRunOptions& options);

/// Counts of a `suite run`.
struct SuiteRunSummary {
  std::size_t total = 0;
  std::size_t skipped = 0;  // already complete with the same spec hash
  std::size_t ran = 0;
  std::size_t failed = 0;    // of those ran: any status but a finished episode
  bool interrupted = false;  // SIGINT: the children were killed, the rest not started
};

/// Runs every episode not already complete, at most options.jobs processes at once, each as
/// `peacock-bench suite episode` (so exactly the commands of planLines()). Reports on err which
/// folders are rerun and why (missing ones silently), and a progress line. SIGINT kills the
/// running children and returns with interrupted set.
SuiteRunSummary runSuiteProcesses(const SuiteFile& suite, const SuiteRunOptions& options,
                                  std::ostream& err);

}  // namespace peacock::bench
