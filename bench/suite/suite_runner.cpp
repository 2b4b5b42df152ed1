#include "bench/suite/suite_runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "bench/suite/child_process.hpp"
#include "bench/suite/suite_folder.hpp"
#include "env/core/input_error.hpp"
#include "metrics/io/atomic_file.hpp"

namespace peacock::bench {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void onInterrupt(int /*signal*/) { g_interrupted = 1; }

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm%02lds", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  return text;
}

// The progress line: a rewritten line on a terminal, else a plain line every 10 s at most.
class Progress {
 public:
  Progress(std::ostream& err, std::size_t total, std::size_t done)
      : err_(err),
        total_(total),
        done_(done),
        start_done_(done),
        terminal_(isatty(STDERR_FILENO) != 0) {}
  void episodeDone(bool failed) {
    ++done_;
    failed_ += failed ? 1 : 0;
    show(false);
  }
  void finish() { show(true); }
  /// Between completions: a plain line every 10 s (a terminal's line keeps its last state).
  void tick() {
    if (!terminal_) show(false);
  }

 private:
  void show(bool last) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (!terminal_ && !last && now - last_line_ < std::chrono::seconds(10)) return;
    last_line_ = now;
    const std::size_t ran = done_ - start_done_;
    std::string eta = "--";
    if (ran > 0)
      eta = clock(elapsed / static_cast<double>(ran) * static_cast<double>(total_ - done_));
    const std::string line = "suite: " + std::to_string(done_) + "/" + std::to_string(total_) +
                             " done, " + std::to_string(failed_) + " failed, elapsed " +
                             clock(elapsed) + ", left ~" + eta;
    if (terminal_) {
      err_ << "\r" << line << "\033[K" << (last ? "\n" : "") << std::flush;
    } else {
      err_ << line << "\n" << std::flush;
    }
  }

  std::ostream& err_;
  std::size_t total_;
  std::size_t done_;
  std::size_t start_done_;
  std::size_t failed_ = 0;
  bool terminal_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_line_ = start_;
};

}  // namespace

void prepareSuiteDir(const SuiteFile& suite, const SuiteRunOptions& options) {
  namespace fs = std::filesystem;
  const fs::path marker = options.out / "suite_name.txt";
  std::error_code ec;
  if (fs::exists(options.out, ec) && !fs::is_directory(options.out, ec))
    throw env::InputError(suite.file, 0, "--out",
                          "--out " + options.out.string() + " exists and is not a folder");
  // Read before anything is removed: the suite file may lie inside --out.
  const std::string suite_text = readText(suite.file);
  const std::vector<std::string> foreign = foreignEntries(options.out);
  std::string foreign_list;
  for (std::size_t i = 0; i < foreign.size() && i < 3; ++i)
    foreign_list += (i > 0 ? ", " : "") + foreign[i];
  if (foreign.size() > 3) foreign_list += ", ... (" + std::to_string(foreign.size()) + " in all)";
  if (fs::exists(marker)) {
    std::string name = readText(marker);
    while (!name.empty() && (name.back() == '\n' || name.back() == '\r')) name.pop_back();
    if (name != suite.name) {
      if (!options.overwrite)
        throw env::InputError(suite.file, 0, "--out",
                              "--out " + options.out.string() + " holds results of suite '" + name +
                                  "', not '" + suite.name +
                                  "' (choose another folder or pass --overwrite)");
      // Only what a suite wrote goes; the user's other files, and the suite file, stay.
      removeSuiteOwnedEntries(options.out, suite.file);
    }
  } else if (fs::exists(options.out) &&
             std::any_of(fs::directory_iterator(options.out), fs::directory_iterator(),
                         [](const fs::directory_entry& entry) {
                           return entry.path().filename() != "suite.lock";  // ours, just taken
                         })) {
    if (!foreign.empty())
      throw env::InputError(suite.file, 0, "--out",
                            "--out " + options.out.string() + " holds files no suite wrote (" +
                                foreign_list +
                                "); --overwrite removes only a suite's own files, so choose an "
                                "empty or new folder");
    if (!options.overwrite)
      throw env::InputError(suite.file, 0, "--out",
                            "--out " + options.out.string() +
                                " holds a suite's files but no suite_name.txt (pass --overwrite "
                                "to clear them)");
    removeSuiteOwnedEntries(options.out, suite.file);
  }
  fs::create_directories(options.out / "episodes");
  metrics::writeFileAtomically(marker, suite.name + "\n");
  metrics::writeFileAtomically(options.out / "suite.yaml", suite_text);
  std::vector<std::string> ids;
  for (const EpisodeSpec& e : suite.episodes) ids.push_back(e.id);
  writeEpisodeIds(options.out, ids);
}

