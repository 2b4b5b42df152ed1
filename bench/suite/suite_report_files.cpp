#include "bench/suite/suite_report_files.hpp"

#include <unistd.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <set>
#include <sstream>

#include "bench/sim/silenced_stderr.hpp"
#include "bench/suite/child_process.hpp"
#include "bench/suite/suite_folder.hpp"
#include "env/core/input_error.hpp"
#include "env/map/octree_file_check.hpp"
#include "metrics/io/atomic_file.hpp"
#include "metrics/io/build_info.hpp"
#include "metrics/io/number_format.hpp"
#include "metrics/report/episode_table.hpp"
#include "metrics/report/ompl_benchmark_log.hpp"
#include "metrics/report/suite_episode.hpp"
#include "metrics/report/suite_tables.hpp"
#include "metrics/report/tuning_choice.hpp"

namespace peacock::bench {
namespace {

std::string safeName(const std::string& text) {
  std::string out;
  for (const char c : text)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ? c : '_';
  return out;
}

std::string nowUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &utc);
  return text;
}

std::string hostname() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  std::string host = name;
  std::replace(host.begin(), host.end(), ' ', '_');
  return host.empty() ? "unknown" : host;
}

// Occupied leaves of map.bt as "x,y,z,size" lines (OctoMap reads the file).
std::string occupiedCells(const std::filesystem::path& file) {
  env::checkOctreeFile(file, env::OctreeFormat::binary);  // a corrupt map.bt is refused by name
  octomap::OcTree tree(0.1);
  bool read = false;
  {
    const SilencedStderr quiet;  // OctoMap reports progress on stderr
    read = tree.readBinary(file.string());
  }
  if (!read) throw std::runtime_error(file.string() + ": cannot be read");
  std::string out = "x,y,z,size\n";
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    out += metrics::shortestText(it.getX()) + "," + metrics::shortestText(it.getY()) + "," +
           metrics::shortestText(it.getZ()) + "," + metrics::shortestText(it.getSize()) + "\n";
  }
  return out;
}

// For each group, the episode of median duration (the lower middle for an even count): the one
// whose occupied map the top-down plots draw.
std::vector<const metrics::SuiteEpisode*> medianEpisodes(
    const std::vector<metrics::SuiteEpisode>& episodes) {
  std::vector<std::string> groups;
  for (const auto& e : episodes)
    if (std::find(groups.begin(), groups.end(), e.group()) == groups.end())
      groups.push_back(e.group());
  std::vector<const metrics::SuiteEpisode*> chosen;
  for (const std::string& group : groups) {
    std::vector<const metrics::SuiteEpisode*> members;
    for (const auto& e : episodes)
      if (e.group() == group && e.has_metrics) members.push_back(&e);
    if (members.empty()) continue;
    std::stable_sort(members.begin(), members.end(), [](const auto* a, const auto* b) {
      return a->record.table3.duration_s < b->record.table3.duration_s;
    });
    chosen.push_back(members[(members.size() - 1) / 2]);
  }
  return chosen;
}

// Each chosen episode's occupied map, and the index of them.
void exportMaps(const std::filesystem::path& dir,
                const std::vector<const metrics::SuiteEpisode*>& chosen) {
  const std::filesystem::path data = dir / "plots" / "data";
  std::filesystem::create_directories(data);
  std::string index = "scenario,planner,variant,mode,seed,duration_s,episode,map_file\n";
  for (const metrics::SuiteEpisode* e : chosen) {
    const std::filesystem::path episode_dir = dir / "episodes" / e->id;
    const std::string map_file = safeName(e->id) + ".occupied.csv";
    metrics::writeFileAtomically(data / map_file, occupiedCells(episode_dir / "map.bt"));
    index += e->meta.scenario + "," + e->meta.label + "," + e->meta.variant + "," + e->meta.mode +
             "," + std::to_string(e->meta.seed) + "," +
             metrics::shortestText(e->record.table3.duration_s) + "," + e->id + "," + map_file +
             "\n";
  }
  metrics::writeFileAtomically(data / "median_episodes.csv", index);
}

