#include "bench/suite/episode_job.hpp"

#include <unistd.h>

#include <chrono>
#include <thread>

#include "bench/suite/child_process.hpp"
#include "metrics/io/atomic_file.hpp"
#include "metrics/io/number_format.hpp"

namespace peacock::bench {
std::string shellQuoted(const std::string& text) {
  const bool plain = !text.empty() && text.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-=.,/:+@%") == std::string::npos;
  if (plain) return text;
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::vector<std::string> episodeJobArgs(const EpisodeJob& job) {
  const metrics::SuiteEpisodeMeta& m = job.meta;
  std::vector<std::string> args = {"suite",           "episode",  "--out",       job.out.string(),
                                   "--suite",         m.suite,    "--spec-hash", m.spec_hash,
                                   "--scenario-name", m.scenario, "--label",     m.label,
                                   "--variant",       m.variant};
  if (job.wall_limit_s > 0.0)
    args.insert(args.end(), {"--wall-limit", metrics::shortestText(job.wall_limit_s)});
  if (!job.executable.empty()) args.insert(args.end(), {"--episode-exe", job.executable});
  args.push_back("--");
  for (const std::string& a : job.run_args) args.push_back(a);
  return args;
}

std::string runEpisodeJob(const EpisodeJob& job) {
  const std::filesystem::path partial =
      job.out.string() + ".partial." + std::to_string(static_cast<long>(getpid()));
  std::filesystem::remove_all(partial);
  std::filesystem::create_directories(partial);
  std::vector<std::string> argv = {job.executable.empty() ? selfExecutable() : job.executable,
                                   "run"};
  for (const std::string& a : job.run_args) argv.push_back(a);
  argv.insert(argv.end(), {"--out", partial.string()});

  const auto start = std::chrono::steady_clock::now();
  pid_t child = 0;
  try {
    child = startChild(argv, partial / "run.log");
  } catch (const ChildStartError&) {
    // The harness could not start the episode: not a result of it, so no folder is left.
    std::filesystem::remove_all(partial);
    throw;
  }
  std::optional<ChildExit> exit;
  bool wall_limited = false;
  // Poll rather than block so the wall-clock guard can act (measurement only, never a result).
  while (!(exit = pollChild(child))) {
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    if (job.wall_limit_s > 0.0 && elapsed.count() > job.wall_limit_s) {
      killGroup(child);
      exit = waitChild(child);
      wall_limited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  std::string status = "ok";
  std::string detail;
  if (wall_limited) {
    status = metrics::toString(metrics::EpisodeStatus::wall_limit);
    detail = "killed after the episode wall-clock limit of " +
             metrics::shortestText(job.wall_limit_s) + " s";
  } else if (exit->signaled) {
    status = metrics::toString(metrics::EpisodeStatus::process_crashed);
    detail = "the episode process died by " + exit->describe();
  } else if (exit->exit_code != 0 || !std::filesystem::exists(partial / "episode.json")) {
    status = metrics::toString(metrics::EpisodeStatus::process_failed);
    detail = "the episode process ended with " + exit->describe() + " (see run.log)";
  }
  if (status != "ok") {
    // Whatever the child left is not a result: keep only its log.
    for (const auto& entry : std::filesystem::directory_iterator(partial))
      if (entry.path().filename() != "run.log") std::filesystem::remove_all(entry.path());
    metrics::SuiteEpisodeMeta meta = job.meta;
    metrics::writeFileAtomically(partial / "episode.json",
                                 metrics::failedEpisodeJson(meta, status, detail));
  }
  metrics::writeFileAtomically(partial / "suite_episode.json",
                               metrics::suiteEpisodeMetaJson(job.meta));
  // Replace an earlier (corrupt or changed) folder: move it aside, rename, then delete it.
  const std::filesystem::path stale =
      job.out.string() + ".stale." + std::to_string(static_cast<long>(getpid()));
  if (std::filesystem::exists(job.out)) std::filesystem::rename(job.out, stale);
  std::filesystem::rename(partial, job.out);
  std::filesystem::remove_all(stale);
  return status;
}

}  // namespace peacock::bench