std::vector<EpisodeJob> suiteJobs(const SuiteFile& suite, const SuiteRunOptions& options) {
  std::vector<EpisodeJob> jobs;
  const std::filesystem::path episodes = std::filesystem::absolute(options.out) / "episodes";
  for (const EpisodeSpec& e : suite.episodes) {
    EpisodeJob job;
    job.out = episodes / e.id;
    job.meta = {suite.name, e.spec_hash, e.scenario_name, e.planner,
                e.label,    e.variant,   e.mode,          e.seed};
    job.run_args = e.runArgs();
    job.wall_limit_s = suite.episode_wall_limit_s;
    // A Python planner's episode runs in the module's episode program, which takes run's
    // arguments (docs/python.md "Suites").
    job.executable = e.python_class.empty() ? options.episode_executable : PEACOCK_PYTHON_RUNNER;
    jobs.push_back(job);
  }
  return jobs;
}

std::vector<std::string> planLines(const SuiteFile& suite, const SuiteRunOptions& options) {
  const std::string exe =
      options.bench_executable.empty() ? selfExecutable() : options.bench_executable;
  std::vector<std::string> lines;
  for (const EpisodeJob& job : suiteJobs(suite, options)) {
    std::string line = shellQuoted(exe);
    for (const std::string& a : episodeJobArgs(job)) line += " " + shellQuoted(a);
    lines.push_back(line);
  }
  return lines;
}

SuiteRunSummary runSuiteProcesses(const SuiteFile& suite, const SuiteRunOptions& options,
                                  std::ostream& err) {
  const std::string exe =
      options.bench_executable.empty() ? selfExecutable() : options.bench_executable;
  const std::vector<EpisodeJob> jobs = suiteJobs(suite, options);
  SuiteRunSummary summary;
  summary.total = jobs.size();

  // Leftovers of an interrupted run: partial folders are removed, their episodes rerun.
  std::map<std::string, std::string> leftovers;  // id -> reason
  const std::filesystem::path episodes = options.out / "episodes";
  for (const auto& entry : std::filesystem::directory_iterator(episodes)) {
    const std::string name = entry.path().filename().string();
    for (const char* tag : {".partial.", ".stale."}) {
      const auto at = name.find(tag);
      if (at == std::string::npos) continue;
      leftovers[name.substr(0, at)] = "interrupted while being written";
      std::filesystem::remove_all(entry.path());
    }
  }
  std::vector<const EpisodeJob*> pending;
  for (const EpisodeJob& job : jobs) {
    const std::string id = job.out.filename().string();
    const std::optional<std::string> hash = metrics::completedSpecHash(job.out);
    if (hash && *hash == job.meta.spec_hash) {
      ++summary.skipped;
      continue;
    }
    if (hash) {
      err << "rerun " << id << ": its spec changed since it ran\n";
    } else if (std::filesystem::exists(job.out)) {
      err << "rerun " << id << ": partial or corrupt folder\n";
    } else if (leftovers.contains(id)) {
      err << "rerun " << id << ": " << leftovers[id] << "\n";
    }
    pending.push_back(&job);
  }
  if (summary.skipped > 0)
    err << "suite: " << summary.skipped << " of " << summary.total
        << " episodes already complete, skipped\n";

  g_interrupted = 0;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  struct sigaction previous {};
  sigaction(SIGINT, &action, &previous);

  Progress progress(err, summary.total, summary.skipped);
  std::map<pid_t, const EpisodeJob*> running;
  std::size_t next = 0;
  const std::size_t jobs_at_once = static_cast<std::size_t>(std::max(1, options.jobs));
  while ((next < pending.size() || !running.empty()) && !g_interrupted) {
    while (next < pending.size() && running.size() < jobs_at_once) {
      std::vector<std::string> argv = {exe};
      for (const std::string& a : episodeJobArgs(*pending[next])) argv.push_back(a);
      running[startChild(argv, "")] = pending[next];
      ++next;
    }
    bool any = false;
    for (auto it = running.begin(); it != running.end();) {
      const std::optional<ChildExit> exit = pollChild(it->first);
      if (!exit) {
        ++it;
        continue;
      }
      any = true;
      ++summary.ran;
      bool failed = exit->signaled || exit->exit_code != 0;
      if (!failed) {
        try {
          failed = !metrics::readSuiteEpisode(it->second->out, false).has_metrics;
        } catch (const std::exception&) {
          failed = true;
        }
      }
      if (failed) {
        ++summary.failed;
        const std::string id = it->second->out.filename().string();
        std::string status = "no result folder (" + exit->describe() + ")";
        try {
          const metrics::SuiteEpisode e = metrics::readSuiteEpisode(it->second->out, false);
          status = e.record.status + ": " + e.record.status_detail;
        } catch (const std::exception&) {
        }
        err << (isatty(STDERR_FILENO) ? "\r\033[K" : "") << "failed " << id << ": " << status
            << "\n";
      }
      progress.episodeDone(failed);
      it = running.erase(it);
    }
    if (!any) {
      progress.tick();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  if (g_interrupted) {
    for (const auto& [pid, job] : running) killGroup(pid);
    for (const auto& [pid, job] : running) waitChild(pid);
    summary.interrupted = true;
  }
  sigaction(SIGINT, &previous, nullptr);
  progress.finish();
  return summary;
}

}  // namespace peacock::bench