bool runQuietly(const std::vector<std::string>& argv) {
  try {
    const ChildExit exit = waitChild(startChild(argv, "/dev/null"));
    return !exit.signaled && exit.exit_code == 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::string plottingPython() {
  for (const char* python : {"python3", "/usr/bin/python3"})
    if (runQuietly({python, "-c", "import matplotlib, numpy"})) return python;
  return "";
}

std::size_t writeSuiteReport(const std::filesystem::path& dir, bool plots, std::ostream& out,
                             std::ostream& err) {
  std::vector<std::string> problems;
  std::vector<metrics::SuiteEpisode> episodes =
      metrics::readSuiteEpisodes(dir / "episodes", true, problems);
  // The report covers the suite as it is now (episode_ids.txt, written by `suite run` and
  // `suite plan`): folders of episodes an edit removed are named and left out.
  const std::set<std::string> current = readEpisodeIds(dir);
  if (!current.empty()) {
    std::vector<std::string> ignored;
    std::erase_if(episodes, [&](const metrics::SuiteEpisode& e) {
      if (current.contains(e.id)) return false;
      ignored.push_back(e.id);
      return true;
    });
    std::erase_if(problems, [&](const std::string& p) {
      for (const std::string& id : ignored)
        if (p.find("/" + id + "/") != std::string::npos) return true;
      return false;
    });
    if (!ignored.empty()) {
      err << "report: left out " << ignored.size()
          << " episode folder(s) the suite no longer has (episode_ids.txt):";
      for (std::size_t i = 0; i < ignored.size() && i < 5; ++i) err << " " << ignored[i];
      err << (ignored.size() > 5 ? " ..." : "") << "\n";
    }
  }
  // A corrupt folder is refused, never left out silently: the report would average the rest.
  for (const std::string& p : problems) err << "corrupt: " << p << "\n";
  if (!problems.empty()) {
    throw env::InputError((dir / "episodes").string(), 0, "episodes",
                          std::to_string(problems.size()) +
                              " episode folder(s) cannot be read (listed above): no report "
                              "written; `suite run` reruns them, or remove them");
  }
  // The maps the plots draw are checked before anything is written, too.
  const std::vector<const metrics::SuiteEpisode*> chosen = medianEpisodes(episodes);
  if (plots)
    for (const metrics::SuiteEpisode* e : chosen)
      env::checkOctreeFile(dir / "episodes" / e->id / "map.bt", env::OctreeFormat::binary);
  if (episodes.empty())
    throw env::InputError((dir / "episodes").string(), 0, "episodes",
                          "expected a results folder with episode folders under episodes/, "
                          "found none: nothing written");
  std::string name = episodes.front().meta.suite;
  std::string table = "# Suite " + name + "\n\n" + std::to_string(episodes.size()) +
                      " episodes, made by `peacock-bench suite report`.\n\n" +
                      metrics::suiteTableMarkdown(episodes);
  metrics::writeFileAtomically(dir / "table.md", table);
  metrics::writeFileAtomically(dir / "table.csv", metrics::suiteTableCsv(episodes));
  metrics::writeFileAtomically(dir / "episodes.csv", metrics::episodeTableCsv(episodes));
  metrics::writeFileAtomically(dir / "timing.md", "# Suite " + name + ": measured costs\n\n" +
                                                      metrics::suiteTimingMarkdown(episodes));
  // A suite with a parameter grid: the tuning protocol's choice (docs/fair_baselines.md "Fair
  // baselines").
  const std::string tuning = metrics::tuningMarkdown(episodes);
  if (!tuning.empty())
    metrics::writeFileAtomically(dir / "tuning.md",
                                 "# Suite " + name + ": tuning protocol\n\n" + tuning);
  const metrics::BuildInfo build = metrics::currentBuildInfo();
  const metrics::OmplLogHeader header{"peacock-bench version " + build.git_commit, hostname(),
                                      nowUtc()};
  std::set<std::string> logs;
  for (const metrics::OmplExperimentLog& log : metrics::omplBenchmarkLogs(episodes, header)) {
    const std::string file = "ompl_benchmark." + safeName(log.name) + ".log";
    logs.insert(file);
    metrics::writeFileAtomically(dir / file, log.text);
  }
  // Report files of an earlier report that this one does not write (a scenario or mode the
  // suite no longer has, a tuning grid it dropped) would describe episodes it left out.
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    const bool stale_log =
        file.starts_with("ompl_benchmark.") && file.ends_with(".log") && !logs.contains(file);
    if (stale_log || (file == "tuning.md" && tuning.empty())) std::filesystem::remove(entry.path());
  }
  metrics::writeFileAtomically(dir / "build.txt",
                               "git_commit: " + build.git_commit + "\ncompiler: " + build.compiler +
                                   "\nbuild_type: " + build.build_type +
                                   "\nlibraries: " + build.libraries +
                                   "\nhost: " + metrics::hostSummary(build.host) + "\n");
  if (plots) {
    const std::string python = plottingPython();
    if (python.empty()) {
      err << "suite report: --plots needs python3 with matplotlib and numpy "
             "(scripts/install_deps.sh installs python3-matplotlib): no plots written\n";
    } else {
      std::filesystem::remove_all(dir / "plots");  // every plot is drawn again
      exportMaps(dir, chosen);
      const std::string script = std::string(PEACOCK_SOURCE_DIR) + "/scripts/plot_suite.py";
      const ChildExit exit = waitChild(startChild({python, script, dir.string()}, ""));
      if (exit.signaled || exit.exit_code != 0)
        err << "suite report: " << script << " failed (" << exit.describe() << ")\n";
    }
  }
  out << "report: " << (dir / "table.md").string() << " (" << episodes.size() << " episodes)\n";
  return episodes.size();
}

}  // namespace peacock::bench
